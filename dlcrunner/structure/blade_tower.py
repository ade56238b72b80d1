"""The blades' modes and the tower's modes coupled through the mass matrix, both ways, implicitly.

Contract: the parameter record :class:`BladeTowerCoupling`, its builder
:func:`blade_tower_coupling` from the tower room's record, and the numba function
:func:`solve_interface` (one small linear solve per step); ``interface_gain @ q̇_t`` are the
interface velocities.

**Kinetic energy.** A blade point at distance ``r`` from the rotor axis, on blade ``b`` at azimuth
``ψ_b`` (0 = up), deflected by ``φ_j q_bj`` along the shaft (flap) moves, with the tower top's
fore-aft translation ``u`` and tilt ``θ_y``, along the shaft by ``u cos τ + θ_y (z_h cos τ −
x_h sin τ + r cos ψ_b)`` (shaft tilt ``τ``, apex ``(x_h, z_h)`` above the top; the rotor plane's
"up" ``(−sin τ, cos τ)`` keeps ``r cos ψ_b`` free of ``τ``); an edge deflection (in the plane,
tangential) moves with the hub's side-to-side translation towards −y ``v + z_h θ_x`` by
``cos ψ_b``. So the cross kinetic energy is ``Σ_b Σ_j q̇_bj g_bj · ẏ`` with the **interface
velocities** ``y = L q_t`` of the tower modes ``q_t``::

    y = (hub along the shaft, tilt, hub lateral towards −y),
    L_0k = φ_k cos τ + φ_k' (z_h cos τ − x_h sin τ),   L_1k = φ_k',   L_2k = φ_k + z_h φ_k'
    (fore-aft modes in the first two rows, side-to-side in the third),
    g_bj = (s_j, S_j cos ψ_b, 0) for flap j,   g_be = (0, 0, s_e cos ψ_b) for the edge,

``s_j = ∫ μ φ_j dx`` (``mass_participation``), ``S_j = ∫ μ r φ_j dx`` (``axis_participation``).
Lagrange's equations with this one kinetic energy give both couplings: the blades feel
``−g_bj · ÿ`` and the tower's modes ``−Lᵀ Σ g_bj q̈_bj``, i.e. a hub force along the shaft
``f_s = −Σ s_j q̈_bj``, a tilt moment ``M_b = −Σ S_j cos ψ_b q̈_bj`` and a lateral force towards −y
``f_l = −s_e Σ ä_b cos ψ_b`` (the collective edge drops out: ``Σ_b cos ψ_b = 0``). With it, the
blades' rigid tilt inertia belongs to the rotor-nacelle body (:mod:`.rna`).

The precone ``β`` turns the flap direction by ``−sin β`` into the radial: it adds
``−sin β cos ψ_b s_j (x_h φ_k' …)``, about ``sin β x_h / r̄ ≈ 0.5 %`` of ``S_j φ_k'`` for the NREL
5 MW, left out; so are the azimuth's rate in ``g`` (``ġ q̇_b ẏ`` terms, of order ``Ω/ω`` of the
coupling's; their power is the rotor's, quantified in the energy balance) and the weight's
change of direction with the tilt (second order).

**The rotation.** A twisted flap mode moves in the rotor plane too (``a_y,j``), so it also carries
the moment participation ``T_j = ∫ μ r a_y,j dx`` about the rotor axis: the cross kinetic energy
``Ω Σ_b Σ_j T_j q̇_bj`` (:func:`dlcrunner.structure.blade_energy.blade_rotation_kinetic_coupling`)
gives the modes ``−T_j Ω̇`` and the rotor ``−Σ_b Σ_j T_j q̈_bj``, as the collective edge's ``S``
does in the drivetrain's own system (:mod:`dlcrunner.drivetrain.edge_coupling`). The rotor speed is
the interface's fourth coordinate (``g_bj,4 = T_j`` for the flap modes, 0 for the asymmetric edge,
whose sum over the blades vanishes), its mobility the drivetrain's exact step (``ΔΩ = ΔΩ_0 + t_Ω τ``,
:func:`dlcrunner.drivetrain.room.rotor_speed_response`), so the same implicit exchange conserves
it. Left out: the nacelle's roll rate on the flap modes (the collective edge sees it).

**Implicit step.** The tower is stepped exactly for generalised forces held over the step, so
its modal velocities at the step's end are linear in them, ``q̇_n+1 = Φ_v x_n + Γ_v Q``. Each
blade mode is stepped by the trapezoidal rule (Newmark's average acceleration) in momentum
form, ``m_j Δq̇_bj = ½Δt (R_n + R_n+1) − g_bj · Δẏ`` (:func:`dlcrunner.structure.blades.step_blades`):
the tower's motion reaches it as the impulse of the interface's velocity change ``Δẏ`` over the
step, and the tower receives, held over the step, the blades' impulse ``f = −Σ g_bj Δq̇_bj / Δt``.
Both are linear: ``f = f_0 + P Δẏ`` (:func:`dlcrunner.structure.blades.blade_interface_response`)
and ``Δẏ = Δẏ_0 + T f`` (``T = L Γ_v Lᵀ``), so one 3 × 3 solve per step,
``(I − T P) Δẏ = Δẏ_0 + T f_0``, makes both sides exchange equal and opposite impulses. Their
cross work per step is then ``−Σ g_bj (q̄̇_bj Δẏ + Δq̇_bj ȳ̇)`` = ``−Δ(Σ g_bj q̇_bj ẏ)`` (with ``ȳ̇``
the step's mean interface velocity; the tower's exact step makes it the true mean, the blades'
rule the endpoints' mean, which differ by ``O(Δt²)``): the scheme conserves the coupled kinetic
energy, so it is stable where an explicit exchange is not (the blades' tilt inertia is 2.5 times
the rest of the 2nd fore-aft mode's at the top; once per step it diverged at 0.01 s). Exchanging
accelerations instead (the blades' Newmark force ``−g · ÿ_n+1``) lags the coupling by half a
step and grows by ``O(Δt²)`` per step.

References
----------
.. [1] J. M. Jonkman, *Dynamics Modeling and Loads Analysis of an Offshore Floating Wind Turbine*,
   NREL/TP-500-41958, 2007, §4 (ElastoDyn's blade–tower coupling by Kane's method).
.. [2] C. A. Felippa, K. C. Park, C. Farhat, "Partitioned analysis of coupled mechanical
   systems", *Comput. Methods Appl. Mech. Eng.* 190, 2001, 3247–3270 (added-mass instability of
   staggered schemes).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from dlcrunner.structure.blades import blade_interface_response
from dlcrunner.structure.tower import FORE_AFT, TowerModel, generalised_forces

__all__ = ["BladeTowerCoupling", "blade_tower_coupling", "solve_interface"]

SHAFT, TILT, LATERAL = range(3)
"""Order of the interface coordinates: hub along the shaft [m], tilt [rad], hub lateral towards −y [m]."""


class BladeTowerCoupling(NamedTuple):
    """The tower's side of the blade–tower interface for one step (module notes)."""

    interface_gain: np.ndarray  # [-, 1/m, -] L (3, n): interface coordinates of the tower modes
    velocity_transition: np.ndarray  # [1/s, -] Φ_v (n, 2n): the modal velocities' rows of the transition
    velocity_gain: np.ndarray  # [s/kg] Γ_v (n, n): … of the input gain
    mobility: np.ndarray  # [s/kg, s/(kg m), s/(kg m^2)] T = L Γ_v Lᵀ (3, 3): Δẏ per held interface load


