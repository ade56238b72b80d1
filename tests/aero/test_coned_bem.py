"""The steady BEM against CCBlade, an independent implementation, on the bundled iea_3.4mw rotor.

tests/data/iea_3.4mw/ccblade_template_rotor.csv (tools/ccblade_reference.py, provenance in
tests/data/PROVENANCE.md): CCBlade of WISDEM 4.2.9 with the template's stations, chord, twist and
airfoil tables (linear in the angle of attack), drag out of the induction, at the 52 rotor speeds
and pitches of the published performance table, both planar (no cone, tilt or shear) and with the
template's 3 deg precone, 5 deg tilt and shear exponent 0.2 over 8 azimuths, with the blade straight
and with its prebend (blade.precurve, the deck's BlCrvAC: CCBlade's precurve).
"""

import math
from pathlib import Path

import numpy as np
import pytest

from dlcrunner.aero.blade_rotor import turbine_blade_aerodynamics
from dlcrunner.aero.coefficients import rotor_coefficients
from dlcrunner.aero.coned_bem import RotorGeometry, blade_curvature, rotor_geometry
from dlcrunner.io.templates import load_turbine

REFERENCE = Path(__file__).parents[1] / "data" / "iea_3.4mw" / "ccblade_template_rotor.csv"


@pytest.fixture(scope="module")
def reference():
    data = np.genfromtxt(REFERENCE, delimiter=",", names=True, skip_header=2)
    return data[data["wind_speed"] <= 20.2]


@pytest.fixture(scope="module")
def turbine():
    return load_turbine("iea_3.4mw")


def _coefficients(turbine, reference, geometry):
    blade = turbine_blade_aerodynamics(turbine)
    out = []
    for tsr, pitch in zip(reference["tip_speed_ratio"], np.radians(reference["pitch"]), strict=True):
        grids = np.array([tsr, tsr + 1e-3]), np.array([pitch, pitch + 1e-4])
        table = rotor_coefficients(blade, *grids, geometry=geometry)
        out.append((table.power[0, 0], table.thrust[0, 0]))
    return np.array(out)


def test_planar_rotor_is_ccblade_planar(turbine, reference):
    ours = _coefficients(turbine, reference, None)
    np.testing.assert_allclose(ours[:, 0], reference["cp_planar_linear"], atol=2e-4)
    np.testing.assert_allclose(ours[:, 1], reference["ct_planar_linear"], atol=2e-4)


def test_coned_tilted_sheared_rotor_is_ccblade(turbine, reference):
    assert turbine.aero.steady_rotor == "coned"
    geometry = rotor_geometry(turbine)._replace(precurve=())  # the straight blade
    assert geometry[:4] == pytest.approx((math.radians(3.0), math.radians(5.0), 0.2, 110.0), rel=1e-4)
    ours = _coefficients(turbine, reference, geometry)
    np.testing.assert_allclose(ours[:, 0], reference["cp_coned_linear"], atol=2e-4)
    np.testing.assert_allclose(ours[:, 1], reference["ct_coned_linear"], atol=2e-4)
    # the geometry takes 2.4 to 9 % off the planar rotor's power: well beyond the agreement held above
    assert np.all(reference["cp_coned_linear"] / reference["cp_planar_linear"] < 0.98)


def test_prebent_rotor_is_ccblade(turbine, reference):
    """The blade's prebend (2.5 m upwind at the tip) takes 0.9 to 2.0 % off the coned rotor's power."""
    geometry = rotor_geometry(turbine)
    assert geometry.precurve == tuple(turbine.blade.precurve) and geometry.precurve[-1] == -2.5
    ours = _coefficients(turbine, reference, geometry)
    np.testing.assert_allclose(ours[:, 0], reference["cp_curved_linear"], atol=2e-4)  # measured 1.5e-4
    np.testing.assert_allclose(ours[:, 1], reference["ct_curved_linear"], atol=2e-4)  # measured 8.7e-5
    effect = reference["cp_curved_linear"] / reference["cp_coned_linear"] - 1.0
    assert np.all(effect < -0.008) and np.all(effect > -0.021)
    shift = np.abs(effect) * reference["cp_coned_linear"]
    assert np.all(np.abs(ours[:, 0] - reference["cp_curved_linear"]) < 0.1 * shift)  # the agreement, a tenth of it


def test_blade_curvature_of_a_blade_bent_straight_at_an_angle():
    """A blade whose prebend grows linearly, c = -k (r - r0), is a straight blade coned by atan(k) more."""
    radius = np.array([2.0, 10.0, 30.0, 50.0, 65.0])
    width = np.array([4.0, 14.0, 20.0, 17.5, 7.5])
    cone, k = math.radians(3.0), 0.05
    x, z, sin_cone, cos_cone, weight = blade_curvature(radius, width, cone, -k * (radius - radius[0]))
    np.testing.assert_allclose(np.arctan2(sin_cone, cos_cone), cone + math.atan(k), rtol=1e-13)
    np.testing.assert_allclose(weight, width * math.hypot(1.0, k), rtol=1e-13)  # the arc length
    np.testing.assert_allclose(np.hypot(x, z), np.hypot(radius, k * (radius - radius[0])), rtol=1e-13)
    straight = blade_curvature(radius, width, cone, np.zeros(0))
    np.testing.assert_array_equal(straight[2], math.sin(cone))
    np.testing.assert_array_equal(straight[4], width)


def test_zero_geometry_is_the_planar_table(turbine):
    """Without cone, tilt or shear every azimuth is the planar element solution."""
    blade = turbine_blade_aerodynamics(turbine)
    tsr = np.linspace(3.0, 15.0, 7)
    pitch = np.radians(np.linspace(-2.0, 20.0, 5))
    planar = rotor_coefficients(blade, tsr, pitch)
    flat = rotor_coefficients(blade, tsr, pitch, geometry=RotorGeometry(0.0, 0.0, 0.0, 110.0))
    np.testing.assert_allclose(flat.power, planar.power, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(flat.thrust, planar.thrust, rtol=1e-12, atol=1e-12)
