"""The blades' loads on the hub beyond their modal impulse (issue 19): their yaw moment (the modes' inertia and the
deflection's centrifugal force), which the shaft tilt turns into the tower top's roll (YawBrMxp), and the tilt
moment of their weight moved by the deflection (YawBrMyp)."""

import math

import numpy as np
import pytest

from dlcrunner.aero.blade_rotor import rotor_load_size
from dlcrunner.io.templates import load_turbine
from dlcrunner.structure.blade_hub import blade_hub_yaw, blade_weight_tilt
from dlcrunner.structure.blade_modes import blade_modes_of, mode_shape_at
from dlcrunner.structure.blades import (
    ACCELERATION,
    DISPLACEMENT,
    N_BLADE_MODES,
    blade_centrifugal_tilt,
    blade_initial_state,
    blade_model,
)
from dlcrunner.structure.tower_modes import GRAVITY


@pytest.fixture(scope="module")
def blades():
    model, _ = blade_model(load_turbine("nrel_5mw"))
    return model


def _state(blades):
    state = blade_initial_state(blades, np.zeros(rotor_load_size(blades.n_blades)), 0.0, 0.0)
    state[:] = 0.0
    return state


def _at(blade, mode, quantity):
    return (blade * N_BLADE_MODES + mode) * 3 + quantity


def test_a_blade_accelerating_downwind_on_the_minus_y_side_pushes_the_hub_to_negative_yaw(blades):
    # blade 1 horizontal towards −y (ψ = 90°), its flap mode accelerating downwind by a: the d'Alembert force
    # −s a is upwind at y = −r, a moment about z of −y F = −S a (S = ∫ μ r φ dx); the rotor's aerodynamic
    # yaw moment Σ p_n r sin ψ has the opposite sign for a downwind force there
    state, a = _state(blades), 2.0
    state[_at(0, 0, ACCELERATION)] = a
    assert blade_hub_yaw(state, math.pi / 2, 0.0, blades) == pytest.approx(-blades.axis_participation[0] * a, rel=1e-12)
    assert blade_hub_yaw(state, 3 * math.pi / 2, 0.0, blades) == pytest.approx(blades.axis_participation[0] * a)
    assert abs(blade_hub_yaw(state, 0.0, 0.0, blades)) < 1e-9 * blades.axis_participation[0] * a  # blade up


def test_the_centrifugal_yaw_moment_is_the_centrifugal_tilt_moment_a_quarter_turn_on(blades):
    rng = np.random.default_rng(7)
    state = _state(blades)
    for b in range(blades.n_blades):
        for j in range(N_BLADE_MODES):
            state[_at(b, j, DISPLACEMENT)] = rng.normal(0.0, 0.5)
    for azimuth in (0.3, 1.9, 4.4):
        # sin ψ_b = cos(ψ_b − π/2): the same deflections seen from the hub's z axis instead of its y axis
        tilt = blade_centrifugal_tilt(state, azimuth - math.pi / 2, 1.2, blades)
        assert blade_hub_yaw(state, azimuth, 1.2, blades) == pytest.approx(tilt, rel=1e-12)


def test_a_steadily_turning_deflection_pattern_exerts_no_yaw_moment(blades):
    # a tilted disk: every blade deflected by Q cos(ψ_b − φ) turning at Ω, so q̈ = −Ω² q; the d'Alembert and the
    # centrifugal moments cancel but for the cone's sin²β (every particle on a circle about the axis)
    omega, phase = 1.2, 0.7
    inertial_only = 0.0
    for azimuth in (0.0, 1.0, 2.5):
        state = _state(blades)
        for b in range(blades.n_blades):
            q = 0.8 * math.cos(azimuth + 2 * math.pi * b / blades.n_blades - phase)
            state[_at(b, 0, DISPLACEMENT)] = q
            state[_at(b, 0, ACCELERATION)] = -(omega**2) * q
        inertial_only = max(inertial_only, abs(blade_hub_yaw(state, azimuth, 0.0, blades)))
        residual = blade_hub_yaw(state, azimuth, omega, blades)
        assert abs(residual) < 1.5 * (1.0 - blades.cone_cos**2) * inertial_only + 1e-9
    assert inertial_only > 1e4  # [N m] the inertial part alone is not small


def test_rigid_blades_exert_no_modal_yaw_moment():
    rigid, _ = blade_model(load_turbine("nrel_5mw", [("blade.flexible", False)]))
    state = _state(rigid)
    assert blade_hub_yaw(state, 1.0, 1.2, rigid) == 0.0


def test_a_blade_bent_downwind_moves_its_weight_downwind_by_its_mass_participation():
    # blade 1 (untwisted) bent downwind by q in flap 1: its mass moves along the shaft by ∫ μ φ_1 dx q cos β, the
    # sum here over the blade's own quadrature of its mass and mode shape; the weight −g e_z at d e_s,
    # e_s = (cos τ, 0, sin τ), has the moment g d cos τ about y, at any azimuth
    turbine = load_turbine("nrel_5mw", [("blade.structural_twist", ())])
    blades, _ = blade_model(turbine)
    modes = blade_modes_of(turbine)
    points, masses = modes.quadrature()
    shape, _ = mode_shape_at(modes, points)
    state, q = _state(blades), 1.5
    state[_at(0, 0, DISPLACEMENT)] = q
    tau, beta = math.radians(turbine.rotor.shaft_tilt), math.radians(turbine.rotor.precone)
    expected = GRAVITY * math.cos(tau) * math.cos(beta) * float(masses @ shape[0]) * q
    assert blade_weight_tilt(state, blades) == pytest.approx(expected, rel=1e-9)
    assert expected > 2.5e4  # [N m] 1.5 m of flap 1 moves 3.1 t m of blade (three blades at 8 m/s: 0.18 MN m)


def test_rigid_blades_move_no_weight():
    rigid, _ = blade_model(load_turbine("nrel_5mw", [("blade.flexible", False)]))
    assert blade_weight_tilt(_state(rigid), rigid) == 0.0
