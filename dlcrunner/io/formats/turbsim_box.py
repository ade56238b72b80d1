"""TurbSim full-field binary wind files (``.bts``): reader and writer.

Layout (TurbSim user's guide, Jonkman 2009, App. B; read by OpenFAST InflowWind), little-endian::

    int16   ID            7 (not periodic) or 8 (periodic)
    int32   nz, ny, nTwr, nt
    float32 dz, dy, dt, u_hub, z_hub, z_bottom
    float32 slope_u, offset_u, slope_v, offset_v, slope_w, offset_w
    int32   n_char, then n_char bytes of description (ASCII)
    int16   for each time step: the grid (iz slowest, then iy, then u, v, w), then the nTwr
            tower points below the grid (u, v, w)

A velocity is ``(stored − offset) / slope`` [m/s]; the writer maps each component's range (grid
and tower points together) onto −32768 .. 32767 as TurbSim does (``WrBinTURBSIM``). The tower
points are TurbSim's "lollipop stick": at y = 0, the first at the grid's bottom height, then down
in steps of dz while above the ground, ``nTwr = int((z_bottom − 10⁻⁴ m) / dz) + 1`` of them (none
when that int is 0; TurbSim ``CreateGrid``); OpenFAST's InflowWind reads them top first
(``Read_TurbSim_BTS``) and interpolates between the last one and zero at the ground, so a point of
the tower below the grid has a wind speed. The grid's y runs from −(ny − 1) dy / 2 upwards (y to the left
looking downwind), z from ``z_bottom`` upwards; the velocities are total (mean wind included).
"""

from __future__ import annotations

import struct
from pathlib import Path

import numpy as np

from dlcrunner.errors import InputError
from dlcrunner.io.atomic import replacing

__all__ = ["read_bts", "tower_heights", "write_bts"]

_HEADER = struct.Struct("<h4i6f6fi")
_INT_MIN, _INT_MAX = -32768, 32767
TOLERANCE = 1e-4
"""TurbSim's ``Tolerance``: the lowest tower point stays this far above the ground [m]."""


def tower_heights(z_bottom: float, dz: float) -> np.ndarray:
    """Heights of TurbSim's tower points below a grid whose lowest row is at ``z_bottom`` [m].

    Parameters
    ----------
    z_bottom : float
        Height of the grid's lowest row above the ground [m].
    dz : float
        Vertical grid spacing [m].

    Returns
    -------
    numpy.ndarray
        ``z_bottom − i dz`` for ``i = 0 … n − 1``, ``n = int((z_bottom − TOLERANCE)/dz) + 1``, top
        first; empty when no point fits between the grid and the ground [m].

    Notes
    -----
    TurbSim's ``CreateGrid`` (OpenFAST ``modules/turbsim/src/TSsubs.f90``): ``NTwrPts =
    INT((Zbottom − Tolerance)/GridRes_Z)``, ``NTwrIndx = NTwrPts + 1``, no tower when ``NTwrPts < 1``.
    """
    below = int((z_bottom - TOLERANCE) / dz)
    if below < 1:
        return np.zeros(0)
    return z_bottom - dz * np.arange(below + 1)


