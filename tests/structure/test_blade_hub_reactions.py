"""The blades' modal inertia on the hub: force and tilt moment of a flap acceleration, by hand.

A flap mode's inertial load ``−μ φ_j q̈_j`` per unit length gives the hub the downwind force
``−s_j q̈_j`` (``s_j = ∫ μ φ_j dx``) and the moment ``−S_j q̈_j`` about an axis in the rotor plane
at right angles to the blade (``S_j = ∫ μ r φ_j dx``): with the blade up (ψ = 0) all of it about the
hub's horizontal axis (the tilt, positive with more downwind load above the hub), with the blade
horizontal none of it.
"""

import math

import numpy as np
import pytest

from dlcrunner.io.templates import load_turbine
from dlcrunner.structure.blades import N_BLADE_MODES, blade_hub_reactions, blade_model

ACCELERATION = 2  # the third entry of each mode's (q, q̇, q̈)


def _state(blade, mode, value):
    state = np.zeros(3 * 3 * N_BLADE_MODES)
    state[(blade * N_BLADE_MODES + mode) * 3 + ACCELERATION] = value
    return state


@pytest.fixture(scope="module")
def blades():
    return blade_model(load_turbine("nrel_5mw"))[0]


@pytest.mark.parametrize("mode", [0, 1])
def test_a_flap_acceleration_of_the_upper_blade_tilts_the_hub_by_its_moment_participation(blades, mode):
    downwind, lateral, tilt = blade_hub_reactions(_state(0, mode, 2.0), 0.0, 0.0, blades)
    assert downwind == pytest.approx(-2.0 * blades.mass_participation[mode], rel=1e-12)
    assert tilt == pytest.approx(-2.0 * blades.axis_participation[mode], rel=1e-12)
    assert lateral == 0.0
    # the moment arm: S_j / s_j lies on the blade, between its root and its tip
    arm = blades.axis_participation[mode] / blades.mass_participation[mode]
    assert 0.3 * blades.length < arm < blades.length + 3.0


def test_a_horizontal_blade_does_not_tilt_the_hub(blades):
    # blade 2 sits at ψ + 120°: with blade 1 at 330°, blade 2 is at 90° (horizontal)
    _, _, tilt = blade_hub_reactions(_state(1, 0, 2.0), math.radians(330.0), 0.0, blades)
    assert abs(tilt) < 1e-9 * blades.axis_participation[0]
