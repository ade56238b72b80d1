"""The bundled iea_3.4mw template (imported from the IEA-3.4-130-RWT OpenFAST deck) against its published
steady performance: performance/performance_ccblade.dat of IEAWindTask37/IEA-3.4-130-RWT (tests/data/PROVENANCE.md).

Held from cut-in (3 m/s) to 20 m/s: rotor speed within 3 % (region 1.5 at the 6.9 rpm minimum within
2 %), thrust within 3 % (the rated knee at 9.81 m/s, where the table pitch drops to 0 deg: 5 %), pitch
(region 1.5: the minimum-pitch schedule within 0.25 deg; the 1 deg fine pitch of region 2 within 0.05
deg; above rated within 0.3 deg, 3 % from 11.9 m/s), electrical power within 3 % from 4.97 m/s (the
knee 3.5 %). Below 4.97 m/s the power is 3.3 to 15 % high: dlcrunner's BEM power coefficient of this
rotor is 0.011 to 0.023 above the table's at the table's own tip-speed ratio and pitch (the +2.3 % of
region 2, large against the small C_P at 3 m/s); a test holds that cause. Before the schedule, region
1.5 was off by -14 % in power and +46 % in thrust.
"""

import math
from pathlib import Path

import numpy as np
import pytest

from dlcrunner.aero.blade_rotor import turbine_blade_aerodynamics
from dlcrunner.aero.coefficients import rotor_coefficients
from dlcrunner.control.operating_curve import steady_point
from dlcrunner.io.templates import load_turbine

TABLE = Path(__file__).parents[2] / "data" / "iea_3.4mw" / "performance_ccblade.dat"


@pytest.fixture(scope="module")
def comparison():
    table = np.loadtxt(TABLE)
    rows = table[table[:, 0] <= 20.2]
    turbine = load_turbine("iea_3.4mw")
    points = [steady_point(turbine, float(v)) for v in rows[:, 0]]
    ours = np.array(
        [[p.rotor_speed * 30 / math.pi, math.degrees(p.pitch), p.aero_power * turbine.generator.efficiency, p.thrust]
         for p in points]
    )  # fmt: skip
    return rows, ours


def test_rotor_speed_power_and_thrust_within_three_percent(comparison):
    rows, ours = comparison
    assert len(rows) == 44  # 3.0 to 20.13 m/s
    np.testing.assert_allclose(ours[:, 0], rows[:, 1], rtol=0.03)  # rotor speed [rpm]
    knee = np.isclose(rows[:, 0], 9.8127, atol=1e-3)  # the table's rated knee: 3.37 MW at 0 deg pitch
    np.testing.assert_allclose(ours[~knee, 3], rows[~knee, 5], rtol=0.03)  # thrust [N], region 1.5 included
    powered = ~knee & (rows[:, 0] >= 4.9)
    np.testing.assert_allclose(ours[powered, 2], rows[powered, 3], rtol=0.03)  # electrical power [W]
    # the knee: the table drops to 0 deg pitch there (our fine pitch stays 1 deg): +3.2 % power, -4.7 % thrust
    np.testing.assert_allclose(ours[knee, 2], rows[knee, 3], rtol=0.035)
    np.testing.assert_allclose(ours[knee, 3], rows[knee, 5], rtol=0.05)


def test_region_one_and_a_half_rotor_speed_and_pitch(comparison):
    rows, ours = comparison
    minimum = rows[:, 1] < 6.9 + 1e-9  # 3 to 5.77 m/s at 6.9 rpm
    assert minimum.sum() == 7
    np.testing.assert_allclose(ours[minimum, 0], 6.9, rtol=0.02)
    np.testing.assert_allclose(ours[minimum, 1], rows[minimum, 2], atol=0.25)  # 3.96 vs 3.91 ... 1.45 vs 1.65 deg


def test_low_wind_power_excess_is_the_rotor_power_coefficient(comparison):
    """Below 4.97 m/s the power is high by what the BEM's C_P exceeds the table's at the table's own point."""
    rows, ours = comparison
    turbine = load_turbine("iea_3.4mw")
    blade = turbine_blade_aerodynamics(turbine)
    low = rows[:, 0] < 4.9
    excess = ours[low, 2] / rows[low, 3] - 1.0
    assert np.all((excess > 0.03) & (excess < 0.16))  # 15.4, 7.0, 4.6, 3.3 %
    for row, power_excess in zip(rows[low], excess, strict=True):
        tsr = row[1] * math.pi / 30.0 * turbine.rotor.tip_radius / row[0]
        pitch = math.radians(row[2])
        cp = rotor_coefficients(blade, np.array([tsr, tsr + 1e-3]), np.array([pitch, pitch + 1e-4])).power[0, 0]
        assert 0.011 < cp - row[9] < 0.024  # the table's aerodynamic C_P
        assert power_excess == pytest.approx(cp / row[9] - 1.0, abs=0.07)


def test_pitch_within_three_percent(comparison):
    rows, ours = comparison
    pitched = rows[:, 2] > 3.0
    pitched &= rows[:, 0] > 9.0  # region 3 (region 1.5 starts at 3.9 deg)
    assert pitched.sum() == 16  # 11.4 to 20.1 m/s
    np.testing.assert_allclose(ours[pitched, 1], rows[pitched, 2], atol=0.3)  # +0.20 to +0.27 deg
    above_12 = pitched & (rows[:, 0] >= 11.8)  # 5.1 % at 10.4 m/s (5.6 vs 5.3 deg), within 3 % from 11.9 m/s
    np.testing.assert_allclose(ours[above_12, 1], rows[above_12, 2], rtol=0.03)
    fine = (rows[:, 2] > 0.5) & (rows[:, 2] < 1.0 + 1e-9)  # the 1 deg fine pitch of region 2
    np.testing.assert_allclose(ours[fine, 1], rows[fine, 2], atol=0.05)


def test_rated_power_and_rotor_speed():
    """Region 3: 3.37 MW electrical at the pitch set point PC_RefSpd 118.17541 rad/s / 97."""
    turbine = load_turbine("iea_3.4mw")
    p = steady_point(turbine, 15.0)
    assert p.aero_power * turbine.generator.efficiency == pytest.approx(3.37e6, rel=1e-4)
    assert p.rotor_speed == pytest.approx(118.17541 / 97.0, rel=1e-5)
