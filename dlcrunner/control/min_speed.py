"""Region 1½ by a PI on the generator speed: the rotor held at its minimum speed (ROSCO's ``VS_MinOMSpd``).

With ``control.region15_control = "pi"`` the generator torque below the region-2 start is not
Jonkman's linear ramp (:mod:`.torque`) but the output of a PI loop on the filtered generator speed
that holds ``ω_2 = control.region2_generator_speed``, saturated to ``[0, k ω_2²]``. While the output
is below ``k ω_2²`` the turbine is in region 1½ at exactly ``ω_2``; once it reaches ``k ω_2²`` the law's
``k ω_g²`` takes over (region 2). This is the logic of ROSCO's ``VariableSpeedControl`` for the
``k ω²`` mode (``VS_SpdErrBr = VS_MinOMSpd − ω_gf``, ``GenBrTq`` saturated to
``[VS_MinTq, VS_MinOMTq]``, region 1½ while ``GenBrTq < VS_MinOMTq``; Abbas et al. 2022), written
here from its description.

Contract: the record :class:`MinSpeedControl`, its builder :func:`min_speed_control`, the
initial integral :func:`min_speed_initial_integral` and the numba step :func:`step_min_speed`;
:func:`dlcrunner.control.room.step_control` wires it, :func:`dlcrunner.control.operating_curve.operating_point`
gives its steady state.

References
----------
.. [1] Abbas, N. J., Zalkind, D. S., Pao, L., Wright, A. (2022). A reference open-source
   controller for fixed and floating offshore wind turbines. *Wind Energy Science* 7, 53-73.
   doi:10.5194/wes-7-53-2022
"""

from __future__ import annotations

import math
from typing import NamedTuple

from numba import njit

__all__ = [
    "INACTIVE",
    "MinSpeedControl",
    "min_speed_control",
    "min_speed_gains",
    "min_speed_initial_integral",
    "min_speed_limits",
    "step_min_speed",
]

#: Rotor speed step of the finite difference of the aerodynamic torque [rad/s].
_SPEED_STEP = 1e-4


class MinSpeedControl(NamedTuple):
    """The region-1½ PI of one turbine (all on the HSS)."""

    active: bool  # [-] control.region15_control == "pi"
    reference_speed: float  # [rad/s] ω_2, the speed held
    max_torque: float  # [N m] k ω_2², the output's upper limit (ROSCO's VS_MinOMTq)
    proportional_gain: float  # [N m/(rad/s)] K_p (negative: a speed below ω_2 lowers the torque)
    integral_gain: float  # [N m/rad] K_i (negative)


INACTIVE = MinSpeedControl(False, 0.0, 0.0, 0.0, 0.0)


def min_speed_gains(
    aero_damping: float, drivetrain_inertia: float, gear_ratio: float, frequency: float, damping: float
) -> tuple[float, float]:
    """PI gains that place the speed loop's poles at ``frequency`` and ``damping``.

    Parameters
    ----------
    aero_damping : float
        ∂T_aero/∂Ω of the rotor at the held speed (negative: stabilising) [N m s/rad].
    drivetrain_inertia : float
        Rotor plus generator side inertia referred to the LSS [kg m^2].
    gear_ratio : float
        Gearbox ratio N [-].
    frequency : float
        Natural frequency ω_n of the closed loop [rad/s].
    damping : float
        Damping ratio ζ of the closed loop [-].

    Returns
    -------
    proportional_gain : float
        K_p [N m/(rad/s)] on the HSS speed error ω_2 − ω_g.
    integral_gain : float
        K_i [N m/rad].

    Notes
    -----
    The rotor about the held speed, ``J Ω̇ = T_aero − N T_g``, is in the generator speed
    ``ω̇_g = A ω_g + B T_g`` with ``A = (∂T_aero/∂Ω)/J`` [1/s] and ``B = −N²/J``. The PI
    ``T_g = K_p e + K_i ∫e``, ``e = ω_2 − ω_g``, closes it to ``s² + (B K_p − A) s + B K_i = 0``, so

    .. math:: K_p = \\frac{2ζω_n + A}{B},\\qquad K_i = \\frac{ω_n^2}{B}

    (ROSCO's ``second_order_PI`` for the torque loop, Abbas et al. 2022, Eq. 13 [1]_).
    """
    a = aero_damping / drivetrain_inertia
    b = -(gear_ratio**2) / drivetrain_inertia
    return (2.0 * damping * frequency + a) / b, frequency**2 / b


