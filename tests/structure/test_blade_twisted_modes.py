"""The blades' twisted mode shapes (ElastoDyn's ``TwistedSF``): analytic cases, an independent coupled beam, Table 9-1.

The independent implementation is a finite-element beam with coupled bending in both planes, its
stiffness tensor turned by the structural twist element by element (4 DOFs per node), whose
lowest three eigenfrequencies the three twisted assumed modes must reproduce.
"""

import math

import numpy as np
import pytest
import scipy.integrate
import scipy.linalg

from dlcrunner.io.templates import load_turbine
from dlcrunner.structure.beam import element_geometric_stiffness, element_mass, element_stiffness
from dlcrunner.structure.blade_modes import (
    blade_modes,
    blade_modes_of,
    coupled_frequencies,
    mode_components_at,
    mode_shape_at,
    rotating_frequencies,
    uncoupling_basis,
)

UNIFORM = {"station_fraction": [0.0, 1.0], "mass_density": [1.0, 1.0], "flap_stiffness": [1.0, 1.0],
           "edge_stiffness": [4.0, 4.0]}  # fmt: skip


def tension_per_speed_squared(turbine, x):
    """The centrifugal tension N(x)/Ω² = cos²β ∫_x^L μ (r_h + s) ds [kg m] (fine trapezoid)."""
    blade, rotor = turbine.blade, turbine.rotor
    length = rotor.tip_radius - rotor.hub_radius
    s = np.linspace(0.0, length, 20001)
    mu = np.interp(s, np.asarray(blade.structure_fraction) * length, blade.mass_density)
    outward = scipy.integrate.cumulative_trapezoid(mu * (rotor.hub_radius + s), s, initial=0.0)
    return math.cos(math.radians(rotor.precone)) ** 2 * np.interp(x, s, outward[-1] - outward)


def coupled_beam_frequencies(turbine, n_elements=120, rotor_speed=0.0):
    """Lowest three frequencies [Hz] of the twisted blade as a beam bending in both planes at Ω [rad/s].

    Rotating: the centrifugal tension's geometric stiffness in both planes and the in-plane
    kinematic ``−Ω² M`` on the in-plane DOFs (the Southwell terms, element by element).
    """
    blade = turbine.blade
    length = turbine.rotor.tip_radius - turbine.rotor.hub_radius
    x = np.linspace(0.0, length, n_elements + 1)
    centre = 0.5 * (x[1:] + x[:-1])
    stations = np.asarray(blade.structure_fraction) * length
    mu, flap, edge = (np.interp(centre, stations, getattr(blade, k)) for k in
                      ("mass_density", "flap_stiffness", "edge_stiffness"))  # fmt: skip
    theta = np.radians(np.interp(centre, stations, blade.structural_twist))
    tension = rotor_speed**2 * tension_per_speed_squared(turbine, centre)
    n = 4 * (n_elements + 1)  # (w_x, θ_x, w_y, θ_y) per node
    stiffness, mass = np.zeros((n, n)), np.zeros((n, n))
    unit = element_stiffness(length / n_elements, 1.0)
    for e in range(n_elements):
        c, s = math.cos(theta[e]), math.sin(theta[e])
        tensor = flap[e] * np.outer([c, s], [c, s]) + edge[e] * np.outer([-s, c], [-s, c])
        rows = [[4 * e + 2 * a, 4 * e + 2 * a + 1, 4 * e + 4 + 2 * a, 4 * e + 5 + 2 * a] for a in range(2)]
        element = element_mass(length / n_elements, mu[e])
        geometric = element_geometric_stiffness(length / n_elements, tension[e])
        for a in range(2):
            mass[np.ix_(rows[a], rows[a])] += element
            stiffness[np.ix_(rows[a], rows[a])] += geometric - (rotor_speed**2 * element if a == 1 else 0.0)
            for b in range(2):
                stiffness[np.ix_(rows[a], rows[b])] += tensor[a, b] * unit
    free = slice(4, n)
    values = scipy.linalg.eigh(stiffness[free, free], mass[free, free], eigvals_only=True)[:3]
    return np.sqrt(values) / (2.0 * math.pi)


