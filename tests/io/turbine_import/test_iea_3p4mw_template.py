"""The bundled iea_3.4mw template (imported from the IEA-3.4-130-RWT OpenFAST deck) against its published
steady performance: performance/performance_ccblade.dat of IEAWindTask37/IEA-3.4-130-RWT (tests/data/PROVENANCE.md).

Held from cut-in (3 m/s) to 20 m/s: rotor speed, thrust and electrical power within 3 % (achieved:
0.66 %, 1.24 %, 2.28 % at 3 m/s and 1.65 % above it); pitch within 0.25 deg (above rated 0.21 deg).
What it took: the steady tables solve the coned, tilted rotor with the blade's prebend in the
template's shear (``aero.steady_rotor = "coned"``, ``blade.precurve`` = the deck's BlCrvAC: CCBlade's
conditions, tests/aero/test_coned_bem.py), region 1½ holds 6.9 rpm by ROSCO's minimum-speed PI
(``control.region15_control = "pi"``), the region-2 gain holds the table's tip-speed ratio on this BEM,
and the minimum-pitch schedule ends at the table's 0 deg rated knee. Before: +15 % power at 3 m/s,
+2.5 % in region 2, -4.7 % thrust at the knee; before the prebend, +4.5 % power at 3 m/s.
"""

import math
from pathlib import Path

import numpy as np
import pytest

from dlcrunner.control.operating_curve import steady_point
from dlcrunner.io.templates import load_turbine

TABLE = Path(__file__).parents[2] / "data" / "iea_3.4mw" / "performance_ccblade.dat"
CCBLADE = TABLE.with_name("ccblade_template_rotor.csv")
PUBLISHED = TABLE.with_name("ccblade_published_decks.csv")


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
    np.testing.assert_allclose(ours[:, 2], rows[:, 3], rtol=0.03)  # electrical power [W], cut-in included
    # what is achieved: rotor speed 0.66 % (region 3: PC_RefSpd), thrust 1.24 % (3 m/s), power 2.28 % (3 m/s),
    # 1.65 % from 3.54 m/s (region 1.5 and 2: -1.5 %, the prebend's -1 %: CCBlade with the prebend gives the same)
    np.testing.assert_allclose(ours[:, 0], rows[:, 1], rtol=0.007)
    np.testing.assert_allclose(ours[:, 3], rows[:, 5], rtol=0.0125)
    np.testing.assert_allclose(ours[0, 2], rows[0, 3], rtol=0.0235)
    np.testing.assert_allclose(ours[1:, 2], rows[1:, 3], rtol=0.017)


def test_region_one_and_a_half_holds_the_minimum_speed(comparison):
    rows, ours = comparison
    minimum = rows[:, 1] < 6.9 + 1e-9  # 3 to 5.77 m/s at 6.9 rpm
    assert minimum.sum() == 7
    held = load_turbine("iea_3.4mw").control.region2_generator_speed / 97.0  # 669.27 rpm / 97 = 6.89969 rpm
    np.testing.assert_allclose(ours[minimum, 0], held, rtol=1e-9)  # the PI leaves no speed error
    np.testing.assert_allclose(ours[minimum, 0], 6.9, rtol=5e-5)
    np.testing.assert_allclose(ours[minimum, 1], rows[minimum, 2], atol=0.25)  # 3.95 vs 3.91 ... 1.55 vs 1.65 deg


