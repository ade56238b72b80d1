"""Turbulence boxes: the grid rule, the memory bound, the box record and its rotor average.

* :class:`BoxGrid` and :func:`box_grid` -- points and spacings of a box from the rotor and the
  duration (the rule below), or given (HAWC2-style 8192 × 32 × 32 for 600 s).
* :func:`generation_bytes` and :func:`check_memory` -- the stated peak-memory bound.
* :class:`TurbulenceBox` -- the time-ordered fluctuation field (float32) the kernel samples.
* :func:`disk_weights` and :func:`rotor_effective_series` -- the rotor-disk average of u, the
  rotor-effective wind of the table rotor taken from the same box.

Grid rule (:func:`box_grid`)
----------------------------
Across the wind: ``n_lateral`` (32) points in y and z, centred on the hub, spanning
``LATERAL_MARGIN`` (1.1) rotor diameters: Δy = Δz = 1.1 · 2R / (n − 1) (4.47 m for the NREL 5 MW,
2.48 m for the WindPACT 1.5 MW). Along the wind: the box period covers the duration exactly,
Δx = V T / n_x, with n_x the smallest power of two such that Δx ≤ Δy (near-cubic cells; 2048 for
600 s at 10 m/s on the 5 MW rotor). So a box point passes the rotor every Δx / V = T / n_x
(0.29 s), and the box resolves the rotor's 1P-3P rotational sampling (0.2-0.6 Hz) of the
lateral structure on a grid ~1/30 of the diameter. Any (n_x, n_y, n_z) can be asked for instead.

Memory bound
------------
Storage: 3 × n_x n_y n_z float32 (101 MB for 8192 × 32 × 32, 403 MB for the 32768 × 32 × 32 of a
3 h run of the NREL 5 MW at 11 m/s). A Mann box is generated one block of x-wavenumber planes at a
time (:func:`dlcrunner.wind.mann.mann_box`): it holds the three (k1, y, z) spectra (complex64 on the
n_x/2 + 1 stored planes, as many bytes as the box), the three float32 components, one block's
float64 stencil temporaries (:data:`_BLOCK_BYTES`) and, when the stencil is kept whole (9 float32
per stored wave vector, up to :data:`dlcrunner.wind.mann.STORED_STENCIL_BYTES`), the stencil:
:func:`generation_bytes`, about twice the box's storage plus 0.1 GB. Grids whose estimate exceeds
:data:`MEMORY_LIMIT` (1.5 GB) are refused: on the 5 MW rotor at 11 m/s, runs longer than 3.7 h
(13 300 s; the next grid, 65 536 × 32 × 32, needs 1.7 GB).
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple

import numpy as np

__all__ = [
    "LATERAL_MARGIN",
    "MEMORY_LIMIT",
    "BoxGrid",
    "TurbulenceBox",
    "box_grid",
    "centred_box",
    "check_memory",
    "disk_weights",
    "generation_bytes",
    "grid_axes",
    "rotor_effective_series",
]

LATERAL_MARGIN = 1.1
"""Box width and height over the rotor diameter [-]."""

DEFAULT_LATERAL_POINTS = 32
"""Points across the wind in y and in z [-] (HAWC2's usual 32 × 32)."""

MEMORY_LIMIT = 1.5e9
"""Largest estimated peak memory of one box generation [B]."""

_PLANES_AT_ONCE = 4096  # [-] planes of the disk average converted to float64 at once
_BLOCK_BYTES = 1.0e8  # [B] one float64 stencil block of dlcrunner.wind.mann (2^16 wave vectors) and its temporaries


class BoxGrid(NamedTuple):
    """Points and spacings of a box: x along the wind (time-ordered), y to the left, z up."""

    nx: int
    ny: int
    nz: int
    dx: float  # [m]
    dy: float  # [m]
    dz: float  # [m]


class TurbulenceBox(NamedTuple):
    """A time-ordered fluctuation field: plane ``i`` passes the hub at ``t = i × time_step``.

    ``u[i, j, k]`` is the longitudinal fluctuation [m/s] at ``y = y0 + j dy``, ``z = z0 + k dz``
    from the hub centre (y to the left looking downwind, z up); ``v`` and ``w`` likewise. The
    mean wind and its shear are not in the box (the sampler adds them).
    """

    u: np.ndarray  # [m/s] float32 (nt, ny, nz)
    v: np.ndarray  # [m/s]
    w: np.ndarray  # [m/s]
    time_step: float  # [s] between planes
    y0: float  # [m] lateral offset of the first column from the hub
    z0: float  # [m] vertical offset of the first row from the hub
    dy: float  # [m]
    dz: float  # [m]
    periodic: bool  # the field repeats after nt planes (Mann, Kaimal-Veers); else it holds at the last
    metadata: dict[str, Any]


def box_grid(
    rotor_radius: float,
    duration: float,
    wind_speed: float,
    *,
    n_lateral: int = DEFAULT_LATERAL_POINTS,
    nx: int | None = None,
    ny: int | None = None,
    nz: int | None = None,
) -> BoxGrid:
    """The box for a rotor of ``rotor_radius`` [m] over ``duration`` [s] at ``wind_speed`` [m/s].

    Parameters
    ----------
    rotor_radius : float
        R [m].
    duration : float
        T [s]: the box period (n_x Δx / V) equals it.
    wind_speed : float
        Mean wind V [m/s].
    n_lateral : int
        Points in y and z unless ``ny``/``nz`` say otherwise [-].
    nx, ny, nz : int, optional
        Explicit point counts (e.g. 8192, 32, 32) [-]; the spacings follow from the rule.

    Notes
    -----
    The rule of the module notes: Δy = Δz = 1.1 · 2R / (n − 1), Δx = V T / n_x,
    n_x = 2^⌈log2(V T / Δy)⌉ (at least 16).
    """
    ny = int(ny or n_lateral)
    nz = int(nz or n_lateral)
    if min(ny, nz) < 2:
        raise ValueError(f"a box needs at least 2 points in y and z, got {ny} × {nz}")
    span = LATERAL_MARGIN * 2.0 * rotor_radius
    dy = span / (ny - 1)
    dz = span / (nz - 1)
    length = wind_speed * duration
    if nx is None:
        nx = max(16, 2 ** math.ceil(math.log2(length / min(dy, dz))))
    if nx < 4:
        raise ValueError(f"a box needs at least 4 points along the wind, got {nx}")
    return BoxGrid(int(nx), ny, nz, length / nx, dy, dz)


def grid_axes(grid: BoxGrid) -> tuple[np.ndarray, np.ndarray]:
    """Lateral and vertical coordinates of the grid's columns and rows from the hub centre [m]."""
    y = (np.arange(grid.ny) - 0.5 * (grid.ny - 1)) * grid.dy
    z = (np.arange(grid.nz) - 0.5 * (grid.nz - 1)) * grid.dz
    return y, z


def centred_box(grid: BoxGrid, components, time_step: float, metadata: dict) -> TurbulenceBox:
    """A periodic box of ``components`` (u, v, w float32 (nx, ny, nz)) on ``grid``, centred on the hub."""
    y, z = grid_axes(grid)
    u, v, w = (np.ascontiguousarray(c, dtype=np.float32) for c in components)
    return TurbulenceBox(u, v, w, time_step, float(y[0]), float(z[0]), grid.dy, grid.dz, True, metadata)


def generation_bytes(grid: BoxGrid, stored_stencil: bool = False) -> float:
    """Estimated peak memory of generating a Mann box on ``grid`` [B] (module notes).

    Parameters
    ----------
    grid : BoxGrid
        Points and spacings [m].
    stored_stencil : bool
        The whole stencil is held too (9 float32 per stored wave vector) [-].
    """
    stored = (grid.nx // 2 + 1) * grid.ny * grid.nz
    points = grid.nx * grid.ny * grid.nz
    stencil = 36.0 * stored if stored_stencil else 0.0
    return 3 * 8.0 * stored + 3 * 4.0 * points + stencil + _BLOCK_BYTES


def check_memory(grid: BoxGrid, stored_stencil: bool = False) -> None:
    """Raise ``ValueError`` when generating on ``grid`` would exceed :data:`MEMORY_LIMIT`."""
    need = generation_bytes(grid, stored_stencil)
    if need > MEMORY_LIMIT:
        raise ValueError(
            f"a {grid.nx} × {grid.ny} × {grid.nz} box needs about {need / 1e9:.1f} GB to generate; "
            f"the limit is {MEMORY_LIMIT / 1e9:.1f} GB (fewer points or a shorter duration)"
        )


def disk_weights(box: TurbulenceBox, rotor_radius: float, n_radial: int = 24, n_angle: int = 64) -> np.ndarray:
    """Weights ``(ny, nz)`` summing to 1 whose sum over a plane is the plane's rotor-disk average.

    Notes
    -----
    The disk average (πR²)^-1 ∫ u dA by a polar midpoint rule (``n_radial`` × ``n_angle``
    equal-area-weighted nodes), each node's bilinear interpolation weights spread onto its
    four grid points (the same interpolation as the kernel's sampler), so the result is the
    average of the field the per-blade rotor would see.
    """
    ny, nz = box.u.shape[1:]
    radius = rotor_radius * np.sqrt((np.arange(n_radial) + 0.5) / n_radial)  # equal-area rings
    angle = (np.arange(n_angle) + 0.5) * (2.0 * math.pi / n_angle)
    y = (radius[:, None] * np.cos(angle)[None, :]).ravel()
    z = (radius[:, None] * np.sin(angle)[None, :]).ravel()
    weights = np.zeros((ny, nz))
    py = np.clip((y - box.y0) / box.dy, 0.0, ny - 1.0)
    pz = np.clip((z - box.z0) / box.dz, 0.0, nz - 1.0)
    j0 = np.minimum(py.astype(int), ny - 2)
    k0 = np.minimum(pz.astype(int), nz - 2)
    fy, fz = py - j0, pz - k0
    for dj, wy in ((0, 1.0 - fy), (1, fy)):
        for dk, wz in ((0, 1.0 - fz), (1, fz)):
            np.add.at(weights, (j0 + dj, k0 + dk), wy * wz)
    return weights / weights.sum()


def rotor_effective_series(box: TurbulenceBox, rotor_radius: float, mean_speed: float, time_step: float, n_steps: int):
    """Rotor-effective wind at every kernel step [m/s]: V plus the box's disk-averaged u.

    The per-plane disk averages are interpolated linearly in time (as the sampler does),
    periodically for a periodic box, else held at the last plane.
    """
    weights = disk_weights(box, rotor_radius)
    plane_average = np.concatenate(
        [
            np.tensordot(box.u[start : start + _PLANES_AT_ONCE].astype(np.float64), weights, axes=([1, 2], [0, 1]))
            for start in range(0, box.u.shape[0], _PLANES_AT_ONCE)
        ]
    )  # a float64 copy of a few planes at a time, not of the whole box
    return mean_speed + interpolate_planes(plane_average, box.time_step, box.periodic, time_step, n_steps)


def interpolate_planes(values: np.ndarray, plane_step: float, periodic: bool, time_step: float, n_steps: int):
    """Values at the planes, linearly interpolated at ``t = n time_step``, n = 0 .. n_steps."""
    count = len(values)
    position = np.arange(n_steps + 1) * (time_step / plane_step)
    if periodic:
        position = np.mod(position, count)
        extended = np.append(values, values[0])
        return np.interp(position, np.arange(count + 1), extended)
    return np.interp(position, np.arange(count), values)
