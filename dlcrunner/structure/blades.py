"""The blade room of the time loop: each blade's flap and edge modes and its root loads.

Contract (as every kernel room): the parameter record :class:`BladeModel`, its builder
:func:`blade_model` from the validated turbine, the initial state :func:`blade_initial_state`,
and the numba functions :func:`blade_rates_of` (modal velocities the rotor sees),
:func:`collective_edge_force` (the drivetrain's third input), :func:`blade_interface_response`
(the blades' inertia on the tower top, for the implicit coupling of :mod:`.blade_tower`),
:func:`step_blades`; its channels and status are :mod:`.blade_channels`, its energy :mod:`.blade_energy`.

Modes (:mod:`.blade_modes`, fixed shapes, unit tip deflection): flap 1, flap 2 and edge 1 of each
blade, as ElastoDyn. The **collective** edge mode ``q_c`` (the blades' mean) is mass-coupled to the
rotor rotation and lives in the drivetrain's linear system (:mod:`dlcrunner.drivetrain.edge_coupling`);
here each blade carries its flap modes and the **asymmetric** part ``a_b = q_edge,b − q_c`` of its
edge mode. Each is a damped oscillator in the rotating blade frame, stepped by Newmark's average
acceleration rule (unconditionally stable, second order) with the loads held over the step::

    m_j q̈ + c_j q̇ + (k0_j + Ω² k_cf,j − Ω² m_j [edge]) q = Q_j − g_bj · ÿ,

``Q_j = Σ p φ_j dr`` from the rotor room, gravity ``g s_e sin ψ_b cos τ`` on the edge and
``s_j g·n`` on the flaps (the weight along the coned blade's flap direction ``n``), and the
tower top's motion through the mass matrix: ``ÿ`` the hub's acceleration along the shaft, the
top's tilt acceleration and the hub's lateral acceleration, ``g_bj = (s_j, S_j cos ψ_b, 0)`` for
the flaps and ``(0, 0, s_e cos ψ_b)`` for the edge. The same coupling loads the tower with the
blades' inertia; both sides are solved together once per step (:mod:`.blade_tower`), and so, with
twisted modes, the flap modes' in-plane inertia against the rotor's speed (``T_j``, a fourth
interface coordinate).

Root moments in the coned, unpitched blade frame (OpenFAST ``RootMyc``/``RootMxc``), by force
summation (aerodynamic + gravity + d'Alembert):

* out-of-plane ``M_flap = Σ p_n x dr − Σ_j h_j q̈_j − S_b ÿ_s − I_xr cos ψ_b ÿ_t``;
* in-plane ``M_edge = Σ p_t x dr + g S_b sin ψ_b cos τ − h_e q̈_edge − I_xr Ω̇ − S_b ÿ_l cos ψ_b``,

with ``h_j = ∫ μ x φ_j dx``, ``S_b = ∫ μ x dx`` (the 1P gravity amplitude ``g S_b``),
``I_xr = ∫ μ x r dx`` (``x`` from the root, ``r`` from the axis). With rigid blades (or the table
rotor) the modal terms vanish; with the table rotor the blade channels stay 0.

References
----------
.. [1] J. M. Jonkman, M. L. Buhl, *FAST User's Guide*, NREL/EL-500-38230, 2005 (ElastoDyn blade
   modes, root load outputs).
.. [2] N. M. Newmark, "A method of computation for structural dynamics", *J. Eng. Mech. Div.
   ASCE* 85, 1959, 67–94.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from dlcrunner.aero.blade_rotor import BLADE_Q_EDGE1, BLADE_Q_FLAP1, blade_load_index
from dlcrunner.drivetrain.edge_coupling import CollectiveEdge
from dlcrunner.numerics.azimuth import azimuth_offsets
from dlcrunner.structure.blade_angles import blade_end_trig, blade_trig
from dlcrunner.structure.blade_modes import blade_modes_of, mode_components_at, mode_shape_at, uncoupling_basis
from dlcrunner.structure.tower_modes import GRAVITY

__all__ = [
    "BladeModel",
    "blade_axis_moment",
    "blade_flap_deflections_of",
    "blade_centrifugal_tilt",
    "blade_interface_response",
    "blade_initial_state",
    "blade_model",
    "blade_rates_of",
    "collective_edge",
    "collective_edge_force",
    "edge_gravity_torque",
    "step_blades",
]

N_BLADE_MODES = 3  # flap 1, flap 2, edge 1 (asymmetric part)
DEFLECTION_LIMIT = 0.3
"""Largest plausible tip deflection as a share of the blade length [-]."""
EDGE = 2
DISPLACEMENT, VELOCITY, ACCELERATION = 0, 1, 2


class BladeModel(NamedTuple):
    """The blades' modes and mass properties."""

    n_blades: int  # [-]
    flexible: bool  # [-] blade modes in the time loop
    root_loads: bool  # [-] the rotor computes blade loads (per-blade BEM); else the channels stay 0
    modal_mass: np.ndarray  # [kg] m_j (3,)
    stiffness: np.ndarray  # [N/m] k0_j (3,)
    centrifugal: np.ndarray  # [kg] k_cf,j, minus m_j for the in-plane (edge) mode (3,)
    damping: np.ndarray  # [N s/m] c_j (3,)
    mass_participation: np.ndarray  # [kg] s_j = ∫ μ a_x,j dx, out of the rotor plane (3,)
    root_participation: np.ndarray  # [kg m] h_j = ∫ μ x a_x,j dx about the root (3,)
    axis_participation: np.ndarray  # [kg m] S_j = ∫ μ r a_x,j dx about the rotor axis (3,)
    in_plane_participation: np.ndarray  # [kg] e_j = ∫ μ a_y,j dx, in the rotor plane (3,)
    in_plane_root: np.ndarray  # [kg m] ∫ μ x a_y,j dx about the root (3,)
    in_plane_axis: np.ndarray  # [kg m] ∫ μ r a_y,j dx about the rotor axis (3,)
    rotation_participation: np.ndarray  # [kg m] T_j: in_plane_axis of the modes here that turn the rotor (3,)
    tip_out_of_plane: np.ndarray  # [-] a_x,j at the tip (3,)
    tip_in_plane: np.ndarray  # [-] a_y,j at the tip (3,)
    first_moment: float  # [kg m] S_b = ∫ μ x dx about the root
    axis_moment: float  # [kg m^2] I_xr = ∫ μ x r dx
    gravity_factor: float  # [m/s^2] g cos τ
    shaft_gravity: float  # [m/s^2] −g sin τ: the weight along the shaft, downwind positive (upwind end up)
    cone_sin: float  # [-] sin β of the precone β (negative: coned upwind)
    cone_cos: float  # [-] cos β
    length: float  # [m] blade length, for the deflection bound
    azimuth_offsets: np.ndarray  # [-] (sin, cos) of each blade's azimuth offset 2π b / B (numerics.azimuth)