def test_cut_in_power_is_ccblade_on_the_same_prebent_rotor(comparison):
    """At 3 m/s (TSR 15.6) the power is +2.3 % (52.8 against 51.6 kW): that is CCBlade on this rotor.

    ccblade_template_rotor.csv, CCBlade at the table's own speed and pitch, electrical power with the
    template's efficiency (= the table's P_el / P_aero, 0.936664 at every row): the straight blade +4.6 %
    (what dlcrunner gave before the prebend), the prebent blade (blade.precurve, the deck's BlCrvAC) +2.5 %
    with the template's polars linear in the angle of attack (dlcrunner's), -0.2 % with CCBlade's own
    smoothing spline of the same polars (as WISDEM made the table). The smoothing is not the turbine's data
    and is not represented. Ours is 0.2 points under CCBlade's: -0.17 % the steady tables' bilinear
    interpolation at TSR 15.6 (steps 0.2 and 0.5 deg), -0.06 % the BEM against CCBlade at the same point, and
    the pitch (3.946 against 3.914 deg) +0.01 %: dC_P/dθ = 0.0011 /deg there, C_P being largest at 3.946 deg.
    """
    rows, ours = comparison
    excess = ours[0, 2] / rows[0, 3] - 1.0
    assert excess == pytest.approx(0.0228, abs=0.001)
    turbine = load_turbine("iea_3.4mw")
    ccblade = np.genfromtxt(CCBLADE, delimiter=",", names=True, skip_header=2)[0]
    assert ccblade["wind_speed"] == rows[0, 0]
    scale = 0.5 * turbine.wind.air_density * math.pi * turbine.rotor.tip_radius**2 * rows[0, 0] ** 3
    electrical = turbine.generator.efficiency * scale / rows[0, 3]
    straight, curved = ccblade["cp_coned_linear"] * electrical - 1.0, ccblade["cp_curved_linear"] * electrical - 1.0
    smoothed = ccblade["cp_curved_spline"] * electrical - 1.0
    assert straight == pytest.approx(0.046, abs=0.001)
    assert curved == pytest.approx(0.025, abs=0.001)
    assert smoothed == pytest.approx(-0.002, abs=0.001)
    assert excess - curved == pytest.approx(-0.0022, abs=0.0005)  # tables -0.17 %, BEM -0.06 %, pitch +0.01 %
    assert turbine.generator.efficiency == pytest.approx(rows[0, 3] / rows[0, 4], rel=1e-6)  # no loss difference


def test_the_table_at_cut_in_is_ccblade_on_the_prebent_deck_and_region_2_is_not():
    """CCBlade with WISDEM's RotorSE settings on the deck of the table's commit (2020) and on today's (2023).

    ccblade_published_decks.csv (tools/ccblade_published_table.py): with the decks' prebend (BlCrvAC) the
    table's 3 m/s aerodynamic power is reproduced within 0.25 %, without it CCBlade is 2.0 % above; in
    region 2 it is the other way round: the prebent rotor is 1.3 to 1.5 % under the table, the straight
    0.3 to 0.45 %. The table's C_P is normalised with R = 64.78 m = 65 m cos 3° − 2.5 m sin 3°, CCBlade's
    radius of the prebent rotor, so the prebend was in its geometry; what else differed in region 2 (the
    blade and polars WISDEM held in September 2020, its settings) is not known: the script is not published.
    """
    table = np.loadtxt(TABLE)
    ccblade = np.genfromtxt(PUBLISHED, delimiter=",", names=True, skip_header=2)
    np.testing.assert_allclose(ccblade["wind_speed"], table[:, 0], rtol=1e-8)
    ratio = {name: ccblade[f"P_{name}"] / table[:, 4] - 1.0 for name in ("2020_curved", "2020_straight",
                                                                           "2023_curved", "2023_straight")}  # fmt: skip
    for year in ("2020", "2023"):
        assert abs(ratio[f"{year}_curved"][0]) < 0.0025  # -0.22 %, -0.13 %
        assert ratio[f"{year}_straight"][0] == pytest.approx(0.020, abs=0.001)  # +1.99 %, +2.07 %
        region2 = (table[:, 0] > 6.0) & (table[:, 0] < 9.6)
        assert np.all((ratio[f"{year}_curved"][region2] > -0.0150) & (ratio[f"{year}_curved"][region2] < -0.0125))
        assert np.all((ratio[f"{year}_straight"][region2] > -0.0045) & (ratio[f"{year}_straight"][region2] < -0.0025))
    radius = math.sqrt(table[0, 4] / (0.5 * 1.225 * math.pi * table[0, 0] ** 3 * table[0, 9]))
    assert radius == pytest.approx(65.0 * math.cos(math.radians(3.0)) - 2.5 * math.sin(math.radians(3.0)), abs=1e-3)


def test_pitch(comparison):
    rows, ours = comparison
    np.testing.assert_allclose(ours[:, 1], rows[:, 2], atol=0.25)  # [deg], the largest -0.20 deg at 10.4 m/s
    pitched = rows[:, 2] > 3.0
    pitched &= rows[:, 0] > 9.0  # region 3 (region 1.5 starts at 3.9 deg)
    assert pitched.sum() == 16  # 10.4 to 20.1 m/s
    # -0.20 to -0.02 deg: the prebent rotor needs less pitch to shed the same power (straight: -0.07 to +0.04)
    np.testing.assert_allclose(ours[pitched, 1], rows[pitched, 2], atol=0.21)
    np.testing.assert_allclose(ours[pitched, 1], rows[pitched, 2], rtol=0.04)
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
