"""The study's case end to end with the DFIG: close to the torque lag, the differences explained.

7.5 m/s, 10 % turbulence, an 8 % generation loss at 60 s, baseline against inertial response, each
drivetrain model, on identical wind (``dlc_tables/study.csv``, one seed). With the default
converter (current loops at the torque lag's 1/τ_c) the two generator models give the same loads;
the DFIG's copper and other losses add up to the lag's efficiency η (``generator.room.other_losses``),
so its marginal efficiency is η too and the frequency support is the same; where the rotor
current limit binds the DFIG clips the support torque, which the lag cannot.
"""

import math

import numpy as np
import pytest

from dlcrunner.config import SimulationCase
from dlcrunner.generator import electrical_power, generator_initial_state, generator_model
from dlcrunner.io.templates import load_turbine
from dlcrunner.simulation.run import simulate

pytestmark = pytest.mark.slow

CASE = dict(wind_speed=7.5, ti=0.1, seed=1, duration=120.0, event_time=60.0, event_size=0.08)


def event_window(model, controller, gearbox, overrides=()):
    turbine = load_turbine("windpact_1.5mw", [("generator.model", model), *overrides])
    result = simulate(turbine, SimulationCase.from_dict({**CASE, "controller": controller, "gearbox": gearbox}))
    c = result.channels
    window = (c["time"] >= 50.0) & (c["time"] <= 100.0)
    return {name: series[window] for name, series in c.items()}, result


def nadir_lift(model, gearbox, overrides=()):
    baseline, _ = event_window(model, "baseline", gearbox, overrides)
    inertial, result = event_window(model, "inertial", gearbox, overrides)
    return inertial["grid_frequency"].min() - baseline["grid_frequency"].min(), baseline, inertial, result


def marginal_efficiency(turbine, torque, speed):
    """dP_e/d(T ω) of the DFIG at its steady operating point [-] (the lag's is its constant η)."""
    g = generator_model(turbine, SimulationCase(wind_speed=7.5), turbine.solver.time_step)
    powers = [electrical_power(generator_initial_state(g, t, speed), speed, g) for t in (0.99 * torque, 1.01 * torque)]
    return (powers[1] - powers[0]) / (0.02 * torque * speed)


@pytest.mark.parametrize("gearbox", ["rigid", "2dof", "4dof"])
def test_dfig_matches_the_torque_lag_and_the_support_scales_with_marginal_efficiency(gearbox):
    lift_lag, base_lag, inertial_lag, result = nadir_lift("torque_lag", gearbox)
    lift_dfig, base_dfig, inertial_dfig, _ = nadir_lift("dfig", gearbox)
    assert lift_lag > 0.02  # the support lifts the nadir by some 27 mHz
    for name in ("lss_torque", "tower_top_side_moment", "gen_torque"):
        for lag, dfig in ((base_lag, base_dfig), (inertial_lag, inertial_dfig)):
            assert dfig[name].max() == pytest.approx(lag[name].max(), rel=0.005), name
    turbine = load_turbine("windpact_1.5mw", [("generator.model", "dfig")])
    point = result.derived["initial_operating_point"]
    speed = point["rotor_speed_rpm"] * math.pi / 30 * turbine.drivetrain.gear_ratio
    torque = inertial_dfig["gen_torque"][0] * 1e3
    ratio = marginal_efficiency(turbine, torque, speed) / turbine.generator.efficiency
    # copper and other losses together are the lag's (1 − η) (before: 1.01–1.05, copper alone)
    assert ratio == pytest.approx(1.0, abs=1e-3)
    assert lift_dfig / lift_lag == pytest.approx(ratio, abs=0.01)


def support_increment(inertial, baseline, name):
    """The largest rise of a channel over the baseline on the same wind after the event [channel unit]."""
    after = inertial["time"] >= CASE["event_time"]
    return float((inertial[name] - baseline[name])[after].max())


def test_rotor_current_limit_clips_the_support_torque():
    """A converter rated for 0.45 pu of rotor current: the torque current clips, the support shrinks.

    The support is measured as the rise over the baseline run on the same wind (the window's maximum
    alone is the turbulence's as much as the support's: a new box moved it by 13 %)."""
    lift, baseline, inertial, _ = nadir_lift("dfig", "2dof")
    limit_key = [("generator.rotor_current_limit", 0.45)]
    limited_lift, limited_baseline, limited, _ = nadir_lift("dfig", "2dof", limit_key)
    turbine = load_turbine("windpact_1.5mw")
    limit = 0.45 * math.sqrt(2) * turbine.generator.apparent_power / (math.sqrt(3) * turbine.generator.rated_voltage)
    current = np.hypot(limited["rotor_current_d"], limited["rotor_current_q"])
    assert current.max() <= limit * (1 + 1e-3)
    assert limited["rotor_current_q"].max() == pytest.approx(limit, rel=1e-3)  # it binds, on the torque axis
    for name, shrink in (("gen_torque", 0.8), ("lss_torque", 0.9)):  # 0.51 and 0.70 measured
        clipped, free = support_increment(limited, limited_baseline, name), support_increment(inertial, baseline, name)
        assert 0.0 < clipped < shrink * free, name
    assert limited_lift < 0.995 * lift  # 0.988: the clip lasts about 2 s of the response
