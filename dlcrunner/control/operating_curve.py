"""Steady operating points: the turbine's operating curve from cut-in to cut-out under its controller.

The same quasi-steady rotor tables (:mod:`dlcrunner.aero.rotor`) and the same torque law as the
time loop are used, so a simulation started at a steady point has no start-up transient. A point
is a function of the turbine, the wind speed and the controller alone: :func:`steady_point` keeps
it in memory and on disk (:func:`dlcrunner._kernel_cache.cached_arrays`, keyed by their content and
the kernel's source), so a fresh process starts a case without solving (nor importing scipy's
root finders).
"""

from __future__ import annotations

import dataclasses
import functools
import json
import math
from dataclasses import dataclass

import numpy as np

from dlcrunner._kernel_cache import cached_arrays, digest_of
from dlcrunner.aero.coefficients import pitch_sensitivity
from dlcrunner.aero.rotor import rotor_coefficients_at, rotor_loads, rotor_model
from dlcrunner.control.controllers import BASELINE, controller
from dlcrunner.control.min_speed import INACTIVE, min_speed_limits
from dlcrunner.control.torque import torque_demand, torque_law_from_control


@dataclass(frozen=True)
class OperatingPoint:
    """One steady operating point (SI)."""

    wind_speed: float  # [m/s]
    rotor_speed: float  # [rad/s]
    pitch: float  # [rad]
    aero_torque: float  # [N m]
    generator_torque: float  # [N m]
    thrust: float  # [N]
    power_coefficient: float  # [-]
    thrust_coefficient: float  # [-]
    tip_speed_ratio: float  # [-]
    region: str  # at min pitch "1.5", "2", "2.5" (the torque law's segment), or "3" (pitch control at rated speed)

    @property
    def aero_power(self) -> float:
        """Aerodynamic power [W]."""
        return self.aero_torque * self.rotor_speed


def torque_law_region(generator_speed: float, law) -> str:
    """The torque law's segment at a generator speed below rated: ``"1.5"``, ``"2"`` or ``"2.5"``.

    Parameters
    ----------
    generator_speed : float
        HSS speed [rad/s].
    law : TorqueLaw
        The torque law (:func:`dlcrunner.control.torque.torque_law_from_control`) [-].

    Notes
    -----
    Region 1½ from the cut-in speed ``ω_1½`` to ``ω_2`` (the linear start-up ramp), region 2 the
    optimal ``k ω²`` up to the transition speed, region 2½ the slip line up to rated (Jonkman et
    al. 2009, §7.1).
    """
    if generator_speed < law.region2_speed:
        return "1.5"
    if generator_speed < law.transition_speed:
        return "2"
    return "2.5"


