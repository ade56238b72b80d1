"""The tower room of the time loop: first and second fore-aft and side-to-side bending modes.

Contract (as every kernel room): a parameter record :class:`TowerModel`, its builder
:func:`tower_model` from the validated turbine, the initial state :func:`tower_initial_state`
(steady deflection under the mean loads) and the numba functions :func:`tower_top_motion`,
:func:`step_tower`, :func:`tower_status` and :func:`write_tower_channels`.

Each direction has two generalised coordinates ``q_j`` (unit top displacement, top slope ``φ_j'``)
of :mod:`.tower_shapes`, by ``tower.mode_shapes``: the first two modes of :mod:`.tower_modes`
(``beam``, the default), or ElastoDyn's polynomial shapes (``polynomial``), with the tower's
generalised mass ``m_jk`` and stiffness ``k_jk`` (with gravity) and the rotor-nacelle assembly
(RNA, :mod:`.rna`) as a point mass on top; ``m_jk``, ``k_jk`` are diagonal for the beam's modes
and full within a direction for the polynomials. The RNA is a rigid body on the tower top, so its
centre of mass above the top (``S_z``) and its rotary inertia (``I``) couple the two coordinates
of a direction::

    M q̈ + C q̇ + K q = Q,
    M_jk = m_jk + S_z (φ_j' + φ_k') + I φ_j' φ_k',    K_jk = k_jk − g S_z φ_j' φ_k',

``I`` the RNA's tilt inertia about the top fore-aft (the rigid blades' included: their flap modes
couple to the tilt through the mass matrix, :mod:`.blade_tower`) and its roll inertia (rotor spin
left out) side-to-side, ``−g S_z`` the
weight of the raised centre of mass (P-Δ above the top; the tower's own and the top mass's are
in ``k_jk``), ``C`` the damping, diagonal (:func:`.tower_shapes.tower_dampers`: ``2 ζ √(k_jj m_jj)`` for the beam,
ElastoDyn's stiffness-proportional damper of the tower alone for its polynomials). The external loads on the RNA
(the rotor's thrust ``T`` along the tilted shaft, its tilt moment ``M_t`` and lateral force
``F_y`` at the apex ``(x_h, z_h)``, the drivetrain's roll reaction ``R`` about the shaft, the
rotor's yaw moment ``M_z`` about the hub's z axis, and the weight) give

* fore-aft ``Q_j = T cos τ + φ_j' (M_t + z_h T cos τ − x_h T sin τ + g S_x)``,
* side-to-side (coordinate towards −y, positive with the roll moment)
  ``Q_j = −F_y + φ_j' (R cos τ − M_z sin τ − z_h F_y)``,

``τ`` the shaft tilt, ``g S_x`` the weight's moment about the top (negative for an RNA whose
centre of mass is upwind). The hub's z axis is tilted with the shaft, ``(−sin τ, 0, cos τ)``, so
a yaw moment of the rotor (its aerodynamic one and the blades' modal inertia and centrifugal
share, :func:`dlcrunner.structure.blade_hub.blade_hub_yaw`) rolls the top by ``−M_z sin τ`` (0.087
of it for the NREL 5 MW): the rooms take both moments about the hub as one roll input, the
moment about the shaft ``R − M_z tan τ`` (:func:`hub_roll_moment`), whose share ``cos τ`` is the roll.
ElastoDyn's ``YawBrMxp`` carries it: in the same-box run at 8 m/s
``YawBrMxp − RotTorq cos τ`` is 0.082 times the low-speed shaft's yaw moment (correlation 0.98),
most of its 3P content (docs/tower-top-loads.md). All is stepped exactly for loads held over the step (zero-order
hold). The rotor sees the hub's velocities in its relative wind (the top's translation plus
its rotation times ``z_h``) and each element the top's tilt and roll rates times its distance
from the hub (:func:`tower_top_velocity`), so aerodynamic damping arises by itself.

**Tower-top loads** (ElastoDyn's ``YawBr*p``, the RNA on the tower, in the frame that turns with
the top) come from the RNA's equilibrium (d'Alembert), with the top's translation ``a`` and
angular acceleration ``α`` and rotation ``θ``::

    Fx = T cos τ + m g θ_y − m a_fa − S_z α_y,        Fy = F_y − m g θ_x + m a_ss + S_z α_x,
    Fz = T sin τ − m g + S_x α_y,
    Mx = R cos τ − M_z sin τ − z_h F_y + g S_z θ_x − S_z a_ss − I_x α_x,
    My = M_t + z_h T cos τ − x_h T sin τ + g (S_x + S_z θ_y) − S_z a_fa − I_y α_y.

The **tower-base moments** are the top loads carried down the tower plus the tower's own
inertia and weight (d'Alembert and P-Δ of its distributed mass, ``S^t_j = Σ m z φ``,
``W^t_j = g Σ m φ`` over the tower alone)::

    TwrBsMyt = My + H Fx' − u_fa Fz − Σ S^t_j q̈_j + Σ W^t_j q_j,
    TwrBsMxt = Mx − H Fy' − u_ss Fz − Σ S^t_j q̈_j + Σ W^t_j q_j,

``Fx' = Fx − m g θ_y`` and ``Fy' = Fy + m g θ_x`` the top forces in the base frame, ``u`` the top
displacements.

Not modelled: torsion and yaw; the RNA's products of inertia (it is symmetric about x–z) and the
rotor's gyroscopic moments; the RNA's centripetal accelerations (second order).

References
----------
.. [1] J. M. Jonkman, M. L. Buhl, *FAST User's Guide*, NREL/EL-500-38230, 2005 (ElastoDyn
   degrees of freedom and output channels ``YawBrFxp`` … ``YawBrMyp``, ``TwrBsMxt``, ``TwrBsMyt``).
.. [2] J. M. Jonkman, *Dynamics Modeling and Loads Analysis of an Offshore Floating Wind Turbine*,
   NREL/TP-500-41958, 2007, §4 (ElastoDyn's tower-top and base loads from Kane's equations).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
import scipy.linalg
from numba import njit

from dlcrunner import status
from dlcrunner.numerics import step_linear_inputs, zero_order_hold
from dlcrunner.structure.rna import rotor_nacelle_body
from dlcrunner.structure.tower_modes import GRAVITY, tower_modes
from dlcrunner.structure.tower_shapes import beam_shapes, tower_dampers, tower_shapes

__all__ = [
    "TowerModel",
    "generalised_forces",
    "hub_roll_moment",
    "modal_state_space",
    "step_tower",
    "tower_dissipation_power",
    "tower_energy",
    "tower_initial_state",
    "tower_model",
    "tower_state_size",
    "tower_status",
    "tower_top_acceleration",
    "tower_top_loads",
    "tower_top_motion",
    "tower_top_rotation",
    "tower_top_velocity",
    "write_tower_channels",
]

N_MODES_PER_DIRECTION = 2
FORE_AFT, SIDE_SIDE = 0, 1
DEFLECTION_LIMIT = 0.2
"""Largest plausible top deflection as a share of the tower height [-]."""
TOP_FX, TOP_FY, TOP_FZ, TOP_MX, TOP_MY, BASE_MY, BASE_MX = range(7)
"""Order of :func:`tower_top_loads`' result."""


