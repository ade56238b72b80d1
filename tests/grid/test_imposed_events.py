"""Imposed-frequency events (``event.kind = frequency_trace | frequency_ramp``) in the coupled time loop.

The references are the imposed signals themselves: the ``grid_frequency`` channel must be the trace
interpolated linearly (to rounding), whatever the plant does, and the inertial law
``T = 2 H_wt dω_s/dt`` must answer a ramp in proportion to its RoCoF.
"""

from pathlib import Path

import numpy as np
import pytest

from dlcrunner.config import SimulationCase
from dlcrunner.io.templates import load_turbine
from dlcrunner.simulation.run import simulate

TRACE = "time,frequency\n0,50\n1,49.8\n3,49.6\n6,49.7\n10,49.9\n"
EVENT_TIME = 10.0


def run(overrides, controller="baseline", duration=25.0):
    turbine = load_turbine("windpact_1.5mw", overrides)
    case = SimulationCase.from_dict(
        {"wind_speed": 7.5, "ti": 0.0, "duration": duration, "event_time": EVENT_TIME, "event_size": 0.01,
         "controller": controller}
    )  # fmt: skip
    result = simulate(turbine, case)
    return {**result.channels, "H_wt": result.derived["inertia_constant_H_wt"]}


@pytest.fixture(scope="module")
def trace_file(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("trace") / "trace.csv"
    path.write_text(TRACE)
    return path


@pytest.fixture(scope="module")
def trace_runs(trace_file):
    overrides = [("event.kind", "frequency_trace"), ("event.trace", str(trace_file))]
    return run(overrides, "baseline"), run(overrides, "inertial")


def test_grid_frequency_reproduces_the_trace(trace_runs):
    channels, _ = trace_runs
    time, frequency = channels["time"], channels["grid_frequency"]
    points = np.loadtxt(TRACE.splitlines()[1:], delimiter=",")
    expected = np.where(time >= EVENT_TIME, np.interp(time - EVENT_TIME, points[:, 0], points[:, 1]), 50.0)
    np.testing.assert_allclose(frequency, expected, rtol=0, atol=1e-9)
    assert frequency.min() == pytest.approx(49.6, abs=1e-9)


def test_the_plant_does_not_move_the_imposed_frequency(trace_runs):
    baseline, inertial = trace_runs
    assert np.max(np.abs(inertial["plant_power"] - baseline["plant_power"])) > 1.0  # MW: the support acts
    np.testing.assert_array_equal(inertial["grid_frequency"], baseline["grid_frequency"])


def test_inertial_support_answers_the_trace(trace_runs):
    baseline, inertial = trace_runs
    time = baseline["time"]
    increment = inertial["power_electric"] - baseline["power_electric"]  # kW
    falling = (time > EVENT_TIME + 0.5) & (time < EVENT_TIME + 3.0)  # df/dt < 0: power added
    rising = (time > EVENT_TIME + 3.5) & (time < EVENT_TIME + 6.0)  # df/dt > 0: power withdrawn
    assert increment[falling].mean() > 0.0
    assert increment[rising].mean() < 0.0


@pytest.mark.parametrize("rocof", [0.25, 0.5])
def test_frequency_ramp_falls_at_its_rocof_to_its_depth(rocof):
    channels = run([("event.kind", "frequency_ramp"), ("event.rocof", rocof), ("event.depth", 0.4)], duration=15.0)
    time, frequency = channels["time"], channels["grid_frequency"]
    expected = 50.0 - np.clip(rocof * (time - EVENT_TIME), 0.0, 0.4)
    np.testing.assert_allclose(frequency, expected, rtol=0, atol=1e-9)


def test_inertial_support_follows_the_ramp_rate():
    """During a long ramp the inertial law gives T = 2 H_wt (r/f0) T_base, and the added power is ∝ r.

    The filter ``1/(T_f s + 1)`` of the derivative of a ramp settles as ``1 − exp(−t/T_f)``: 3 s after
    the start (6 T_f at the template's 0.5 s) the support torque is within 0.3 % of the analytic value.
    """
    turbine = load_turbine("windpact_1.5mw")
    increments = []
    for rocof in (0.1, 0.2):
        overrides = [("event.kind", "frequency_ramp"), ("event.rocof", rocof), ("event.depth", 6 * rocof)]
        base, support = run(overrides, "baseline", 20.0), run(overrides, "inertial", 20.0)
        time = base["time"]
        window = (time >= EVENT_TIME + 3.0) & (time <= EVENT_TIME + 4.0)
        torque_base = turbine.generator.apparent_power / turbine.synchronous_generator_speed  # N m
        h_wt = support["H_wt"]  # s, the law's gain: Eq. 11 of this template
        expected = 2.0 * h_wt * rocof / 50.0 * torque_base / 1e3  # kN m at the HSS
        np.testing.assert_allclose(support["support_torque"][window], expected, rtol=3e-3)
        increments.append(float(np.mean(support["power_electric"][window] - base["power_electric"][window])))
    assert increments[0] > 5.0  # kW
    assert increments[1] / increments[0] == pytest.approx(2.0, rel=0.05)
