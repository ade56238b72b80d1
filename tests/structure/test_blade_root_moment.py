"""The blade-root out-of-plane moment's terms of a rotating, coned blade on a tilted shaft (RootMyc, issue 19).

Each term against a hand calculation: no air (zero aerodynamic loads), the blade's own mass
integrals by the trapezoid over the template's stations (rigid blade) or its mode shape (flexible).
"""

import math

import numpy as np
import pytest

from dlcrunner.aero.blade_rotor import ROTOR_LOAD_SIZE, rotor_load_size
from dlcrunner.channels import CHANNEL_LAYOUT, CHANNEL_NAMES
from dlcrunner.io.templates import load_turbine
from dlcrunner.structure.blade_channels import write_blade_channels
from dlcrunner.structure.blades import blade_initial_state, blade_model
from dlcrunner.structure.tower_modes import GRAVITY


def root_flap(turbine, azimuth=0.0, rotor_speed=0.0, flap1=0.0):
    """Blade 1's root flap moment [N m] with no air, the blades at rest in their modes but ``flap1`` [m]."""
    blades, _ = blade_model(turbine)
    state = blade_initial_state(blades, np.zeros(rotor_load_size(blades.n_blades)), 0.0, 0.0)
    state[:] = 0.0
    if flap1:
        state[0] = flap1  # blade 1, flap 1, displacement
    row = np.zeros(len(CHANNEL_NAMES))
    loads = np.zeros(ROTOR_LOAD_SIZE + 5 * blades.n_blades)
    still = (0.0, 0.0, 0.0, 0.0)  # the hub's and the tower top's accelerations
    write_blade_channels(row, CHANNEL_LAYOUT, state, loads, azimuth, (0.0, 0.0), (rotor_speed, 0.0), still, blades)
    return row[CHANNEL_LAYOUT.blade1_root_flap_moment], blades


def rigid_turbine(precone, tilt):
    return load_turbine("nrel_5mw", [("blade.flexible", False), ("rotor.precone", precone), ("rotor.shaft_tilt", tilt)])


def blade_integrals(turbine):
    """``∫ μ x dx`` [kg m] and ``∫ μ x r dx`` [kg m^2] about the root, r = hub radius + x."""
    length = turbine.rotor.tip_radius - turbine.rotor.hub_radius
    x = np.asarray(turbine.blade.structure_fraction) * length
    mu = np.asarray(turbine.blade.mass_density)
    return np.trapezoid(mu * x, x), np.trapezoid(mu * x * (turbine.rotor.hub_radius + x), x)


def test_a_blade_coned_upwind_is_pulled_downwind_by_its_centrifugal_force():
    turbine = rigid_turbine(precone=-2.5, tilt=0.0)
    _, second = blade_integrals(turbine)
    omega, beta = 1.2, math.radians(-2.5)
    moment, _ = root_flap(turbine, azimuth=math.pi / 2, rotor_speed=omega)  # blade horizontal: no cone weight
    # each element's centrifugal force Ω² μ r cos β, radial, has the arm x sin β about the root's flap axis
    assert moment == pytest.approx(-(omega**2) * math.cos(beta) * math.sin(beta) * second, rel=1e-12)
    assert moment > 0.4e6  # the NREL 5 MW at rated: about 0.7 MN m, 7 % of its RootMyc


def test_the_weight_along_a_tilted_shaft_bends_every_blade_downwind():
    turbine = rigid_turbine(precone=0.0, tilt=-5.0)
    first, _ = blade_integrals(turbine)
    for azimuth in (0.0, 2.0, 4.0):
        moment, _ = root_flap(turbine, azimuth=azimuth)
        assert moment == pytest.approx(first * GRAVITY * math.sin(math.radians(5.0)), rel=1e-12)


def test_the_weight_on_a_coned_blade_varies_once_per_revolution():
    turbine = rigid_turbine(precone=-2.5, tilt=0.0)
    first, _ = blade_integrals(turbine)
    up, _ = root_flap(turbine, azimuth=0.0)
    down, _ = root_flap(turbine, azimuth=math.pi)
    # up, the weight along the blade has the component −g sin β (β < 0: downwind) on the flap direction
    assert up == pytest.approx(GRAVITY * math.sin(math.radians(-2.5)) * first, rel=1e-12)
    assert down == pytest.approx(-up, rel=1e-12)


def test_the_centrifugal_force_on_a_deflected_blade_pulls_it_back():
    turbine = load_turbine("nrel_5mw", [("rotor.precone", 0.0), ("rotor.shaft_tilt", 0.0)])
    omega, deflection = 1.0, 2.0
    moment, blades = root_flap(turbine, rotor_speed=omega, flap1=deflection)
    resting, _ = root_flap(turbine, rotor_speed=omega)
    # the element deflected by w φ(x) feels Ω² μ r outwards, at the arm w φ: −Ω² w ∫ μ r φ dx
    assert moment - resting == pytest.approx(-(omega**2) * deflection * blades.axis_participation[0], rel=1e-12)
    assert moment < resting  # a blade bent downwind is pulled back upwind
