"""The operating point's pitch turns the twisted blade shapes (ElastoDyn's pitched ``j`` frame).

Each section's principal axes turn with the blade's pitch as with its structural twist, so a uniform
pitch ``p`` is the twist plus ``p`` everywhere; turning the whole blade about its axis leaves its
standstill frequencies as they are (a rigid rotation of every section); an untwisted template keeps
its untwisted shapes, bit for bit, whatever the pitch.
"""

import math

import numpy as np
import pytest

from dlcrunner.io.templates import load_turbine
from dlcrunner.structure.blades import blade_model

PITCH = math.radians(8.7)  # a pitch above rated [rad] (the NREL 5 MW's steady 13 m/s: 6.6°)


def test_the_pitch_turns_the_shapes_as_the_same_twist_everywhere():
    turbine = load_turbine("nrel_5mw")
    pitched, shapes = blade_model(turbine, pitch=PITCH)
    twist = [t + math.degrees(PITCH) for t in turbine.blade.structural_twist]
    turned = load_turbine("nrel_5mw", [("blade.structural_twist", twist)])
    expected, expected_shapes = blade_model(turned)
    for name in ("modal_mass", "stiffness", "centrifugal", "mass_participation", "in_plane_participation",
                 "axis_participation", "in_plane_axis", "rotation_participation", "tip_in_plane"):  # fmt: skip
        np.testing.assert_allclose(getattr(pitched, name), getattr(expected, name), rtol=1e-12, atol=1e-9, err_msg=name)
    np.testing.assert_allclose(shapes[1], expected_shapes[1], rtol=1e-12, atol=1e-12)


def test_a_pitched_blade_keeps_its_standstill_frequencies_and_moves_its_flap_mode_further_in_plane():
    turbine = load_turbine("nrel_5mw")
    level, _ = blade_model(turbine)
    pitched, _ = blade_model(turbine, pitch=PITCH)
    frequencies = [np.sqrt(b.stiffness / b.modal_mass) for b in (level, pitched)]
    np.testing.assert_allclose(frequencies[1], frequencies[0], rtol=1e-6)
    # the flap 1 tip moves in the plane by about sin(θ_tip + p) more (θ_tip = 0): 0.11 -> 0.26 at 8.7°
    assert pitched.tip_in_plane[0] - level.tip_in_plane[0] == pytest.approx(math.sin(PITCH), rel=0.2)
    assert pitched.rotation_participation[0] > 1.5 * level.rotation_participation[0]


def test_an_untwisted_template_keeps_its_shapes_whatever_the_pitch():
    turbine = load_turbine("nrel_5mw", [("blade.structural_twist", [])])
    level, level_shapes = blade_model(turbine)
    pitched, shapes = blade_model(turbine, pitch=PITCH)
    for name, value in level._asdict().items():
        np.testing.assert_array_equal(getattr(pitched, name), value, err_msg=name)
    for a, b in zip(shapes, level_shapes, strict=True):
        np.testing.assert_array_equal(a, b)
