"""Gain-scheduled PI collective pitch control with a first-order, limited servo.

The gains follow the design of Jonkman et al. (2009), NREL/TP-500-38060, §7.4 and Hansen et al.
(2005), Risø-R-1500: the rotor-speed loop is a second-order system with natural frequency ω_n and
damping ζ when the PI gains are

.. math::

    K_P(θ) = \\frac{2 J ω_{r0} ζ ω_n}{N (−∂P/∂θ(θ))},\\qquad
    K_I(θ) = \\frac{J ω_{r0} ω_n^2}{N (−∂P/∂θ(θ))},

with J the drivetrain inertia referred to the LSS, ω_r0 the rated rotor speed, N the gear ratio.
The aerodynamic sensitivity ∂P/∂θ is computed from the BEM tables along the region-3 operating
curve and tabulated against the steady pitch; the schedule interpolates that table (held at its
end values outside it). Jonkman's linear fit ``∂P/∂θ = (∂P/∂θ)_0 (1 + θ/θ_K)`` is the special
case of a linear table; it is reported for comparison with published gains but not imposed,
because some rotors (the WindPACT 1.5 MW) are far from linear near rated.
"""

from __future__ import annotations

from collections import namedtuple
from dataclasses import dataclass

import numpy as np
from numba import njit

from dlcrunner.numerics.interpolation import interpolate_scalar

PitchController = namedtuple(
    "PitchController",
    [
        "proportional_numerator",  # [W s/rad] 2 J ω_r0 ζ ω_n / N: K_P(θ) = this / (−∂P/∂θ(θ))
        "integral_numerator",  # [W/rad] J ω_r0 ω_n² / N: K_I(θ) = this / (−∂P/∂θ(θ))
        "schedule_pitch",  # [rad] increasing pitch of the sensitivity table
        "schedule_sensitivity",  # [W/rad] ∂P/∂θ (< 0) at those pitches
        "reference_speed",  # [rad/s] generator speed set point
        "min_pitch",  # [rad] the pitch's lower angle limit
        "min_pitch_torque",  # [N m] increasing HSS torques of the below-rated minimum-pitch schedule
        "min_pitch_values",  # [rad] minimum pitch command at those torques (>= min_pitch)
        "max_pitch",  # [rad]
        "max_rate",  # [rad/s]
        "servo_time_constant",  # [s]
    ],
)


@dataclass(frozen=True)
class PitchGainDesign:
    """Result of the gain design, with the sensitivity table it was built from."""

    proportional_numerator: float  # [W s/rad]
    integral_numerator: float  # [W/rad]
    wind_speed: np.ndarray  # [m/s] region-3 points used
    pitch: np.ndarray  # [rad] steady pitch at those points, increasing
    sensitivity: np.ndarray  # [W/rad] ∂P/∂θ at those points
    fit_sensitivity_at_zero: float  # [W/rad] (∂P/∂θ)_0 of the linear fit (Jonkman's form)
    fit_doubling_pitch: float  # [rad] θ_K of the linear fit (NaN when the fit's intercept is not negative)

    @property
    def fit_proportional_gain(self) -> float:
        """K_P at θ = 0 of the linear fit [s] (Jonkman's PC_KP)."""
        return self.proportional_numerator / -self.fit_sensitivity_at_zero

    @property
    def fit_integral_gain(self) -> float:
        """K_I at θ = 0 of the linear fit [-] (Jonkman's PC_KI)."""
        return self.integral_numerator / -self.fit_sensitivity_at_zero


