"""What limits the support torque: the law's rate limit only when asked, the generator torque, the converter power."""

import numpy as np

from dlcrunner.io.templates import load_turbine

EVENT_TIME = 5.0
CASE = {"wind_speed": 8.0, "ti": 0.0, "duration": 15.0, "event_time": EVENT_TIME, "event_size": 0.08}
SLOW_LAW = [("plant.n_turbines", 0), ("control.max_torque_rate", 100.0), ("solver.output_step", 0.01)]


def droop_expected(turbine, channels):
    base = turbine.generator.apparent_power / turbine.synchronous_generator_speed
    return -turbine.control.droop.k_dr * (channels["grid_frequency"] / turbine.grid.f0 - 1.0) * base * 1e-3


def test_support_after_the_law_is_not_rate_limited(runner):
    # default (study Fig. 7): a 100 N m/s law rate limit leaves the droop torque exact
    turbine = load_turbine("windpact_1.5mw", SLOW_LAW)
    c = runner(overrides=SLOW_LAW, controller="droop", **CASE).channels
    np.testing.assert_allclose(c["support_torque"], droop_expected(turbine, c), rtol=1e-9, atol=1e-9)


def test_rate_limited_support_follows_the_law_rate(runner):
    overrides = [*SLOW_LAW, ("control.support.rate_limited", True)]
    turbine = load_turbine("windpact_1.5mw", overrides)
    c = runner(overrides=overrides, controller="droop", **CASE).channels
    expected = droop_expected(turbine, c)
    assert c["support_torque"].max() < 0.5 * expected.max()  # the law's rate limit holds it back
    rate = np.diff(c["gen_torque"] * 1e3) / np.diff(c["time"])
    assert rate.max() <= 100.0 * 1.01  # N m/s


def test_converter_power_limit_caps_law_plus_support(runner):
    overrides = [("plant.n_turbines", 0), ("control.support.max_power", 0.3), ("control.droop.k_dr", 200.0)]
    turbine = load_turbine("windpact_1.5mw", overrides)
    c = runner(overrides=overrides, controller="droop", **CASE).channels
    limit = 0.3 * turbine.generator.apparent_power  # W
    mechanical = c["gen_torque"] * 1e3 * c["generator_speed"] * np.pi / 30.0
    after = c["time"] > EVENT_TIME + 0.5
    assert mechanical[after].max() <= limit * 1.01  # speed filter ripple aside
    assert mechanical[after].max() > limit * 0.97  # and the big droop gain reaches it