def operating_point(
    wind_speed, rotor, law, gear_ratio, regulated_speed, min_pitch, max_pitch, torque_scale=1.0, min_pitch_table=None,
    min_speed=INACTIVE,
) -> OperatingPoint:  # fmt: skip
    """Steady operating point at ``wind_speed``.

    Parameters
    ----------
    wind_speed : float
        Hub-height (rotor-effective) wind speed [m/s].
    rotor : RotorModel
        Quasi-steady rotor tables [-].
    law : TorqueLaw
        Generator torque law [-].
    gear_ratio : float
        Gearbox ratio [-].
    regulated_speed : float
        Generator speed the pitch controller holds in region 3 [rad/s].
    min_pitch, max_pitch : float
        Pitch limits [rad].
    torque_scale : float
        Factor on the whole torque law (``1 − margin`` for de-loaded operation) [-].
    min_pitch_table : tuple of numpy.ndarray, optional
        ``(T_k [N m], θ_k [rad])``: the lowest pitch against the torque law's demand
        (:func:`min_pitch_torques`); default: ``min_pitch`` at every torque.
    min_speed : MinSpeedControl, optional
        The region-1½ PI (:mod:`dlcrunner.control.min_speed`); default: none, Jonkman's ramp.

    Returns
    -------
    OperatingPoint

    Raises
    ------
    ValueError
        When no steady point exists (wind too low to turn the rotor against the law, or too
        high for the pitch range).

    Notes
    -----
    Below rated (min pitch, regions 1½, 2 and 2½ by the torque law's segment at the generator speed,
    :func:`torque_law_region`): the stable root of ``T_aero(ω) = N s T_law(N ω)``, i.e. where the
    difference crosses zero from above. If the difference is still positive at rated speed,
    region 3: ``ω`` = the pitch controller's reference and the smallest pitch with ``T_aero(θ) = N s T_law(ω_g,rated)``.
    With a minimum-pitch schedule the pitch below rated is ``θ_min(T_law(N ω))`` (the kernel's
    :func:`dlcrunner.control.pitch.scheduled_min_pitch`), and region 3 starts from ``θ_min`` at
    the region-3 torque. With the region-1½ PI the rotor is held at ``Ω_2 = ω_2/N`` while the torque that
    balances it there, ``T_aero(Ω_2, θ_min(T)) = N s T``, is below the PI's limit ``k ω_2²``
    (region 1½, the integral action leaves no speed error); otherwise the ``k ω²`` root above it. When
    the rotor's torque at ``Ω_2`` is not positive, the PI's output stays at zero and the rotor idles
    below ``Ω_2`` where its torque vanishes.
    """

    from scipy import optimize  # here: a cached point (steady_point) needs no root finder

    def lowest_pitch(torque):
        return min_pitch if min_pitch_table is None else float(np.interp(torque, *min_pitch_table))

    def below_rated_torque(rotor_speed):  # the law's speed segments: no pitch of the pitch controller
        return torque_demand(gear_ratio * rotor_speed, -math.inf, law)

    def below_rated_pitch(rotor_speed):
        return lowest_pitch(below_rated_torque(rotor_speed))

    def torque_balance(rotor_speed, pitch):
        aero, _, _ = rotor_loads(wind_speed, rotor_speed, pitch, rotor)
        return aero - gear_ratio * torque_scale * torque_demand(gear_ratio * rotor_speed, pitch, law)

    def below_rated_balance(rotor_speed):
        pitch = below_rated_pitch(rotor_speed)
        aero, _, _ = rotor_loads(wind_speed, rotor_speed, pitch, rotor)
        return aero - gear_ratio * torque_scale * below_rated_torque(rotor_speed)

    if min_speed.active:
        held = _held_at_minimum_speed(wind_speed, rotor, gear_ratio, torque_scale, lowest_pitch, min_speed)
        if held is not None:
            return held
    rated_rotor_speed = law.rated_speed / gear_ratio
    regulated_rotor_speed = regulated_speed / gear_ratio
    speeds = np.linspace(0.02 * rated_rotor_speed, rated_rotor_speed * (1.0 - 1e-9), 400)
    balance = np.array([below_rated_balance(w) for w in speeds])
    if balance[-1] < 0.0:
        crossings = np.nonzero((balance[:-1] > 0.0) & (balance[1:] <= 0.0))[0]
        if crossings.size == 0:
            raise ValueError(
                f"no steady operating point at {wind_speed:g} m/s: the rotor cannot turn against the torque law"
            )
        i = crossings[-1]
        rotor_speed = optimize.brentq(below_rated_balance, speeds[i], speeds[i + 1], xtol=1e-12)
        pitch = below_rated_pitch(rotor_speed)
        region = torque_law_region(gear_ratio * rotor_speed, law)
    else:
        rotor_speed = regulated_rotor_speed
        region3_min_pitch = lowest_pitch(torque_demand(regulated_speed, max_pitch, law))
        pitches = np.linspace(region3_min_pitch, max_pitch, 721)
        values = np.array([torque_balance(rotor_speed, p + 1e-9) for p in pitches])
        crossings = np.nonzero((values[:-1] >= 0.0) & (values[1:] < 0.0))[0]
        if crossings.size == 0:
            raise ValueError(f"no steady operating point at {wind_speed:g} m/s within the pitch range")
        i = crossings[0]
        pitch = (
            optimize.brentq(lambda p: torque_balance(rotor_speed, p + 1e-9), pitches[i], pitches[i + 1], xtol=1e-12)
            + 1e-9
        )
        region = "3"
    return _point(wind_speed, rotor_speed, pitch, rotor, gear_ratio, region)


