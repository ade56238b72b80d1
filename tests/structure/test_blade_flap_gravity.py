"""The weight on the blades' flap modes (issue 19, "gravity on the flap modes too").

The flap direction of a coned blade on a tilted shaft is built here from rotation matrices (shaft
tilted nose-up by τ about −y, blade turned by ψ about the shaft, coned by β towards the shaft),
independently of the room's closed form ``g·n = g sin τ cos β + g cos τ sin β cos ψ``; the modal
force is that component of the weight times ``s_j = ∫ μ φ_j dx``.
"""

import math

import numpy as np
import pytest

from dlcrunner.aero.blade_rotor import rotor_load_size
from dlcrunner.io.templates import load_turbine
from dlcrunner.structure.blades import _flap_gravity, blade_initial_state, blade_model, step_blades
from dlcrunner.structure.tower_modes import GRAVITY


def rotation(axis, angle):
    """Right-handed rotation matrix about the unit ``axis`` by ``angle`` [rad] (Rodrigues)."""
    axis = np.asarray(axis, dtype=float)
    k = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return np.eye(3) + math.sin(angle) * k + (1.0 - math.cos(angle)) * k @ k


def flap_direction(tilt, precone, azimuth):
    """Unit flap direction (downwind out of the rotor plane) in the inertial frame (x downwind, z up)."""
    nose_up = rotation([0.0, 1.0, 0.0], tilt)  # the downwind shaft dips, its upwind end up, for tilt > 0
    shaft = nose_up @ np.array([1.0, 0.0, 0.0])
    up_in_plane = nose_up @ np.array([0.0, 0.0, 1.0])
    radial = rotation(shaft, azimuth) @ up_in_plane  # ψ = 0 up, turning about the downwind shaft
    normal = np.cross(radial, shaft)  # in the rotor plane, ⟂ the blade: the coning axis
    span = rotation(normal, precone) @ radial  # β < 0 leans the blade upwind
    flap = np.cross(normal, span)
    return flap / np.linalg.norm(flap)


@pytest.fixture(scope="module")
def turbine():
    return load_turbine("nrel_5mw")


@pytest.mark.parametrize("azimuth_deg", [0.0, 60.0, 135.0, 180.0, 290.0])
def test_the_flap_modes_weight_is_the_weight_along_the_coned_blades_flap_direction(turbine, azimuth_deg):
    blades, _ = blade_model(turbine)
    tilt = math.radians(-turbine.rotor.shaft_tilt)  # ElastoDyn's −5°: nose up 5°
    precone = math.radians(turbine.rotor.precone)  # −2.5°: upwind
    n = flap_direction(tilt, precone, math.radians(azimuth_deg))
    assert n[0] > 0.99  # downwind
    expected = np.array([0.0, 0.0, -GRAVITY]) @ n
    assert _flap_gravity.py_func(math.radians(azimuth_deg), 0, blades) == pytest.approx(expected, rel=1e-12)


def test_the_upwind_end_up_shaft_pushes_a_blade_downwind_and_the_cone_lifts_the_top_blade_upwind(turbine):
    blades, _ = blade_model(turbine)
    # blade 1 up, its flap direction turned 5° − 2.5° from the horizontal: g sin 2.5° downwind; down, 5° + 2.5°
    up = _flap_gravity.py_func(0.0, 0, blades)
    down = _flap_gravity.py_func(math.pi, 0, blades)
    assert up == pytest.approx(GRAVITY * math.sin(math.radians(2.5)), rel=1e-12)
    assert down == pytest.approx(GRAVITY * math.sin(math.radians(7.5)), rel=1e-12)


def test_a_parked_blade_rests_at_the_static_flap_deflection_of_its_weight(turbine):
    # no air, no rotation, blade 1 up: at q_j = s_j (g·n) / k_j Newmark's steps leave the flap modes at rest
    blades, _ = blade_model(turbine)
    weight = np.array([0.0, 0.0, -GRAVITY]) @ flap_direction(math.radians(5.0), math.radians(-2.5), 0.0)
    static = blades.mass_participation[:2] * weight / blades.stiffness[:2]
    state = blade_initial_state(blades)
    state[[0, 3]] = static
    loads = np.zeros(rotor_load_size(blades.n_blades))
    for _ in range(100):
        step_blades.py_func(state, loads, 0.0, 0.0, (0.0, 0.0, 0.0, 0.0), blades, 0.01)
    np.testing.assert_allclose(state[[0, 3]], static, rtol=1e-9)
    assert static[0] == pytest.approx(0.056, abs=0.001)  # [m] of the tip, the NREL 5 MW's first flap mode