class TowerModel(NamedTuple):
    """The tower's modes discretised for one step, with their load coefficients (mode order: fa1, fa2, ss1, ss2)."""

    transition: np.ndarray  # [-] Φ (2n, 2n) of [q_1, q̇_1, q_2, q̇_2, …]
    input_gain: np.ndarray  # [m/N, (m/s)/N] Γ (2n, n) for the generalised forces Q_j [N]
    direction: np.ndarray  # [-] FORE_AFT or SIDE_SIDE per mode (n,)
    top_shape: np.ndarray  # [-] φ_j(H) (n,)
    top_slope: np.ndarray  # [1/m] φ_j'(H) (n,)
    modal_mass: np.ndarray  # [kg] of each mode with the RNA as a point mass (n,)
    modal_stiffness: np.ndarray  # [N/m] (n,)
    modal_damping: np.ndarray  # [N s/m] (n,)
    mass_matrix: np.ndarray  # [kg] M with the RNA's rigid body (n, n)
    mass_inverse: np.ndarray  # [1/kg] M⁻¹ (n, n)
    stiffness_matrix: np.ndarray  # [N/m] K with the raised centre of mass's P-Δ (n, n)
    first_moment: np.ndarray  # [kg m] S^t_j of the tower alone (n,)
    weight_moment: np.ndarray  # [N] W^t_j of the tower alone (n,)
    frequency: np.ndarray  # [Hz] (n,) of the point-mass modes
    hub_height: float  # [m] thrust arm about the tower base
    shaft_height: float  # [m] z_h, the rotor apex above the tower top
    apex_downwind: float  # [m] x_h, the rotor apex downwind of the yaw axis (negative upwind)
    shaft_cos: float  # [-] cos τ
    shaft_sin: float  # [-] sin τ (negative: upwind end up)
    rna_mass: float  # [kg] m
    rna_first_moment_x: float  # [kg m] S_x
    rna_first_moment_z: float  # [kg m] S_z
    rna_tilt_inertia: float  # [kg m^2] I_y about the top
    rna_roll_inertia: float  # [kg m^2] I_x about the top, without the rotor's spin
    height: float  # [m] tower height H


