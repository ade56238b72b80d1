"""The DFIG delivers what the template's efficiency says: nameplate power at rated, the torque lag's power below.

Reference: the templates' generator efficiency (NREL 5 MW: GenEff 94.4 %, Jonkman et al. 2009,
NREL/TP-500-38060, Table 1-1 and §7: 5 MW electrical from VS_RtPwr = 5.297 MW mechanical).
Before the DFIG lumped its losses besides copper, it delivered 5 195 kW at 15 m/s (3.9 % high).
"""

import pytest

from dlcrunner.config import SimulationCase
from dlcrunner.io.templates import load_turbine
from dlcrunner.simulation.run import simulate

DURATION = 20.0  # [s] after the 30 s settling, steady wind
WINDOW = 10.0  # [s] the last part, averaged


def mean_power(template: str, model: str, wind_speed: float) -> float:
    """Mean electrical power [kW] of a steady, unsheared run."""
    turbine = load_turbine(template, [("generator.model", model), ("wind.shear_exponent", 0.0)])
    c = simulate(turbine, SimulationCase(wind_speed=wind_speed, ti=0.0, duration=DURATION)).channels
    return float(c["power_electric"][c["time"] > DURATION - WINDOW].mean())


@pytest.mark.parametrize("template", ["nrel_5mw", "windpact_1.5mw"])
def test_dfig_delivers_the_nameplate_power_above_rated(template):
    rated = load_turbine(template).generator.rated_power / 1e3
    assert mean_power(template, "dfig", 15.0) == pytest.approx(rated, rel=0.005)


@pytest.mark.parametrize("template", ["nrel_5mw", "windpact_1.5mw"])
@pytest.mark.parametrize("wind_speed", [6.0, 9.0, 15.0])
def test_dfig_and_torque_lag_deliver_the_same_steady_power(template, wind_speed):
    lag = mean_power(template, "torque_lag", wind_speed)
    assert mean_power(template, "dfig", wind_speed) == pytest.approx(lag, rel=0.01)
