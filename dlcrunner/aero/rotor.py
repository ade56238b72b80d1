"""The rotor room of the time loop: quasi-steady aerodynamic loads from the BEM Cp/Ct tables.

Contract (as every kernel room): a parameter record :class:`RotorModel`, its builder
:func:`rotor_model` from the validated turbine, the initial state :func:`rotor_initial_state`
(the azimuth), and the numba functions :func:`rotor_loads` (outputs), :func:`step_rotor` (state)
and :func:`write_rotor_channels` (the rotor's channels of the glossary).
"""

from __future__ import annotations

import functools
import json
import math
from typing import NamedTuple

import numpy as np
from numba import njit

from dlcrunner.aero.blade import blade_aerodynamics
from dlcrunner.aero.coefficients import bilinear_lookup, rotor_coefficients
from dlcrunner.aero.coned_bem import RotorGeometry, rotor_geometry

__all__ = [
    "PITCH_GRID",
    "ROTOR_AZIMUTH",
    "ROTOR_STATE_SIZE",
    "TIP_SPEED_RATIO_GRID",
    "RotorModel",
    "rotor_coefficients_at",
    "rotor_initial_state",
    "rotor_loads",
    "rotor_model",
    "step_rotor",
    "write_rotor_channels",
]

TIP_SPEED_RATIO_GRID = np.round(np.arange(0.5, 20.0 + 1e-9, 0.2), 10)
"""Tip-speed ratios of the Cp/Ct tables [-]."""
PITCH_GRID = np.radians(np.round(np.arange(-5.0, 90.0 + 1e-9, 0.5), 10))
"""Pitch angles of the Cp/Ct tables [rad]."""

ROTOR_AZIMUTH = 0  # index of the azimuth [rad] in the rotor state block
ROTOR_STATE_SIZE = 1


class RotorModel(NamedTuple):
    """Quasi-steady rotor: Cp(λ, θ) and Ct(λ, θ) on uniform grids."""

    tsr_start: float  # [-] first tip-speed ratio of the tables
    tsr_step: float  # [-] tip-speed-ratio spacing
    pitch_start: float  # [rad] first pitch of the tables
    pitch_step: float  # [rad] pitch spacing
    power_coefficient: np.ndarray  # [-] Cp, shape (n_tsr, n_pitch)
    thrust_coefficient: np.ndarray  # [-] Ct, shape (n_tsr, n_pitch)
    radius: float  # [m] tip radius
    air_density: float  # [kg/m^3]


@functools.lru_cache(maxsize=8)
def _rotor_model_cached(rotor_json: str) -> RotorModel:
    data = json.loads(rotor_json)
    blade = blade_aerodynamics(
        data["span"],
        data["chord"],
        data["twist"],
        data["airfoil"],
        data["airfoils"],
        data["n_blades"],
        data["tip_radius"],
        data["hub_radius"],
    )
    geometry = data.get("geometry")
    table = rotor_coefficients(
        blade, TIP_SPEED_RATIO_GRID, PITCH_GRID, geometry=None if geometry is None else RotorGeometry(*geometry)
    )
    return RotorModel(
        tsr_start=float(table.tip_speed_ratio[0]),
        tsr_step=float(table.tip_speed_ratio[1] - table.tip_speed_ratio[0]),
        pitch_start=float(table.pitch[0]),
        pitch_step=float(table.pitch[1] - table.pitch[0]),
        power_coefficient=np.ascontiguousarray(table.power, dtype=np.float64),
        thrust_coefficient=np.ascontiguousarray(table.thrust, dtype=np.float64),
        radius=float(data["tip_radius"]),
        air_density=float(data["air_density"]),
    )