def _rigid(turbine) -> BladeModel:
    zeros = np.zeros(N_BLADE_MODES)
    length = turbine.rotor.tip_radius - turbine.rotor.hub_radius
    x = np.asarray(turbine.blade.structure_fraction) * length
    mu = np.asarray(turbine.blade.mass_density)
    r = turbine.rotor.hub_radius + x
    return BladeModel(
        n_blades=int(turbine.rotor.n_blades),
        flexible=False,
        root_loads=turbine.rotor.model == "bem",
        modal_mass=np.ones(N_BLADE_MODES),
        stiffness=zeros,
        centrifugal=zeros,
        damping=zeros,
        mass_participation=zeros,
        root_participation=zeros,
        axis_participation=zeros,
        in_plane_participation=zeros,
        in_plane_root=zeros,
        in_plane_axis=zeros,
        rotation_participation=zeros,
        tip_out_of_plane=zeros,
        tip_in_plane=zeros,
        first_moment=float(np.trapezoid(mu * x, x)),
        axis_moment=float(np.trapezoid(mu * x * r, x)),
        gravity_factor=GRAVITY * math.cos(math.radians(-turbine.rotor.shaft_tilt)),
        shaft_gravity=-GRAVITY * math.sin(math.radians(turbine.rotor.shaft_tilt)),
        cone_sin=math.sin(math.radians(turbine.rotor.precone)),
        cone_cos=math.cos(math.radians(turbine.rotor.precone)),
        length=float(length),
        azimuth_offsets=azimuth_offsets(turbine.rotor.n_blades),
    )


