"""Region 1½ by the minimum-speed PI (control.region15_control = "pi", ROSCO's VS_MinOMSpd).

The bundled iea_3.4mw selects it: its published table (performance_ccblade.dat) holds 6.9 rpm from
3 to 5.77 m/s. The time loop in a steady wind must hold it as the steady solver does; the loop's
poles must be those the gains were designed for.
"""

import math

import numpy as np
import pytest

from dlcrunner.config import SimulationCase
from dlcrunner.control.min_speed import MinSpeedControl, min_speed_gains, step_min_speed
from dlcrunner.control.operating_curve import steady_point
from dlcrunner.control.torque import torque_demand, torque_law_from_control
from dlcrunner.io.templates import load_turbine
from dlcrunner.simulation.run import simulate

HELD_RPM = 6.9  # the table's minimum rotor speed [rpm]


def test_gains_place_the_poles_of_the_linear_rotor():
    """A linear rotor J Ω' = T_aero + c (Ω - Ω_2) - N T_g under the discrete PI: frequency and damping as designed."""
    inertia, ratio, slope = 3.0e7, 97.0, -4.0e5  # [kg m^2], [-], [N m s/rad]
    frequency, damping = 0.2, 0.7
    kp, ki = min_speed_gains(slope, inertia, ratio, frequency, damping)
    reference = 70.0  # [rad/s] HSS
    limit = 2.0e4
    pi = MinSpeedControl(True, reference, limit, kp, ki)
    equilibrium = 1.0e4  # [N m] the generator torque that balances the rotor at the held speed
    dt, speed, integral = 0.005, reference * 0.98, equilibrium  # 2 % below, the integral at equilibrium
    speeds = []
    for _ in range(int(120.0 / dt)):
        torque, integral = step_min_speed(integral, speed, dt, pi)
        rotor_speed = speed / ratio
        aero = ratio * equilibrium + slope * (rotor_speed - reference / ratio)
        rotor_speed += dt * (aero - ratio * torque) / inertia
        speed = rotor_speed * ratio
        speeds.append(speed)
    speeds = np.array(speeds)
    assert speeds[-1] == pytest.approx(reference, rel=1e-6)  # the integral leaves no error
    assert integral == pytest.approx(equilibrium, rel=1e-4)
    # a PI zero makes the response not the pure second order: compare with the exact continuous solution
    a, b = slope / inertia, -(ratio**2) / inertia
    poles = np.roots([1.0, b * kp - a, b * ki])
    assert np.abs(poles) == pytest.approx(frequency, rel=1e-9)
    assert -poles.real.max() / frequency == pytest.approx(damping, rel=1e-9)
    t = dt * np.arange(1, speeds.size + 1)
    # e(t) = e0 exp(-ζ ω t)(cos ω_d t + c sin ω_d t) with e' (0) from the proportional kick
    omega_d = frequency * math.sqrt(1.0 - damping**2)
    e0 = -0.02 * reference
    de0 = (a - b * kp) * e0  # the error's first derivative at t = 0+
    c = (de0 + damping * frequency * e0) / omega_d
    exact = reference + np.exp(-damping * frequency * t) * (e0 * np.cos(omega_d * t) + c * np.sin(omega_d * t))
    np.testing.assert_allclose(speeds, exact, atol=2e-3 * abs(e0))


def test_output_saturates_without_wind_up():
    pi = MinSpeedControl(True, 70.0, 1.0e4, -1000.0, -100.0)
    integral = 0.0
    for _ in range(1000):  # 10 s far above the held speed: the integral rises to the limit, not beyond
        torque, integral = step_min_speed(integral, 80.0, 0.01, pi)
    assert torque == integral == 1.0e4
    torque, integral = step_min_speed(integral, 69.0, 0.01, pi)  # back below: it leaves the limit at once
    assert torque < 1.0e4


def test_torque_law_takes_the_pi_output_while_it_is_below_its_limit():
    law = torque_law_from_control(load_turbine("iea_3.4mw").control)
    limit = law.gain * law.region2_speed**2
    below = 0.5 * law.region2_speed  # far under the held speed: the ramp would give 0 there
    assert torque_demand(below, 0.0, law) == 0.0
    assert torque_demand(below, 0.0, law, 0.0, 0.3 * limit) == 0.3 * limit  # region 1.5: the PI's torque
    speed = 1.2 * law.region2_speed  # the PI saturated: k w^2, as without it
    assert torque_demand(speed, 0.0, law, 0.0, limit) == torque_demand(speed, 0.0, law)
    assert torque_demand(speed, 0.0, law) == pytest.approx(law.gain * speed**2, rel=1e-12)
    region3 = torque_demand(law.rated_speed * 1.01, 0.0, law)
    assert torque_demand(law.rated_speed * 1.01, 0.0, law, 0.0, 0.3 * limit) == region3  # region 3 comes first


@pytest.fixture(scope="module")
def turbine():
    turbine = load_turbine("iea_3.4mw")
    assert turbine.control.region15_control == "pi"
    return turbine


@pytest.mark.parametrize("wind_speed", [3.0, 4.0])
def test_time_loop_holds_the_minimum_speed_as_the_steady_solver(turbine, wind_speed):
    point = steady_point(turbine, wind_speed)
    assert point.region == "1.5"
    held = turbine.control.region2_generator_speed / turbine.drivetrain.gear_ratio  # 6.89969 rpm
    assert point.rotor_speed * 30.0 / math.pi == pytest.approx(held, rel=1e-9)
    assert held == pytest.approx(HELD_RPM, rel=5e-5)
    channels = simulate(turbine, SimulationCase(wind_speed=wind_speed, ti=0.0, duration=120.0)).channels
    settled = channels["time"] > 60.0
    rotor_rpm = channels["rotor_speed"][settled]  # the channels in the glossary's units: rpm, deg, kW
    assert np.mean(rotor_rpm) == pytest.approx(HELD_RPM, rel=2e-3)
    assert np.ptp(rotor_rpm) < 0.01 * HELD_RPM
    assert np.mean(channels["pitch"][settled]) == pytest.approx(math.degrees(point.pitch), abs=0.1)
    power = np.mean(channels["aero_power"][settled]) * 1e3
    assert power == pytest.approx(point.aero_power, rel=0.03)


def test_ramp_templates_do_not_select_it():
    for name in ("nrel_5mw", "windpact_1.5mw"):
        assert load_turbine(name).control.region15_control == "ramp"


def test_too_little_wind_to_hold_the_speed_idles_the_rotor_at_zero_torque():
    """NREL 5 MW with the PI at 3 m/s: 9 rpm needs more than the wind gives; the output stays at zero (no wind-up)
    and the rotor idles where its torque vanishes, in the steady solver and in the time loop."""
    turbine = load_turbine("nrel_5mw", [("control.region15_control", "pi")])
    held = turbine.control.region2_generator_speed / turbine.drivetrain.gear_ratio  # [rpm]
    point = steady_point(turbine, 3.0)
    assert point.region == "1.5"
    assert point.generator_torque == pytest.approx(0.0, abs=1e-6)
    assert 0.8 * held < point.rotor_speed * 30.0 / math.pi < 0.95 * held  # 8.04 of 8.98 rpm
    channels = simulate(turbine, SimulationCase(wind_speed=3.0, ti=0.0, duration=120.0)).channels
    settled = channels["time"] > 90.0
    assert np.max(np.abs(channels["gen_torque"][settled])) < 1e-6  # [kN m]
    assert np.mean(channels["rotor_speed"][settled]) == pytest.approx(point.rotor_speed * 30.0 / math.pi, rel=0.01)
