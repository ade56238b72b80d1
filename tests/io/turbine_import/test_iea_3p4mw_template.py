"""The bundled iea_3.4mw template (imported from the IEA-3.4-130-RWT OpenFAST deck) against its published
steady performance: performance/performance_ccblade.dat of IEAWindTask37/IEA-3.4-130-RWT (tests/data/PROVENANCE.md).

Held within 3 % from the start of region 2 (the table's rotor leaves its 6.9 rpm minimum at 5.77 m/s)
to 20 m/s: rotor speed, electrical power, thrust (the rated knee at 9.81 m/s, where the table pitch
drops to 0 deg: 3.5 % and 5 %), and pitch (within 0.3 deg above rated, 3 % from 11.9 m/s; the 1 deg
fine pitch of region 2 within 0.05 deg). Region 1.5 (3 to 5.4 m/s) is not held: the table pitches the blades up
to 3.9 deg at the minimum speed, and dlcrunner's torque law has no minimum-pitch schedule below rated
(docs/turbine-import.md gives the differences).
"""

import math
from pathlib import Path

import numpy as np
import pytest

from dlcrunner.control.operating_curve import steady_point
from dlcrunner.io.templates import load_turbine

TABLE = Path(__file__).parents[2] / "data" / "iea_3.4mw" / "performance_ccblade.dat"


@pytest.fixture(scope="module")
def comparison():
    table = np.loadtxt(TABLE)
    rows = table[(table[:, 0] >= 5.7) & (table[:, 0] <= 20.2)]
    turbine = load_turbine("iea_3.4mw")
    points = [steady_point(turbine, float(v)) for v in rows[:, 0]]
    ours = np.array(
        [[p.rotor_speed * 30 / math.pi, math.degrees(p.pitch), p.aero_power * turbine.generator.efficiency, p.thrust]
         for p in points]
    )  # fmt: skip
    return rows, ours


def test_rotor_speed_power_and_thrust_within_three_percent(comparison):
    rows, ours = comparison
    assert len(rows) == 38  # 5.77 to 20.13 m/s
    np.testing.assert_allclose(ours[:, 0], rows[:, 1], rtol=0.03)  # rotor speed [rpm]
    knee = np.isclose(rows[:, 0], 9.8127, atol=1e-3)  # the table's rated knee: 3.37 MW at 0 deg pitch
    np.testing.assert_allclose(ours[~knee, 2], rows[~knee, 3], rtol=0.03)  # electrical power [W]
    np.testing.assert_allclose(ours[~knee, 3], rows[~knee, 5], rtol=0.03)  # thrust [N]
    # the knee: the table drops to 0 deg pitch there (our fine pitch stays 1 deg): +3.2 % power, -4.7 % thrust
    np.testing.assert_allclose(ours[knee, 2], rows[knee, 3], rtol=0.035)
    np.testing.assert_allclose(ours[knee, 3], rows[knee, 5], rtol=0.05)


def test_pitch_within_three_percent(comparison):
    rows, ours = comparison
    pitched = rows[:, 2] > 3.0
    assert pitched.sum() == 16  # 11.4 to 20.1 m/s
    np.testing.assert_allclose(ours[pitched, 1], rows[pitched, 2], atol=0.3)  # +0.20 to +0.27 deg
    above_12 = pitched & (rows[:, 0] >= 11.8)  # 5.1 % at 10.4 m/s (5.6 vs 5.3 deg), within 3 % from 11.9 m/s
    np.testing.assert_allclose(ours[above_12, 1], rows[above_12, 2], rtol=0.03)
    fine = (rows[:, 2] > 0.5) & ~pitched  # the 1 deg fine pitch of region 2
    np.testing.assert_allclose(ours[fine, 1], rows[fine, 2], atol=0.05)


def test_rated_power_and_rotor_speed():
    """Region 3: 3.37 MW electrical at the pitch set point PC_RefSpd 118.17541 rad/s / 97."""
    turbine = load_turbine("iea_3.4mw")
    p = steady_point(turbine, 15.0)
    assert p.aero_power * turbine.generator.efficiency == pytest.approx(3.37e6, rel=1e-4)
    assert p.rotor_speed == pytest.approx(118.17541 / 97.0, rel=1e-5)
