"""The wind room of the time loop: the inflow each turbine instance sees at each step.

Contract (as every kernel room): a parameter record :class:`WindModel`, its builder
:func:`wind_model` from the validated turbine and case, no state (the series is precomputed),
and the numba functions :func:`wind_speed_at` (the rotor-effective speed, for the table rotor),
:func:`wind_velocity_at` (the field at a point across the rotor, for the per-blade rotor) and
:func:`write_wind_channels`.

Coordinates of :func:`wind_velocity_at`: the inertial frame at the hub, x downwind along the mean
wind, z up, y = z × x (to the left looking downwind); ``(y, z)`` is the point's offset from the hub
centre [m]. The field is frozen (Taylor): step ``n`` samples the turbulence at ``t = n Δt``.

Wind models are chosen from :data:`WIND_MODELS` (template key ``wind.turbulence``):
``rotor_effective`` (the rotor-effective longitudinal series of
:func:`dlcrunner.wind.rotor_effective_wind_speed`, uniform over the rotor), ``mann`` and
``kaimal`` (3-D boxes of :mod:`dlcrunner.wind.mann` and :mod:`dlcrunner.wind.kaimal_box`,
generated once per key and reused through :mod:`dlcrunner.wind.generate`); ``wind.box = PATH``
replays a box file instead (HAWC2 ``.bin`` set or TurbSim ``.bts``). With a box, the point
sampler interpolates it (bilinear in y, z, linear in time) and the table rotor's
rotor-effective speed is the same box's rotor-disk average (:func:`dlcrunner.wind.box.rotor_effective_series`).
Instance 0 of the kernel is the turbulent turbine, instance 1 the plant's mean-wind companion.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from types import MappingProxyType
from typing import NamedTuple

import numpy as np
from numba import njit

from dlcrunner.wind.shear import SHEAR_MODELS, shear_from_table, shear_table
from dlcrunner.wind.turbulence import rotor_effective_wind_speed, turbulence_sigma

__all__ = [
    "WIND_MODELS",
    "WIND_MODEL_SUMMARIES",
    "WindModel",
    "box_wind_model",
    "wind_model",
    "wind_series",
    "wind_plane_position",
    "wind_speed_at",
    "wind_velocity_at",
    "wind_velocity_in_plane",
    "write_wind_channels",
]


_NO_BOX = np.zeros(8, dtype=np.float32)
_NO_BOX.setflags(write=False)


class WindModel(NamedTuple):
    """Inflow of the two turbine instances: rotor-effective series and, optionally, a 3-D box."""

    speed: np.ndarray  # [m/s] turbulent rotor-effective wind at every mechanical step, (n_steps + 1,)
    mean_speed: float  # [m/s] steady mean wind of the plant's mean-wind companion
    hub_height: float = 90.0  # [m] height of the hub centre above ground
    shear_start: float = 0.0  # [m] first height of the shear table
    shear_step: float = 1e3  # [m] its spacing
    shear_factors: np.ndarray = np.ones(2)  # [-] V(z)/V_hub (wind.shear.shear_table); default: no shear
    has_box: int = 0  # [-] 1: the point sampler interpolates the box below
    box_u: np.ndarray = _NO_BOX  # [m/s] float32 (nt ny nz,) fluctuations, the (nt, ny, nz) box in C order
    box_v: np.ndarray = _NO_BOX  # [m/s]   (plane i at t = i box_time_step; flat: one offset per point, below)
    box_w: np.ndarray = _NO_BOX  # [m/s]
    box_nt: int = 2  # [-] planes
    box_ny: int = 2  # [-] columns (y)
    box_nz: int = 2  # [-] rows (z)
    box_time_step: float = 1.0  # [s] between planes
    time_step: float = 0.01  # [s] mechanical step (step n is t = n time_step)
    box_y0: float = 0.0  # [m] lateral offset of the box's first column from the hub
    box_z0: float = 0.0  # [m] vertical offset of the box's first row from the hub
    box_dy: float = 1.0  # [m]
    box_dz: float = 1.0  # [m]
    box_periodic: int = 1  # [-] 1: wraps after nt planes; 0: holds the last plane


def wind_series(turbine, case, n_steps: int) -> np.ndarray:
    """Rotor-effective wind speed at every mechanical step [m/s] (seeded by ``case.seed``)."""
    sigma = turbulence_sigma(turbine, case)
    dt = turbine.solver.time_step
    if sigma == 0.0:
        return np.full(n_steps + 1, case.wind_speed)
    series = rotor_effective_wind_speed(
        case.wind_speed, sigma, turbine.rotor.hub_height, turbine.rotor.tip_radius, n_steps * dt, dt, case.seed
    )
    return np.ascontiguousarray(series[: n_steps + 1], dtype=np.float64)


def _rotor_effective_model(turbine, case, time_step: float) -> WindModel:
    n_steps = int(round(case.duration / time_step))
    return WindModel(
        speed=wind_series(turbine, case, n_steps),
        mean_speed=float(case.wind_speed),
        time_step=float(time_step),
        **shear_fields(turbine),
    )


def box_wind_model(turbine, case, time_step: float, box) -> WindModel:
    """The inflow sampling ``box`` (a :class:`dlcrunner.wind.box.TurbulenceBox`) for ``case``.

    Raises
    ------
    ValueError
        When the box does not cover the rotor disk, or a non-periodic box is shorter than the case.
    """
    from dlcrunner.wind.box import rotor_effective_series

    radius = float(turbine.rotor.tip_radius)
    nt, ny, nz = box.u.shape
    y_span = (box.y0, box.y0 + (ny - 1) * box.dy)
    z_span = (box.z0, box.z0 + (nz - 1) * box.dz)
    if (
        y_span[0] > -radius + 1e-6
        or y_span[1] < radius - 1e-6
        or z_span[0] > -radius + 1e-6
        or z_span[1] < radius - 1e-6
    ):
        raise ValueError(
            f"the box spans y {y_span[0]:.1f} .. {y_span[1]:.1f} m, z {z_span[0]:.1f} .. {z_span[1]:.1f} m "
            f"from the hub; the rotor needs ±{radius:.1f} m"
        )
    if not box.periodic and (nt - 1) * box.time_step < case.duration - 1e-9:
        raise ValueError(f"the box covers {(nt - 1) * box.time_step:.1f} s; the case needs {case.duration:.1f} s")
    n_steps = int(round(case.duration / time_step))
    return WindModel(
        speed=np.ascontiguousarray(rotor_effective_series(box, radius, case.wind_speed, time_step, n_steps)),
        mean_speed=float(case.wind_speed),
        **shear_fields(turbine),
        has_box=1,
        box_u=_flat(box.u),
        box_v=_flat(box.v),
        box_w=_flat(box.w),
        box_nt=int(nt),
        box_ny=int(ny),
        box_nz=int(nz),
        box_time_step=float(box.time_step),
        time_step=float(time_step),
        box_y0=float(box.y0),
        box_z0=float(box.z0),
        box_dy=float(box.dy),
        box_dz=float(box.dz),
        box_periodic=int(bool(box.periodic)),
    )


def _flat(component: np.ndarray) -> np.ndarray:
    """One box component as the sampler reads it: float32, C order, flat (a view when it already is)."""
    return np.ascontiguousarray(component, dtype=np.float32).reshape(-1)


def _generated_box_model(name: str):
    def build(turbine, case, time_step: float) -> WindModel:
        from dlcrunner.wind.generate import generated_box

        if turbulence_sigma(turbine, case) == 0.0:  # steady wind: no box to sample
            return _rotor_effective_model(turbine, case, time_step)
        return box_wind_model(turbine, case, time_step, generated_box(name, turbine, case))

    build.__name__ = f"_{name}_model"
    return build


def shear_fields(turbine) -> dict:
    """The :class:`WindModel` fields of the template's mean-wind profile (``[wind]``, ``rotor.hub_height``)."""
    start, step, factors = shear_table(
        turbine.rotor.hub_height,
        turbine.rotor.tip_radius,
        SHEAR_MODELS[turbine.wind.shear_model],
        turbine.wind.shear_exponent,
        turbine.wind.roughness_length,
    )
    return {
        "hub_height": float(turbine.rotor.hub_height),
        "shear_start": start,
        "shear_step": step,
        "shear_factors": factors,
    }