def blade_model(turbine, case=None, time_step=None, pitch=0.0):
    """The blade room of ``turbine`` and the mode shapes at its aerodynamic stations.

    ``pitch`` [rad], a fixed pitch, turns twisted shapes with the blade (ElastoDyn's pitched
    frame); the time loop passes none (docs/blade-structural-twist.md: what the steady pitch would
    change at 13 m/s).

    Returns
    -------
    BladeModel
        The record [SI].
    shapes : tuple of ndarray or None
        ``(out_of_plane (3, n), in_plane (3, n))``: the modes' components at the aerodynamic stations
        for the rotor room; ``None`` with rigid blades.
    """
    rigid = _rigid(turbine)
    if not (turbine.blade.flexible and turbine.rotor.model == "bem"):
        return rigid, None
    modes = blade_modes_of(turbine, pitch=pitch)
    points, masses = modes.quadrature()
    radius = modes.radius(points)
    span = np.clip(np.asarray(turbine.blade.span, dtype=float), 0.0, modes.length)
    if modes.twisted:
        record, out_span, in_span = _twisted_record(rigid, modes, points, masses, span)
        return record, (out_span, in_span)
    shape_points, _ = mode_shape_at(modes, points)
    shape_span, _ = mode_shape_at(modes, span)
    damping = 2.0 * modes.damping_ratio * np.sqrt(modes.modal_stiffness * modes.modal_mass)
    out_rows, in_rows = np.array([1.0, 1.0, 0.0]), np.array([0.0, 0.0, 1.0])
    participation = np.asarray(modes.mass_participation, dtype=float)
    root = shape_points @ (masses * points)
    axis = np.asarray(modes.moment_participation, dtype=float)
    record = rigid._replace(
        flexible=True,
        modal_mass=np.asarray(modes.modal_mass, dtype=float),
        stiffness=np.asarray(modes.modal_stiffness, dtype=float),
        centrifugal=np.asarray(modes.centrifugal_stiffness, dtype=float) - np.array([0.0, 0.0, 1.0]) * modes.modal_mass,
        damping=damping,
        mass_participation=participation * out_rows,
        root_participation=root * out_rows,
        axis_participation=axis * out_rows,
        in_plane_participation=participation * in_rows,
        in_plane_root=root * in_rows,
        in_plane_axis=axis * in_rows,
        tip_out_of_plane=out_rows,
        tip_in_plane=in_rows,
        first_moment=float(np.sum(masses * points)),
        axis_moment=float(np.sum(masses * points * radius)),
    )
    shapes = (np.ascontiguousarray(shape_span * out_rows[:, None]), np.ascontiguousarray(shape_span * in_rows[:, None]))
    return record, shapes


