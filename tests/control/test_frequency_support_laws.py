"""Each frequency-support law against its equation, on the closed-form grid frequency.

With the plant disconnected (``plant.n_turbines = 0``) the grid frequency is the closed-form step
response of the power-system model, whatever the turbine does; the torque-rate limit is lifted so
the support torque is the law itself. Steady wind (ti = 0) keeps the turbine deterministic.
"""

import math

import numpy as np
import pytest
from scipy import signal

from dlcrunner.control.frequency_support import inertia_constant
from dlcrunner.grid.frequency import grid_step_response
from dlcrunner.io.templates import load_turbine

EVENT_TIME = 5.0
EVENT_SIZE = 0.08
FREE = [("plant.n_turbines", 0), ("control.max_torque_rate", 1e9), ("solver.output_step", 0.01)]


def torque_base(turbine):
    """T_base = S_base / ω_sm [N m] of the generator."""
    return turbine.generator.apparent_power / turbine.synchronous_generator_speed


def run_law(runner, controller, overrides=(), wind_speed=8.0, duration=25.0):
    return runner(
        overrides=[*FREE, *overrides],
        wind_speed=wind_speed,
        ti=0.0,
        duration=duration,
        event_time=EVENT_TIME,
        event_size=EVENT_SIZE,
        controller=controller,
        gearbox="2dof",
    ).channels


def test_droop_torque_is_k_dr_times_frequency_deviation(runner):
    turbine = load_turbine("windpact_1.5mw")
    c = run_law(runner, "droop")
    deviation = c["grid_frequency"] / turbine.grid.f0 - 1.0
    expected = -turbine.control.droop.k_dr * deviation * torque_base(turbine) * 1e-3  # kNm
    np.testing.assert_allclose(c["support_torque"], expected, rtol=1e-9, atol=1e-9)
    assert c["support_torque"].max() > 0.5  # kNm: the law really acted


def expected_inertial_torque(turbine, time, transfer_function):
    """−2 H_wt × (filter applied to the closed-form dω_s/dt) × T_base [kNm], by scipy.signal.lsim."""
    response = grid_step_response(turbine.grid, EVENT_SIZE)
    fine = np.arange(0.0, time[-1] - EVENT_TIME + 1e-9, 1e-3)
    _, filtered, _ = signal.lsim(transfer_function, response.rate(fine), fine)
    at_samples = np.interp(time - EVENT_TIME, fine, filtered, left=0.0)
    return -2.0 * inertia_constant(turbine) * at_samples * torque_base(turbine) * 1e-3


def test_inertial_torque_is_2H_times_the_filtered_rate_of_change_of_frequency(runner):
    turbine = load_turbine("windpact_1.5mw")  # default filter T_f = 0.5 s
    c = run_law(runner, "inertial")
    filter_ = ([1.0], [turbine.control.inertial.T_filter, 1.0])
    expected = expected_inertial_torque(turbine, c["time"], filter_)
    after = c["time"] >= EVENT_TIME
    assert np.max(np.abs(c["support_torque"][after] - expected[after])) < 0.01 * np.abs(expected).max()


def test_inertial_torque_with_a_fast_filter_is_2H_times_the_rate(runner):
    turbine = load_turbine("windpact_1.5mw", [("control.inertial.T_filter", 0.01)])
    c = run_law(runner, "inertial", [("control.inertial.T_filter", 0.01)])
    response = grid_step_response(turbine.grid, EVENT_SIZE)
    window = (c["time"] > EVENT_TIME + 0.2) & (c["time"] < EVENT_TIME + 5.0)
    rate = response.rate(c["time"][window] - EVENT_TIME)  # closed-form dω/dt [pu/s]
    expected = -2.0 * inertia_constant(turbine) * rate * torque_base(turbine) * 1e-3
    assert np.max(np.abs(c["support_torque"][window] - expected)) < 0.03 * np.abs(expected).max()


def test_compensation_element_applies_its_transfer_function(runner):
    turbine = load_turbine("windpact_1.5mw")  # defaults: k = ω_n² = 4, ξ = 0.7
    comp = turbine.control.inertial_comp
    c = run_law(runner, "inertial_comp")
    element = ([comp.gain], [1.0, 2.0 * comp.damping * comp.natural_frequency, comp.natural_frequency**2])
    expected = expected_inertial_torque(turbine, c["time"], element)
    after = c["time"] >= EVENT_TIME
    assert np.max(np.abs(c["support_torque"][after] - expected[after])) < 0.01 * np.abs(expected).max()


def test_default_inertia_constant_is_eq_11(runner):
    turbine = load_turbine("windpact_1.5mw")
    jwt = turbine.rotor.inertia / turbine.drivetrain.gear_ratio**2 + turbine.drivetrain.generator_inertia
    synchronous = 2.0 * math.pi * 50.0 / 2  # two pole pairs at 50 Hz [rad/s]
    assert inertia_constant(turbine) == pytest.approx(jwt * synchronous**2 / (2.0 * 1.5e6), rel=1e-12)


def test_power_setpoint_holds_its_upper_limit_and_rate_limit(runner):
    turbine = load_turbine("windpact_1.5mw")
    p = turbine.control.power_setpoint
    c = run_law(runner, "power_setpoint", [("control.power_setpoint.K_pf", 200.0)])
    support_power = c["support_torque"] * 1e3 * c["generator_speed"] * math.pi / 30.0 / turbine.generator.apparent_power
    after = c["time"] > EVENT_TIME
    # the law divides P_ir by the filtered generator speed; times the actual speed it differs by
    # the speed ripple (below 1e-3 here)
    assert support_power[after].max() <= p.P_max * (1.0 + 1e-3)
    assert support_power[after].max() > 0.99 * p.P_max  # saturated: K_pf x deviation far above P_max
    rate = np.diff(support_power) / np.diff(c["time"])
    assert rate.max() <= p.rate_max * 1.05  # per-step rate limit (speed-filter ripple aside)
    assert rate.min() >= p.rate_min * 1.05 - 0.05


def test_deloaded_turbine_holds_its_margin_above_rated(runner):
    turbine = load_turbine("windpact_1.5mw")
    c = run_law(runner, "deloaded", wind_speed=16.0, duration=10.0)
    before = c["time"] < EVENT_TIME
    rated_electrical = turbine.generator.efficiency * turbine.rated_mechanical_power
    margin = turbine.control.deloaded.margin
    assert c["power_electric"][before].mean() * 1e3 == pytest.approx((1.0 - margin) * rated_electrical, rel=1e-3)


def test_deloaded_release_never_exceeds_the_reserve(runner):
    turbine = load_turbine("windpact_1.5mw")
    c = run_law(runner, "deloaded", [("control.deloaded.k_dr", 500.0)], wind_speed=16.0)
    margin = turbine.control.deloaded.margin
    law_torque = turbine.control.rated_generator_torque  # constant-torque region 3 (WindPACT)
    after = c["time"] > EVENT_TIME
    # support = (1 − m) T_law + release − T_law, release ∈ [0, m T_law]  →  support ∈ [−m T_law, 0]
    assert c["support_torque"][after].max() <= 1e-9
    assert c["support_torque"][after].min() >= -margin * law_torque * 1e-3 - 1e-9
    assert c["support_torque"][after].max() > -1e-6  # the big droop gain releases the full reserve
