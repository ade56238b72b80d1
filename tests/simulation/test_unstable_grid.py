"""An unstable or overloaded power system fails the run with the reason, never passes as a result."""

import numpy as np
import pytest

from dlcrunner.errors import InputError, SimulationError
from dlcrunner.grid.frequency import frequency_model_matrices
from dlcrunner.io.templates import load_turbine

# a PI governor far too aggressive for the reheat lag: an eigenvalue in the right half-plane
UNSTABLE = [("grid.preset", "anderson_mirheydar"), ("grid.Ki", 100.0)]


def test_the_unstable_grid_really_is_unstable():
    grid = load_turbine("windpact_1.5mw", UNSTABLE).grid
    a, _ = frequency_model_matrices(
        grid.M, grid.D, grid.Kp, grid.Ki, grid.tau_t, prime_mover=grid.prime_mover, F_H=grid.F_H, T_R=grid.T_R,
        K_m=grid.K_m,
    )  # fmt: skip
    assert np.max(np.linalg.eigvals(a).real) > 0.1


def test_an_unstable_grid_fails_with_the_reason(runner):
    with pytest.raises(SimulationError, match=r"diverged at t = .* grid frequency left ±10 % of nominal"):
        runner(overrides=UNSTABLE, wind_speed=8.0, ti=0.0, duration=120.0, event_time=10.0, event_size=0.05)


def test_a_plant_larger_than_the_system_is_bad_input():
    with pytest.raises(InputError, match=r"plant\.n_turbines.*more than 100% of the system base grid\.S_base"):
        load_turbine("windpact_1.5mw", [("grid.S_base", 1e-6)])