def _twisted_record(rigid, modes, points, masses, span):
    """The record and the shapes' components at ``span`` of twisted modes (ElastoDyn's ``TwistedSF``).

    The time loop's modes are the uncoupled combinations ``Σ_j V_jk a_j`` of the twisted shapes
    (:func:`dlcrunner.structure.blade_modes.uncoupling_basis`): diagonal mass and stiffness at
    standstill; of the rotating terms (centrifugal stiffness, the in-plane ``−Ω² ∫ μ a_y²``) the
    diagonal is kept, as the untwisted modes keep it (the flap modes' centrifugal cross term).
    """
    basis = uncoupling_basis(modes)
    out_points, in_points, _, _ = (c.T @ basis for c in mode_components_at(modes, points))
    out_span, in_span, _, _ = (c.T @ basis for c in mode_components_at(modes, span))
    out_tip, in_tip, _, _ = (c.T @ basis for c in mode_components_at(modes, [modes.length]))
    mass = np.diag(basis.T @ modes.mass_matrix @ basis).copy()
    stiffness = np.diag(basis.T @ np.diag(modes.modal_stiffness) @ basis).copy()
    rotating = np.diag(basis.T @ (modes.centrifugal_matrix - modes.in_plane_mass) @ basis).copy()
    radius = modes.radius(points)
    record = rigid._replace(
        flexible=True,
        modal_mass=mass,
        stiffness=stiffness,
        centrifugal=rotating,
        damping=2.0 * modes.damping_ratio * np.sqrt(stiffness * mass),
        mass_participation=masses @ out_points,
        root_participation=(masses * points) @ out_points,
        axis_participation=(masses * radius) @ out_points,
        in_plane_participation=masses @ in_points,
        in_plane_root=(masses * points) @ in_points,
        in_plane_axis=(masses * radius) @ in_points,
        rotation_participation=((masses * radius) @ in_points) * np.array([1.0, 1.0, 0.0]),
        tip_out_of_plane=np.ascontiguousarray(out_tip[0]),
        tip_in_plane=np.ascontiguousarray(in_tip[0]),
        first_moment=float(np.sum(masses * points)),
        axis_moment=float(np.sum(masses * points * radius)),
    )
    return record, np.ascontiguousarray(out_span.T), np.ascontiguousarray(in_span.T)


def collective_edge(blades: BladeModel, rotor_speed: float) -> CollectiveEdge | None:
    """The collective edge mode for the drivetrain at ``rotor_speed`` [rad/s] (``None`` with rigid blades)."""
    if not blades.flexible:
        return None
    return CollectiveEdge(
        modal_mass=float(blades.modal_mass[EDGE]),
        damping=float(blades.damping[EDGE]),
        stiffness=float(blades.stiffness[EDGE] + rotor_speed**2 * blades.centrifugal[EDGE]),
        participation=float(blades.in_plane_axis[EDGE]),
        n_blades=blades.n_blades,
    )


def blade_initial_state(blades: BladeModel, loads=None, azimuth: float = 0.0, rotor_speed: float = 0.0):
    """Static modal deflections under the rotor's ``loads`` (none: zeros) at ``rotor_speed`` [rad/s], at rest [SI]."""
    state = np.zeros(blades.n_blades * N_BLADE_MODES * 3)
    if not blades.flexible or loads is None:
        return state
    stiffness = blades.stiffness + rotor_speed**2 * blades.centrifugal
    mean_edge = collective_edge_force(loads, azimuth, blades)
    for b in range(blades.n_blades):
        forces = _modal_forces(loads, b, azimuth, blades) - np.array([0.0, 0.0, mean_edge])
        state[(b * N_BLADE_MODES + np.arange(N_BLADE_MODES)) * 3] = forces / stiffness
    return state


@njit(cache=True, inline="always")
def _index(blade, mode, quantity):
    return (blade * N_BLADE_MODES + mode) * 3 + quantity


def _modal_forces(loads, blade, azimuth, blades):
    """Aerodynamic and gravity forces on the three modes of ``blade`` [N]."""
    base = blade_load_index(blade, BLADE_Q_FLAP1)
    return np.array([loads[base + j] + _weight_force(j, azimuth, blade, blades) for j in range(N_BLADE_MODES)])


@njit(cache=True, inline="always")
def _flap_gravity(azimuth, blade, blades):
    """The weight along ``blade``'s flap direction per unit mass [m/s^2]: ``g·n = g_s cos β + g cos τ sin β cos ψ_b``.

    The flap direction of a coned blade on a tilted shaft, ``n = cos β x_shaft − sin β e_r``, sees
    the weight's component along the shaft ``g_s`` (downwind for an upwind end up) and, through the cone,
    its component along the blade once per revolution; times ``s_j = ∫ μ φ_j dx`` it is the weight's
    force on flap mode ``j`` (the same terms as the root moment's weight in :func:`write_blade_channels`).
    """
    return _flap_gravity_at(blade_trig(azimuth, blade, blades)[1], blades)


