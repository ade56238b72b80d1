"""Variable-speed generator torque law (regions 1½, 2, 2½ and 3).

Follows the baseline controller of Jonkman et al. (2009), NREL/TP-500-38060, §7.2: zero torque
below the cut-in generator speed, a linear region 1½, the optimal-mode law ``T = k ω_g²`` in
region 2, a straight region-2½ line of given slip ending at rated torque and speed, and constant
power (or constant torque) above rated speed or once the blades pitch.
"""

from __future__ import annotations

import math
from collections import namedtuple

from numba import njit

RPM = math.pi / 30.0  # rad/s per rpm

TorqueLaw = namedtuple(
    "TorqueLaw",
    [
        "region15_speed",  # [rad/s] HSS, zero torque below
        "region2_speed",  # [rad/s] HSS, region 2 starts
        "transition_speed",  # [rad/s] HSS, region 2 meets the region-2½ line
        "synchronous_speed",  # [rad/s] HSS, where the region-2½ line crosses zero torque
        "region25_slope",  # [N m s/rad]
        "rated_speed",  # [rad/s] HSS
        "rated_torque",  # [N m]
        "rated_power",  # [W] mechanical region-3 power, = rated_torque * pitch reference speed
        "gain",  # [N m/(rad/s)^2]
        "max_torque",  # [N m]
        "max_torque_rate",  # [N m/s]
        "region3_min_pitch",  # [rad] pitch above which region 3 is forced (min pitch + 1 deg)
        "constant_power",  # 1.0 constant power, 0.0 constant torque above rated
    ],
)


def torque_law_from_control(control, pitch_reference_speed: float | None = None) -> TorqueLaw:
    """Build the numba-friendly law from a :class:`dlcrunner.config.turbine.Control`.

    Parameters
    ----------
    control : Control
        Validated control section (speeds in rpm, torques in N m) [-].
    pitch_reference_speed : float, optional
        Generator speed held by the pitch controller [rad/s]; region-3 power is rated torque
        times this speed (Jonkman's VS_RtPwr = rated torque × PC_RefSpd). Default: rated speed.

    Notes
    -----
    Region 2½ (Jonkman 2009, DISCON): synchronous speed ``ω_sync = ω_rated/(1 + slip/100)``,
    slope ``T_3(ω_rated)/(ω_rated − ω_sync)`` with ``T_3(ω_rated)`` the region-3 torque at rated
    speed, ``P_rated/ω_rated`` for constant power (DISCON's ``VS_RtPwr/VS_RtGnSp``) or
    ``T_rated``: the line meets region 3 without a step, so a speed crossing rated does not
    switch the torque by the ratio of the pitch reference to the rated speed (1 % for the
    5 MW). Its start is the lower intersection of
    ``k ω²`` with the line, ``ω_tr = (s − sqrt(s (s − 4 k ω_sync)))/(2k)``, or the region-2
    start when they do not intersect.
    """
    rated_speed = control.rated_generator_speed * RPM
    rated_power = control.rated_generator_torque * (pitch_reference_speed or rated_speed)
    region3_torque = rated_power / rated_speed if control.constant_power_region3 else control.rated_generator_torque
    synchronous_speed = rated_speed / (1.0 + 0.01 * control.region25_slip)
    slope = region3_torque / (rated_speed - synchronous_speed)
    k = control.region2_gain
    discriminant = slope * (slope - 4.0 * k * synchronous_speed)
    region2_speed = control.region2_generator_speed * RPM
    if discriminant >= 0.0:
        transition_speed = (slope - math.sqrt(discriminant)) / (2.0 * k)
    else:
        transition_speed = rated_speed
    transition_speed = min(max(transition_speed, region2_speed), rated_speed)
    return TorqueLaw(
        region15_speed=control.region15_generator_speed * RPM,
        region2_speed=region2_speed,
        transition_speed=transition_speed,
        synchronous_speed=synchronous_speed,
        region25_slope=slope,
        rated_speed=rated_speed,
        rated_torque=control.rated_generator_torque,
        rated_power=rated_power,
        gain=k,
        max_torque=control.max_generator_torque,
        max_torque_rate=control.max_torque_rate,
        region3_min_pitch=math.radians(control.min_pitch + 1.0),
        constant_power=1.0 if control.constant_power_region3 else 0.0,
    )


@njit(cache=True, inline="always")
def torque_demand(generator_speed, pitch, law, min_pitch_raise=0.0, region15_torque=-1.0):
    """Generator torque demand of the torque–speed law.

    Parameters
    ----------
    generator_speed : float
        Filtered generator speed [rad/s].
    pitch : float
        Current blade pitch (command) [rad].
    law : TorqueLaw
        Law parameters [-].
    min_pitch_raise : float
        How far the below-rated minimum-pitch schedule raises the lowest pitch above ``min_pitch`` now
        (:func:`dlcrunner.control.pitch.scheduled_min_pitch` minus ``min_pitch``) [rad].
    region15_torque : float
        Output of the region-1½ PI (:func:`dlcrunner.control.min_speed.step_min_speed`) [N m];
        negative (default): no PI, Jonkman's ramp.

    Returns
    -------
    float
        Torque demand [N m], before rate and magnitude limits.

    Notes
    -----
    Region 3 when ``ω_g ≥ ω_rated`` or ``θ − Δθ_min ≥ θ_min + 1°`` (``Δθ_min`` the schedule's
    raise: a pitch held up by the schedule is not the pitch controller's): ``T = P_rated/ω_g`` (constant power)
    or ``T_rated``. Otherwise 0 below ``ω_1½``, linear to ``k ω_2²`` up to ``ω_2``, ``k ω_g²`` up
    to ``ω_tr``, then ``s (ω_g − ω_sync)``. With the region-1½ PI, its output ``T_PI`` replaces the
    first two segments while ``T_PI < k ω_2²`` (ROSCO's ``VS_State`` 1); once it saturates there,
    ``k ω_g²`` and the region-2½ line follow.
    """
    w = generator_speed
    if w >= law.rated_speed or pitch - min_pitch_raise >= law.region3_min_pitch:
        if law.constant_power > 0.5:
            return law.rated_power / max(w, 1e-3)
        return law.rated_torque
    if region15_torque >= 0.0:
        if region15_torque < law.gain * law.region2_speed * law.region2_speed:
            return region15_torque
        if w < law.transition_speed:
            return law.gain * w * w
        return law.region25_slope * (w - law.synchronous_speed)
    if w <= law.region15_speed:
        return 0.0
    if w < law.region2_speed:
        span = law.region2_speed - law.region15_speed
        if span <= 0.0:
            return law.gain * w * w
        return law.gain * law.region2_speed**2 * (w - law.region15_speed) / span
    if w < law.transition_speed:
        return law.gain * w * w
    return law.region25_slope * (w - law.synchronous_speed)


@njit(cache=True, inline="always")
def limit_torque(demand, previous, time_step, law):
    """Apply the torque rate limit and the magnitude limits ``[0, T_max]``.

    Parameters
    ----------
    demand : float
        Unlimited torque demand [N m].
    previous : float
        Torque demand of the previous step [N m].
    time_step : float
        Controller step [s].
    law : TorqueLaw
        Limits [-].
    """
    step = law.max_torque_rate * time_step
    demand = min(max(demand, previous - step), previous + step)
    return min(max(demand, 0.0), law.max_torque)