WIND_MODELS: MappingProxyType[str, Callable[..., WindModel]] = MappingProxyType(
    {
        "rotor_effective": _rotor_effective_model,
        "mann": _generated_box_model("mann"),
        "kaimal": _generated_box_model("kaimal"),
    }
)
"""Wind models by name (``wind.turbulence``): builder ``(turbine, case, time_step) -> WindModel``."""

WIND_MODEL_SUMMARIES: MappingProxyType[str, str] = MappingProxyType(
    {
        "rotor_effective": "IEC Kaimal rotor-averaged u series, uniform over the rotor",
        "mann": "Mann (1994) uniform-shear 3-D box, IEC Annex C parameters",
        "kaimal": "IEC Kaimal 3-D box with the IEC exponential coherence",
    }
)
"""One line per entry of :data:`WIND_MODELS` (template key description, ``dlc keys``, docs/model.md)."""


def wind_model(turbine, case, time_step: float, name: str | None = None) -> WindModel:
    """Build the inflow of ``case`` on ``turbine`` with the wind model ``name``.

    Parameters
    ----------
    turbine : Turbine
        Validated turbine (rotor geometry, turbulence class) [-].
    case : SimulationCase
        Mean wind, turbulence, seed and duration [-].
    time_step : float
        Mechanical step [s].
    name : str, optional
        One of :data:`WIND_MODELS` [-]; default the template's ``wind.turbulence``. A template
        ``wind.box`` (a box file) replaces the generated turbulence whatever the name.
    """
    name = name or getattr(turbine.wind, "turbulence", "rotor_effective")
    box_path = getattr(turbine.wind, "box", None)
    if box_path:
        from dlcrunner.io.wind_boxes import read_box

        box = read_box(box_path, turbine.rotor.hub_height, case.wind_speed)
        try:
            return box_wind_model(turbine, case, time_step, box)
        except ValueError as error:
            raise ValueError(f"wind.box {box_path}: {error}") from None
    try:
        builder = WIND_MODELS[name]
    except KeyError:
        raise ValueError(f"unknown wind model {name!r}; allowed: {', '.join(WIND_MODELS)}") from None
    return builder(turbine, case, time_step)


