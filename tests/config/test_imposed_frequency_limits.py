"""An imposed frequency (``event.depth`` of a ramp, a trace's points) beyond the grid model's ±10 % of
``grid.f0`` is refused when the template loads, naming the key (or the trace file and its point), the value
and the allowed range; on main it ran until the time loop failed the job (issue 23, D6).

The reference is the time loop itself: what the check accepts at its bound runs to the end, and what it
refuses just beyond the bound is what the loop fails.
"""

import pytest

from dlcrunner.config import SimulationCase
from dlcrunner.errors import InputError
from dlcrunner.io.templates import load_turbine
from dlcrunner.simulation.run import simulate

RAMP = [("event.kind", "frequency_ramp"), ("event.rocof", 20.0)]


def trace(tmp_path, *frequencies) -> str:
    path = tmp_path / "trace.csv"
    path.write_text("time,frequency\n" + "".join(f"{0.1 * i:g},{f!r}\n" for i, f in enumerate(frequencies)))
    return str(path)


def refused(overrides) -> InputError:
    with pytest.raises(InputError) as caught:
        load_turbine("windpact_1.5mw", overrides)
    return caught.value


@pytest.mark.parametrize("depth", [5.01, -5.01, 60.0])
def test_a_ramp_deeper_than_10_percent_names_event_depth_and_the_range(depth):
    error = refused([*RAMP, ("event.depth", depth)])
    assert error.key == "event.depth"
    assert f"{depth!r} Hz" in error.message and "45 to 55 Hz for grid.f0 = 50 Hz" in error.message


def test_the_range_follows_grid_f0():
    error = refused([*RAMP, ("grid.f0", 60.0), ("event.depth", 6.5)])
    assert "54 to 66 Hz for grid.f0 = 60 Hz" in error.message


def test_a_trace_point_beyond_10_percent_names_the_file_and_the_point(tmp_path):
    path = trace(tmp_path, 50.0, 49.0, 44.9, 49.0)
    error = refused([("event.kind", "frequency_trace"), ("event.trace", path)])
    assert error.key == "event.trace"
    assert f"{path}: point 3 (time 0.2 s after the event): 44.9 Hz" in error.message


def run(overrides, duration=1.0):
    turbine = load_turbine("windpact_1.5mw", overrides)
    case = SimulationCase.from_dict({"wind_speed": 8.0, "ti": 0.0, "duration": duration, "event_time": 0.5,
                                     "event_size": 0.01, "controller": "baseline"})  # fmt: skip
    return simulate(turbine, case)


def test_what_the_check_accepts_at_its_bound_the_time_loop_runs(tmp_path):
    result = run([*RAMP, ("event.depth", 4.999)])
    assert result.channels["grid_frequency"].min() == pytest.approx(45.001, abs=1e-9)
    path = trace(tmp_path, 50.0, 45.0, 50.0)  # 45/50 - 1 rounds inside the bound
    assert run([("event.kind", "frequency_trace"), ("event.trace", path)]).channels["grid_frequency"].min() == 45.0


@pytest.mark.parametrize(("depth", "unstable"), [(4.999, False), (5.01, True), (-5.01, True)])
def test_what_the_check_refuses_the_time_loops_grid_check_fails(depth, unstable):
    """The ramp's held end as ``grid_model`` imposes it, through the time loop's own ``grid_status``.

    (A turbine with such an event cannot be built any more, so the deviation is made here as
    ``grid_model`` makes it: ``imposed_frequency(...) / f0 - 1``.)
    """
    import dataclasses

    import numpy as np

    from dlcrunner import status
    from dlcrunner.grid.events import imposed_frequency
    from dlcrunner.grid.power_system import grid_status

    event = dataclasses.replace(load_turbine("windpact_1.5mw", RAMP).event, depth=depth)
    deviation = imposed_frequency(event, np.array([0.0, 10.0]), 0.0, 50.0) / 50.0 - 1.0
    assert grid_status(deviation[-1:]) == (status.GRID_UNSTABLE if unstable else status.OK)
    accepted = not unstable
    try:
        load_turbine("windpact_1.5mw", [*RAMP, ("event.depth", depth)])
    except InputError:
        accepted = False
    assert accepted == (not unstable)
