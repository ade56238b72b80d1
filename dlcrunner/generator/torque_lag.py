"""Generator as its converter's first-order torque lag, sub-stepped at the electrical rate.

The electromagnetic torque follows the controller's demand through ``τ_c dT/dt = T* − T``
(``generator.converter_time_constant``), stepped exactly for the demand held over each of
``solver.electrical_substeps`` sub-steps; the drivetrain receives the sub-steps' mean torque
(multirate coupling: the electrical side runs faster than the mechanics it feeds).
Electrical power ``P = η T ω_g`` with the generator efficiency η.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from dlcrunner import status

__all__ = [
    "GENERATOR_STATE_SIZE",
    "GENERATOR_TORQUE",
    "GeneratorModel",
    "electrical_power",
    "generator_initial_state",
    "generator_status",
    "generator_torque_of",
    "step_generator",
    "torque_lag_model",
    "write_generator_channels",
]

GENERATOR_TORQUE = 0  # index of the electromagnetic torque [N m] (HSS) in the generator state
GENERATOR_STATE_SIZE = 1


class GeneratorModel(NamedTuple):
    """First-order torque lag with electrical sub-steps."""

    time_constant: float  # [s] converter torque time constant τ_c
    efficiency: float  # [-] generator efficiency η
    substeps: int  # [-] electrical sub-steps per mechanical step
    decay: float  # [-] exp(−h/τ_c) over one sub-step h = Δt/substeps
    mean_factor: float  # [-] τ_c/h (1 − decay): the sub-step's mean of the exponential


def torque_lag_model(turbine, case, time_step: float) -> GeneratorModel:
    """The torque-lag generator of ``turbine`` for the mechanical step ``time_step`` [s]."""
    tau = turbine.generator.converter_time_constant
    substeps = int(turbine.solver.electrical_substeps)
    h = time_step / substeps
    decay = math.exp(-h / tau)
    return GeneratorModel(
        time_constant=tau,
        efficiency=turbine.generator.efficiency,
        substeps=substeps,
        decay=decay,
        mean_factor=tau / h * (1.0 - decay),
    )


def generator_initial_state(generator: GeneratorModel, torque: float) -> np.ndarray:
    """Generator state in steady operation at electromagnetic ``torque`` [N m]."""
    state = np.zeros(GENERATOR_STATE_SIZE)
    state[GENERATOR_TORQUE] = torque
    return state


@njit(cache=True, inline="always")
def generator_torque_of(state):
    """Electromagnetic torque [N m] (HSS) of the generator ``state``."""
    return state[GENERATOR_TORQUE]


@njit(cache=True, inline="always")
def step_generator(state, demand, generator):
    """Advance the torque over one mechanical step towards ``demand`` [N m]; return the step's mean torque [N m].

    Notes
    -----
    Per sub-step h: ``T ← T* + (T − T*) e^{−h/τ}``; its mean over the sub-step is
    ``T* + (T − T*) τ/h (1 − e^{−h/τ})``.
    """
    torque = state[GENERATOR_TORQUE]
    mean_torque = 0.0
    for _ in range(generator.substeps):
        mean_torque += demand + (torque - demand) * generator.mean_factor
        torque = demand + (torque - demand) * generator.decay
    state[GENERATOR_TORQUE] = torque
    return mean_torque / generator.substeps


@njit(cache=True, inline="always")
def electrical_power(torque, generator_speed, generator):
    """Electrical power ``η T ω_g`` [W] for ``torque`` [N m] at ``generator_speed`` [rad/s]."""
    return generator.efficiency * torque * generator_speed


@njit(cache=True, inline="always")
def generator_status(state):
    """``status.OK`` or ``status.NOT_FINITE`` when the torque is not finite."""
    if not math.isfinite(state[GENERATOR_TORQUE]):
        return status.NOT_FINITE
    return status.OK


@njit(cache=True, inline="always")
def write_generator_channels(row, channels, torque, power):
    """Write the generator's channels (SI) into one output ``row``: torque [N m] and power [W] at the step's start."""
    row[channels.gen_torque] = torque
    row[channels.power_electric] = power