def tower_state_size(tower: TowerModel) -> int:
    """Length of one instance's tower state [-]."""
    return 2 * tower.modal_mass.shape[0]


def _rigid_body_matrices(direction, slope, mass, stiffness, body):
    """``(M, K)`` of the tower's generalised ``mass`` and ``stiffness`` (n, n) with the RNA as a rigid body [kg], [N/m].

    Module notes; the tower's matrices are diagonal for the beam's modes, full within a direction
    for ElastoDyn's polynomial shapes (:mod:`.tower_shapes`).
    """
    n = slope.shape[0]
    m_matrix, k_matrix = np.array(mass, dtype=float), np.array(stiffness, dtype=float)
    for j in range(n):
        for k in range(n):
            if direction[j] != direction[k]:
                continue
            inertia = body.tilt_inertia if direction[j] == FORE_AFT else body.roll_inertia
            m_matrix[j, k] += body.first_moment_z * (slope[j] + slope[k]) + inertia * slope[j] * slope[k]
            k_matrix[j, k] -= GRAVITY * body.first_moment_z * slope[j] * slope[k]
    return m_matrix, k_matrix


def modal_state_space(mass_inverse, stiffness_matrix, damping):
    """Continuous ``(A, B)`` of ``M q̈ + C q̇ + K q = Q`` with the states ``[q_1, q̇_1, q_2, q̇_2, …]``.

    Parameters
    ----------
    mass_inverse : ndarray, shape (n, n)
        M⁻¹ [1/kg].
    stiffness_matrix : ndarray, shape (n, n)
        K [N/m].
    damping : ndarray, shape (n,)
        The modal dampers, C = diag(c) [N s/m].

    Returns
    -------
    state_matrix : ndarray, shape (2n, 2n)
        A [1/s, 1/s^2].
    input_matrix : ndarray, shape (2n, n)
        B [1/kg] for the generalised forces [N].
    """
    n = damping.shape[0]
    state_matrix = np.zeros((2 * n, 2 * n))
    input_matrix = np.zeros((2 * n, n))
    state_matrix[0::2, 1::2] = np.eye(n)
    state_matrix[1::2, 0::2] = -mass_inverse @ stiffness_matrix
    state_matrix[1::2, 1::2] = -mass_inverse * damping[None, :]
    input_matrix[1::2, :] = mass_inverse
    return state_matrix, input_matrix


