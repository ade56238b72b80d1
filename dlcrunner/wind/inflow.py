"""The wind room of the time loop: the inflow each turbine instance sees at each step.

Contract (as every kernel room): a parameter record :class:`WindModel`, its builder
:func:`wind_model` from the validated turbine and case, no state (the series is precomputed),
and the numba functions :func:`wind_speed_at` (output) and :func:`write_wind_channels`.

Wind models are chosen from :data:`WIND_MODELS` (one entry today: the rotor-effective
longitudinal series of :func:`dlcrunner.wind.rotor_effective_wind_speed`; 3-D boxes come next).
Instance 0 of the kernel is the turbulent turbine, instance 1 the plant's mean-wind companion.
"""

from __future__ import annotations

from collections.abc import Callable
from types import MappingProxyType
from typing import NamedTuple

import numpy as np
from numba import njit

from dlcrunner.wind.turbulence import normal_turbulence_sigma, rotor_effective_wind_speed

__all__ = [
    "WIND_MODELS",
    "WindModel",
    "turbulence_sigma",
    "wind_model",
    "wind_series",
    "wind_speed_at",
    "write_wind_channels",
]


class WindModel(NamedTuple):
    """Rotor-effective inflow of the two turbine instances."""

    speed: np.ndarray  # [m/s] turbulent rotor-effective wind at every mechanical step, (n_steps + 1,)
    mean_speed: float  # [m/s] steady mean wind of the plant's mean-wind companion


def turbulence_sigma(turbine, case) -> float:
    """Standard deviation of the longitudinal wind [m/s]: ``ti × V`` or the IEC NTM of the template's class."""
    if case.ti is not None:
        return case.ti * case.wind_speed
    return normal_turbulence_sigma(case.wind_speed, turbine.wind.turbulence_class)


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
    return WindModel(speed=wind_series(turbine, case, n_steps), mean_speed=float(case.wind_speed))


WIND_MODELS: MappingProxyType[str, Callable[..., WindModel]] = MappingProxyType(
    {"rotor_effective": _rotor_effective_model}
)
"""Wind models by name: builder ``(turbine, case, time_step) -> WindModel``."""


def wind_model(turbine, case, time_step: float, name: str = "rotor_effective") -> WindModel:
    """Build the inflow of ``case`` on ``turbine`` with the wind model ``name``.

    Parameters
    ----------
    turbine : Turbine
        Validated turbine (rotor geometry, turbulence class) [-].
    case : SimulationCase
        Mean wind, turbulence, seed and duration [-].
    time_step : float
        Mechanical step [s].
    name : str
        One of :data:`WIND_MODELS` [-].
    """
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
def write_wind_channels(row, channels, wind_speed):
    """Write the wind's channels (SI) into one output ``row``."""
    row[channels.wind_speed] = wind_speed