def test_without_a_twist_the_components_are_the_untwisted_shapes_exactly():
    modes = blade_modes_of(load_turbine("nrel_5mw", [("blade.structural_twist", [])]))
    span = np.linspace(0.0, modes.length, 17)
    shape, slope = mode_shape_at(modes, span)
    out_of_plane, in_plane, out_slope, in_slope = mode_components_at(modes, span)
    assert not modes.twisted
    assert np.array_equal(out_of_plane[:2], shape[:2]) and np.array_equal(in_plane[2], shape[2])
    assert not out_of_plane[2].any() and not in_plane[:2].any()
    assert np.array_equal(out_slope[:2], slope[:2]) and np.array_equal(in_slope[2], slope[2])
    assert np.array_equal(modes.mass_matrix, np.diag(modes.modal_mass))


def test_a_zero_twist_integrated_twice_gives_back_the_shapes():
    # the twisted path with θ = 0: the curvature integrated twice from the clamped root is φ
    modes = blade_modes(1.0, n_elements=40, pitch=0.0, **UNIFORM)
    span = np.linspace(0.0, 1.0, 11)
    shape, slope = mode_shape_at(modes, span)
    out_of_plane, in_plane, out_slope, _ = mode_components_at(modes, span)
    assert modes.twisted
    np.testing.assert_allclose(out_of_plane[:2], shape[:2], atol=1e-6)
    np.testing.assert_allclose(in_plane[2], shape[2], atol=1e-6)
    np.testing.assert_allclose(out_slope[:2], slope[:2], atol=1e-5)
    assert np.abs(in_plane[:2]).max() == 0.0 and np.abs(out_of_plane[2]).max() == 0.0


def test_a_constant_twist_turns_each_shape_rigidly():
    # θ constant: a_flap = φ (cos θ, sin θ), a_edge = φ (−sin θ, cos θ) exactly
    theta = math.radians(20.0)
    modes = blade_modes(1.0, n_elements=40, structural_twist=[theta, theta], **UNIFORM)
    span = np.linspace(0.0, 1.0, 11)
    shape, _ = mode_shape_at(modes, span)
    out_of_plane, in_plane, _, _ = mode_components_at(modes, span)
    c, s = math.cos(theta), math.sin(theta)
    np.testing.assert_allclose(out_of_plane, shape * np.array([[c], [c], [-s]]), atol=1e-6)
    np.testing.assert_allclose(in_plane, shape * np.array([[s], [s], [c]]), atol=1e-6)
    # a rigid turn keeps the mass orthogonal and every frequency
    np.testing.assert_allclose(modes.mass_matrix, np.diag(modes.modal_mass), atol=1e-6 * modes.modal_mass.max())
    np.testing.assert_allclose(coupled_frequencies(modes), np.sort(modes.frequency), rtol=1e-6)


def test_the_nrel_5mw_twisted_modes_match_a_coupled_beam_within_0_1_percent():
    turbine = load_turbine("nrel_5mw")
    modes = blade_modes_of(turbine)
    reference = coupled_beam_frequencies(turbine)
    untwisted = np.sort(modes.frequency)  # flap 1, edge 1, flap 2
    twisted = coupled_frequencies(modes)
    np.testing.assert_allclose(twisted, reference, rtol=1e-3)  # measured 0.03 %, 0.06 %, 0.07 %
    assert np.all(twisted >= reference)  # three fixed shapes: a Rayleigh-Ritz upper bound
    # the twist's own shift (coupled beam: edge −0.36 %, flap 2 +0.27 %) with its sign and within 30 %
    shift, reference_shift = twisted[1:] - untwisted[1:], reference[1:] - untwisted[1:]
    assert reference_shift[0] < 0.0 < reference_shift[1]
    np.testing.assert_allclose(shift, reference_shift, rtol=0.3)


def test_the_twisted_nrel_5mw_blade_stays_within_jonkmans_table_9_1():
    # Jonkman et al. 2009 (NREL/TP-500-38060) Table 9-1, FAST and ADAMS, full system: 1st flap
    # 0.666-0.699 Hz, 1st edge 1.079-1.090 Hz, 2nd flap 1.922-2.021 Hz
    flap1, edge1, flap2 = coupled_frequencies(blade_modes_of(load_turbine("nrel_5mw")))
    assert 0.666 <= flap1 <= 0.699 and 1.079 <= edge1 <= 1.090 and 1.922 <= flap2 <= 2.021


