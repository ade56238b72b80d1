"""The NREL 5 MW from its OpenFAST deck (ROSCO's Examples/Test_Cases/NREL-5MW) against the bundled nrel_5mw.

The bundled template was made from the r-test deck of the same turbine (tools/convert_turbine_data.py,
ElastoDyn summary-file masses, the Jonkman DISCON.F90 torque law); the import reads the ROSCO deck
(tests/data/PROVENANCE.md). Two independent routes to the same turbine: the steady curve and the
structural modes must agree within 1 %.
"""

import math
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("weio")

from dlcrunner.config import Turbine  # noqa: E402
from dlcrunner.control.operating_curve import steady_point  # noqa: E402
from dlcrunner.io.templates import load_turbine  # noqa: E402
from dlcrunner.io.turbine_import import import_turbine  # noqa: E402
from dlcrunner.structure.system_modes import system_modes  # noqa: E402

DECK = Path(__file__).parents[2] / "data" / "openfast_decks" / "nrel_5mw_rosco" / "NREL-5MW.fst"
RPM = 2.0 * math.pi / 60.0

JONKMAN_TORQUE_LAW = [
    ("control.region15_generator_speed", 670.0),
    ("control.region2_generator_speed", 871.0),
    ("control.rated_generator_speed", 1161.963),
    ("control.region2_gain", 2.332287),
    ("control.pitch_reference_generator_speed", 1173.7),
]
"""The DISCON.F90 torque law of the bundled template (VS_CtInSp, VS_Rgn2Sp, VS_RtGnSp, VS_Rgn2K, PC_RefSpd); the ROSCO
DISCON.IN has a TSR-tracking law with VS_MinOMSpd 34.6 rad/s and VS_Rgn2K 2.31055 instead."""


def imported(overrides=()) -> Turbine:
    return import_turbine(DECK, overrides).turbine


def curve(turbine, winds):
    points = [steady_point(turbine, float(v)) for v in winds]
    return np.array([[p.rotor_speed, p.pitch, p.aero_power * turbine.generator.efficiency, p.thrust] for p in points])


def test_masses_are_those_of_the_elastodyn_summary_file():
    """Summed on ElastoDyn's nodes, the deck gives the r-test summary file's figures (bundled template)."""
    deck, bundled = imported(), load_turbine("nrel_5mw")
    assert deck.blade.mass == pytest.approx(bundled.blade.mass, rel=1e-7)  # 17536.614 kg
    assert deck.rotor.inertia == pytest.approx(bundled.rotor.inertia, rel=1e-7)  # 38677040.613 kg m^2
    assert deck.rotor.mass == pytest.approx(bundled.rotor.mass, rel=1e-7)
    assert deck.tower.mass == pytest.approx(bundled.tower.mass, rel=1e-7)  # 347460.232 kg
    assert deck.tower.top_mass == pytest.approx(bundled.tower.top_mass, rel=1e-7)


def test_steady_curve_within_one_percent_of_the_bundled_template():
    """Cut-in to cut-out, rotor speed, pitch (above 1 deg), electrical power and thrust within 1 %.

    The torque law is set to the bundled template's (JONKMAN_TORQUE_LAW): the comparison is of
    the rotor, blade, polars and rating the import reads.
    """
    winds = np.arange(3.0, 25.01, 1.0)
    deck, bundled = curve(imported(JONKMAN_TORQUE_LAW), winds), curve(load_turbine("nrel_5mw"), winds)
    for column in (0, 2, 3):
        np.testing.assert_allclose(deck[:, column], bundled[:, column], rtol=0.01)
    pitched = bundled[:, 1] > math.radians(1.0)
    np.testing.assert_allclose(deck[pitched, 1], bundled[pitched, 1], rtol=0.01)
    np.testing.assert_allclose(deck[~pitched, 1], bundled[~pitched, 1], atol=math.radians(0.01))


def test_rosco_torque_law_agrees_from_region_2():
    """With the deck's own (ROSCO) torque law the curve agrees from 8 m/s, where both track the optimum.

    Below, ROSCO runs down to VS_MinOMSpd (3.3 rpm) where the Jonkman law holds 6.9 rpm: a different
    controller, not an import error.
    """
    winds = np.arange(8.0, 25.01, 1.0)
    deck, bundled = curve(imported(), winds), curve(load_turbine("nrel_5mw"), winds)
    knee = winds == 11.0  # region 2½: ROSCO's own transition against Jonkman's, ending at DISCON's torque
    for column in (0, 2, 3):
        np.testing.assert_allclose(deck[~knee, column], bundled[~knee, column], rtol=0.01)
        np.testing.assert_allclose(deck[knee, column], bundled[knee, column], rtol=0.015)
    low = curve(imported(), [4.0])[0, 0]
    assert low == pytest.approx(7.5 * 4.0 / 63.0, rel=0.05)  # TSR tracking down to 4 m/s, not 6.9 rpm
    assert low < 6.0 * RPM


def test_structural_modes_within_one_percent_of_the_bundled_template():
    deck, bundled = system_modes(imported(), 0.0), system_modes(load_turbine("nrel_5mw"), 0.0)
    assert [m.name for m in deck] == [m.name for m in bundled]
    np.testing.assert_allclose([m.frequency for m in deck], [m.frequency for m in bundled], rtol=0.01)
    np.testing.assert_allclose([m.damping_ratio for m in deck], [m.damping_ratio for m in bundled], rtol=0.01)


def test_the_tower_carries_elastodyns_polynomial_mode_shapes():
    """TwFAM1Sh … TwSSM2Sh of the deck's tower file, for tower.mode_shapes = "polynomial" (the r-test's, bundled)."""
    deck, bundled = imported().tower, load_turbine("nrel_5mw").tower
    for key in ("fore_aft_shape_1", "fore_aft_shape_2", "side_side_shape_1", "side_side_shape_2"):
        assert getattr(deck, key) == getattr(bundled, key), key
    assert deck.fore_aft_shape_1 == (0.7004, 2.1963, -5.6202, 6.2275, -2.504)
    assert deck.mode_shapes == "beam"  # the default; the shapes are there to switch to


def test_the_blade_axis_offsets_blcrvac_become_the_precurve():
    """AeroDyn places each node BlCrvAC downwind of the pitch axis; the import keeps it as blade.precurve."""
    columns = np.loadtxt(DECK.with_name("NRELOffshrBsline5MW_AeroDyn_blade.dat"), skiprows=6, max_rows=19)
    turbine = imported()
    np.testing.assert_array_equal(turbine.blade.span, columns[:, 0])
    np.testing.assert_array_equal(turbine.blade.precurve, columns[:, 1])  # -0.116 m at 14.35 m
    assert "BlCrvAC (precurve)" in turbine.meta.provenance


def test_the_blades_structural_twist_strctwst_is_the_bundled_templates():
    """StrcTwst of the deck's ElastoDyn blade file turns the blade modes as in the bundled template (r-test's file)."""
    deck, bundled = imported().blade, load_turbine("nrel_5mw").blade
    assert deck.structure_fraction == bundled.structure_fraction
    assert deck.structural_twist == bundled.structural_twist
    assert deck.structural_twist[0] == 13.308  # deg at the root, NRELOffshrBsline5MW_Blade.dat
    assert "structural_twist = StrcTwst" in imported().meta.provenance
