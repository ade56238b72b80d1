"""Multirate coupling error: the default steps against a reference with both sides at the fine step.

The mechanical side steps at ``solver.time_step`` (0.01 s), the DFIG at ``time_step /
electrical_substeps`` (1 ms), exchanging speed and torque once per mechanical step. The reference
runs both at 1 ms (one electrical step per mechanical step). The study's case, inertial response,
2dof, on the quasi-steady table rotor (``rotor.model = table``), so that the error measured is the
generator coupling's and the drivetrain's, not the per-blade rotor's own step error. docs/model.md,
"Multirate coupling" quotes the figures.
"""

import numpy as np
import pytest

from dlcrunner.config import SimulationCase
from dlcrunner.io.templates import load_turbine
from dlcrunner.simulation.run import simulate

pytestmark = pytest.mark.slow

CASE = SimulationCase.from_dict(
    dict(
        wind_speed=7.5,
        ti=0.1,
        seed=1,
        duration=120.0,
        event_time=60.0,
        event_size=0.08,
        controller="inertial",
        gearbox="2dof",
    )
)


def run(time_step, substeps, model="dfig"):
    overrides = [
        ("rotor.model", "table"),
        ("generator.model", model),
        ("solver.time_step", time_step),
        ("solver.electrical_substeps", substeps),
        ("solver.output_step", 0.01),
    ]
    c = simulate(load_turbine("windpact_1.5mw", overrides), CASE).channels
    window = (c["time"] >= 50.0) & (c["time"] <= 100.0)
    return {name: series[window] for name, series in c.items()}


@pytest.fixture(scope="module")
def reference():
    return run(0.001, 1)


def errors(result, reference):
    """Nadir error [Hz], LSS-torque peak and generator-torque rms errors [-] against the reference."""
    torque = reference["gen_torque"]
    return (
        result["grid_frequency"].min() - reference["grid_frequency"].min(),
        result["lss_torque"].max() / reference["lss_torque"].max() - 1.0,
        np.sqrt(np.mean((result["gen_torque"] - torque) ** 2)) / np.mean(torque),
    )


def test_default_steps_are_close_to_the_fine_step_reference(reference):
    nadir, lss, torque = errors(run(0.01, 10), reference)
    assert abs(nadir) < 0.5e-3  # [Hz]: 0.25 mHz, against a 27 mHz support effect
    # 0.053 % (0.024 % before the Mann box carried its spectrum up to 1.7 Hz: the peak is a gust's now);
    # halving the mechanical step gives 0.024 %, so it is the step's first-order error, not a bias
    assert abs(lss) < 1e-3
    assert torque < 5e-4  # 0.017 %


def test_coupling_error_is_first_order_in_the_mechanical_step(reference):
    """At a fixed 1 ms electrical step, halving the mechanical step halves the error (non-iterative exchange)."""
    coarse = errors(run(0.01, 10), reference)
    half = errors(run(0.005, 5), reference)
    assert abs(coarse[0]) / abs(half[0]) == pytest.approx(2.0, rel=0.35)
    assert coarse[2] / half[2] == pytest.approx(2.0, rel=0.35)


def test_the_dfig_adds_little_to_the_mechanical_step_error(reference):
    """The torque lag at the same steps has nearly the same error: the mechanics' step dominates it."""
    lag = errors(run(0.01, 10, "torque_lag"), run(0.001, 1, "torque_lag"))
    dfig = errors(run(0.01, 10), reference)
    assert abs(dfig[0] - lag[0]) < 0.2 * abs(lag[0])
    assert abs(dfig[2] - lag[2]) < 0.2 * lag[2]
