"""The blades' and the tower's modes coupled through one kinetic energy, stepped implicitly (structure.blade_tower).

The NREL 5 MW parked (blade 1 up), no air, structural damping off: the coupled step of the time
loop (:func:`solve_interface`, then the tower's exact step and the blades' trapezoidal step) as a
linear map of the structural state.

* it neither gains nor loses energy: every eigenvalue of the step map on the unit circle (to
  1e-9), at Δt = 0.01, 0.02 and 0.05 s (exchanging accelerations instead of impulses, the
  blades' Newmark force ``−g · ÿ_n+1``, grew by 1e-3 per step at 0.01 s);
* its frequencies converge, at second order in the step, to those of the mass matrix of the one
  kinetic energy of module notes (tower modes with the rigid rotor-nacelle body, each blade's
  modes, the cross terms ``g_bj L``);
* the 2nd fore-aft tower mode of that mass matrix is the full-system model's (``dlc modes``,
  Jonkman's Table 9-1: 2.90 Hz) within 1 %; without the tilt coupling (the blades' rigid tilt
  inertia on the top and the flap modes feeling only its translation) it is 2.42 Hz.
"""

import math

import numpy as np
import pytest
import scipy.linalg
from numba import njit

from dlcrunner.aero.blade_rotor import rotor_load_size
from dlcrunner.io.templates import load_turbine
from dlcrunner.structure.blade_tower import blade_tower_coupling, solve_interface
from dlcrunner.structure.blades import blade_model, step_blades
from dlcrunner.structure.system_modes import system_modes
from dlcrunner.structure.tower import FORE_AFT, step_tower, tower_model

UNDAMPED = [("tower.damping_ratio", 0.0), ("blade.damping_ratio", 0.0), ("solver.output_step", 0.1)]


@njit(cache=True)
def _step(tower_state, blade_state, loads, models, dt):
    """One coupled structural step of the time loop (no air, parked)."""
    tower, blades, coupling = models
    n = tower_state.shape[0] // 2
    forces, inputs, scratch = np.empty(n), np.empty(n), np.empty(2 * n)
    f_s, m_b, f_l, _, d_s, d_t, d_l, _ = solve_interface(
        tower_state, blade_state, (0.0, 0.0, 0.0, 0.0), loads, 0.0, 0.0, (tower, blades, coupling), forces, dt
    )  # the rotor held: no rotor response
    step_tower(tower_state, f_s, m_b, -f_l, 0.0, tower, inputs, scratch)
    change = (d_s, d_t, d_l, 0.0)
    step_blades(blade_state, loads, 0.0, 0.0, change, blades, dt)


def records(dt, overrides=UNDAMPED):
    turbine = load_turbine("nrel_5mw", [("solver.time_step", dt), *overrides])
    tower = tower_model(turbine, None, dt)
    blades, _ = blade_model(turbine)
    return tower, blades, blade_tower_coupling(tower)


def step_map(dt):
    """The step's matrix on the state (tower q, q̇; blades q, q̇, own acceleration), less its affine part (the weight)."""
    tower, blades, coupling = records(dt)
    n_tower, n_blades = 2 * tower.modal_mass.shape[0], 9 * blades.n_blades
    loads = np.zeros(rotor_load_size(blades.n_blades))

    def step(z):
        t, b = z[:n_tower].copy(), z[n_tower:].copy()
        _step(t, b, loads, (tower, blades, coupling), dt)
        return np.concatenate([t, b])

    base = step(np.zeros(n_tower + n_blades))
    return np.stack([step(e) - base for e in np.eye(n_tower + n_blades)], axis=1)


def coupled_matrices(dt=0.01):
    """Mass and stiffness matrices of the one kinetic energy (module notes), parked at blade 1 up."""
    tower, blades, coupling = records(dt)
    rows = []
    for b in range(blades.n_blades):
        c = math.cos(2.0 * math.pi * b / blades.n_blades)
        s, big_s, e = blades.mass_participation, blades.axis_participation, blades.in_plane_participation
        rows += [[s[j], big_s[j] * c, e[j] * c] for j in range(3)]
    cross = np.array(rows) @ coupling.interface_gain
    mass = np.block([[tower.mass_matrix, cross.T], [cross, np.diag(np.tile(blades.modal_mass, blades.n_blades))]])
    stiffness = scipy.linalg.block_diag(tower.stiffness_matrix, np.diag(np.tile(blades.stiffness, blades.n_blades)))
    return tower, mass, stiffness


def frequencies(mass, stiffness):
    return np.sort(np.sqrt(scipy.linalg.eigh(stiffness, mass, eigvals_only=True))) / (2.0 * math.pi)


@pytest.mark.parametrize("dt", [0.01, 0.02, 0.05])
def test_the_implicit_step_neither_gains_nor_loses_energy(dt):
    radius = np.abs(np.linalg.eigvals(step_map(dt)))
    assert radius.max() < 1.0 + 1e-9


def step_frequencies(dt):
    """The oscillating eigenvalues' frequencies of the step map [Hz], sorted (each pair once)."""
    values = np.linalg.eigvals(step_map(dt))
    values = values[(np.abs(values) > 0.5) & (np.imag(values) > 1e-12)]
    return np.sort(np.angle(values)) / (2.0 * math.pi * dt)


def test_the_steps_frequencies_converge_at_second_order_to_the_coupled_mass_matrix():
    _, mass, stiffness = coupled_matrices()
    exact = frequencies(mass, stiffness)
    errors = [np.max(np.abs(step_frequencies(dt) / exact - 1.0)) for dt in (0.01, 0.005)]
    assert errors[1] < 1e-3
    assert errors[0] / errors[1] == pytest.approx(4.0, rel=0.1)


def test_the_coupled_second_fore_aft_tower_mode_is_the_full_system_models():
    tower, mass, stiffness = coupled_matrices()
    coupled = frequencies(mass, stiffness)
    reported = {m.name: m.frequency for m in system_modes(load_turbine("nrel_5mw"), locked_generator=True)}
    expected = reported["tower 2nd fore-aft"]
    nearest = coupled[np.argmin(np.abs(coupled - expected))]
    assert nearest == pytest.approx(expected, rel=0.01)
    assert expected == pytest.approx(2.90, rel=0.01)  # Jonkman 2009, Table 9-1
    # the tower alone with the blades' rigid tilt inertia on its top: the tilt coupling is what lifts it
    fore_aft = np.ix_(tower.direction == FORE_AFT, tower.direction == FORE_AFT)
    alone = frequencies(tower.mass_matrix[fore_aft], tower.stiffness_matrix[fore_aft])
    assert alone[1] == pytest.approx(2.42, rel=0.01)