@njit(cache=True, inline="always")
def wind_speed_at(wind, step, instance):
    """Rotor-effective wind speed [m/s] of turbine ``instance`` (0 turbulent, 1 mean) at ``step``."""
    if instance == 0:
        return wind.speed[step]
    return wind.mean_speed


@njit(cache=True, inline="always")
def wind_plane_position(wind, step):
    """Where ``step`` falls between the box's planes: ``(o0, o1, ft, 1/Δy, 1/Δz)`` [-], [1/m].

    The part of :func:`wind_velocity_at` that depends on the step only: the per-blade rotor takes
    it once per step and samples its elements with :func:`wind_velocity_in_plane`. ``o0``, ``o1``
    are the flat offsets of the planes ``i0``, ``i1`` either side of the step (``i ny nz``), ``ft``
    the step's fraction of the way from ``i0`` to ``i1``.
    """
    nt = wind.box_nt
    s = step * wind.time_step / wind.box_time_step
    if wind.box_periodic != 0:
        s = s - nt * math.floor(s / nt)
        i0 = min(int(s), nt - 1)
        i1 = i0 + 1 if i0 + 1 < nt else 0
    else:
        s = min(max(s, 0.0), nt - 1.0)
        i0 = min(int(s), nt - 2)
        i1 = i0 + 1
    plane = wind.box_ny * wind.box_nz
    return i0 * plane, i1 * plane, s - i0, 1.0 / wind.box_dy, 1.0 / wind.box_dz