@njit(cache=True, inline="always")
def _flap_gravity_at(cos_azimuth, blades):
    """:func:`_flap_gravity` of the blade's ``cos ψ_b`` [-]."""
    return blades.shaft_gravity * blades.cone_cos + blades.gravity_factor * blades.cone_sin * cos_azimuth


@njit(cache=True, inline="always")
def _weight_force(mode, azimuth, blade, blades):
    """The weight's force on ``mode`` of ``blade`` [N]: ``s_j g·n + g cos τ e_j sin ψ_b``.

    Out of the plane along the flap direction (:func:`_flap_gravity`), in it the weight's
    component along the direction of rotation; untwisted the flap modes see only the first,
    the edge only the second, twisted each mode both.
    """
    sin_azimuth, cos_azimuth = blade_trig(azimuth, blade, blades)
    return _weight_force_at(mode, sin_azimuth, cos_azimuth, blades)


@njit(cache=True, inline="always")
def _weight_force_at(mode, sin_azimuth, cos_azimuth, blades):
    """:func:`_weight_force` of the blade's ``sin ψ_b``, ``cos ψ_b`` [-]."""
    in_plane = blades.gravity_factor * blades.in_plane_participation[mode] * sin_azimuth
    return blades.mass_participation[mode] * _flap_gravity_at(cos_azimuth, blades) + in_plane


@njit(cache=True, inline="always")
def collective_edge_force(loads, azimuth, blades):
    """The blades' mean edge modal force [N] (aerodynamic + gravity): the drivetrain's third input."""
    if not blades.flexible:
        return 0.0
    total = 0.0
    for b in range(blades.n_blades):
        total += loads[blade_load_index(b, BLADE_Q_EDGE1)] + _weight_force(EDGE, azimuth, b, blades)
    return total / blades.n_blades


@njit(cache=True, inline="always")
def edge_gravity_torque(state, collective_deflection, azimuth, blades):
    """The deflected blades' weight moment about the shaft [N m], driving positive.

    ``T_g = g cos τ Σ_b cos ψ_b Σ_j e_j q_bj − g cos τ sin β Σ_b sin ψ_b Σ_j s_j q_bj`` (the edge's
    ``q_b = a_b + q_c``; ``e_j``, ``s_j`` the in- and out-of-plane participations) =
    ``−∂V/∂ψ`` of the weight's potential on the edge and flap deflections
    (:func:`blade_gravity_potential`; a coned blade's flap deflection moves its mass radially by
    ``−sin β q``), with ``collective_deflection`` q_c [m]
    and the asymmetric parts ``a_b`` of ``state``. The rotor receives it beside the aerodynamic
    torque, so the weight's work on the edge modes (``g cos τ s_e sin ψ_b q̇_b``) and on the
    rotation together are ``−dV/dt``, as in ElastoDyn's equations with gravity on every body: a
    sheared 1P edge deflection pattern, fixed in space, offsets the rotor's centre of mass and
    the weight works on the rotation (about 3 kW for the NREL 5 MW at 11 m/s).
    """
    if not blades.flexible:
        return 0.0
    total = 0.0
    flap = 0.0
    for b in range(blades.n_blades):
        sin_azimuth, cos_azimuth = blade_trig(azimuth, b, blades)
        in_plane = 0.0
        out_of_plane = 0.0
        for j in range(N_BLADE_MODES):
            q = state[_index(b, j, DISPLACEMENT)] + (collective_deflection if j == EDGE else 0.0)
            in_plane += blades.in_plane_participation[j] * q
            out_of_plane += blades.mass_participation[j] * q
        total += cos_azimuth * in_plane
        flap += sin_azimuth * out_of_plane
    return blades.gravity_factor * (total - blades.cone_sin * flap)


