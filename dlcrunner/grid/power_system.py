"""The grid room of the time loop: the power-system frequency and the wind plant feeding it.

Contract (as every kernel room): parameter records :class:`GridModel` and :class:`PlantModel`,
their builders :func:`grid_model` and :func:`plant_model` from the validated turbine and case,
the initial state :func:`grid_initial_state` (all deviations zero), and the numba functions
:func:`frequency_deviation`, :func:`plant_power`, :func:`step_grid`, :func:`grid_status` and
:func:`write_grid_channels`.

**Plant** (study Sec. II): one turbine upscaled. The turbine runs twice on the same grid, in the
turbulent wind (instance 0) and in the steady mean wind (instance 1), and
``P_plant = N P_mean + √N (P_turb − P_mean)``: the common response of N turbines adds up
coherently, their uncorrelated turbulent fluctuations as √N. ``N = 0`` disconnects the plant
(one instance only, no feedback on the grid).

**Event** (``event.kind``, :mod:`.events`): a generation loss, a step of ``ΔP_L = event_size`` [pu]
from ``event_time`` on. The frequency model of :mod:`.frequency` is stepped exactly (zero-order
hold) with the input ``(P_plant − P_plant,0)/S_base − ΔP_L`` held over the step. An *imposed*
event (``frequency_trace``, ``frequency_ramp``) replaces that step by the prescribed deviation
sampled on the step grid, ``Δω_{n+1} = f_imp(t_{n+1})/f0 − 1``: the plant meets the frequency
and does not change it (the grid not coupled).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from dlcrunner import status
from dlcrunner.grid.events import IMPOSED_KINDS, imposed_frequency
from dlcrunner.grid.frequency import grid_matrices
from dlcrunner.numerics import step_linear, zero_order_hold

__all__ = [
    "GridModel",
    "PlantModel",
    "frequency_deviation",
    "grid_initial_state",
    "grid_model",
    "grid_status",
    "plant_model",
    "plant_power",
    "step_grid",
    "write_grid_channels",
]


FREQUENCY_LIMIT = 0.1
"""Largest plausible frequency deviation [pu]: beyond ±10 % of nominal no system stays connected."""


class GridModel(NamedTuple):
    """Power-system frequency model discretised for one step, with its event."""

    transition: np.ndarray  # [-] Φ, (n, n), state [Δω, governor integral, prime mover (, reheat)] [pu]
    input_gain: np.ndarray  # [pu/pu] Γ, (n,)
    system_base: float  # [W] S_base
    nominal_frequency: float  # [Hz] f0
    event_step: int  # [-] first step of the generation loss (past the end when there is none)
    event_size: float  # [pu] generation lost
    imposed: np.ndarray  # [pu] frequency deviation imposed at every step, (n_steps + 2,); empty: the coupled model


class PlantModel(NamedTuple):
    """The wind plant as one turbine upscaled."""

    n_turbines: int  # [-] N (0: plant disconnected)
    n_instances: int  # [-] turbine instances simulated: 2 (turbulent, mean wind) or 1
    sqrt_n: float  # [-] √N
    initial_power: float  # [W] plant power at the start, N P_0


def grid_model(turbine, case, time_step: float) -> GridModel:
    """Discretise the frequency model of ``turbine.grid`` and place the event of ``case`` on the step grid."""
    g = turbine.grid
    n_steps = int(round(case.duration / time_step))
    a_grid, b_grid = grid_matrices(g)
    transition, input_gain = zero_order_hold(a_grid, b_grid[:, None], time_step)
    event_step = int(round(case.event_time / time_step))
    imposed = np.zeros(0)
    if case.event_size != 0.0 and turbine.event.kind in IMPOSED_KINDS:
        times = time_step * np.arange(n_steps + 2)
        imposed = imposed_frequency(turbine.event, times, case.event_time, g.f0) / g.f0 - 1.0
        event_step = n_steps + 10  # no generation loss
    return GridModel(
        transition=np.ascontiguousarray(transition),
        input_gain=np.ascontiguousarray(input_gain[:, 0]),
        system_base=g.S_base * 1e6,
        nominal_frequency=g.f0,
        event_step=event_step if case.event_size != 0.0 else n_steps + 10,
        event_size=case.event_size,
        imposed=np.ascontiguousarray(imposed),
    )


def plant_model(turbine, initial_turbine_power: float) -> PlantModel:
    """The plant of ``turbine.plant`` starting from one turbine's electrical power ``initial_turbine_power`` [W]."""
    n = int(turbine.plant.n_turbines)
    return PlantModel(
        n_turbines=n,
        n_instances=2 if n > 0 else 1,
        sqrt_n=math.sqrt(n),
        initial_power=n * initial_turbine_power,
    )


def grid_initial_state(grid: GridModel) -> np.ndarray:
    """All deviations zero: nominal frequency, governor and prime mover at their set-points [pu].

    With an imposed event the frequency deviation starts at the imposed one (zero unless the event is at ``t = 0``).
    """
    state = np.zeros(grid.transition.shape[0])
    if grid.imposed.shape[0] > 0:
        state[0] = grid.imposed[0]
    return state


@njit(cache=True, inline="always")
def frequency_deviation(state):
    """Grid frequency deviation Δω [pu] of the grid ``state``."""
    return state[0]


@njit(cache=True, inline="always")
def plant_power(turbine_power, plant):
    """Plant electrical power [W] from the instances' electrical powers ``turbine_power`` [W] (0 when disconnected)."""
    if plant.n_turbines > 0:
        return plant.n_turbines * turbine_power[1] + plant.sqrt_n * (turbine_power[0] - turbine_power[1])
    return 0.0


@njit(cache=True, inline="always")
def step_grid(state, power, reference_power, step, grid, plant, scratch):
    """Advance the grid ``state`` in place over mechanical ``step`` with the plant's ``power`` [W] held.

    ``reference_power`` [W] is the plant's power in the initial equilibrium (the delta variables'
    zero): ``plant.initial_power``, or what the turbines settled at before ``t = 0``. With an imposed
    event (``grid.imposed`` not empty) the deviation at the step's end is the imposed one instead.
    """
    if grid.imposed.shape[0] > 0:
        state[0] = grid.imposed[step + 1]
        return
    plant_deviation = (power - reference_power) / grid.system_base
    load_step = grid.event_size if step >= grid.event_step else 0.0
    step_linear(grid.transition, state, grid.input_gain, plant_deviation - load_step, scratch)
    for i in range(state.shape[0]):
        state[i] = scratch[i]


@njit(cache=True, inline="always")
def grid_status(state):
    """``status.OK``, or ``NOT_FINITE`` / ``GRID_UNSTABLE`` when the frequency deviation leaves ±``FREQUENCY_LIMIT``."""
    if not math.isfinite(state[0]):
        return status.NOT_FINITE
    if abs(state[0]) > FREQUENCY_LIMIT:
        return status.GRID_UNSTABLE
    return status.OK


@njit(cache=True, inline="always")
def write_grid_channels(row, channels, state, power, grid):
    """Write the grid's channels (SI) into one output ``row``: frequency [Hz] and plant power [W]."""
    row[channels.grid_frequency] = grid.nominal_frequency * (1.0 + state[0])
    row[channels.plant_power] = power