def tower_model(turbine, case, time_step: float, added_roll_inertia: float = 0.0,
                n_modes: int = N_MODES_PER_DIRECTION) -> TowerModel:  # fmt: skip
    """The first ``n_modes`` fore-aft and side-to-side modes of ``turbine.tower`` for ``time_step`` [s].

    ``added_roll_inertia`` [kg m^2] is the drivetrain's share of the nacelle's roll inertia about the
    shaft (:func:`dlcrunner.drivetrain.room.nacelle_roll_moment`; a rigid gearing's), added to the
    rotor-nacelle assembly's roll inertia about the top's x axis.
    """
    tower = turbine.tower
    if tower.mode_shapes == "beam":
        blocks = [_beam_block(tower, stiffness, n_modes) for stiffness in (tower.fore_aft_stiffness,
                                                                          tower.side_side_stiffness)]  # fmt: skip
    else:
        if n_modes > N_MODES_PER_DIRECTION:
            raise ValueError(f"tower.mode_shapes = {tower.mode_shapes!r} has {N_MODES_PER_DIRECTION} shapes per "
                             f"direction; {n_modes} asked")  # fmt: skip
        blocks = [_truncated(tower_shapes(tower, tower.top_mass, d), n_modes) for d in ("fore_aft", "side_side")]
    direction = np.array([FORE_AFT] * n_modes + [SIDE_SIDE] * n_modes, dtype=np.int64)
    body = rotor_nacelle_body(turbine)  # the blades' rigid tilt inertia with it: their modes couple to the tilt
    body = body._replace(roll_inertia=body.roll_inertia + added_roll_inertia * math.cos(body.shaft_tilt) ** 2)
    slope = np.concatenate([b.top_slope for b in blocks])
    tower_mass = scipy.linalg.block_diag(*[b.mass for b in blocks])
    tower_stiffness = scipy.linalg.block_diag(*[b.stiffness for b in blocks])
    mass, stiffness = np.diag(tower_mass).copy(), np.diag(tower_stiffness).copy()
    damping = np.concatenate([tower_dampers(tower, d, b) for d, b in zip(("fore_aft", "side_side"), blocks,
                                                                         strict=True)])  # fmt: skip
    mass_matrix, stiffness_matrix = _rigid_body_matrices(direction, slope, tower_mass, tower_stiffness, body)
    mass_inverse = np.linalg.inv(mass_matrix)
    state_matrix, input_matrix = modal_state_space(mass_inverse, stiffness_matrix, damping)
    transition, input_gain = zero_order_hold(state_matrix, input_matrix, time_step)
    tilt = body.shaft_tilt
    return TowerModel(
        transition=np.ascontiguousarray(transition),
        input_gain=np.ascontiguousarray(input_gain),
        direction=direction,
        top_shape=np.concatenate([b.top_shape for b in blocks]),
        top_slope=slope,
        modal_mass=mass,
        modal_stiffness=stiffness,
        modal_damping=damping,
        mass_matrix=np.ascontiguousarray(mass_matrix),
        mass_inverse=np.ascontiguousarray(mass_inverse),
        stiffness_matrix=np.ascontiguousarray(stiffness_matrix),
        first_moment=np.concatenate([b.first_moment for b in blocks]),
        weight_moment=np.concatenate([b.weight_moment for b in blocks]),
        frequency=np.concatenate([b.frequency for b in blocks]),
        hub_height=float(turbine.rotor.hub_height),
        shaft_height=float(body.apex[1]),
        apex_downwind=float(body.apex[0]),
        shaft_cos=math.cos(tilt),
        shaft_sin=math.sin(tilt),
        rna_mass=body.mass,
        rna_first_moment_x=body.first_moment_x,
        rna_first_moment_z=body.first_moment_z,
        rna_tilt_inertia=body.tilt_inertia,
        rna_roll_inertia=body.roll_inertia,
        height=float(tower.height),
    )


def _beam_block(tower, stiffness, n_modes):
    """The beam's first ``n_modes`` modes of one direction as diagonal generalised matrices (:mod:`.tower_shapes`)."""
    modes = tower_modes(tower.height, tower.station_fraction, tower.mass_density, stiffness, tower.top_mass,
                        n_modes=n_modes)  # fmt: skip
    return beam_shapes(modes, tower.top_mass, tower.height)


def _truncated(shapes, n_modes):
    """The first ``n_modes`` coordinates of ``shapes`` (a :class:`.tower_shapes.TowerShapes`)."""
    keep = slice(0, n_modes)
    return shapes.__class__(shapes.mass[keep, keep], shapes.stiffness[keep, keep], shapes.top_shape[keep],
                            shapes.top_slope[keep], shapes.first_moment[keep], shapes.weight_moment[keep],
                            shapes.frequency[keep])  # fmt: skip


def tower_initial_state(tower: TowerModel, thrust: float, roll_moment: float, tilt_moment: float = 0.0,
                        lateral_force: float = 0.0) -> np.ndarray:  # fmt: skip
    """Steady deflection ``K q = Q`` under the mean hub loads [N], [N m] and the weight, at rest."""
    state = np.zeros(tower_state_size(tower))
    forces = np.empty(tower.modal_mass.shape[0])
    generalised_forces(tower, thrust, tilt_moment, lateral_force, roll_moment, forces)
    state[0::2] = np.linalg.solve(tower.stiffness_matrix, forces)
    return state


