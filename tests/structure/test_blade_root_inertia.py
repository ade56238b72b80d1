"""The blade-root moments' d'Alembert terms of an accelerating hub and rotor (rigid blade, no air, no gravity
along the shaft): each against a hand calculation, and the lateral one against the blade's orientation.

* the hub accelerating downwind at ``a``: every element lags, ``M_flap = −a ∫ μ x dx``;
* the rotor accelerating at ``Ω̇`` in its direction of rotation: ``M_edge = −Ω̇ ∫ μ x r dx``;
* the tower top tilting at ``α``: a blade at azimuth ψ accelerates along the shaft by ``α r cos ψ``,
  ``M_flap = −α cos ψ ∫ μ x r dx`` (full upright, none horizontal);
* the hub accelerating sideways: the blade upright (ψ = 0) takes it across its span, the full
  ``∓ a ∫ μ x dx`` in the edge direction; horizontal (ψ = 90°) it is along the span: no edge moment.

The static tests (test_blade_root_moment) hold these accelerations at zero; the mutation pass of issue 23
dropped or turned each term without a failure.
"""

import math

import numpy as np
import pytest

from dlcrunner.aero.blade_rotor import ROTOR_LOAD_SIZE, rotor_load_size
from dlcrunner.channels import CHANNEL_LAYOUT, CHANNEL_NAMES
from dlcrunner.io.templates import load_turbine
from dlcrunner.structure.blade_channels import write_blade_channels
from dlcrunner.structure.blades import blade_initial_state, blade_model

TURBINE = load_turbine("nrel_5mw", [("blade.flexible", False), ("rotor.precone", 0.0), ("rotor.shaft_tilt", 0.0)])


def root_moments(azimuth=0.0, rotor_acceleration=0.0, hub_acceleration=(0.0, 0.0, 0.0, 0.0)):
    """Blade 1's (flap, edge) root moments [N m]: at rest, no air, the given accelerations."""
    blades, _ = blade_model(TURBINE)
    state = blade_initial_state(blades, np.zeros(rotor_load_size(blades.n_blades)), 0.0, 0.0)
    state[:] = 0.0
    row = np.zeros(len(CHANNEL_NAMES))
    loads = np.zeros(ROTOR_LOAD_SIZE + 5 * blades.n_blades)
    write_blade_channels(row, CHANNEL_LAYOUT, state, loads, azimuth, (0.0, 0.0), (0.0, rotor_acceleration),
                         hub_acceleration, blades)  # fmt: skip
    return row[CHANNEL_LAYOUT.blade1_root_flap_moment], row[CHANNEL_LAYOUT.blade1_root_edge_moment]


def integrals():
    length = TURBINE.rotor.tip_radius - TURBINE.rotor.hub_radius
    x = np.asarray(TURBINE.blade.structure_fraction) * length
    mu = np.asarray(TURBINE.blade.mass_density)
    return np.trapezoid(mu * x, x), np.trapezoid(mu * x * (TURBINE.rotor.hub_radius + x), x)


def test_a_hub_accelerating_downwind_bends_the_blade_upwind():
    first, _ = integrals()
    weight_free = root_moments(azimuth=math.pi / 2)[0]  # the blade horizontal: no weight in flap
    flap, _ = root_moments(azimuth=math.pi / 2, hub_acceleration=(0.5, 0.0, 0.0, 0.0))
    assert flap - weight_free == pytest.approx(-0.5 * first, rel=1e-12)


def test_a_rotor_accelerating_holds_the_blade_back_in_its_edge_direction():
    _, second = integrals()
    upright = root_moments(azimuth=0.0)[1]  # the blade upright: no weight in edge
    _, edge = root_moments(azimuth=0.0, rotor_acceleration=0.2)
    assert edge - upright == pytest.approx(-0.2 * second, rel=1e-12)


def test_a_sideways_hub_acceleration_loads_an_upright_blade_in_edge_and_a_horizontal_one_not():
    first, _ = integrals()
    sideways = (0.0, 0.0, 0.5, 0.0)
    upright = root_moments(azimuth=0.0, hub_acceleration=sideways)[1] - root_moments(azimuth=0.0)[1]
    across = root_moments(azimuth=math.pi / 2, hub_acceleration=sideways)[1] - root_moments(azimuth=math.pi / 2)[1]
    assert abs(upright) == pytest.approx(0.5 * first, rel=1e-12)
    assert across == pytest.approx(0.0, abs=1e-9 * abs(upright))


def test_the_weight_of_a_descending_blade_pulls_it_forward_as_a_decelerating_rotor_would():
    """At ψ = 90° the blade (azimuth from up, turning towards −y) is horizontal and moving down: its weight
    acts in its direction of rotation, the opposite of the d'Alembert load of a rotor accelerating forward."""
    first, _ = integrals()
    weight = root_moments(azimuth=math.pi / 2)[1] - root_moments(azimuth=0.0)[1]
    forward = root_moments(azimuth=0.0, rotor_acceleration=0.2)[1] - root_moments(azimuth=0.0)[1]
    assert weight == pytest.approx(-np.sign(forward) * 9.80665 * first, rel=1e-3)


@pytest.mark.parametrize("azimuth, share", [(0.0, 1.0), (math.pi, -1.0), (math.pi / 2, 0.0)])
def test_a_tilting_tower_top_bends_an_upright_blade_by_its_distance_from_the_axis(azimuth, share):
    _, second = integrals()
    still = root_moments(azimuth=azimuth)[0]
    flap, _ = root_moments(azimuth=azimuth, hub_acceleration=(0.0, 0.3, 0.0, 0.0))
    assert flap - still == pytest.approx(-0.3 * share * second, rel=1e-12, abs=1e-6 * second)
