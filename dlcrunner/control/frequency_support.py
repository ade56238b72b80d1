"""Frequency-support laws in the time loop: the support filter and the torque demand it adds.

The controllers, their actions and their filter designs are listed in
:mod:`dlcrunner.control.controllers`; this module discretises the chosen filter (first-order hold
of the grid frequency, exact for a frequency varying linearly over the step, so a filtered
derivative has no half-step lag) and applies the action to the torque law's demand.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from dlcrunner.control.controllers import (
    ACTION_DELOAD,
    ACTION_POWER,
    ACTION_TORQUE,
    controller,
    support_filter,
)
from dlcrunner.numerics import first_order_hold, step_linear_ramp

__all__ = [
    "SupportModel",
    "inertia_constant",
    "limit_support",
    "step_support_filter",
    "support_demand",
    "support_model",
    "support_signal",
    "turbine_inertia_constant",
]


class SupportModel(NamedTuple):
    """One frequency-support controller, discretised for one step."""

    action: int  # ACTION_* code of dlcrunner.control.controllers
    transition: np.ndarray  # [-] Φ of the filter, (m, m)
    input_gain: np.ndarray  # [state unit / pu] Γ0, (m,)
    ramp_gain: np.ndarray  # [state unit / pu] Γ1: x ← Φ x + Γ0 u_prev + Γ1 (u − u_prev), (m,)
    output_row: np.ndarray  # [pu / state unit] C, (m,)
    feedthrough: float  # [pu/pu] D: z = C x + D u
    torque_base: float  # [N m] generator torque base S_base/ω_sm
    power_base: float  # [W] generator power base S_base
    power_min: float  # [pu] power set-point limits
    power_max: float  # [pu]
    rate_min: float  # [pu/s] power set-point rate limits
    rate_max: float  # [pu/s]
    margin: float  # [-] de-loading margin
    rate_limited: bool  # the torque law's rate limit also limits the support (else it acts on the law alone)
    max_power: float  # [W] converter power limit on law plus support


def turbine_inertia_constant(rotor_inertia, generator_inertia, gear_ratio, synchronous_speed, apparent_power):
    """Inertia constant of the turbine, study Eq. 11.

    Parameters
    ----------
    rotor_inertia : float
        Rotor inertia at the LSS [kg m^2].
    generator_inertia : float
        Generator inertia at the HSS [kg m^2].
    gear_ratio : float
        Gearbox ratio [-].
    synchronous_speed : float
        Mechanical synchronous speed ω_sm of the generator [rad/s].
    apparent_power : float
        Generator base S_base [VA].

    Returns
    -------
    float
        ``H_wt = J_wt ω_sm² / (2 S_base)`` [s], ``J_wt = J_rot/N² + J_gen``.
    """
    total = rotor_inertia / gear_ratio**2 + generator_inertia
    return total * synchronous_speed**2 / (2.0 * apparent_power)


def inertia_constant(turbine) -> float:
    """H_wt of the inertial laws [s]: the template's, or the turbine's own (study Eq. 11)."""
    if turbine.control.inertial.H_wt is not None:
        return turbine.control.inertial.H_wt
    return turbine_inertia_constant(
        turbine.rotor.inertia,
        turbine.drivetrain.generator_inertia,
        turbine.drivetrain.gear_ratio,
        turbine.synchronous_generator_speed,
        turbine.generator.apparent_power,
    )


def support_model(turbine, case, time_step: float) -> SupportModel:
    """Discretise the support controller ``case.controller`` of ``turbine`` for ``time_step`` [s]."""
    entry = controller(case.controller)
    filt = support_filter(case.controller, turbine.control, inertia_constant(turbine))
    transition, input_gain, ramp_gain = first_order_hold(filt.state_matrix, filt.input_matrix[:, None], time_step)
    ps = turbine.control.power_setpoint
    return SupportModel(
        action=entry.action,
        transition=np.ascontiguousarray(transition),
        input_gain=np.ascontiguousarray(input_gain[:, 0]),
        ramp_gain=np.ascontiguousarray(ramp_gain[:, 0]),
        output_row=np.ascontiguousarray(filt.output_matrix, dtype=np.float64),
        feedthrough=float(filt.feedthrough),
        torque_base=turbine.generator.apparent_power / turbine.synchronous_generator_speed,
        power_base=turbine.generator.apparent_power,
        power_min=ps.P_min,
        power_max=ps.P_max,
        rate_min=ps.rate_min,
        rate_max=ps.rate_max,
        margin=turbine.control.deloaded.margin,  # read by the de-load action only
        rate_limited=bool(turbine.control.support.rate_limited),
        max_power=turbine.control.support.max_power * turbine.generator.apparent_power,
    )


@njit(cache=True, inline="always")
def step_support_filter(state, previous_deviation, deviation, support, scratch):
    """Advance the filter ``state`` in place from the previous frequency deviation to this one [pu]."""
    step_linear_ramp(
        support.transition, state, support.input_gain, support.ramp_gain, previous_deviation, deviation, scratch
    )


@njit(cache=True, inline="always")
def support_signal(state, deviation, support):
    """Filter output ``z = C x + D Δω_s`` [pu] for the frequency deviation ``deviation`` [pu]."""
    signal = support.feedthrough * deviation
    for i in range(state.shape[0]):
        signal += support.output_row[i] * state[i]
    return signal


@njit(cache=True, inline="always")
def limit_support(demand, speed, max_torque, support):
    """Clamp law plus support to ``[0, min(T_max, P_max/ω)]`` [N m] at the filtered ``speed`` [rad/s]."""
    upper = min(max_torque, support.max_power / max(speed, 1e-3))
    return min(max(demand, 0.0), upper)


@njit(cache=True, inline="always")
def support_demand(law_torque, signal, speed, power_support, support, time_step):
    """The torque demand with the support action applied.

    Parameters
    ----------
    law_torque : float
        Demand of the torque law [N m] (HSS).
    signal : float
        Support filter output [pu].
    speed : float
        Filtered generator speed [rad/s].
    power_support : float
        Power set-point addition of the previous step [pu] (power action only).
    support : SupportModel
        Action and limits [-].
    time_step : float
        Controller step [s].

    Returns
    -------
    demand : float
        Torque demand [N m] before the torque law's rate and magnitude limits.
    power_support : float
        Updated power set-point addition [pu].

    Notes
    -----
    Torque action: ``T = T_law + z T_base``. Power action: ``P_ir`` limited in rate to
    ``[rate_min, rate_max]`` and in value to ``[P_min, P_max]``, ``T = T_law + P_ir S_base/ω``.
    De-load: ``T = (1 − m) T_law + clip(z T_base, 0, m T_law)``.
    """
    if support.action == ACTION_TORQUE:
        return law_torque + signal * support.torque_base, power_support
    if support.action == ACTION_POWER:
        lower = power_support + support.rate_min * time_step
        upper = power_support + support.rate_max * time_step
        p = min(max(signal, lower), upper)
        power_support = min(max(p, support.power_min), support.power_max)
        return law_torque + power_support * support.power_base / max(speed, 1e-3), power_support
    if support.action == ACTION_DELOAD:
        scaled = (1.0 - support.margin) * law_torque
        release = min(max(signal * support.torque_base, 0.0), support.margin * law_torque)
        return scaled + release, power_support
    return law_torque, power_support
