"""The bundled iea_3.4mw template (imported from the IEA-3.4-130-RWT OpenFAST deck) against its published
steady performance: performance/performance_ccblade.dat of IEAWindTask37/IEA-3.4-130-RWT (tests/data/PROVENANCE.md).

Held from cut-in (3 m/s) to 20 m/s: rotor speed, thrust and electrical power within 3 % (achieved:
0.66 %, 0.87 %, 1.44 %), except the electrical power at 3 m/s, +4.5 % (53.9 against 51.6 kW; held, with
its cause); pitch within 0.25 deg (above rated 0.08 deg). What it took: the steady tables solve the
coned, tilted rotor in the template's shear (``aero.steady_rotor = "coned"``, CCBlade's conditions:
tests/aero/test_coned_bem.py), region 1½ holds 6.9 rpm by ROSCO's minimum-speed PI
(``control.region15_control = "pi"``), the region-2 gain holds the table's tip-speed ratio on this BEM,
and the minimum-pitch schedule ends at the table's 0 deg rated knee. Before: +15 % power at 3 m/s,
+2.5 % in region 2, -4.7 % thrust at the knee.
"""

import math
from pathlib import Path

import numpy as np
import pytest

from dlcrunner.control.operating_curve import steady_point
from dlcrunner.io.templates import load_turbine

TABLE = Path(__file__).parents[2] / "data" / "iea_3.4mw" / "performance_ccblade.dat"
CCBLADE = TABLE.with_name("ccblade_template_rotor.csv")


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
    np.testing.assert_allclose(ours[:, 3], rows[:, 5], rtol=0.03)  # thrust [N], the rated knee included
    powered = rows[:, 0] > 3.2
    np.testing.assert_allclose(ours[powered, 2], rows[powered, 3], rtol=0.03)  # electrical power [W]
    # what is achieved: rotor speed 0.66 % (region 3: PC_RefSpd), thrust 0.87 %, power 1.44 % (3.54 m/s)
    np.testing.assert_allclose(ours[:, 0], rows[:, 1], rtol=0.007)
    np.testing.assert_allclose(ours[:, 3], rows[:, 5], rtol=0.009)
    np.testing.assert_allclose(ours[powered, 2], rows[powered, 3], rtol=0.015)


def test_region_one_and_a_half_holds_the_minimum_speed(comparison):
    rows, ours = comparison
    minimum = rows[:, 1] < 6.9 + 1e-9  # 3 to 5.77 m/s at 6.9 rpm
    assert minimum.sum() == 7
    held = load_turbine("iea_3.4mw").control.region2_generator_speed / 97.0  # 669.27 rpm / 97 = 6.89969 rpm
    np.testing.assert_allclose(ours[minimum, 0], held, rtol=1e-9)  # the PI leaves no speed error
    np.testing.assert_allclose(ours[minimum, 0], 6.9, rtol=5e-5)
    np.testing.assert_allclose(ours[minimum, 1], rows[minimum, 2], atol=0.25)  # 3.96 vs 3.91 ... 1.45 vs 1.65 deg


def test_cut_in_power_excess_is_ccblades_polar_smoothing(comparison):
    """At 3 m/s the power is +4.5 % (53.9 against 51.6 kW): of it, +2.6 % is CCBlade's smoothed polars.

    ccblade_template_rotor.csv: CCBlade on this rotor at the table's own speed and pitch gives, with the
    template's polars interpolated linearly as dlcrunner does, C_P 4.2 % above the table (dlcrunner's BEM
    is that within 2e-4, tests/aero/test_coned_bem.py), and with CCBlade's own smoothing spline of the
    same polars (as WISDEM made the table) 1.6 % above it.
    """
    rows, ours = comparison
    excess = ours[0, 2] / rows[0, 3] - 1.0
    assert excess == pytest.approx(0.045, abs=0.003)
    ccblade = np.genfromtxt(CCBLADE, delimiter=",", names=True, skip_header=2)[0]
    assert ccblade["wind_speed"] == rows[0, 0]
    linear, spline = ccblade["cp_coned_linear"] / rows[0, 9] - 1.0, ccblade["cp_coned_spline"] / rows[0, 9] - 1.0
    assert linear == pytest.approx(0.042, abs=0.002)
    assert spline == pytest.approx(0.016, abs=0.002)
    assert excess == pytest.approx(linear, abs=0.005)  # the rest: our pitch 3.96 against the table's 3.91 deg


def test_pitch(comparison):
    rows, ours = comparison
    np.testing.assert_allclose(ours[:, 1], rows[:, 2], atol=0.25)  # [deg], region 1.5 the largest (-0.21 deg)
    pitched = rows[:, 2] > 3.0
    pitched &= rows[:, 0] > 9.0  # region 3 (region 1.5 starts at 3.9 deg)
    assert pitched.sum() == 16  # 10.4 to 20.1 m/s
    np.testing.assert_allclose(ours[pitched, 1], rows[pitched, 2], atol=0.08)  # -0.07 to +0.04 deg
    np.testing.assert_allclose(ours[pitched, 1], rows[pitched, 2], rtol=0.015)
    fine = (rows[:, 0] > 5.8) & (rows[:, 0] < 9.6)  # the 1 deg fine pitch of region 2
    np.testing.assert_allclose(ours[fine, 1], 1.0, atol=1e-6)
    knee = np.isclose(rows[:, 0], 9.8127, atol=1e-3)  # the table's rated knee at 0 deg: the schedule's last row
    np.testing.assert_allclose(ours[knee, 1], 0.0, atol=1e-3)  # the interpolated schedule: 1e-4 deg


def test_rated_power_and_rotor_speed():
    """Region 3: 3.37 MW electrical at the pitch set point PC_RefSpd 118.17541 rad/s / 97."""
    turbine = load_turbine("iea_3.4mw")
    p = steady_point(turbine, 15.0)
    assert p.aero_power * turbine.generator.efficiency == pytest.approx(3.37e6, rel=1e-4)
    assert p.rotor_speed == pytest.approx(118.17541 / 97.0, rel=1e-5)