def test_the_flap_mode_has_the_in_plane_tip_component_the_prototype_measured():
    # tools/structural_twist_estimate.py: flap 1's tip moves 0.12 in plane per unit out of plane
    # (StrcTwst 13.3° at the root, 0 at the tip); flap 2 the other way
    modes = blade_modes_of(load_turbine("nrel_5mw"))
    out_of_plane, in_plane, _, _ = mode_components_at(modes, [modes.length])
    assert in_plane[0, 0] == pytest.approx(0.1226, abs=5e-4)
    assert in_plane[1, 0] < 0.0 and out_of_plane[2, 0] < 0.0


def test_rotating_untwisted_the_coupled_modes_are_southwells_but_for_the_flap_modes_cross_term():
    # untwisted the only coupling left is the tension's between flap 1 and flap 2 (882 kg against
    # 1594 and 3251 kg on the diagonal): second order, 0.07 % on flap 1 at 12.1 rpm
    modes = blade_modes_of(load_turbine("nrel_5mw", [("blade.structural_twist", [])]))
    speed = 12.1 * math.pi / 30.0
    assert modes.centrifugal_matrix[0, 2] == modes.centrifugal_matrix[1, 2] == 0.0
    np.testing.assert_array_equal(np.diag(modes.centrifugal_matrix), modes.centrifugal_stiffness)
    np.testing.assert_allclose(coupled_frequencies(modes, speed), np.sort(rotating_frequencies(modes, speed)),
                               rtol=1e-3)  # fmt: skip


def test_a_zero_twist_gives_the_untwisted_centrifugal_stiffness_within_0_1_percent():
    untwisted = blade_modes_of(load_turbine("nrel_5mw", [("blade.structural_twist", [])]))
    zero = blade_modes_of(load_turbine("nrel_5mw", [("blade.structural_twist", [0.0] * 49)]))
    assert zero.twisted
    np.testing.assert_allclose(zero.centrifugal_matrix, untwisted.centrifugal_matrix,
                               atol=1e-3 * untwisted.centrifugal_matrix.max())  # fmt: skip


@pytest.mark.parametrize("rpm", [9.17, 12.1])
def test_the_rotating_twisted_modes_match_the_rotating_coupled_beam(rpm):
    turbine = load_turbine("nrel_5mw")
    speed = rpm * math.pi / 30.0
    reference = coupled_beam_frequencies(turbine, rotor_speed=speed)
    # measured 0.04 %, 0.06 %, 0.07 %; the untwisted modes are 0.3 % off on the edge mode
    np.testing.assert_allclose(coupled_frequencies(blade_modes_of(turbine), speed), reference, rtol=1e-3)
    untwisted = blade_modes_of(load_turbine("nrel_5mw", [("blade.structural_twist", [])]))
    assert abs(rotating_frequencies(untwisted, speed)[2] / reference[1] - 1.0) > 2e-3


def test_the_uncoupling_basis_diagonalises_mass_and_stiffness_and_keeps_the_frequencies():
    modes = blade_modes_of(load_turbine("nrel_5mw"))
    basis = uncoupling_basis(modes)
    mass = basis.T @ modes.mass_matrix @ basis
    stiffness = basis.T @ np.diag(modes.modal_stiffness) @ basis
    np.testing.assert_allclose(mass - np.diag(np.diag(mass)), 0.0, atol=1e-9 * mass.max())
    np.testing.assert_allclose(stiffness - np.diag(np.diag(stiffness)), 0.0, atol=1e-9 * stiffness.max())
    np.testing.assert_array_equal(np.diag(basis), 1.0)  # each mode keeps its name: flap 1, flap 2, edge 1
    frequencies = np.sqrt(np.diag(stiffness) / np.diag(mass)) / (2.0 * math.pi)
    np.testing.assert_allclose(np.sort(frequencies), coupled_frequencies(modes), rtol=1e-12)
    # flap 2 and edge mix most (the mass's cross term −131 kg): 0.13 and −0.11
    assert abs(basis[2, 1]) > 0.1 and abs(basis[1, 2]) > 0.1


def test_untwisted_the_uncoupling_basis_is_the_identity():
    modes = blade_modes_of(load_turbine("nrel_5mw", [("blade.structural_twist", [])]))
    np.testing.assert_array_equal(uncoupling_basis(modes), np.eye(3))