def blade_tower_coupling(tower: TowerModel) -> BladeTowerCoupling:
    """The interface matrices of the tower room's record (module notes).

    Parameters
    ----------
    tower : TowerModel
        The tower room's record for the loop's time step [SI].

    Returns
    -------
    BladeTowerCoupling
        ``L``, ``Φ_v``, ``Γ_v`` and ``T = L Γ_v Lᵀ`` [SI].

    Notes
    -----
    The modal velocities at the end of the exact zero-order-hold step are
    ``q̇_n+1 = Φ_v x_n + Γ_v Q``, the velocity rows of ``x_n+1 = Φ x_n + Γ Q``; so the interface's
    velocity change is ``Δẏ = L (Φ_v x_n + Γ_v Q − q̇_n)``, and the blades' held loads ``f`` enter
    as ``Q = Q_ext + Lᵀ f``.
    """
    n = tower.modal_mass.shape[0]
    fore_aft = tower.direction == FORE_AFT
    gain = np.zeros((3, n))
    arm = tower.shaft_height * tower.shaft_cos - tower.apex_downwind * tower.shaft_sin  # z_h cos τ − x_h sin τ
    gain[SHAFT] = np.where(fore_aft, tower.top_shape * tower.shaft_cos + tower.top_slope * arm, 0.0)
    gain[TILT] = np.where(fore_aft, tower.top_slope, 0.0)
    gain[LATERAL] = np.where(fore_aft, 0.0, tower.top_shape + tower.shaft_height * tower.top_slope)
    velocity_gain = tower.input_gain[1::2, :]
    return BladeTowerCoupling(
        interface_gain=np.ascontiguousarray(gain),
        velocity_transition=np.ascontiguousarray(tower.transition[1::2, :]),
        velocity_gain=np.ascontiguousarray(velocity_gain),
        mobility=np.ascontiguousarray(gain @ velocity_gain @ gain.T),
    )