@njit(cache=True, inline="always")
def generalised_forces(tower, thrust, tilt_moment, lateral_force, roll_moment, out):
    """Generalised forces ``Q_j`` [N] of the hub loads and the RNA's weight into ``out`` (module notes).

    ``thrust`` [N] along the shaft, ``tilt_moment`` [N m] at the apex, ``lateral_force`` [N] (+y),
    ``roll_moment`` [N m] the drivetrain's reaction about the shaft.
    """
    fx, fz = thrust * tower.shaft_cos, thrust * tower.shaft_sin
    pitch = tilt_moment + tower.shaft_height * fx - tower.apex_downwind * fz + GRAVITY * tower.rna_first_moment_x
    roll = roll_moment * tower.shaft_cos - tower.shaft_height * lateral_force
    for j in range(out.shape[0]):
        if tower.direction[j] == FORE_AFT:
            out[j] = tower.top_shape[j] * fx + tower.top_slope[j] * pitch
        else:
            out[j] = -tower.top_shape[j] * lateral_force + tower.top_slope[j] * roll


@njit(cache=True, inline="always")
def hub_roll_moment(tower, shaft_moment, yaw_moment):
    """The tower's roll input [N m]: the moment about the shaft ``R`` with the hub's yaw moment ``M_z`` folded in.

    Parameters
    ----------
    tower : TowerModel
        The record (the shaft tilt τ) [-].
    shaft_moment : float
        ``R`` [N m], the drivetrain's reaction on the nacelle about the shaft.
    yaw_moment : float
        ``M_z`` [N m], the rotor's moment about the hub's z axis (the tilted shaft's normal).

    Returns
    -------
    float
        ``R − M_z tan τ`` [N m]: the moment about the shaft whose top-frame x component ``cos τ``
        (:func:`generalised_forces`, :func:`tower_top_loads`) is the roll ``R cos τ − M_z sin τ``.

    Notes
    -----
    The shaft is ``(cos τ, 0, sin τ)`` and the hub's z axis ``(−sin τ, 0, cos τ)`` in the top's
    frame, so the x component of ``R e_s + M_z e_z`` is ``R cos τ − M_z sin τ`` (module notes).
    """
    return shaft_moment - yaw_moment * tower.shaft_sin / tower.shaft_cos


@njit(cache=True, inline="always")
def _top_sums(state, direction, coefficients):
    """``Σ c_j q_j`` and ``Σ c_j q̇_j`` over the fore-aft and the side-to-side modes: ``(fa, fa rate, ss, ss rate)``."""
    fa = fa_rate = ss = ss_rate = 0.0
    for j in range(coefficients.shape[0]):
        if direction[j] == FORE_AFT:
            fa += coefficients[j] * state[2 * j]
            fa_rate += coefficients[j] * state[2 * j + 1]
        else:
            ss += coefficients[j] * state[2 * j]
            ss_rate += coefficients[j] * state[2 * j + 1]
    return fa, fa_rate, ss, ss_rate


@njit(cache=True, inline="always")
def tower_top_motion(state, tower):
    """Tower-top fore-aft and side-to-side displacements [m] and velocities [m/s]: ``(x_fa, v_fa, x_ss, v_ss)``."""
    return _top_sums(state, tower.direction, tower.top_shape)


@njit(cache=True, inline="always")
def tower_top_rotation(state, tower):
    """Tower-top tilt and roll angles [rad] and rates [rad/s]: ``(θ_y, θ̇_y, θ_x, θ̇_x)`` (roll positive about x)."""
    return _top_sums(state, tower.direction, tower.top_slope)


@njit(cache=True, inline="always")
def tower_top_velocity(state, tower):
    """The tower top's motion as the rotor sees it: ``(v_fa, v_ss, ω_y, ω_x, θ_y)``.

    The hub's fore-aft and side-to-side velocities [m/s] (downwind; towards −y): the top's
    translation plus its rotation times the apex height ``z_h``; the top's tilt and roll
    rates [rad/s], which move each blade element by its distance from the hub; and the top's
    tilt angle [rad], which turns the rotor disk (the skewed wake's inflow angle).
    """
    _, v_fa, _, v_ss = tower_top_motion(state, tower)
    theta_y, w_y, _, w_x = tower_top_rotation(state, tower)
    return v_fa + tower.shaft_height * w_y, v_ss + tower.shaft_height * w_x, w_y, w_x, theta_y


