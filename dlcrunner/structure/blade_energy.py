"""The blade room's energy: the modes' kinetic and strain energy, the weight's potential, the cross terms.

Python functions over recorded states (the layout of :mod:`.blades`) for the energy ledger of
:mod:`dlcrunner.structure.energy` and its tests; not used in the time loop. Each mode's
out-of-plane (``s_j``, ``S_j``) and in-plane (``e_j``) participations enter as
:class:`~dlcrunner.structure.blades.BladeModel` holds them, so untwisted and twisted modes share
the same expressions.

References
----------
.. [1] J. M. Jonkman, M. L. Buhl, *FAST User's Guide*, NREL/EL-500-38230, 2005 (ElastoDyn blade modes).
"""

from __future__ import annotations

import math

import numpy as np

from dlcrunner.structure.blades import EDGE, N_BLADE_MODES, BladeModel

__all__ = [
    "blade_dissipation_power",
    "blade_energy",
    "blade_gravity_potential",
    "blade_rotation_kinetic_coupling",
    "blade_stiffness",
    "blade_tower_kinetic_coupling",
]

DISPLACEMENT, VELOCITY = 0, 1


def _modal_arrays(state, blades: BladeModel):
    """Displacements and velocities (..., n_blades, 3) of a blade state (..., n_blades × 9) [m, m/s]."""
    state = np.asarray(state, dtype=float)
    shaped = state.reshape(state.shape[:-1] + (blades.n_blades, N_BLADE_MODES, 3))
    return shaped[..., DISPLACEMENT], shaped[..., VELOCITY]


def blade_stiffness(rotor_speed, blades: BladeModel):
    """Modal stiffness ``k0_j + Ω² k_cf,j`` (…, 3) at ``rotor_speed`` [rad/s] (any shape) [N/m]."""
    omega = np.asarray(rotor_speed, dtype=float)[..., None]
    return blades.stiffness + omega**2 * blades.centrifugal


def blade_energy(state, rotor_speed, blades: BladeModel):
    """Kinetic plus strain energy of the blade room's modes (flaps and asymmetric edges) [J].

    Parameters
    ----------
    state : array_like, shape (..., n_blades × 9)
        Blade states (the room's layout) [m, m/s, m/s^2].
    rotor_speed : array_like, shape (...)
        Rotor speed of the centrifugal stiffening [rad/s].
    blades : BladeModel
        The record [SI].

    Returns
    -------
    ndarray or float
        ``Σ_b Σ_j ½ m_j q̇_bj² + ½ (k0_j + Ω² k_cf,j) q_bj²`` [J].

    Notes
    -----
    The edge entries are the asymmetric parts ``a_b = q_edge,b − q_c`` (they sum to zero over the
    blades), so the collective edge's energy is the drivetrain's
    (:func:`dlcrunner.drivetrain.edge_coupling.collective_edge_energy`) and there is no cross
    term. ``½ Ω² k_cf q²`` is the work of the centrifugal tension (Southwell); the weight's
    potential is :func:`blade_gravity_potential`.
    """
    q, rate = _modal_arrays(state, blades)
    stiffness = blade_stiffness(rotor_speed, blades)[..., None, :]
    return 0.5 * np.sum(blades.modal_mass * rate**2 + stiffness * q**2, axis=(-2, -1))


def blade_dissipation_power(state, blades: BladeModel):
    """Power of the blade room's structural damping ``Σ c_j q̇_bj²`` [W] for states (..., n_blades × 9)."""
    _, rate = _modal_arrays(state, blades)
    return np.sum(blades.damping * rate**2, axis=(-2, -1))