@njit(cache=True, inline="always")
def _free_change(state, forces, coupling):
    """``Δẏ_0 = L (Φ_v x_n + Γ_v Q − q̇_n)``: the interface's velocity change over the step without the blades."""
    gain, transition, velocity_gain = coupling.interface_gain, coupling.velocity_transition, coupling.velocity_gain
    shaft = tilt = lateral = 0.0
    for k in range(gain.shape[1]):
        change = -state[2 * k + 1]
        for i in range(state.shape[0]):
            change += transition[k, i] * state[i]
        for i in range(forces.shape[0]):
            change += velocity_gain[k, i] * forces[i]
        shaft += gain[SHAFT, k] * change
        tilt += gain[TILT, k] * change
        lateral += gain[LATERAL, k] * change
    return shaft, tilt, lateral


@njit(cache=True, inline="always")
def _row_times(matrix, i, vector):
    """``(A v)_i`` for a 3-column ``matrix`` and a 3-tuple ``vector``."""
    return matrix[i, 0] * vector[0] + matrix[i, 1] * vector[1] + matrix[i, 2] * vector[2]


@njit(cache=True, inline="always")
def _solve3(a, b):
    """``x`` of ``a x = b`` for a 3 × 3 ``a`` (nested tuples) and a 3-tuple ``b``, by Cramer's rule."""
    (a00, a01, a02), (a10, a11, a12), (a20, a21, a22) = a
    b0, b1, b2 = b
    c00, c01, c02 = a11 * a22 - a12 * a21, a12 * a20 - a10 * a22, a10 * a21 - a11 * a20
    det = a00 * c00 + a01 * c01 + a02 * c02
    x0 = (b0 * c00 + a01 * (a12 * b2 - b1 * a22) + a02 * (b1 * a21 - a11 * b2)) / det
    x1 = (a00 * (b1 * a22 - a12 * b2) + b0 * c01 + a02 * (a10 * b2 - b1 * a20)) / det
    x2 = (a00 * (a11 * b2 - b1 * a21) + a01 * (b1 * a20 - a10 * b2) + b0 * c02) / det
    return x0, x1, x2