@njit(cache=True, inline="always")
def blade_rates_of(state, collective_rate, blades, out):
    """Modal velocities (n_blades, 3) [m/s] into ``out``: flap 1, flap 2, edge (collective + asymmetric)."""
    for b in range(out.shape[0]):
        out[b, 0] = state[_index(b, 0, VELOCITY)]
        out[b, 1] = state[_index(b, 1, VELOCITY)]
        out[b, 2] = state[_index(b, EDGE, VELOCITY)] + collective_rate


@njit(cache=True, inline="always")
def blade_flap_deflections_of(state, out):
    """Flap 1 and flap 2 modal displacements (n_blades, 2) [m] into ``out`` (the bent blades' coning)."""
    for b in range(out.shape[0]):
        out[b, 0] = state[_index(b, 0, DISPLACEMENT)]
        out[b, 1] = state[_index(b, 1, DISPLACEMENT)]


@njit(cache=True, inline="always")
def _interface_row(blade, mode, azimuth, blades):
    """``g_bj``: how ``mode`` of ``blade`` moves with the hub along the shaft [kg], the tilt [kg m], laterally [kg]
    and with the rotor's rotation [kg m].

    Each mode's out-of-plane component with the hub's motion along the shaft (``s_j``) and the
    top's tilt (``S_j cos ψ_b``: the blade's points at ``r cos ψ_b`` above the apex), its in-plane
    component with the hub's lateral motion towards −y (``e_j cos ψ_b``, the tangent's share) and
    with the rotation (``T_j = ∫ μ r a_y,j dx``, the twisted flap modes'; the edge's is the
    collective edge's in the drivetrain); untwisted the flap modes have only the first two, the
    edge only the third; :mod:`.blade_tower`.
    """
    c = blade_trig(azimuth, blade, blades)[1]
    return (blades.mass_participation[mode], blades.axis_participation[mode] * c,
            blades.in_plane_participation[mode] * c, blades.rotation_participation[mode])  # fmt: skip


@njit(cache=True, inline="always")
def _mode_terms(state, blade, mode, loads, azimuth, rotor_speed, mean_edge, blades, dt):
    """``(R, D, c + ½Δt k)`` of one mode's step without the tower's motion (Newmark, average acceleration).

    ``R = F − c (q̇ + ½Δt a) − k (q + Δt q̇ + ¼Δt² a)``, ``D = m + ½Δt c + ¼Δt² k``, so that the
    step's end acceleration is ``R / D``; ``F`` the aerodynamic and weight forces, the weight at
    the step's end azimuth ``ψ + Ω Δt`` (:func:`step_blades`); the asymmetric edge's less the
    blades' mean ``mean_edge``.
    """
    sin_end, cos_end = blade_end_trig(azimuth, rotor_speed, dt, blade, blades)
    force = loads[blade_load_index(blade, BLADE_Q_FLAP1) + mode] + _weight_force_at(mode, sin_end, cos_end, blades)
    if mode == EDGE:
        force -= mean_edge
    stiffness = blades.stiffness[mode] + rotor_speed * rotor_speed * blades.centrifugal[mode]
    damping = blades.damping[mode]
    q = state[_index(blade, mode, DISPLACEMENT)]
    v = state[_index(blade, mode, VELOCITY)]
    a = state[_index(blade, mode, ACCELERATION)]
    h = 0.5 * dt
    residual = force - damping * (v + h * a) - stiffness * (q + dt * v + h * h * a)
    return residual, blades.modal_mass[mode] + damping * h + stiffness * h * h, damping + h * stiffness