def rotor_model(turbine, case=None, time_step=None) -> RotorModel:
    """Quasi-steady rotor tables of ``turbine`` (BEM, cached per process by content).

    Parameters
    ----------
    turbine : Turbine
        Validated turbine (blade, airfoils, rotor, air density) [-].
    case : SimulationCase, optional
        Unused: the tables do not depend on the case [-].
    time_step : float, optional
        Unused [s].
    """
    blade = turbine.blade
    geometry = rotor_geometry(turbine)
    key = json.dumps(
        {
            "span": blade.span,
            "chord": blade.chord,
            "twist": blade.twist,
            "airfoil": blade.airfoil,
            "airfoils": {
                name: {"alpha": t.alpha, "cl": t.cl, "cd": t.cd} for name, t in sorted(turbine.airfoils.items())
            },
            "n_blades": turbine.rotor.n_blades,
            "tip_radius": turbine.rotor.tip_radius,
            "hub_radius": turbine.rotor.hub_radius,
            "air_density": turbine.wind.air_density,
        }
        | ({} if geometry is None else {"geometry": list(geometry)}),
        sort_keys=True,
    )
    return _rotor_model_cached(key)


def rotor_initial_state() -> np.ndarray:
    """Initial rotor state of one turbine: azimuth 0 (blade 1 up) [rad]."""
    return np.zeros(ROTOR_STATE_SIZE)


@njit(cache=True, inline="always")
def rotor_coefficients_at(tsr, pitch, rotor):
    """Power and thrust coefficients [-] at tip-speed ratio ``tsr`` [-] and ``pitch`` [rad] (clamped bilinear)."""
    cp = bilinear_lookup(
        rotor.tsr_start, rotor.tsr_step, rotor.pitch_start, rotor.pitch_step, rotor.power_coefficient, tsr, pitch
    )
    ct = bilinear_lookup(
        rotor.tsr_start, rotor.tsr_step, rotor.pitch_start, rotor.pitch_step, rotor.thrust_coefficient, tsr, pitch
    )
    return cp, ct


@njit(cache=True, inline="always")
def rotor_loads(wind_speed, rotor_speed, pitch, rotor):
    """Quasi-steady aerodynamic torque and thrust of the rotor.

    Parameters
    ----------
    wind_speed : float
        Rotor-effective wind speed [m/s].
    rotor_speed : float
        Rotor speed [rad/s].
    pitch : float
        Collective pitch [rad].
    rotor : RotorModel
        Tables [-].

    Returns
    -------
    torque : float
        Aerodynamic torque on the rotor [N m].
    thrust : float
        Rotor thrust [N].
    tsr : float
        Tip-speed ratio [-].

    Notes
    -----
    ``T = ½ ρ π R³ V² C_p(λ, θ)/λ`` and ``F = ½ ρ π R² V² C_t(λ, θ)``, ``λ = ω R / V``; λ is
    floored at the table's first value so the torque stays finite at standstill, and V at
    0.1 m/s.
    """
    v = max(wind_speed, 0.1)
    tsr = rotor_speed * rotor.radius / v
    cp, ct = rotor_coefficients_at(tsr, pitch, rotor)
    dynamic = 0.5 * rotor.air_density * math.pi * rotor.radius**2 * v * v
    torque = dynamic * rotor.radius * cp / max(tsr, rotor.tsr_start)
    return torque, dynamic * ct, tsr


@njit(cache=True, inline="always")
def step_rotor(state, rotor_speed, time_step):
    """Advance the azimuth [rad] over one step at ``rotor_speed`` [rad/s], ``time_step`` [s], kept in [0, 2π)."""
    azimuth = state[ROTOR_AZIMUTH] + rotor_speed * time_step
    if azimuth >= 2.0 * math.pi:
        azimuth -= 2.0 * math.pi
    elif azimuth < 0.0:
        azimuth += 2.0 * math.pi
    state[ROTOR_AZIMUTH] = azimuth


@njit(cache=True, inline="always")
def write_rotor_channels(row, channels, rotor_speed, torque, thrust, tsr):
    """Write the rotor's channels (SI) into one output ``row`` at the glossary ``channels`` indices."""
    row[channels.tip_speed_ratio] = tsr
    row[channels.aero_torque] = torque
    row[channels.aero_power] = torque * rotor_speed
    row[channels.thrust] = thrust