def write_bts(
    path: Path,
    velocities: np.ndarray,
    dt: float,
    dy: float,
    dz: float,
    hub_speed: float,
    hub_height: float,
    z_bottom: float,
    *,
    periodic: bool = True,
    description: str = "written by dlcrunner",
    tower: np.ndarray | None = None,
) -> Path:
    """Write total velocities ``(3, nt, ny, nz)`` [m/s] (y index to +y, z up) as a ``.bts`` file.

    Parameters
    ----------
    path : Path
        File to write [-].
    velocities : numpy.ndarray
        u, v, w [m/s] at every time, column and row.
    dt, dy, dz : float
        Time step [s] and grid spacings [m].
    hub_speed, hub_height, z_bottom : float
        Hub-height mean wind [m/s], hub height [m], height of the lowest row [m].
    periodic : bool
        ID 8 (the field repeats after nt steps) or 7 [-].
    description : str
        ASCII text kept in the header [-].
    tower : numpy.ndarray, optional
        u, v, w [m/s] of the tower points ``(3, nt, nTwr)``, top first, at :func:`tower_heights`;
        none by default (``nTwr = 0``).
    """
    velocities = np.asarray(velocities, dtype=np.float64)
    _, nt, ny, nz = velocities.shape
    tower = np.zeros((3, nt, 0)) if tower is None else np.asarray(tower, dtype=np.float64)
    if tower.shape[:2] != (3, nt):
        raise ValueError(f"tower points of shape {tower.shape}: expected (3, {nt}, nTwr)")
    n_tower = tower.shape[2]
    slopes, offsets = [], []
    for component, stick in zip(velocities, tower, strict=True):
        low = min(float(component.min()), float(stick.min(initial=np.inf)))
        high = max(float(component.max()), float(stick.max(initial=-np.inf)))
        slope = (_INT_MAX - _INT_MIN) / (high - low) if high > low else 1.0
        slopes.append(slope)
        offsets.append(_INT_MIN - slope * low)
    scale = np.array(slopes)[:, None, None, None]
    shift = np.array(offsets)[:, None, None, None]
    stored = np.clip(np.rint(velocities * scale + shift), _INT_MIN, _INT_MAX).astype("<i2")
    grid = np.transpose(stored, (1, 3, 2, 0)).reshape(nt, 3 * ny * nz)  # (nt, nz, ny, 3)
    scale, shift = scale[:, :, :, 0], shift[:, :, :, 0]
    stick = np.clip(np.rint(tower * scale + shift), _INT_MIN, _INT_MAX).astype("<i2")
    data = np.concatenate([grid, np.transpose(stick, (1, 2, 0)).reshape(nt, 3 * n_tower)], axis=1)
    text = description.encode("ascii", "replace")
    header = _HEADER.pack(
        8 if periodic else 7, nz, ny, n_tower, nt, dz, dy, dt, hub_speed, hub_height, z_bottom,
        slopes[0], offsets[0], slopes[1], offsets[1], slopes[2], offsets[2], len(text),
    )  # fmt: skip
    with replacing(Path(path)) as temporary:
        temporary.write_bytes(header + text + np.ascontiguousarray(data).tobytes())
    return Path(path)


def read_bts(path: Path) -> dict:
    """Read a ``.bts`` file.

    Returns
    -------
    dict
        ``velocities`` float32 (3, nt, ny, nz) [m/s] (y index to +y, z up), ``tower`` float32
        (3, nt, nTwr) [m/s] (top first, at :func:`tower_heights`), ``dt`` [s], ``dy``,
        ``dz`` [m], ``hub_speed`` [m/s], ``hub_height``, ``z_bottom`` [m], ``periodic``,
        ``description``.

    Raises
    ------
    InputError
        Not a TurbSim full-field file, or cut short.
    """
    path = Path(path)
    try:
        raw = path.read_bytes()
    except FileNotFoundError:
        raise InputError(str(path), "", "no such file") from None
    if len(raw) < _HEADER.size:
        raise InputError(str(path), "", f"{len(raw)} bytes: too short for a TurbSim .bts header")
    fields = _HEADER.unpack_from(raw)
    identifier, nz, ny, n_tower, nt = fields[:5]
    dz, dy, dt, hub_speed, hub_height, z_bottom = fields[5:11]
    slopes, offsets = np.array(fields[11:17:2]), np.array(fields[12:17:2])
    n_char = fields[17]
    if identifier not in (7, 8) or min(nz, ny, nt) < 1 or n_tower < 0 or n_char < 0:
        raise InputError(str(path), "", f"not a TurbSim full-field file (ID {identifier}, grid {nz} × {ny} × {nt})")
    start = _HEADER.size + n_char
    per_step = 3 * (ny * nz + n_tower)
    if len(raw) - start < 2 * per_step * nt:
        raise InputError(str(path), "", f"{len(raw)} bytes: the header announces {nt} steps of {ny} × {nz} points")
    data = np.frombuffer(raw, dtype="<i2", count=per_step * nt, offset=start).reshape(nt, per_step)
    grid = data[:, : 3 * ny * nz].reshape(nt, nz, ny, 3)
    velocities = (np.transpose(grid, (3, 0, 2, 1)) - offsets[:, None, None, None]) / slopes[:, None, None, None]
    stick = data[:, 3 * ny * nz :].reshape(nt, n_tower, 3)
    tower = (np.transpose(stick, (2, 0, 1)) - offsets[:, None, None]) / slopes[:, None, None]
    return {
        "velocities": velocities.astype(np.float32),
        "tower": tower.astype(np.float32),
        "dt": dt,
        "dy": dy,
        "dz": dz,
        "hub_speed": hub_speed,
        "hub_height": hub_height,
        "z_bottom": z_bottom,
        "periodic": identifier == 8,
        "description": raw[_HEADER.size : start].decode("ascii", "replace"),
    }
