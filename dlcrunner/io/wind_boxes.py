"""Turbulence boxes from and to files: a HAWC2 ``.bin`` set (with its JSON sidecar) or a TurbSim ``.bts``.

:func:`read_box` turns either into the time-ordered fluctuation box the wind room samples
(:class:`dlcrunner.wind.box.TurbulenceBox`); :func:`write_hawc2_set` and :func:`write_turbsim`
write one. HAWC2 boxes hold fluctuations and are convected at the case's mean wind
(Δt = Δx / V); a TurbSim file holds total velocities on its own time step, so each point's time
mean is removed (the sampler adds the template's sheared mean back) and its grid is placed by
its own heights (``z_bottom``) against the turbine's hub height.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from dlcrunner.errors import InputError
from dlcrunner.io.formats.hawc2_box import SIDECAR_NAME, read_hawc2_box, write_hawc2_box
from dlcrunner.io.formats.turbsim_box import read_bts, tower_heights, write_bts

__all__ = ["read_box", "write_hawc2_set", "write_turbsim"]


def read_box(path: str | Path, hub_height: float, wind_speed: float):
    """The box in ``path`` (``.bts``, a ``.json`` sidecar or the folder of a ``.bin`` set).

    Parameters
    ----------
    path : str or Path
        The file or folder [-].
    hub_height : float
        The turbine's hub height [m] (places a ``.bts`` grid).
    wind_speed : float
        The case's mean wind [m/s] (convects a HAWC2 box).

    Raises
    ------
    InputError
        A missing or malformed file, naming it.
    """
    from dlcrunner.wind.box import TurbulenceBox

    path = Path(path)
    if path.suffix.lower() == ".bts":
        content = read_bts(path)
        velocities = content["velocities"].astype(np.float64)
        fluctuations = (velocities - velocities.mean(axis=1, keepdims=True)).astype(np.float32)
        ny, nz = fluctuations.shape[2:]
        return TurbulenceBox(
            *(np.ascontiguousarray(c) for c in fluctuations),
            time_step=float(content["dt"]),
            y0=-0.5 * (ny - 1) * float(content["dy"]),
            z0=float(content["z_bottom"]) - float(hub_height),
            dy=float(content["dy"]),
            dz=float(content["dz"]),
            periodic=bool(content["periodic"]),
            metadata={"source": str(path), "format": "turbsim", "description": content["description"]},
        )
    if path.is_dir() or path.suffix.lower() == ".json":
        components, sidecar = read_hawc2_box(path)
        ny, nz = components["u"].shape[1:]
        dx, dy, dz = (float(sidecar[key]) for key in ("dx", "dy", "dz"))
        return TurbulenceBox(
            components["u"],
            components["v"],
            components["w"],
            time_step=dx / float(wind_speed),
            y0=-0.5 * (ny - 1) * dy,
            z0=-0.5 * (nz - 1) * dz,
            dy=dy,
            dz=dz,
            periodic=True,
            metadata={"source": str(path), "format": "hawc2", **{k: v for k, v in sidecar.items() if k != "files"}},
        )
    raise InputError(str(path), "wind.box", f"not a box: allowed a .bts file, a {SIDECAR_NAME} sidecar or its folder")


def write_hawc2_set(folder: Path, box, extra: dict | None = None) -> list[Path]:
    """Write ``box`` as ``folder/u.bin, v.bin, w.bin`` and ``box.json`` (dx from the box's V)."""
    metadata = dict(box.metadata)
    speed = float(metadata.get("mean_wind_speed", 1.0))
    sidecar = {
        "dx": box.time_step * speed,
        "dy": box.dy,
        "dz": box.dz,
        "mean_wind_speed": speed,
        **{k: v for k, v in metadata.items() if k not in ("grid",)},
        **(extra or {}),
    }
    return write_hawc2_box(Path(folder), {"u": box.u, "v": box.v, "w": box.w}, sidecar)


def write_turbsim(path: Path, box, hub_height: float, mean_speed=None) -> Path:
    """Write ``box`` as a TurbSim ``.bts``: u plus the mean wind, with TurbSim's tower points.

    Parameters
    ----------
    path : Path
        File to write [-].
    box : TurbulenceBox
        The fluctuations [m/s]; ``metadata["mean_wind_speed"]`` is the hub-height mean [m/s].
    hub_height : float
        Hub height [m]; the grid's rows are at ``hub_height + box.z0 + k dz``.
    mean_speed : callable, optional
        Mean wind [m/s] at an array of heights above the ground [m]; default uniform, the hub's.

    Notes
    -----
    The box has no points below its grid, where TurbSim also simulates the tower points
    (:func:`~dlcrunner.io.formats.turbsim_box.tower_heights`). They are written as the mean wind at
    their height plus the fluctuation of the grid's bottom centre (the middle column, or the mean
    of the two middle ones for an even ``ny``) at every time: fully correlated down the tower
    line, which makes the tower's wind loads no smoother than the lowest blade passage sees. The
    first tower point is at the bottom row itself, as in TurbSim.
    """
    speed = float(box.metadata.get("mean_wind_speed", 0.0))
    ny, nz = box.u.shape[1:]
    if mean_speed is None:
        def mean_speed(heights):
            return np.full(np.shape(heights), speed)
    z_bottom = hub_height + box.z0
    grid_heights = z_bottom + box.dz * np.arange(nz)
    stick_heights = tower_heights(z_bottom, box.dz)
    profile = np.asarray(mean_speed(grid_heights), dtype=float)
    stick_profile = np.asarray(mean_speed(stick_heights), dtype=float)
    velocities = np.stack([box.u + profile[None, None, :], box.v, box.w])
    middle = [ny // 2] if ny % 2 else [ny // 2 - 1, ny // 2]
    bottom_centre = [np.asarray(c, dtype=np.float64)[:, middle, 0].mean(axis=1) for c in (box.u, box.v, box.w)]
    tower = np.stack([fluctuation[:, None] + np.zeros(len(stick_heights)) for fluctuation in bottom_centre])
    tower[0] += stick_profile[None, :]
    return write_bts(
        path, velocities, box.time_step, box.dy, box.dz, speed, hub_height, z_bottom,
        periodic=box.periodic, description=f"dlcrunner {box.metadata.get('model', '')} box", tower=tower,
    )  # fmt: skip
