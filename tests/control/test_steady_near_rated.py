"""Steady wind around rated: the torque law and the pitch controller hand over without a limit cycle.

Before the pitch gains were designed on the frozen-wake sensitivity (Jonkman et al. 2009,
NREL/TP-500-38060, §7.4), the equilibrium sensitivity of the steady tables (−2.6 MW/rad at 0° for
the 5 MW against −22 MW/rad frozen) scheduled gains several times too high near rated, and the
5 MW cycled 0–1.95° at 0.17 Hz in a steady 11.4 m/s. The full sweep (0.5 m/s below to 2 m/s above
rated in 0.1 m/s steps, both templates, with and without shear) is in
``docs/control-and-aero-switches.md``; these tests run a coarser one.
"""

import numpy as np
import pytest

from dlcrunner.config import SimulationCase
from dlcrunner.io.templates import load_turbine
from dlcrunner.simulation.run import simulate

DURATION = 60.0  # [s] after the 30 s settling
WINDOW = 30.0  # [s] the last part, where the statistics are taken
OFFSETS = (-0.5, -0.2, 0.0, 0.1, 0.3, 1.0, 2.0)  # [m/s] from the template's rated wind speed


def sweep(template: str, shear: float, channel: str = "pitch", overrides=()):
    turbine = load_turbine(template, [("wind.shear_exponent", shear), *overrides])
    rated = turbine.control.rated_wind_speed_hint
    for offset in OFFSETS:
        c = simulate(turbine, SimulationCase(wind_speed=rated + offset, ti=0.0, duration=DURATION)).channels
        settled = c["time"] > DURATION - WINDOW
        yield rated + offset, c[channel][settled]


@pytest.mark.slow
@pytest.mark.parametrize("template", ["nrel_5mw", "windpact_1.5mw"])
@pytest.mark.parametrize("sheared", [False, True], ids=["no_shear", "shear"])
def test_pitch_is_steady_in_steady_wind_around_rated(template, sheared):
    shear = load_turbine(template).wind.shear_exponent if sheared else 0.0
    spread = {v: float(np.std(pitch)) for v, pitch in sweep(template, shear)}
    worst = max(spread, key=spread.get)
    assert spread[worst] < 0.05, f"pitch std {spread[worst]:.3f} deg at {worst:.1f} m/s"


@pytest.mark.parametrize("template", ["nrel_5mw", "windpact_1.5mw"])
def test_tower_base_is_steady_without_shear_and_tower_shadow(template):
    # the criterion is < 1 % of the mean without shear; the tower shadow's ringing of the 2nd
    # fore-aft mode (2–5 % today, docs/control-and-aero-switches.md) waits for the tower top's
    # rotation in the rotor (issue 19, part A), so the shadow is off here (seen: below 0.03 %)
    overrides = [("aero.tower_shadow", False)]
    spread = {v: float(np.std(m) / np.mean(m)) for v, m in sweep(template, 0.0, "tower_base_fa_moment", overrides)}
    worst = max(spread, key=spread.get)
    assert spread[worst] < 0.01, f"tower-base fore-aft std {spread[worst]:.2%} of the mean at {worst:.1f} m/s"