def blade_gravity_potential(state, collective_deflection, azimuth, blades: BladeModel):
    """Potential energy of the weight on the edge and flap deflections [J].

    ``V = −g cos τ Σ_b sin ψ_b Σ_j e_j q_bj − Σ_b (g·n)_b Σ_j s_j q_bj`` (edge ``q_b = a_b + q_c``) with the flap
    direction's weight ``(g·n)_b = −g sin τ cos β + g cos τ sin β cos ψ_b``;
    ``collective_deflection`` q_c [m] and ``azimuth`` of blade 1 [rad] broadcast with the
    state's leading axes. The forces ``−∂V/∂q`` are the room's; ``V`` also changes with the
    azimuth, ``∂V/∂ψ Ω``: the deflected blades' weight moment about the shaft, which the
    drivetrain receives (:func:`edge_gravity_torque`).
    """
    q, _ = _modal_arrays(state, blades)
    q = q.copy()
    psi = np.asarray(azimuth, dtype=float)[..., None] + 2.0 * math.pi * np.arange(blades.n_blades) / blades.n_blades
    q[..., EDGE] += np.asarray(collective_deflection, dtype=float)[..., None]
    flap_weight = blades.shaft_gravity * blades.cone_cos + blades.gravity_factor * blades.cone_sin * np.cos(psi)
    in_plane = np.sum(blades.in_plane_participation * q, axis=-1)
    out_of_plane = np.sum(blades.mass_participation * q, axis=-1)
    return -np.sum(blades.gravity_factor * np.sin(psi) * in_plane + flap_weight * out_of_plane, axis=-1)


def blade_rotation_kinetic_coupling(state, rotor_speed, blades: BladeModel):
    """Cross kinetic energy of the blade room's modes and the rotor's rotation [J].

    ``Ω Σ_b Σ_j T_j q̇_bj`` with ``T_j = ∫ μ r a_y,j dx`` (``rotation_participation``: the twisted flap
    modes' in-plane moment about the axis; zero untwisted, and the edge's is the collective edge's,
    :func:`dlcrunner.drivetrain.edge_coupling.collective_edge_energy`) for blade states
    (..., n_blades × 9) and ``rotor_speed`` Ω [rad/s] broadcasting with their leading axes.
    """
    _, rate = _modal_arrays(state, blades)
    return np.asarray(rotor_speed, dtype=float) * np.sum(blades.rotation_participation * rate, axis=(-2, -1))


def blade_tower_kinetic_coupling(state, collective_rate, azimuth, interface_rate, blades: BladeModel):
    """Cross kinetic energy of the blade modes and the tower top [J].

    ``Σ_b Σ_j q̇_bj g_bj · ẏ`` (:mod:`.blade_tower`) with ``interface_rate = (ẏ_s, ẏ_t, ẏ_l)``: the
    hub's velocity along the shaft [m/s], the top's tilt rate [rad/s] and the hub's lateral
    velocity towards −y [m/s]: ``Σ_b (s_1 q̇_b1 + s_2 q̇_b2) ẏ_s + (S_1 q̇_b1 + S_2 q̇_b2) cos ψ_b ẏ_t
    + s_e (q̇_c + ȧ_b) cos ψ_b ẏ_l`` untwisted; twisted every mode has all three terms, with its
    out-of-plane ``s_j``, ``S_j`` and in-plane ``e_j`` participations.
    """
    _, rate = _modal_arrays(state, blades)
    rate = rate.copy()
    rate[..., EDGE] += np.asarray(collective_rate, dtype=float)[..., None]
    v_s, w_t, v_l = (np.asarray(v, dtype=float) for v in interface_rate)
    cos = np.cos(np.asarray(azimuth, dtype=float)[..., None] + 2.0 * math.pi * np.arange(blades.n_blades)
                 / blades.n_blades)  # fmt: skip
    shaft = np.sum(blades.mass_participation * rate, axis=(-2, -1))
    tilt = np.sum(np.sum(blades.axis_participation * rate, axis=-1) * cos, axis=-1)
    lateral = np.sum(np.sum(blades.in_plane_participation * rate, axis=-1) * cos, axis=-1)
    return shaft * v_s + tilt * w_t + lateral * v_l
