"""The twisted blade modes in the time loop against the independent 1P harmonic balance of one blade.

``tools/structural_twist_estimate.py`` solves one blade's linear 1P response in the frequency
domain (mass, stiffness, quasi-steady aerodynamic damping at frozen induction, forced by the
in-plane weight and the tilt's in-plane wind) on the same twisted shapes. It leaves out what the
kernel has (the flap's weight by tilt and precone, the skewed wake, dynamic inflow, the tower), so
the comparison is of what the **twist changes**: NREL 5 MW, steady 8 m/s, no shear, 60–120 s.
"""

import functools
import math

import numpy as np
import pytest

from dlcrunner.io.templates import load_turbine
from dlcrunner.structure.blade_modes import blade_modes_of
from tools.structural_twist_estimate import blade_shapes, one_p_response

OVERRIDES = [("wind.shear_exponent", 0.0), ("plant.n_turbines", 0), ("solver.output_step", 0.02)]
UNTWISTED = [("blade.structural_twist", [])]
POINT = (8.0, 9.1657 * math.pi / 30.0, 0.0)  # the steady 8 m/s operating point [m/s, rad/s, rad]


def one_p(channels, name):
    """``(mean, cos ψ, sin ψ)`` amplitudes of a channel over 60–120 s, ψ blade 1's azimuth."""
    keep = channels["time"] >= 60.0
    psi = np.radians(channels["azimuth"][keep])
    basis = np.column_stack([np.ones_like(psi), np.cos(psi), np.sin(psi)])
    return np.linalg.lstsq(basis, channels[name][keep], rcond=None)[0]


@functools.cache
def steady(runner, twisted):
    overrides = OVERRIDES + ([] if twisted else UNTWISTED)
    return runner("nrel_5mw", overrides, wind_speed=8.0, ti=0.0, duration=120.0, event_size=0.0).channels


@functools.cache
def harmonic_balance(twisted):
    """``(tip out-of-plane sin ψ amplitude [m], rotor lateral force [N])`` of the prototype."""
    turbine = load_turbine("nrel_5mw")
    modes = blade_modes_of(turbine)
    shapes = blade_shapes(modes, turbine.blade.structure_fraction, np.radians(turbine.blade.structural_twist), twisted)
    _, q_sin, lateral = one_p_response(turbine, modes, shapes, POINT)
    return float(shapes[0][:, -1] @ q_sin), lateral


@pytest.fixture(scope="module")
def runs(runner):
    return steady(runner, False), steady(runner, True)


def test_the_twist_raises_the_flap_tips_in_plane_driven_1p_as_the_harmonic_balance(runs):
    # the in-plane weight drives the twisted flap mode: the tip's sin ψ amplitude rises by 0.066 m
    # in the kernel, by 0.068 m in the harmonic balance (untwisted 0.023 and 0.060 m: see the notes)
    untwisted, twisted = (one_p(c, "blade1_tip_flap_deflection")[2] for c in runs)
    expected = harmonic_balance(True)[0] - harmonic_balance(False)[0]
    assert twisted - untwisted == pytest.approx(expected, rel=0.15)


def test_the_twists_lateral_force_lowers_the_tower_base_side_moment_as_the_harmonic_balance(runs):
    # the harmonic balance: +0.27 kN of rotor lateral force, −24 kN m at the hub height's lever; the
    # kernel without the elements' coning: −28 kN m (1957.9 → 1929.9 kN m). With the coning the kernel
    # gives −94 kN m: the twist's larger 1P flap motion also tilts the elements, which the harmonic
    # balance leaves out (OpenFAST's twist share, +0.54 kN, is −48 kN m; tests/simulation/
    # test_openfast_lateral_force.py), so the balance is a floor here and OpenFAST's share the scale
    untwisted, twisted = (one_p(c, "tower_base_ss_moment")[0] for c in runs)
    hub_height = load_turbine("nrel_5mw").rotor.hub_height
    balance = -(harmonic_balance(True)[1] - harmonic_balance(False)[1]) * hub_height / 1e3  # kN m
    assert twisted - untwisted < 0.7 * balance  # at least what the balance gives
    assert twisted - untwisted > -2.5 * 0.5365 * hub_height  # within 2.5x of OpenFAST's share [kN m]


def test_the_twist_leaves_what_it_should_not_move(runs):
    # the tower-top roll moment (drivetrain reaction) and the mean flap root moment within 0.2 % (the
    # roll moment moves 0.12 % with the elements' coning: 1955.0 → 1952.6 kN m)
    for name in ("tower_top_side_moment", "blade1_root_flap_moment"):
        untwisted, twisted = (one_p(c, name)[0] for c in runs)
        assert twisted == pytest.approx(untwisted, rel=2e-3)