def _point(wind_speed, rotor_speed, pitch, rotor, gear_ratio, region) -> OperatingPoint:
    """The operating point at a solved rotor speed [rad/s] and pitch [rad]: the rotor's loads there."""
    aero, thrust, tsr = rotor_loads(wind_speed, rotor_speed, pitch, rotor)
    cp, ct = rotor_coefficients_at(tsr, pitch, rotor)
    return OperatingPoint(
        wind_speed=float(wind_speed),
        rotor_speed=float(rotor_speed),
        pitch=float(pitch),
        aero_torque=float(aero),
        generator_torque=float(aero / gear_ratio),
        thrust=float(thrust),
        power_coefficient=float(cp),
        thrust_coefficient=float(ct),
        tip_speed_ratio=float(tsr),
        region=region,
    )


def _held_at_minimum_speed(wind_speed, rotor, gear_ratio, torque_scale, lowest_pitch, min_speed):
    """The region-1½ point held by the PI at ``min_speed.reference_speed``, or None when the PI saturates."""
    from scipy import optimize

    rotor_speed = min_speed.reference_speed / gear_ratio

    def balance(torque):  # the law's (PI) torque at the held speed
        aero, _, _ = rotor_loads(wind_speed, rotor_speed, lowest_pitch(torque), rotor)
        return aero - gear_ratio * torque_scale * torque

    if balance(min_speed.max_torque) >= 0.0:
        return None  # the wind turns the rotor faster than the PI's limit allows: region 2
    if balance(0.0) > 0.0:
        torque = optimize.brentq(balance, 0.0, min_speed.max_torque, xtol=1e-9)
        return _point(wind_speed, rotor_speed, lowest_pitch(torque), rotor, gear_ratio, "1.5")
    # too little wind to hold the speed: the PI's output stays at zero and the rotor idles below it,
    # where its own torque vanishes (the stable root: the torque falls through zero as the speed rises)
    pitch = lowest_pitch(0.0)

    def idle(speed):
        return rotor_loads(wind_speed, speed, pitch, rotor)[0]

    speeds = np.linspace(0.02 * rotor_speed, rotor_speed, 200)
    torques = np.array([idle(w) for w in speeds])
    crossings = np.nonzero((torques[:-1] > 0.0) & (torques[1:] <= 0.0))[0]
    if crossings.size == 0:
        raise ValueError(f"no steady operating point at {wind_speed:g} m/s: the rotor cannot turn at its minimum speed")
    i = crossings[-1]
    idling = optimize.brentq(idle, speeds[i], speeds[i + 1], xtol=1e-12)
    return _point(wind_speed, idling, pitch, rotor, gear_ratio, "1.5")


def power_pitch_sensitivity(point: OperatingPoint, blade, air_density: float) -> float:
    """∂P/∂θ at constant wind and rotor speed with the wake frozen [W/rad].

    Parameters
    ----------
    point : OperatingPoint
        Steady operating point (wind speed, tip-speed ratio, pitch) [SI].
    blade : BladeAerodynamics
        The rotor's steady BEM blade (:func:`dlcrunner.aero.blade_rotor.turbine_blade_aerodynamics`) [-].
    air_density : float
        Air density [kg/m^3].

    Notes
    -----
    ``∂P/∂θ = ½ ρ π R² V³ ∂C_P/∂θ`` with the induction factors of the operating point held
    (:func:`dlcrunner.aero.pitch_sensitivity`, ``frozen_wake=True``): the response of the rotor
    faster than its wake, which is what a speed loop of about 0.1 Hz sees through the dynamic
    inflow's lag of several seconds. FAST's linearisation, from which Jonkman et al. (2009,
    NREL/TP-500-38060, §7.4, Table 7-2) designed the NREL 5 MW gains, freezes the wake the same
    way. The equilibrium derivative of the steady tables is much smaller near rated (about
    −2.6 MW/rad against −22 MW/rad at 0° for the 5 MW: at rated the rotor is near its optimal
    pitch), so gains scheduled on it are several times too high there and the loop
    limit-cycles against the wake.
    """
    radius = blade.tip_radius
    power_derivative, _ = pitch_sensitivity(blade, point.tip_speed_ratio, point.pitch)
    return 0.5 * air_density * math.pi * radius**2 * point.wind_speed**3 * power_derivative