@njit(cache=True, inline="always")
def blade_centrifugal_tilt(state, azimuth, rotor_speed, blades):
    """The tilt moment of the deflected blades' centrifugal forces on the hub [N m].

    ``−Ω² cos²β Σ_b cos ψ_b Σ_j S_j q_bj``: each blade's centrifugal root moment (as in
    :func:`write_blade_channels`) about the hub's horizontal axis. With the d'Alembert moment of
    the modes' shaft-wise acceleration (:mod:`.blade_tower`) it makes the moment of a steadily
    turning deflection pattern vanish (a tilted disk: every particle on a circle about the axis);
    without it a 1P flap pattern under the weight left a mean tilt moment (−14 kN m at 8 m/s on
    the NREL 5 MW). A force of the rotation: the rotor, not the tower, pays for its work.

    Parameters
    ----------
    state : ndarray
        One instance's blade state (the room's layout) [m, m/s, m/s^2].
    azimuth : float or ndarray
        Blade 1's azimuth [rad], or the step's table of :func:`dlcrunner.structure.blade_angles.blade_angles_of` [-].
    rotor_speed : float
        Ω [rad/s].
    blades : BladeModel
        The record [SI].

    Returns
    -------
    float
        The tilt moment on the hub [N m], the sign of the rotor's aerodynamic tilt moment.
    """
    total = blade_axis_moment(state, azimuth, DISPLACEMENT, blades)
    return -rotor_speed * rotor_speed * blades.cone_cos * blades.cone_cos * total


@njit(cache=True, inline="always")
def blade_axis_moment(state, azimuth, quantity, blades, trig=1):
    """``Σ_b cos ψ_b Σ_j S_j x_bj`` of the modes' ``quantity`` (DISPLACEMENT, VELOCITY or ACCELERATION) [kg m^2 …].

    The modes' first moment about the rotor axis seen along the hub's z axis (``S_j`` =
    ``axis_participation``); with ``trig`` = 0, ``Σ_b sin ψ_b …``, along its y axis. ``azimuth``:
    blade 1's [rad] or the step's table (:func:`dlcrunner.structure.blade_angles.blade_angles_of`).
    Rigid blades: 0.
    """
    total = 0.0
    if blades.flexible:
        for b in range(blades.n_blades):
            moment = 0.0  # the collective edge's share sums to zero over the blades (Σ cos ψ_b = 0)
            for j in range(N_BLADE_MODES):
                moment += blades.axis_participation[j] * state[_index(b, j, quantity)]
            total += blade_trig(azimuth, b, blades)[trig] * moment
    return total


@njit(cache=True, inline="always")
def blade_interface_response(state, loads, azimuth, rotor_speed, blades, dt):
    """The blades' loads on the hub and the rotor over the next step, affine in the interface's velocity change.

    Returns ``(f_0, P, f_r, p_r)`` with the loads held over the step ``f = f_0 + P Δẏ + p_r ΔΩ``:
    force along the shaft [N], tilt moment [N m], lateral force towards −y [N], and on the rotor
    the torque ``τ = f_r + p_r · Δẏ + p_rr ΔΩ`` [N m]; the impulse of the modes' momentum change,
    ``f = −Σ_bj g_bj Δq̇_bj / Δt``, when each mode receives the impulse ``−g_bj · (Δẏ, ΔΩ)`` of the
    interface's and the rotor speed's change (:func:`step_blades`, :mod:`.blade_tower`).
    Rigid blades: zeros.

    Parameters
    ----------
    state : ndarray
        One instance's blade state at the step start [m, m/s, m/s^2].
    loads : ndarray
        The rotor room's loads (the modes' aerodynamic forces) [N].
    azimuth, rotor_speed : float
        Blade 1's azimuth [rad] (or the step's table of :func:`dlcrunner.structure.blade_angles.blade_angles_of`)
        and Ω [rad/s] at the step start.
    blades : BladeModel
        The record [SI].
    dt : float
        Time step [s].

    Returns
    -------
    f_0 : tuple of float
        [N, N m, N] the loads without the interface's motion.
    P : tuple of tuple of float
        [kg/s, kg m/s, kg m^2/s] their change per unit ``Δẏ`` (symmetric, ``Σ g gᵀ / (D Δt)``).
    f_r : float
        [N m] the torque on the rotor without the interface's motion.
    p_r : tuple of float
        [kg m/s, kg m^2/s, kg m/s, kg m^2/s] ``(p_sr, p_tr, p_lr, p_rr)``: the rotation's column of
        the same ``Σ g gᵀ / (D Δt)``; all zero for untwisted modes.
    """
    f_s = f_t = f_l = f_r = p_ss = p_st = p_tt = p_ll = p_sl = p_tl = p_sr = p_tr = p_lr = p_rr = 0.0
    if blades.flexible:
        mean_edge = collective_edge_force(loads, azimuth, blades)
        h = 0.5 * dt
        for b in range(blades.n_blades):
            for mode in range(N_BLADE_MODES):
                residual, pivot, _ = _mode_terms(state, b, mode, loads, azimuth, rotor_speed, mean_edge, blades, dt)
                g_s, g_t, g_l, g_r = _interface_row(b, mode, azimuth, blades)
                change = h * (state[_index(b, mode, ACCELERATION)] + residual / pivot) / dt  # Δq̇ / Δt, uncoupled
                f_s -= g_s * change
                f_t -= g_t * change
                f_l -= g_l * change
                f_r -= g_r * change
                w = 1.0 / (pivot * dt)
                p_ss += w * g_s * g_s
                p_st += w * g_s * g_t
                p_tt += w * g_t * g_t
                p_ll += w * g_l * g_l
                p_sl += w * g_s * g_l
                p_tl += w * g_t * g_l
                p_sr += w * g_s * g_r
                p_tr += w * g_t * g_r
                p_lr += w * g_l * g_r
                p_rr += w * g_r * g_r
    return (f_s, f_t, f_l), ((p_ss, p_st, p_sl), (p_st, p_tt, p_tl), (p_sl, p_tl, p_ll)), f_r, (p_sr, p_tr, p_lr, p_rr)