@njit(cache=True, inline="always")
def solve_interface(tower_state, blade_state, hub_loads, loads, azimuth, rotor_speed, models, forces, dt,
                    rotor_response=(0.0, 0.0)):  # fmt: skip
    """The blades' loads on the hub and the rotor and the interface accelerations of one implicit step (module notes).

    Parameters
    ----------
    tower_state, blade_state : ndarray
        One instance's tower and blade states at the step start [SI].
    hub_loads : tuple of float
        The other loads on the tower held over the step: thrust [N], tilt moment [N m], lateral
        force (+y) [N], roll reaction [N m] (:func:`dlcrunner.structure.tower.generalised_forces`).
    loads : ndarray
        The rotor room's loads (the blades' modal forces) [N].
    azimuth, rotor_speed : float
        Blade 1's azimuth [rad] (or the step's table of :func:`dlcrunner.structure.blade_angles.blade_angles_of`)
        and the rotor speed [rad/s] at the step start.
    models : tuple
        ``(tower, blades, coupling)`` records.
    forces : ndarray, shape (n,)
        Scratch of the tower modes' number.
    dt : float
        Time step [s].
    rotor_response : tuple of float
        ``(ΔΩ_0, t_Ω)``: the drivetrain's rotor-speed change over the step without the blades'
        torque [rad/s] and its change per held torque [rad/(s N m)]
        (:func:`dlcrunner.drivetrain.room.rotor_speed_response`).

    Returns
    -------
    tuple of float
        ``(f_s, M_b, f_l, τ, Δẏ_s, Δẏ_t, Δẏ_l, ΔΩ)``: the blades' force along the shaft [N], tilt
        moment [N m] and lateral force towards −y [N] on the hub and their torque on the rotor
        [N m], held over the step, and the interface's and the rotor speed's change over it [m/s,
        rad/s, m/s, rad/s] for :func:`dlcrunner.structure.blades.step_blades`.

    Notes
    -----
    The rotor is the fourth interface coordinate (the twisted flap modes' in-plane moment
    participation ``T_j``): ``ΔΩ = ΔΩ_0 + t_Ω τ`` with ``τ = f_r + p_r · Δẏ + p_rr ΔΩ``, eliminated
    first, ``ΔΩ = c + d · Δẏ`` with ``c = (ΔΩ_0 + t_Ω f_r) / (1 − t_Ω p_rr)``,
    ``d = t_Ω p_r / (1 − t_Ω p_rr)``, so the tower's 3 × 3 solve takes ``f_0 + p_r c`` and
    ``P + p_r dᵀ``; untwisted ``p_r`` and ``f_r`` are zero and the solve is the tower's alone.
    """
    tower, blades, coupling = models
    thrust, tilt_moment, lateral_force, roll_moment = hub_loads
    generalised_forces(tower, thrust, tilt_moment, lateral_force, roll_moment, forces)
    free = _free_change(tower_state, forces, coupling)
    f0, p, f_r, (p_sr, p_tr, p_lr, p_rr) = blade_interface_response(blade_state, loads, azimuth, rotor_speed, blades,
                                                                     dt)  # fmt: skip
    free_speed, speed_mobility = rotor_response
    pivot = 1.0 - speed_mobility * p_rr
    c = (free_speed + speed_mobility * f_r) / pivot
    d = speed_mobility * p_sr / pivot, speed_mobility * p_tr / pivot, speed_mobility * p_lr / pivot
    f0 = f0[0] + p_sr * c, f0[1] + p_tr * c, f0[2] + p_lr * c
    (p00, p01, p02), (p10, p11, p12), (p20, p21, p22) = p
    p = ((p00 + p_sr * d[0], p01 + p_sr * d[1], p02 + p_sr * d[2]),
         (p10 + p_tr * d[0], p11 + p_tr * d[1], p12 + p_tr * d[2]),
         (p20 + p_lr * d[0], p21 + p_lr * d[1], p22 + p_lr * d[2]))  # fmt: skip
    t = coupling.mobility
    tf0 = _row_times(t, 0, f0), _row_times(t, 1, f0), _row_times(t, 2, f0)
    (p00, p01, p02), (p10, p11, p12), (p20, p21, p22) = p
    columns = (p00, p10, p20), (p01, p11, p21), (p02, p12, p22)
    c0, c1, c2 = columns
    system = (
        (1.0 - _row_times(t, 0, c0), -_row_times(t, 0, c1), -_row_times(t, 0, c2)),
        (-_row_times(t, 1, c0), 1.0 - _row_times(t, 1, c1), -_row_times(t, 1, c2)),
        (-_row_times(t, 2, c0), -_row_times(t, 2, c1), 1.0 - _row_times(t, 2, c2)),
    )  # (I − T P)
    y = _solve3(system, (free[0] + tf0[0], free[1] + tf0[1], free[2] + tf0[2]))
    f = (f0[0] + p00 * y[0] + p01 * y[1] + p02 * y[2],
         f0[1] + p10 * y[0] + p11 * y[1] + p12 * y[2],
         f0[2] + p20 * y[0] + p21 * y[1] + p22 * y[2])  # fmt: skip
    speed = c + d[0] * y[0] + d[1] * y[1] + d[2] * y[2]
    torque = f_r + p_sr * y[0] + p_tr * y[1] + p_lr * y[2] + p_rr * speed
    return f[0], f[1], f[2], torque, y[0], y[1], y[2], speed