_POINT_FIELDS = tuple(f.name for f in dataclasses.fields(OperatingPoint))


def steady_point(turbine, wind_speed: float, controller_name: str = BASELINE) -> OperatingPoint:
    """Steady operating point of ``turbine`` at ``wind_speed`` [m/s] under the controller ``controller_name``.

    Cached in memory and on disk by the turbine's content, the wind speed and the controller (the
    stored floats are the solved ones, bit for bit); a wind speed without a steady point raises
    ``ValueError`` every time and stores nothing.
    """
    return _steady_point_cached(turbine.content_text(), float(wind_speed), controller_name)


@functools.lru_cache(maxsize=64)
def _steady_point_cached(turbine_json: str, wind_speed: float, controller_name: str) -> OperatingPoint:
    def solve() -> dict[str, np.ndarray]:
        from dlcrunner.config import Turbine

        point = solve_steady_point(Turbine.from_dict(json.loads(turbine_json), source="steady point"), wind_speed,
                                   controller_name)  # fmt: skip
        return {name: np.asarray(getattr(point, name)) for name in _POINT_FIELDS}

    arrays = cached_arrays(digest_of("steady_point", turbine_json, wind_speed, controller_name), solve)
    return OperatingPoint(**{name: arrays[name].item() for name in _POINT_FIELDS})


def solve_steady_point(turbine, wind_speed: float, controller_name: str = BASELINE) -> OperatingPoint:
    """:func:`steady_point` solved afresh, not cached (for callers that cache their own result, the pitch design)."""
    c = turbine.control
    return operating_point(
        wind_speed,
        rotor_model(turbine),
        torque_law_from_control(c, turbine.pitch_reference_speed),
        turbine.drivetrain.gear_ratio,
        turbine.pitch_reference_speed,
        math.radians(c.min_pitch),
        math.radians(c.max_pitch),
        controller(controller_name).torque_scale(c),
        min_pitch_torques(turbine),
        min_speed_limits(c),
    )


def min_pitch_torques(turbine) -> tuple[np.ndarray, np.ndarray]:
    """The below-rated minimum-pitch schedule against the generator torque: ``(T_k [N m], θ_k [rad])``.

    Parameters
    ----------
    turbine : Turbine
        Validated turbine; its ``control.min_pitch_wind_speeds`` and ``min_pitch_schedule`` [m/s, deg].

    Returns
    -------
    tuple of numpy.ndarray
        Increasing HSS torques and the lowest pitch at each; ``([0], [min_pitch])`` without a schedule.

    Raises
    ------
    InputError
        When a scheduled wind speed has no below-rated steady point at its pitch, or the torques
        do not increase with the wind speed (the schedule cannot be told apart by the torque).

    Notes
    -----
    ROSCO schedules ``PS_BldPitchMin`` against its estimated wind speed (Abbas et al. 2022, Wind
    Energ. Sci. 7, 53-73). Below rated the steady torque of the law rises with the wind speed, so
    the same schedule is expressed against the torque: ``T_k = T_law(N ω_k)`` with ``ω_k`` the
    steady rotor speed at ``V_k`` and the fixed pitch ``θ_k``. In steady operation the two
    schedules give the same points; in the time loop the torque is the law's demand, so no
    wind-speed estimator is needed.
    """
    return _min_pitch_torques_cached(turbine.content_text())


