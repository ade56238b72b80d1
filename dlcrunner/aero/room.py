"""The rotor room of the time loop: aerodynamic loads from the per-blade BEM or the Cp/Ct tables.

Contract (as every kernel room): the parameter record :class:`AeroModel`, its builder
:func:`aero_model` from the validated turbine (``rotor.model``: :data:`ROTOR_MODELS`), the
initial state :func:`aero_initial_state` (azimuth first, then the per-blade rotor's induction and
separation states) and the numba functions :func:`step_aero` (loads at the start of the step
into the loads array, states over the step), :func:`step_azimuth` and :func:`write_aero_channels`.

* ``bem`` -- :mod:`dlcrunner.aero.blade_rotor`: every element of every blade in its own inflow.
* ``table`` -- :mod:`dlcrunner.aero.rotor`: quasi-steady ``C_p(λ, θ)``, ``C_t(λ, θ)`` in the
  rotor-effective wind, less the tower top's fore-aft velocity; no blade loads (their channels
  stay 0), for speed.

Both fill the same loads array (:mod:`dlcrunner.aero.blade_rotor` ``LOAD_*`` constants), so the
glue code does not depend on the model.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from dlcrunner.aero.blade_rotor import (
    AZIMUTH,
    LOAD_THRUST,
    LOAD_TILT,
    LOAD_TORQUE,
    LOAD_TSR,
    LOAD_WIND,
    BladeRotor,
    blade_rotor,
    blade_rotor_initial_state,
    blade_rotor_state_size,
    rotor_load_size,
    rotor_scratch_shape,
    step_blade_rotor,
)
from dlcrunner.aero.rotor import RotorModel, rotor_loads, rotor_model
from dlcrunner.wind.inflow import wind_speed_at

__all__ = [
    "ROTOR_MODELS",
    "AeroModel",
    "aero_scratch_shape",
    "aero_initial_state",
    "aim_azimuth",
    "aero_model",
    "azimuth_of",
    "step_aero",
    "step_azimuth",
    "write_aero_channels",
]

ROTOR_BEM, ROTOR_TABLE = 0, 1
ROTOR_MODELS = {"bem": ROTOR_BEM, "table": ROTOR_TABLE}
"""Rotor aerodynamic models by ``rotor.model`` name and their kernel code."""


class AeroModel(NamedTuple):
    """The rotor's aerodynamics: which model, and both models' records."""

    model: int  # [-] ROTOR_BEM or ROTOR_TABLE
    table: RotorModel  # quasi-steady tables (also used by the controller design)
    blades: BladeRotor  # per-blade elements
    n_loads: int  # [-] length of the loads array
    initial_azimuth: float  # [rad] azimuth of blade 1 at t = 0 (rotor.initial_azimuth)


def aero_model(turbine, case=None, time_step=None, out_of_plane_shape=None, in_plane_shape=None) -> AeroModel:
    """The rotor room of ``turbine`` (mode shapes at the elements from the blade room; none: rigid blades).

    Parameters
    ----------
    turbine : Turbine
        Validated turbine [-].
    case : SimulationCase, optional
        Unused: the rotor does not depend on the case [-].
    time_step : float, optional
        Unused [s].
    out_of_plane_shape, in_plane_shape : ndarray, optional
        Blade mode shapes at the aerodynamic stations [-] (see :func:`blade_rotor`).
    """
    blades = blade_rotor(turbine, out_of_plane_shape, in_plane_shape)
    return AeroModel(
        model=ROTOR_MODELS[turbine.rotor.model],
        table=rotor_model(turbine),
        blades=blades,
        n_loads=rotor_load_size(blades.n_blades),
        initial_azimuth=math.radians(turbine.rotor.initial_azimuth) % (2.0 * math.pi),
    )


def aero_initial_state(
    aero: AeroModel, turbine, wind_speed: float, rotor_speed: float, pitch: float, settle_time: float = 0.0
) -> np.ndarray:
    """Initial rotor state: the azimuth and the steady induction at the operating point [SI].

    Parameters
    ----------
    aero : AeroModel
        The rotor room [-].
    turbine : Turbine
        Validated turbine [-].
    wind_speed, rotor_speed, pitch : float
        Operating point [m/s], [rad/s], [rad].
    settle_time : float
        Settling before ``t = 0`` [s]: the azimuth starts ``Ω T_settle`` behind
        ``aero.initial_azimuth`` so that the settling ends close to it (:func:`aim_azimuth`
        corrects it halfway for the settling's speed changes).
    """
    if aero.model == ROTOR_TABLE:
        state = np.zeros(blade_rotor_state_size(aero.blades))
    else:
        state = blade_rotor_initial_state(aero.blades, turbine, wind_speed, rotor_speed, pitch)
    state[AZIMUTH] = (aero.initial_azimuth - rotor_speed * settle_time) % (2.0 * math.pi)
    return state


@njit(cache=True, inline="always")
def aim_azimuth(state, aero, rotor_speed, remaining):
    """Set the azimuth so that ``remaining`` [s] at ``rotor_speed`` [rad/s] end at the initial azimuth.

    Called halfway through the settling: the jump (the settling's speed change so far, a degree or
    less) has the second half to die out, and ``t = 0`` finds blade 1 at ``aero.initial_azimuth``
    to within the speed change of that half (seen: below 0.05°).
    """
    state[AZIMUTH] = (aero.initial_azimuth - rotor_speed * remaining) % (2.0 * math.pi)


def aero_scratch_shape(aero: AeroModel) -> tuple[int, int]:
    """Shape of the work array :func:`step_aero` takes [-]."""
    return rotor_scratch_shape(aero.blades)


@njit(cache=True, inline="always")
def azimuth_of(state):
    """Azimuth of blade 1 [rad] (0: up) of the rotor ``state``."""
    return state[AZIMUTH]


@njit(cache=True, inline="always")
def step_aero(aero, state, wind, step, instance, rotor_speed, pitch, hub_velocity, blade_rates, blade_flap, loads, dt,
              scratch):  # fmt: skip
    """Aerodynamic loads at the start of the step into ``loads``; the aerodynamic states over ``dt``.

    ``hub_velocity`` = the hub's (fore-aft, side-to-side) velocities [m/s], the tower top's
    (tilt, roll) rates [rad/s] and its tilt angle [rad], ``blade_rates`` the
    blade modal velocities (n_blades, 3) [m/s], ``blade_flap`` the flap modal displacements
    (n_blades, 2) [m], ``scratch`` a work array of
    :func:`aero_scratch_shape`; see :func:`dlcrunner.aero.blade_rotor.step_blade_rotor`.
    """
    if aero.model == ROTOR_BEM:
        step_blade_rotor(aero.blades, state, wind, step, instance, rotor_speed, pitch, hub_velocity, blade_rates,
                         blade_flap, loads, dt, scratch)  # fmt: skip
        # the channel is the free stream's rotor-effective wind, the same for every variant of a case
        wind_speed = wind_speed_at(wind, step, instance)
        loads[LOAD_WIND] = wind_speed
        loads[LOAD_TSR] = rotor_speed * aero.blades.tip_radius / max(wind_speed, 0.1)
        return
    for j in range(loads.shape[0]):
        loads[j] = 0.0
    wind_speed = wind_speed_at(wind, step, instance)
    torque, thrust, tsr = rotor_loads(wind_speed - hub_velocity[0], rotor_speed, pitch, aero.table)
    loads[LOAD_TORQUE] = torque
    loads[LOAD_THRUST] = thrust
    loads[LOAD_WIND] = wind_speed
    loads[LOAD_TSR] = tsr


@njit(cache=True, inline="always")
def step_azimuth(state, rotor_speed, time_step):
    """Advance the azimuth [rad] over one step at ``rotor_speed`` [rad/s], kept in [0, 2π)."""
    azimuth = state[AZIMUTH] + rotor_speed * time_step
    two_pi = 2.0 * math.pi
    if azimuth >= two_pi:
        azimuth -= two_pi
    elif azimuth < 0.0:
        azimuth += two_pi
    state[AZIMUTH] = azimuth


@njit(cache=True, inline="always")
def write_aero_channels(row, channels, state, loads, rotor_speed):
    """Write the rotor's channels (SI) into one output ``row``: azimuth, wind, λ, torque, power, thrust, tilt."""
    row[channels.azimuth] = state[AZIMUTH]
    row[channels.wind_speed] = loads[LOAD_WIND]
    row[channels.tip_speed_ratio] = loads[LOAD_TSR]
    row[channels.aero_torque] = loads[LOAD_TORQUE]
    row[channels.aero_power] = loads[LOAD_TORQUE] * rotor_speed
    row[channels.thrust] = loads[LOAD_THRUST]
    row[channels.rotor_tilt_moment] = loads[LOAD_TILT]