@njit(cache=True, inline="always")
def wind_velocity_in_plane(wind, plane, step, instance, y, z):
    """Wind velocity ``(u, v, w)`` [m/s] at ``(y, z)`` [m] with the step's ``plane`` of :func:`wind_plane_position`.

    Same as :func:`wind_velocity_at` (whose notes give the model); the step's time interpolation is
    taken once for all the points of a step.
    """
    factor = shear_from_table(wind.shear_start, wind.shear_step, wind.shear_factors, wind.hub_height + z)
    u = wind.mean_speed * factor
    if instance != 0:
        return u, 0.0, 0.0
    if wind.has_box == 0:
        return u + wind.speed[step] - wind.mean_speed, 0.0, 0.0
    o0, o1, ft, inverse_dy, inverse_dz = plane
    ny, nz = wind.box_ny, wind.box_nz
    py = min(max((y - wind.box_y0) * inverse_dy, 0.0), ny - 1.0)
    pz = min(max((z - wind.box_z0) * inverse_dz, 0.0), nz - 1.0)
    j0 = min(int(py), ny - 2)
    k0 = min(int(pz), nz - 2)
    fy = py - j0
    fz = pz - k0
    # the eight corner weights, shared by the three components
    gt, gy, gz = 1.0 - ft, 1.0 - fy, 1.0 - fz
    w00, w01, w10, w11 = gy * gz, gy * fz, fy * gz, fy * fz
    a00, a01, a10, a11 = gt * w00, gt * w01, gt * w10, gt * w11
    b00, b01, b10, b11 = ft * w00, ft * w01, ft * w10, ft * w11
    # the corner (j0, k0)'s flat offset in plane i0 and in plane i1, shared by the three components
    corner = j0 * nz + k0
    a = np.uint64(o0 + corner)  # unsigned: non-negative by the clamps above, so no negative-index wrap
    b = np.uint64(o1 + corner)
    row = np.uint64(nz)
    u += _weighted(wind.box_u, a, b, row, a00, a01, a10, a11, b00, b01, b10, b11)
    v = _weighted(wind.box_v, a, b, row, a00, a01, a10, a11, b00, b01, b10, b11)
    w = _weighted(wind.box_w, a, b, row, a00, a01, a10, a11, b00, b01, b10, b11)
    return u, v, w


@njit(cache=True, inline="always")
def _weighted(box, a, b, row, a00, a01, a10, a11, b00, b01, b10, b11):
    """Trilinear interpolation of the flat ``box`` with the corner weights of the planes at ``a`` and ``b``.

    ``a``, ``b``: flat offsets of the corner ``(j0, k0)`` in the two planes; ``row`` = ``nz``, the
    offset of ``j0 + 1`` (unsigned, all three).
    """
    one = np.uint64(1)
    return (a00 * box[a] + a01 * box[a + one] + a10 * box[a + row] + a11 * box[a + row + one]) + (
        b00 * box[b] + b01 * box[b + one] + b10 * box[b + row] + b11 * box[b + row + one]
    )


@njit(cache=True, inline="always")
def wind_velocity_at(wind, step, instance, y, z):
    """Wind velocity ``(u, v, w)`` [m/s] at the point ``(y, z)`` [m] from the hub centre at ``step``.

    Parameters
    ----------
    wind : WindModel
        Inflow [-].
    step : int
        Mechanical step (time ``step × Δt``) [-].
    instance : int
        0 for the turbulent turbine, 1 for the plant's mean-wind companion [-].
    y, z : float
        Lateral (to the left looking downwind) and vertical offsets from the hub centre [m].

    Notes
    -----
    ``u = V s(h + z) + u'(t, y, z)``, ``v = v'``, ``w = w'`` with the mean ``V``, the shear factor
    ``s`` of :func:`dlcrunner.wind.shear.shear_factor` (tabulated, :func:`dlcrunner.wind.shear.shear_table`)
    and the fluctuations of the box: bilinear in (y, z) between the four surrounding grid points
    (points beyond the grid take its edge),
    linear in time between the planes at ``t = i Δt_box`` (frozen turbulence; a periodic box
    wraps, another holds its last plane). Without a box (``rotor_effective``) the fluctuation is
    the rotor-effective ``u'(t) = V_eff(t) − V``, uniform over the rotor, and ``v = w = 0``.
    The mean-wind companion sees the sheared mean only. No allocation.
    """
    return wind_velocity_in_plane(wind, wind_plane_position(wind, step), step, instance, y, z)


@njit(cache=True, inline="always")
def write_wind_channels(row, channels, wind_speed):
    """Write the wind's channels (SI) into one output ``row``."""
    row[channels.wind_speed] = wind_speed