@njit(cache=True, inline="always")
def _residual_forces(state, forces, tower):
    """``Q − C q̇ − K q`` into ``forces`` (which holds Q on entry) [N]."""
    n = forces.shape[0]
    for j in range(n):
        value = forces[j] - tower.modal_damping[j] * state[2 * j + 1]
        for k in range(n):
            value -= tower.stiffness_matrix[j, k] * state[2 * k]
        forces[j] = value


@njit(cache=True, inline="always")
def _modal_acceleration(j, forces, tower):
    """``q̈_j = (M⁻¹ r)_j`` for the residual forces ``r`` [m/s^2]."""
    value = 0.0
    for k in range(forces.shape[0]):
        value += tower.mass_inverse[j, k] * forces[k]
    return value


@njit(cache=True, inline="always")
def tower_top_acceleration(state, thrust, tilt_moment, lateral_force, roll_moment, tower, forces):
    """Tower-top accelerations under the hub loads: ``(a_fa, a_ss, α_x)`` [m/s^2, m/s^2, rad/s^2].

    The fore-aft and side-to-side translations and the roll (about x, positive with the roll
    moment); ``forces`` is scratch.
    """
    generalised_forces(tower, thrust, tilt_moment, lateral_force, roll_moment, forces)
    _residual_forces(state, forces, tower)
    fa = ss = roll = 0.0
    for j in range(forces.shape[0]):
        modal = _modal_acceleration(j, forces, tower)
        if tower.direction[j] == FORE_AFT:
            fa += tower.top_shape[j] * modal
        else:
            ss += tower.top_shape[j] * modal
            roll += tower.top_slope[j] * modal
    return fa, ss, roll


@njit(cache=True, inline="always")
def step_tower(state, thrust, tilt_moment, lateral_force, roll_moment, tower, inputs, scratch):
    """Advance the tower ``state`` in place with the hub loads [N], [N m] held over the step."""
    generalised_forces(tower, thrust, tilt_moment, lateral_force, roll_moment, inputs)
    step_linear_inputs(tower.transition, state, tower.input_gain, inputs, scratch)
    for i in range(state.shape[0]):
        state[i] = scratch[i]


@njit(cache=True, inline="always")
def tower_status(state, tower):
    """``status.OK``, or ``NOT_FINITE`` / ``TOWER_DEFLECTION`` when a top deflection is absurd."""
    for i in range(state.shape[0]):
        if not math.isfinite(state[i]):
            return status.NOT_FINITE
    x_fa, _, x_ss, _ = tower_top_motion(state, tower)
    limit = DEFLECTION_LIMIT * tower.height
    if abs(x_fa) > limit or abs(x_ss) > limit:
        return status.TOWER_DEFLECTION
    return status.OK


@njit(cache=True, inline="always")
def tower_top_loads(state, thrust, tilt_moment, lateral_force, roll_moment, tower, forces):
    """The RNA's loads on the tower top and the tower-base moments [N], [N m] (module notes).

    Returns ``(Fx, Fy, Fz, Mx, My, TwrBsMyt, TwrBsMxt)`` (order :data:`TOP_FX` …); ``forces`` is scratch.
    """
    generalised_forces(tower, thrust, tilt_moment, lateral_force, roll_moment, forces)
    _residual_forces(state, forces, tower)
    a_fa = alpha_y = a_ss = alpha_x = inertia_fa = inertia_ss = weight_fa = weight_ss = 0.0
    for j in range(forces.shape[0]):
        modal = _modal_acceleration(j, forces, tower)
        q = state[2 * j]
        if tower.direction[j] == FORE_AFT:
            a_fa += tower.top_shape[j] * modal
            alpha_y += tower.top_slope[j] * modal
            inertia_fa += tower.first_moment[j] * modal
            weight_fa += tower.weight_moment[j] * q
        else:
            a_ss += tower.top_shape[j] * modal
            alpha_x += tower.top_slope[j] * modal
            inertia_ss += tower.first_moment[j] * modal
            weight_ss += tower.weight_moment[j] * q
    x_fa, _, x_ss, _ = tower_top_motion(state, tower)
    theta_y, _, theta_x, _ = tower_top_rotation(state, tower)
    m, s_x, s_z = tower.rna_mass, tower.rna_first_moment_x, tower.rna_first_moment_z
    fx_aero, fz_aero = thrust * tower.shaft_cos, thrust * tower.shaft_sin
    fx_base = fx_aero - m * a_fa - s_z * alpha_y  # the top force in the base frame
    fy_base = lateral_force + m * a_ss + s_z * alpha_x
    fz = fz_aero - m * GRAVITY + s_x * alpha_y
    mx = (roll_moment * tower.shaft_cos - tower.shaft_height * lateral_force + GRAVITY * s_z * theta_x
          - s_z * a_ss - tower.rna_roll_inertia * alpha_x)  # fmt: skip
    my = (tilt_moment + tower.shaft_height * fx_aero - tower.apex_downwind * fz_aero
          + GRAVITY * (s_x + s_z * theta_y) - s_z * a_fa - tower.rna_tilt_inertia * alpha_y)  # fmt: skip
    h = tower.height
    base_my = my + h * fx_base - x_fa * fz - inertia_fa + weight_fa
    base_mx = mx - h * fy_base - x_ss * fz - inertia_ss + weight_ss
    return fx_base + m * GRAVITY * theta_y, fy_base - m * GRAVITY * theta_x, fz, mx, my, base_my, base_mx