@functools.lru_cache(maxsize=16)
def _min_pitch_torques_cached(turbine_json: str) -> tuple[np.ndarray, np.ndarray]:
    from dlcrunner.config import Turbine
    from dlcrunner.errors import InputError

    turbine = Turbine.from_dict(json.loads(turbine_json), source="minimum-pitch schedule")
    c = turbine.control
    if not c.min_pitch_wind_speeds:
        return np.zeros(1), np.array([math.radians(c.min_pitch)])
    rotor = rotor_model(turbine)
    law = torque_law_from_control(c, turbine.pitch_reference_speed)
    ratio = turbine.drivetrain.gear_ratio
    min_speed = min_speed_limits(c)
    torques = []
    for wind_speed, pitch in zip(c.min_pitch_wind_speeds, c.min_pitch_schedule, strict=True):
        key = "control.min_pitch_wind_speeds"
        try:
            point = operating_point(wind_speed, rotor, law, ratio, turbine.pitch_reference_speed,
                                    math.radians(pitch), math.radians(c.max_pitch), min_speed=min_speed)  # fmt: skip
        except ValueError as error:
            raise InputError("template", key, f"{wind_speed!r} m/s at {pitch!r} deg: {error}") from None
        if point.region == "3":
            raise InputError("template", key, f"{wind_speed!r} m/s at {pitch!r} deg is above rated: the schedule "
                             "is a below-rated one (region 3 is the pitch controller's)")  # fmt: skip
        if min_speed.active and point.region == "1.5":
            torques.append(point.generator_torque)  # the PI's torque at the held speed
        else:
            torques.append(torque_demand(ratio * point.rotor_speed, -math.inf, law))
    if any(b <= a for a, b in zip(torques, torques[1:], strict=False)):
        raise InputError("template", "control.min_pitch_wind_speeds", f"steady generator torques {torques!r} N m do "
                         "not increase with the wind speed: the torque cannot follow the schedule")  # fmt: skip
    return np.array(torques), np.radians(np.asarray(c.min_pitch_schedule, dtype=float))


def max_power_pitch(turbine, wind_speeds, rotor_speed: float, step: float = 0.02) -> np.ndarray:
    """Pitch maximising the power coefficient at a fixed rotor speed, per wind speed [deg].

    Parameters
    ----------
    turbine : Turbine
        Validated turbine (blade, airfoils, rotor) [-].
    wind_speeds : sequence of float
        Wind speeds [m/s].
    rotor_speed : float
        Rotor speed held (the minimum rotor speed of region 1½) [rad/s].
    step : float
        Pitch resolution of the search [deg].

    Notes
    -----
    ``θ*(V) = argmax_θ C_P(λ = ω R / V, θ)`` with the steady BEM of :mod:`dlcrunner.aero.coefficients`
    on a pitch grid of ``step``, refined by the parabola through the best three points: the
    rule behind the region-1½ pitch of CCBlade/ROSCO performance tables at a minimum rotor speed
    (Bortolotti et al. 2019, NREL/TP-5000-73492, IEA-3.4-130-RWT), a design aid for
    ``control.min_pitch_schedule``.
    """
    from dlcrunner.aero.blade_rotor import turbine_blade_aerodynamics
    from dlcrunner.aero.coefficients import rotor_coefficients
    from dlcrunner.aero.coned_bem import rotor_geometry

    blade = turbine_blade_aerodynamics(turbine)
    geometry = rotor_geometry(turbine)  # the steady tables' rotor (aero.steady_rotor)
    grid = np.radians(np.arange(-2.0, 12.0 + 1e-9, step))
    result = []
    for wind_speed in wind_speeds:
        tsr = rotor_speed * turbine.rotor.tip_radius / float(wind_speed)
        cp = rotor_coefficients(blade, np.array([tsr, tsr + 1e-3]), grid, geometry=geometry).power[0]
        i = int(np.clip(np.argmax(cp), 1, grid.size - 2))
        a, b, c = cp[i - 1 : i + 2]
        shift = 0.5 * (a - c) / (a - 2.0 * b + c) if a - 2.0 * b + c < 0.0 else 0.0
        result.append(math.degrees(grid[i] + shift * (grid[1] - grid[0])))
    return np.array(result)