@njit(cache=True, inline="always")
def step_blades(state, loads, azimuth, rotor_speed, interface_change, blades, dt):
    """Advance every blade's flap modes and asymmetric edge mode over ``dt`` [s].

    The trapezoidal rule (Newmark's average acceleration) in momentum form::

        m (q̇_n+1 − q̇_n) = ½Δt (R_n + R_n+1) − g_bj · Δẏ,    q_n+1 − q_n = ½Δt (q̇_n + q̇_n+1),

    ``R = F − c q̇ − k q`` the mode's own forces, ``Δẏ = interface_change`` the change over the step
    of the hub's velocity along the shaft [m/s], the tower top's tilt rate [rad/s], the hub's
    lateral velocity towards −y [m/s] and the rotor speed [rad/s], as
    :func:`dlcrunner.structure.blade_tower.solve_interface` makes it consistent with the blades'
    impulse on the tower and the rotor. The state's third entry per mode
    is ``R / m``, the acceleration without the tower's motion (the mode's own equilibrium).
    The weight on each mode is taken at the step's end azimuth ``ψ + Ω Δt``, where the rule sets
    the equilibrium: a known force evaluated at the start lags one step, and the weight then does
    a first-order spurious work on the 1P edge motion (330 W on the 5 MW at 11 m/s and
    Δt = 0.01 s, against 0.4 W so; the energy balance test).
    """
    if not blades.flexible:
        return
    d_s, d_t, d_l, d_r = interface_change
    mean_edge = collective_edge_force(loads, azimuth, blades)
    h = 0.5 * dt
    for b in range(blades.n_blades):
        for mode in range(N_BLADE_MODES):
            residual, pivot, spring_rate = _mode_terms(state, b, mode, loads, azimuth, rotor_speed, mean_edge, blades,
                                                       dt)  # fmt: skip
            g_s, g_t, g_l, g_r = _interface_row(b, mode, azimuth, blades)
            kick = (g_s * d_s + g_t * d_t + g_l * d_l + g_r * d_r) / pivot  # the interface impulse's share of Δq̇
            a_free = residual / pivot
            q = state[_index(b, mode, DISPLACEMENT)]
            v = state[_index(b, mode, VELOCITY)]
            a = state[_index(b, mode, ACCELERATION)]
            v_new = v + h * (a + a_free) - kick
            state[_index(b, mode, DISPLACEMENT)] = q + h * (v + v_new)
            state[_index(b, mode, VELOCITY)] = v_new
            state[_index(b, mode, ACCELERATION)] = a_free + kick * spring_rate / blades.modal_mass[mode]