@njit(cache=True, inline="always")
def write_tower_channels(row, channels, state, thrust, tilt_moment, lateral_force, roll_moment, tower, forces):
    """Write the tower's channels (SI) into one output ``row``: top deflections, accelerations, top and base loads.

    ``forces`` is scratch of the number of modes.
    """
    x_fa, _, x_ss, _ = tower_top_motion(state, tower)
    a_fa, a_ss, _ = tower_top_acceleration(state, thrust, tilt_moment, lateral_force, roll_moment, tower, forces)
    loads = tower_top_loads(state, thrust, tilt_moment, lateral_force, roll_moment, tower, forces)
    row[channels.tower_top_fa_displacement] = x_fa
    row[channels.tower_top_ss_displacement] = x_ss
    row[channels.tower_top_fa_acceleration] = a_fa
    row[channels.tower_top_ss_acceleration] = a_ss
    row[channels.tower_top_fa_force] = loads[TOP_FX]
    row[channels.tower_top_ss_force] = loads[TOP_FY]
    row[channels.tower_top_axial_force] = loads[TOP_FZ]
    row[channels.tower_top_side_moment] = loads[TOP_MX]
    row[channels.tower_top_fa_moment] = loads[TOP_MY]
    row[channels.tower_base_fa_moment] = loads[BASE_MY]
    row[channels.tower_base_ss_moment] = loads[BASE_MX]


def tower_energy(state, tower: TowerModel):
    """Kinetic plus strain and gravity potential energy of the tower modes and the RNA's rigid body [J].

    Parameters
    ----------
    state : array_like, shape (..., 2 n)
        Tower states ``[q_1, q̇_1, q_2, q̇_2, …]`` [m, m/s] (any leading sample axes).
    tower : TowerModel
        The record [SI].

    Returns
    -------
    ndarray or float
        ``½ q̇ᵀ M q̇ + ½ qᵀ K q`` [J].

    Notes
    -----
    ``K`` is the beam's bending stiffness less the geometric stiffness of the tower's and the top
    mass's weight (gravity softening, :mod:`.tower_modes`) and the raised centre of mass's
    ``g S_z φ'φ'``, so ``½ qᵀ K q`` is the strain energy plus the (negative, second-order) change
    of the weight's potential: the P-Δ work. The weight's first-order moment ``g S_x`` is a
    constant generalised force, whose work is the potential ``−g S_x θ_y``
    (:func:`generalised_forces`), not part of this energy.
    """
    state = np.asarray(state, dtype=float)
    q, rate = state[..., 0::2], state[..., 1::2]
    kinetic = np.einsum("...j,jk,...k->...", rate, tower.mass_matrix, rate)
    strain = np.einsum("...j,jk,...k->...", q, tower.stiffness_matrix, q)
    return 0.5 * (kinetic + strain)


def tower_dissipation_power(state, tower: TowerModel):
    """Power of the tower's structural damping [W]: ``Σ_j c_j q̇_j²`` for states of shape (..., 2 n) [m, m/s]."""
    rate = np.asarray(state, dtype=float)[..., 1::2]
    return np.sum(tower.modal_damping * rate**2, axis=-1)
