"""The control room of the time loop: speed filter, torque law with frequency support, pitch.

Contract (as every kernel room): a parameter record :class:`ControlModel`, its builder
:func:`control_model` from the validated turbine and case, the initial state
:func:`control_initial_state` (and a support-filter block of :func:`support_state_size`), and the
numba functions :func:`step_control`, :func:`advance_control`, :func:`control_status` and
:func:`write_control_channels`.

One controller step at the start of a mechanical step (non-iterative coupling, study Sec. II):

1. first-order low-pass of the measured generator speed (Jonkman 2009, §7.1);
2. the support filter stepped from the previous grid-frequency sample to this one (first-order
   hold) and its signal;
3. the region-1½ PI (:mod:`.min_speed`, when the template selects it), the torque law
   (:mod:`.torque`) with its rate and magnitude limits, then the support action
   (:mod:`.frequency_support`) added after it as in the study's Fig. 7, limited by the generator
   torque and the converter power (``[control.support]``; ``rate_limited = true`` sends the sum
   through the law's rate limit instead);
4. the gain-scheduled PI pitch command and the limited first-order servo (:mod:`.pitch`); the
   new pitch takes effect in :func:`advance_control`, after the step's outputs are written.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from dlcrunner import status
from dlcrunner.aero.rotor import rotor_model
from dlcrunner.control.controllers import ACTION_DELOAD, ACTION_NONE
from dlcrunner.control.frequency_support import (
    SupportModel,
    limit_support,
    step_support_filter,
    support_demand,
    support_model,
    support_signal,
)
from dlcrunner.control.min_speed import (
    MinSpeedControl,
    min_speed_control,
    min_speed_initial_integral,
    step_min_speed,
)
from dlcrunner.control.pitch import (
    PitchController,
    inverse_sensitivity,
    pitch_command,
    pitch_servo,
    scheduled_min_pitch,
)
from dlcrunner.control.schedule import pitch_controller
from dlcrunner.control.torque import TorqueLaw, limit_torque, torque_demand, torque_law_from_control
from dlcrunner.drivetrain.room import drivetrain_parameters

__all__ = [
    "CONTROL_STATE_SIZE",
    "ControlModel",
    "advance_control",
    "control_initial_state",
    "control_model",
    "control_status",
    "pitch_of",
    "step_control",
    "support_state_size",
    "write_control_channels",
]

# the control state block of one turbine
SPEED_FILTERED = 0  # [rad/s] filtered generator speed
DEMAND_PREVIOUS = 1  # [N m] rate-limited torque of the previous step (the law's, or law plus support)
PITCH = 2  # [rad] blade pitch
PITCH_INTEGRAL = 3  # [rad] integrated generator-speed error of the PI ([rad/s] × [s])
POWER_SUPPORT = 4  # [pu] power set-point addition of the power action
PITCH_NEXT = 5  # [rad] pitch at the end of the step (set by step_control)
MIN_SPEED_INTEGRAL = 6  # [N m] integral term of the region-1½ PI (control.region15_control = "pi")
CONTROL_STATE_SIZE = 7


class ControlModel(NamedTuple):
    """The turbine controller of one case."""

    law: TorqueLaw  # generator torque law (HSS)
    pitch: PitchController  # gain-scheduled PI and servo
    support: SupportModel  # frequency-support controller
    min_speed: MinSpeedControl  # region-1½ PI (inactive: Jonkman's ramp)
    speed_filter_factor: float  # [-] exp(−2π f_c Δt) of the generator-speed low-pass
    time_step: float  # [s] controller step (the mechanical step)


def control_model(turbine, case, time_step: float) -> ControlModel:
    """Build the controller of ``case`` on ``turbine`` for ``time_step`` [s]."""
    return ControlModel(
        law=torque_law_from_control(turbine.control, turbine.pitch_reference_speed),
        pitch=pitch_controller(turbine),
        support=support_model(turbine, case, time_step),
        min_speed=min_speed_control(turbine, rotor_model(turbine), drivetrain_parameters(turbine).rigid_inertia),
        speed_filter_factor=math.exp(-2.0 * math.pi * turbine.control.speed_filter_frequency * time_step),
        time_step=time_step,
    )


def control_initial_state(control: ControlModel, point, generator_speed: float) -> np.ndarray:
    """Control state in steady operation at ``point`` (an OperatingPoint) and ``generator_speed`` [rad/s]."""
    state = np.zeros(CONTROL_STATE_SIZE)
    integral_gain = control.pitch.integral_numerator * inverse_sensitivity(point.pitch, control.pitch)
    state[SPEED_FILTERED] = generator_speed
    scale = 1.0 - control.support.margin if control.support.action == ACTION_DELOAD else 1.0
    # the rate limit's memory: the law's own torque, unless the support goes through it too
    state[DEMAND_PREVIOUS] = point.generator_torque if control.support.rate_limited else point.generator_torque / scale
    state[PITCH] = point.pitch
    state[PITCH_INTEGRAL] = point.pitch / integral_gain
    state[PITCH_NEXT] = point.pitch
    law_torque = point.generator_torque / scale
    state[MIN_SPEED_INTEGRAL] = min_speed_initial_integral(control.min_speed, law_torque, point.region)
    return state


def support_state_size(control: ControlModel) -> int:
    """Size of the support-filter state block [-] (its initial state is zero: no support)."""
    return int(control.support.transition.shape[0])


@njit(cache=True, inline="always")
def pitch_of(state):
    """Blade pitch [rad] of the control ``state`` (the value in effect over this step)."""
    return state[PITCH]


@njit(cache=True, inline="always")
def step_control(state, filter_state, generator_speed, deviation, previous_deviation, first, control, scratch):
    """One controller step; returns the generator torque demand and the support's part of it.

    Parameters
    ----------
    state : numpy.ndarray, shape (CONTROL_STATE_SIZE,)
        Control state of the turbine, updated (the pitch only by :func:`advance_control`) [SI].
    filter_state : numpy.ndarray
        Support-filter state, updated [filter unit].
    generator_speed : float
        Measured generator speed [rad/s].
    deviation, previous_deviation : float
        Grid frequency deviation now and at the previous step [pu].
    first : bool
        First step: the filter is not stepped (no previous sample).
    control : ControlModel
        Controller [-].
    scratch : numpy.ndarray
        Work array of the filter's size [-].

    Returns
    -------
    demand : float
        Generator torque demand [N m] (HSS), after the law's rate and magnitude limits.
    support_torque : float
        Torque the support controller added to the law's demand [N m] (0 for ``baseline``).
    """
    law = control.law
    pitch = control.pitch
    support = control.support
    dt = control.time_step
    speed = generator_speed + (state[SPEED_FILTERED] - generator_speed) * control.speed_filter_factor
    state[SPEED_FILTERED] = speed
    if not first:
        step_support_filter(filter_state, previous_deviation, deviation, support, scratch)
    signal = support_signal(filter_state, deviation, support)
    # the below-rated minimum-pitch schedule on the law's own (rate-limited) torque of the previous step
    min_pitch = scheduled_min_pitch(state[DEMAND_PREVIOUS], pitch)
    region15_torque = -1.0  # Jonkman's ramp
    if control.min_speed.active:
        region15_torque, state[MIN_SPEED_INTEGRAL] = step_min_speed(
            state[MIN_SPEED_INTEGRAL], speed, dt, control.min_speed
        )
    law_torque = torque_demand(speed, state[PITCH], law, min_pitch - pitch.min_pitch, region15_torque)
    if support.rate_limited:
        # the sum through the law's rate limit (dlcrunner <= 0.1)
        demand, power_support = support_demand(law_torque, signal, speed, state[POWER_SUPPORT], support, dt)
        demand = limit_torque(demand, state[DEMAND_PREVIOUS], dt, law)
        state[DEMAND_PREVIOUS] = demand
    else:
        # the study's Fig. 7: the support is added after the law and its rate limit
        law_torque = limit_torque(law_torque, state[DEMAND_PREVIOUS], dt, law)
        state[DEMAND_PREVIOUS] = law_torque
        demand, power_support = support_demand(law_torque, signal, speed, state[POWER_SUPPORT], support, dt)
        demand = limit_support(demand, speed, law.max_torque, support)
    state[POWER_SUPPORT] = power_support
    error = speed - pitch.reference_speed
    command, integral = pitch_command(error, state[PITCH_INTEGRAL], state[PITCH], dt, pitch, min_pitch)
    state[PITCH_INTEGRAL] = integral
    state[PITCH_NEXT] = pitch_servo(state[PITCH], command, dt, pitch)
    support_torque = demand - law_torque if support.action != ACTION_NONE else 0.0
    return demand, support_torque


@njit(cache=True, inline="always")
def advance_control(state):
    """End of the step: the servo's new pitch takes effect."""
    state[PITCH] = state[PITCH_NEXT]


@njit(cache=True, inline="always")
def control_status(state):
    """``status.OK`` or ``status.NOT_FINITE`` when the pitch is not finite."""
    if not math.isfinite(state[PITCH]):
        return status.NOT_FINITE
    return status.OK


@njit(cache=True, inline="always")
def write_control_channels(row, channels, state, support_torque):
    """Write the controller's channels (SI) into one output ``row`` (before :func:`advance_control`)."""
    row[channels.pitch] = state[PITCH]
    row[channels.support_torque] = support_torque