def min_speed_limits(control) -> MinSpeedControl:
    """The held speed and the output limit of ``control``'s region-1½ PI, without gains (the steady state's).

    Parameters
    ----------
    control : Control
        Validated ``[control]``: ``region15_control``, ``region2_generator_speed`` [rpm],
        ``region2_gain`` [N m/(rad/s)²] [-].
    """
    if control.region15_control != "pi":
        return INACTIVE
    speed = control.region2_generator_speed * math.pi / 30.0
    return MinSpeedControl(True, speed, control.region2_gain * speed * speed, 0.0, 0.0)


def min_speed_control(turbine, rotor, drivetrain_inertia: float) -> MinSpeedControl:
    """The region-1½ PI of ``turbine`` (:data:`INACTIVE` for ``control.region15_control = "ramp"``).

    Parameters
    ----------
    turbine : Turbine
        Validated turbine: ``control.region2_generator_speed`` [rpm], ``region2_gain``
        [N m/(rad/s)²], ``min_speed_frequency`` [rad/s], ``min_speed_damping`` [-], the cut-in
        wind speed [m/s] and the lowest pitch there [deg] [-].
    rotor : RotorModel
        The quasi-steady rotor tables (:func:`dlcrunner.aero.rotor.rotor_model`) [-].
    drivetrain_inertia : float
        Rotor plus generator side inertia referred to the LSS [kg m^2].

    Notes
    -----
    The gains are designed (:func:`min_speed_gains`) at the held rotor speed Ω_2 = ω_2/N in the
    cut-in wind, at the lowest pitch the schedule gives there, with ∂T_aero/∂Ω by a central
    difference of the rotor tables. ROSCO writes one torque-loop gain (``VS_n = 1``) the same way.
    """
    from dlcrunner.aero.rotor import rotor_loads

    c = turbine.control
    limits = min_speed_limits(c)
    if not limits.active:
        return INACTIVE
    ratio = turbine.drivetrain.gear_ratio
    speed = limits.reference_speed
    pitch = math.radians(c.min_pitch_schedule[0] if c.min_pitch_schedule else c.min_pitch)
    wind = c.cut_in_wind_speed
    upper = rotor_loads(wind, speed / ratio + _SPEED_STEP, pitch, rotor)[0]
    lower = rotor_loads(wind, speed / ratio - _SPEED_STEP, pitch, rotor)[0]
    kp, ki = min_speed_gains(
        (upper - lower) / (2.0 * _SPEED_STEP), drivetrain_inertia, ratio, c.min_speed_frequency, c.min_speed_damping
    )
    return limits._replace(proportional_gain=kp, integral_gain=ki)


def min_speed_initial_integral(pi: MinSpeedControl, law_torque: float, region: str) -> float:
    """The PI's integral term in steady operation [N m]: the law's torque in region 1½, else saturated.

    Parameters
    ----------
    pi : MinSpeedControl
        The region-1½ PI [-].
    law_torque : float
        The torque law's steady demand [N m].
    region : str
        The steady point's region (``"1.5"``, ``"2"``, ``"2.5"``, ``"3"``) [-].
    """
    if not pi.active:
        return 0.0
    return min(law_torque, pi.max_torque) if region == "1.5" else pi.max_torque


@njit(cache=True, inline="always")
def step_min_speed(integral, generator_speed, time_step, pi):
    """One step of the region-1½ PI; returns (its torque, the new integral term) [N m].

    Parameters
    ----------
    integral : float
        Integral term K_i ∫e of the previous step [N m].
    generator_speed : float
        Filtered generator speed ω_g [rad/s].
    time_step : float
        Controller step Δt [s].
    pi : MinSpeedControl
        The region-1½ PI [-].

    Notes
    -----
    ``e = ω_2 − ω_g``; the integral term ``I ← sat(I + Δt K_i e)`` and the output
    ``T = sat(K_p e + I)``, both saturated to ``[0, k ω_2²]`` (ROSCO's ``PIController``, which
    saturates the integral term itself: no wind-up).
    """
    error = pi.reference_speed - generator_speed
    integral = min(max(integral + time_step * pi.integral_gain * error, 0.0), pi.max_torque)
    torque = min(max(pi.proportional_gain * error + integral, 0.0), pi.max_torque)
    return torque, integral
