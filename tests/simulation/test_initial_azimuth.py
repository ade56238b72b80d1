"""``rotor.initial_azimuth``: the run starts at t = 0 with blade 1 there, after the settling too.

Before, the per-blade rotor's 30 s settling ended wherever the rotor had turned to (200° for the
NREL 5 MW at 8 m/s), so its 1P content was out of phase with another code's run started at the
same azimuth (OpenFAST's ElastoDyn ``Azimuth``, HAWC2's initial rotor position).
"""

import numpy as np
import pytest

from dlcrunner.config import SimulationCase
from dlcrunner.io.templates import load_turbine
from dlcrunner.simulation.run import simulate


def azimuth(template, overrides):
    turbine = load_turbine(template, overrides)
    c = simulate(turbine, SimulationCase(wind_speed=8.0, ti=0.0, duration=2.0)).channels
    return c["azimuth"], c["rotor_speed"], c["time"]


@pytest.mark.parametrize("model", ["bem", "table"])
@pytest.mark.parametrize("start", [0.0, 37.5, 240.0])
def test_blade_1_is_at_the_initial_azimuth_at_t_0(model, start):
    series, speed, time = azimuth("nrel_5mw", [("rotor.model", model), ("rotor.initial_azimuth", start)])
    offset = (series[0] - start + 180.0) % 360.0 - 180.0  # [deg]
    assert abs(offset) < 1e-9
    # and turns on from there at the rotor speed (no jump after t = 0) [deg, rpm × 6 = deg/s]
    advance = np.unwrap(np.radians(series[:5]))
    np.testing.assert_allclose(np.degrees(np.diff(advance)), 6.0 * speed[:4] * np.diff(time[:5]), rtol=1e-3)


def test_default_is_blade_1_up():
    series, _, _ = azimuth("nrel_5mw", [])
    assert series[0] == pytest.approx(0.0, abs=1e-9)
