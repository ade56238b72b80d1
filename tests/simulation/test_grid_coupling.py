"""With the plant disconnected, the kernel's frequency equals the closed-form solution, for every grid preset."""

import pytest

from dlcrunner.grid import nadir, quasi_steady_deviation
from dlcrunner.grid.frequency import grid_step_response
from dlcrunner.grid.presets import GRID_PRESETS
from dlcrunner.io.templates import load_turbine
from dlcrunner.post.kpi import frequency_response

EVENT_TIME = 20.0
EVENT_SIZE = 0.08
F0 = 50.0


def grid_and_response(runner, preset, extra=()):
    overrides = [("plant.n_turbines", 0), ("solver.output_step", 0.01), ("grid.preset", preset), *extra]
    result = runner(
        overrides=overrides,
        wind_speed=7.5,
        ti=0.1,
        seed=3,
        duration=140.0,
        event_time=EVENT_TIME,
        event_size=EVENT_SIZE,
        controller="inertial",
        gearbox="2dof",
    )
    c = result.channels
    simulated = frequency_response(c["time"], c["grid_frequency"], EVENT_TIME, F0, settle_window=5.0)
    return load_turbine("windpact_1.5mw", overrides).grid, simulated


@pytest.mark.parametrize("preset", list(GRID_PRESETS))
def test_nadir_value_and_time_match_closed_form(runner, preset):
    grid, simulated = grid_and_response(runner, preset)
    reference_time, reference_deviation = nadir(grid_step_response(grid, EVENT_SIZE))
    assert simulated.nadir - F0 == pytest.approx(F0 * reference_deviation, rel=0.01)
    assert simulated.nadir_time == pytest.approx(reference_time, rel=0.01)


@pytest.mark.parametrize("preset", ["anderson_mirheydar", "fast_first_order"])
def test_steady_state_deviation_of_a_droop_governor_matches_closed_form(runner, preset):
    grid, simulated = grid_and_response(runner, preset, [("grid.Ki", 0.0)])
    expected = F0 * quasi_steady_deviation(grid.Kp, 0.0, grid.D, EVENT_SIZE, grid.K_m)
    assert simulated.final_deviation == pytest.approx(expected, rel=0.01)
    reference_time, reference_deviation = nadir(grid_step_response(grid, EVENT_SIZE))
    assert simulated.nadir - F0 == pytest.approx(F0 * reference_deviation, rel=0.01)
    assert simulated.nadir_time == pytest.approx(reference_time, rel=0.01)


@pytest.mark.parametrize("preset", ["anderson_mirheydar", "fast_first_order"])
def test_initial_rocof_is_event_over_inertia(runner, preset):
    grid, simulated = grid_and_response(runner, preset)
    assert simulated.max_rocof == pytest.approx(-EVENT_SIZE * F0 / grid.M, rel=0.01)


def test_default_grid_reaches_its_nadir_after_2_to_10_s(runner):
    # the bundled templates' grid, plant disconnected: a realistic, not an instant, nadir
    turbine = load_turbine("windpact_1.5mw")
    assert turbine.grid.preset == "anderson_mirheydar"
    result = runner(
        overrides=[("plant.n_turbines", 0)],
        wind_speed=7.5,
        ti=0.0,
        duration=60.0,
        event_time=EVENT_TIME,
        event_size=EVENT_SIZE,
    )
    c = result.channels
    simulated = frequency_response(c["time"], c["grid_frequency"], EVENT_TIME, F0)
    assert 2.0 <= simulated.nadir_time <= 10.0
    reference_time, _ = nadir(grid_step_response(turbine.grid, EVENT_SIZE))
    assert simulated.nadir_time == pytest.approx(reference_time, rel=0.01)


def test_the_coupled_grid_is_per_unit_the_relative_nadir_is_the_same_at_50_and_60_hz(runner):
    # issue 23 (grid.f0): without support, f0 enters nothing but the frequency base; the support laws' f0
    # dependence is the generator's synchronous speed 2π f0/p (docs/input-limits.md)
    case = {"wind_speed": 8.0, "ti": 0.0, "duration": 15.0, "event_time": 2.0, "event_size": 0.05}
    nadirs = []
    for f0 in (50.0, 60.0):
        result = runner(overrides=[("grid.f0", f0), ("rotor.model", "table")], controller="baseline", **case)
        nadirs.append(result.channels["grid_frequency"].min() / f0 - 1.0)
    assert nadirs[0] == pytest.approx(nadirs[1], rel=1e-12) and nadirs[0] < -0.005