def design_pitch_gains(
    wind_speed,
    pitch,
    sensitivity,
    drivetrain_inertia,
    rated_rotor_speed,
    gear_ratio,
    natural_frequency,
    damping_ratio,
) -> PitchGainDesign:
    """Tabulate the sensitivity and compute the gain numerators.

    Parameters
    ----------
    wind_speed : array_like
        Region-3 wind speeds of the points [m/s].
    pitch : array_like
        Steady pitch at those points [rad].
    sensitivity : array_like
        ∂P/∂θ at those points, at rated rotor speed [W/rad].
    drivetrain_inertia : float
        Rotor plus generator-side inertia referred to the LSS [kg m^2].
    rated_rotor_speed : float
        Rated rotor speed [rad/s].
    gear_ratio : float
        Gearbox ratio [-].
    natural_frequency : float
        Design natural frequency ω_n of the speed loop [rad/s].
    damping_ratio : float
        Design damping ratio ζ [-].

    Raises
    ------
    ValueError
        When a sensitivity is not negative (pitching to feather would not reduce power).

    Notes
    -----
    Gains as in the module docstring. The least-squares line ``∂P/∂θ = a + b θ`` gives
    Jonkman's ``θ_K = a/b`` and ``K_P(0) = 2 J ω_r0 ζ ω_n / (N (−a))`` for comparison.
    """
    order = np.argsort(pitch)
    pitch = np.asarray(pitch, dtype=float)[order]
    sensitivity = np.asarray(sensitivity, dtype=float)[order]
    if np.any(sensitivity >= 0.0):
        bad = pitch[np.argmax(sensitivity >= 0.0)]
        raise ValueError(
            f"power sensitivity to pitch is not negative at {np.degrees(bad):.2f} deg: cannot schedule the pitch gains"
        )
    slope, intercept = np.polyfit(pitch, sensitivity, 1)
    numerator = drivetrain_inertia * rated_rotor_speed / gear_ratio
    return PitchGainDesign(
        proportional_numerator=2.0 * numerator * damping_ratio * natural_frequency,
        integral_numerator=numerator * natural_frequency**2,
        wind_speed=np.asarray(wind_speed, dtype=float)[order],
        pitch=pitch,
        sensitivity=sensitivity,
        fit_sensitivity_at_zero=float(intercept),
        fit_doubling_pitch=float(intercept / slope) if intercept < 0.0 and slope < 0.0 else float("nan"),
    )


@njit(cache=True, inline="always")
def inverse_sensitivity(pitch, controller):
    """1/(−∂P/∂θ) [rad/W] at pitch ``pitch`` [rad], interpolated in the sensitivity table."""
    return 1.0 / -interpolate_scalar(pitch, controller.schedule_pitch, controller.schedule_sensitivity)


@njit(cache=True, inline="always")
def scheduled_min_pitch(torque, controller):
    """Lowest pitch command [rad] at the generator torque ``torque`` [N m] (HSS, the torque law's demand).

    Notes
    -----
    ``θ_min(T) = interp(T; T_k, θ_k)``, held at the end values outside the table: the below-rated
    minimum-pitch schedule of the template (``control.min_pitch_wind_speeds``, ``min_pitch_schedule``,
    as ROSCO's ``PS_WindSpeeds``/``PS_BldPitchMin``, Abbas et al. 2022, Wind Energ. Sci. 7, 53-73)
    mapped from wind speed to the steady generator torque at each wind speed, which rises
    monotonically below rated (:func:`dlcrunner.control.operating_curve.min_pitch_torques`), so it
    needs no wind-speed estimator. A single-entry table is a constant ``min_pitch``.
    """
    return interpolate_scalar(torque, controller.min_pitch_torque, controller.min_pitch_values)


@njit(cache=True, inline="always")
def pitch_command(speed_error, integral, pitch, time_step, controller, min_pitch):
    """One step of the gain-scheduled PI.

    Parameters
    ----------
    speed_error : float
        Filtered generator speed minus its reference [rad/s].
    integral : float
        Integrated speed error before this step [rad].
    pitch : float
        Current blade pitch, for the schedule [rad].
    time_step : float
        Controller step [s].
    controller : PitchController
        Gains and limits [-].
    min_pitch : float
        Lowest command now (:func:`scheduled_min_pitch`) [rad].

    Returns
    -------
    command : float
        Pitch command [rad], within the angle limits.
    integral : float
        Updated integral [rad], clamped so the integral term alone stays within the limits
        (anti-windup as in Jonkman 2009, §7.4).
    """
    schedule = inverse_sensitivity(pitch, controller)
    integral = integral + speed_error * time_step
    integral_gain = controller.integral_numerator * schedule
    integral = min(max(integral, min_pitch / integral_gain), controller.max_pitch / integral_gain)
    command = controller.proportional_numerator * schedule * speed_error + integral_gain * integral
    command = min(max(command, min_pitch), controller.max_pitch)
    return command, integral


@njit(cache=True, inline="always")
def pitch_servo(pitch, command, time_step, controller):
    """First-order pitch servo with rate and angle limits.

    Notes
    -----
    ``θ' = clip((θ_c − θ)/τ, −θ'_max, θ'_max)``, exact for the linear part:
    ``θ_{n+1} = θ_c + (θ_n − θ_c) e^{−Δt/τ}``, then the rate and angle limits.
    """
    target = command + (pitch - command) * np.exp(-time_step / controller.servo_time_constant)
    step = controller.max_rate * time_step
    target = min(max(target, pitch - step), pitch + step)
    return min(max(target, controller.min_pitch), controller.max_pitch)
