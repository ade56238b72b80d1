"""The blade room of the time loop: each blade's flap and edge modes and its root loads.

Contract (as every kernel room): the parameter record :class:`BladeModel`, its builder
:func:`blade_model` from the validated turbine, the initial state :func:`blade_initial_state`,
and the numba functions :func:`blade_rates_of` (modal velocities the rotor sees),
:func:`collective_edge_force` (the drivetrain's third input), :func:`blade_hub_reactions` (the
blades' inertia on the tower top), :func:`step_blades` and :func:`write_blade_channels`.

Modes (:mod:`.blade_modes`, fixed shapes, unit tip deflection): flap 1, flap 2 and edge 1 of each
blade, as ElastoDyn. The **collective** edge mode ``q_c`` (the blades' mean) is mass-coupled to the
rotor rotation and lives in the drivetrain's linear system (:mod:`dlcrunner.drivetrain.edge_coupling`);
here each blade carries its flap modes and the **asymmetric** part ``a_b = q_edge,b − q_c`` of its
edge mode. Each is a damped oscillator in the rotating blade frame, stepped by Newmark's average
acceleration rule (unconditionally stable, second order) with the loads held over the step::

    m_j q̈ + c_j q̇ + (k0_j + Ω² k_cf,j − Ω² m_j [edge]) q = Q_j − s_j a_hub,j,

``Q_j = Σ p φ_j dr`` from the rotor room, gravity ``g s_e sin ψ_b cos τ`` on the edge and
``s_j g·n`` on the flaps (the weight along the coned blade's flap direction ``n``), and the
tower top's acceleration along the mode (``a_hub``, of the step start: the blade–tower coupling
is exchanged once per step; its mass ratio is a few per cent).

Root moments in the coned, unpitched blade frame (OpenFAST ``RootMyc``/``RootMxc``), by force
summation (aerodynamic + gravity + d'Alembert):

* out-of-plane ``M_flap = Σ p_n x dr − Σ_j h_j q̈_j − S_b ẍ_fa``;
* in-plane ``M_edge = Σ p_t x dr + g S_b sin ψ_b cos τ − h_e q̈_edge − I_xr Ω̇ − S_b a_ss,b``,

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

from dlcrunner import status
from dlcrunner.aero.blade_rotor import BLADE_EDGE, BLADE_FLAP, BLADE_Q_EDGE1, BLADE_Q_FLAP1, blade_load_index
from dlcrunner.drivetrain.edge_coupling import CollectiveEdge
from dlcrunner.structure.blade_modes import blade_modes_of, mode_shape_at
from dlcrunner.structure.tower_modes import GRAVITY

__all__ = [
    "BladeModel",
    "blade_dissipation_power",
    "blade_energy",
    "blade_gravity_potential",
    "blade_hub_reactions",
    "blade_initial_state",
    "blade_model",
    "blade_rates_of",
    "blade_status",
    "blade_stiffness",
    "blade_tower_kinetic_coupling",
    "collective_edge",
    "collective_edge_force",
    "edge_gravity_torque",
    "step_blades",
    "write_blade_channels",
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
    mass_participation: np.ndarray  # [kg] s_j = ∫ μ φ_j dx (3,)
    root_participation: np.ndarray  # [kg m] h_j = ∫ μ x φ_j dx about the root (3,)
    axis_participation: np.ndarray  # [kg m] S_j = ∫ μ r φ_j dx about the rotor axis (3,)
    first_moment: float  # [kg m] S_b = ∫ μ x dx about the root
    axis_moment: float  # [kg m^2] I_xr = ∫ μ x r dx
    gravity_factor: float  # [m/s^2] g cos τ
    shaft_gravity: float  # [m/s^2] −g sin τ: the weight along the shaft, downwind positive (upwind end up)
    cone_sin: float  # [-] sin β of the precone β (negative: coned upwind)
    cone_cos: float  # [-] cos β
    length: float  # [m] blade length, for the deflection bound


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
        first_moment=float(np.trapezoid(mu * x, x)),
        axis_moment=float(np.trapezoid(mu * x * r, x)),
        gravity_factor=GRAVITY * math.cos(math.radians(-turbine.rotor.shaft_tilt)),
        shaft_gravity=-GRAVITY * math.sin(math.radians(turbine.rotor.shaft_tilt)),
        cone_sin=math.sin(math.radians(turbine.rotor.precone)),
        cone_cos=math.cos(math.radians(turbine.rotor.precone)),
        length=float(length),
    )


def blade_model(turbine, case=None, time_step=None):
    """The blade room of ``turbine`` and the mode shapes at its aerodynamic stations.

    Returns
    -------
    BladeModel
        The record [SI].
    shapes : tuple of ndarray or None
        ``(flap_shape (2, n), edge_shape (n,))`` at the aerodynamic stations for the rotor room;
        ``None`` with rigid blades.
    """
    rigid = _rigid(turbine)
    if not (turbine.blade.flexible and turbine.rotor.model == "bem"):
        return rigid, None
    modes = blade_modes_of(turbine)
    points, masses = modes.quadrature()
    shape_points, _ = mode_shape_at(modes, points)
    radius = modes.radius(points)
    span = np.asarray(turbine.blade.span, dtype=float)
    shape_span, _ = mode_shape_at(modes, np.clip(span, 0.0, modes.length))
    damping = 2.0 * modes.damping_ratio * np.sqrt(modes.modal_stiffness * modes.modal_mass)
    record = rigid._replace(
        flexible=True,
        modal_mass=np.asarray(modes.modal_mass, dtype=float),
        stiffness=np.asarray(modes.modal_stiffness, dtype=float),
        centrifugal=np.asarray(modes.centrifugal_stiffness, dtype=float) - np.array([0.0, 0.0, 1.0]) * modes.modal_mass,
        damping=damping,
        mass_participation=np.asarray(modes.mass_participation, dtype=float),
        root_participation=shape_points @ (masses * points),
        axis_participation=np.asarray(modes.moment_participation, dtype=float),
        first_moment=float(np.sum(masses * points)),
        axis_moment=float(np.sum(masses * points * radius)),
    )
    return record, (np.ascontiguousarray(shape_span[:2]), np.ascontiguousarray(shape_span[2]))


def collective_edge(blades: BladeModel, rotor_speed: float) -> CollectiveEdge | None:
    """The collective edge mode for the drivetrain at ``rotor_speed`` [rad/s] (``None`` with rigid blades)."""
    if not blades.flexible:
        return None
    return CollectiveEdge(
        modal_mass=float(blades.modal_mass[EDGE]),
        damping=float(blades.damping[EDGE]),
        stiffness=float(blades.stiffness[EDGE] + rotor_speed**2 * blades.centrifugal[EDGE]),
        participation=float(blades.axis_participation[EDGE]),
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


@njit(cache=True, inline="always")
def _blade_azimuth(azimuth, blade, blades):
    return azimuth + 2.0 * math.pi * blade / blades.n_blades


def _modal_forces(loads, blade, azimuth, blades):
    """Aerodynamic and gravity forces on the three modes of ``blade`` [N]."""
    base = blade_load_index(blade, BLADE_Q_FLAP1)
    edge = loads[blade_load_index(blade, BLADE_Q_EDGE1)] + _edge_gravity(azimuth, blade, blades)
    weight = _flap_gravity(azimuth, blade, blades)
    return np.array([loads[base] + blades.mass_participation[0] * weight,
                     loads[base + 1] + blades.mass_participation[1] * weight, edge])  # fmt: skip


@njit(cache=True, inline="always")
def _flap_gravity(azimuth, blade, blades):
    """The weight along ``blade``'s flap direction per unit mass [m/s^2]: ``g·n = g_s cos β + g cos τ sin β cos ψ_b``.

    The flap direction of a coned blade on a tilted shaft, ``n = cos β x_shaft − sin β e_r``, sees
    the weight's component along the shaft ``g_s`` (downwind for an upwind end up) and, through the cone,
    its component along the blade once per revolution; times ``s_j = ∫ μ φ_j dx`` it is the weight's
    force on flap mode ``j`` (the same terms as the root moment's weight in :func:`write_blade_channels`).
    """
    psi = _blade_azimuth(azimuth, blade, blades)
    return blades.shaft_gravity * blades.cone_cos + blades.gravity_factor * blades.cone_sin * math.cos(psi)


@njit(cache=True, inline="always")
def _edge_gravity(azimuth, blade, blades):
    """The weight's force on ``blade``'s edge mode [N]: ``g cos τ s_e sin ψ_b``."""
    return blades.gravity_factor * blades.mass_participation[EDGE] * math.sin(_blade_azimuth(azimuth, blade, blades))


@njit(cache=True, inline="always")
def collective_edge_force(loads, azimuth, blades):
    """The blades' mean edge modal force [N] (aerodynamic + gravity): the drivetrain's third input."""
    if not blades.flexible:
        return 0.0
    total = 0.0
    for b in range(blades.n_blades):
        total += loads[blade_load_index(b, BLADE_Q_EDGE1)] + _edge_gravity(azimuth, b, blades)
    return total / blades.n_blades


@njit(cache=True, inline="always")
def edge_gravity_torque(state, collective_deflection, azimuth, blades):
    """The deflected blades' weight moment about the shaft [N m], driving positive.

    ``T_g = g cos τ s_e Σ_b cos ψ_b (a_b + q_c) − g cos τ sin β Σ_b sin ψ_b Σ_j s_j q_bj`` =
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
        psi = _blade_azimuth(azimuth, b, blades)
        deflection = state[_index(b, EDGE, DISPLACEMENT)] + collective_deflection
        total += math.cos(psi) * deflection
        flap += math.sin(psi) * (blades.mass_participation[0] * state[_index(b, 0, DISPLACEMENT)]
                                 + blades.mass_participation[1] * state[_index(b, 1, DISPLACEMENT)])  # fmt: skip
    return blades.gravity_factor * (blades.mass_participation[EDGE] * total - blades.cone_sin * flap)


@njit(cache=True, inline="always")
def blade_rates_of(state, collective_rate, blades, out):
    """Modal velocities (n_blades, 3) [m/s] into ``out``: flap 1, flap 2, edge (collective + asymmetric)."""
    for b in range(out.shape[0]):
        out[b, 0] = state[_index(b, 0, VELOCITY)]
        out[b, 1] = state[_index(b, 1, VELOCITY)]
        out[b, 2] = state[_index(b, EDGE, VELOCITY)] + collective_rate


@njit(cache=True, inline="always")
def blade_hub_reactions(state, azimuth, collective_acceleration, blades):
    """Inertial forces of the blades' modal accelerations on the hub [N]: (downwind, lateral +y)."""
    downwind = 0.0
    lateral = 0.0
    if not blades.flexible:
        return downwind, lateral
    for b in range(blades.n_blades):
        c = math.cos(_blade_azimuth(azimuth, b, blades))
        downwind -= blades.mass_participation[0] * state[_index(b, 0, ACCELERATION)]
        downwind -= blades.mass_participation[1] * state[_index(b, 1, ACCELERATION)]
        edge = state[_index(b, EDGE, ACCELERATION)] + collective_acceleration
        lateral += blades.mass_participation[EDGE] * edge * c  # t_b · y = −cos ψ_b, reaction −m a
    return downwind, lateral


@njit(cache=True, inline="always")
def _newmark(state, blade, mode, force, mass, damping, stiffness, dt):
    q = state[_index(blade, mode, DISPLACEMENT)]
    v = state[_index(blade, mode, VELOCITY)]
    a = state[_index(blade, mode, ACCELERATION)]
    h = 0.5 * dt
    a_new = (force - damping * (v + h * a) - stiffness * (q + dt * v + h * h * a)) / (
        mass + damping * h + stiffness * h * h
    )
    state[_index(blade, mode, DISPLACEMENT)] = q + dt * v + h * h * (a + a_new)
    state[_index(blade, mode, VELOCITY)] = v + h * (a + a_new)
    state[_index(blade, mode, ACCELERATION)] = a_new


@njit(cache=True, inline="always")
def step_blades(state, loads, azimuth, rotor_speed, hub_acceleration, blades, dt):
    """Advance every blade's flap modes and asymmetric edge mode over ``dt`` [s].

    ``hub_acceleration`` = tower-top (fore-aft downwind, side-to-side towards −y) accelerations
    [m/s^2] at the step start. The weight on each edge mode is taken at the step's end azimuth
    ``ψ + Ω Δt``, where Newmark's rule sets the equilibrium: a known force evaluated at the start
    lags one step, and the weight then does a first-order spurious work on the 1P edge motion
    (330 W on the 5 MW at 11 m/s and Δt = 0.01 s, against 0.4 W now; the energy balance test).
    """
    if not blades.flexible:
        return
    fa_acceleration, ss_acceleration = hub_acceleration
    mean_edge = collective_edge_force(loads, azimuth, blades)
    omega_squared = rotor_speed * rotor_speed
    for b in range(blades.n_blades):
        psi = _blade_azimuth(azimuth, b, blades)
        base = blade_load_index(b, BLADE_Q_FLAP1)
        weight = _flap_gravity(azimuth + rotor_speed * dt, b, blades)  # at the step's end, as the edge's
        for j in range(2):
            force = loads[base + j] + blades.mass_participation[j] * (weight - fa_acceleration)
            stiffness = blades.stiffness[j] + omega_squared * blades.centrifugal[j]
            _newmark(state, b, j, force, blades.modal_mass[j], blades.damping[j], stiffness, dt)
        # a_hub · t_b = s̈ cos ψ_b for the side-to-side coordinate towards −y
        force = (
            loads[blade_load_index(b, BLADE_Q_EDGE1)] + _edge_gravity(azimuth + rotor_speed * dt, b, blades) - mean_edge
            - blades.mass_participation[EDGE] * ss_acceleration * math.cos(psi)
        )  # fmt: skip
        stiffness = blades.stiffness[EDGE] + omega_squared * blades.centrifugal[EDGE]
        _newmark(state, b, EDGE, force, blades.modal_mass[EDGE], blades.damping[EDGE], stiffness, dt)


@njit(cache=True, inline="always")
def blade_status(state, collective_deflection, blades):
    """``status.OK``, or ``NOT_FINITE`` / ``BLADE_DEFLECTION`` when a blade's modal state is absurd."""
    if not blades.flexible:
        return status.OK
    limit = DEFLECTION_LIMIT * blades.length
    for b in range(blades.n_blades):
        flap = state[_index(b, 0, DISPLACEMENT)] + state[_index(b, 1, DISPLACEMENT)]
        edge = state[_index(b, EDGE, DISPLACEMENT)] + collective_deflection
        if not (math.isfinite(flap) and math.isfinite(edge)):
            return status.NOT_FINITE
        if abs(flap) > limit or abs(edge) > limit:
            return status.BLADE_DEFLECTION
    return status.OK


@njit(cache=True, inline="always")
def write_blade_channels(row, channels, state, loads, azimuth, collective, rotor_motion, hub_acceleration,
                         blades):  # fmt: skip
    """Write the blade root moments [N m] and blade 1's tip deflections [m] into one output ``row``.

    ``collective`` = (q_c [m], q̈_c [m/s^2]) of the drivetrain, ``rotor_motion`` = (Ω [rad/s],
    Ω̇ [rad/s^2]), ``hub_acceleration`` as in :func:`step_blades`.

    Notes
    -----
    The out-of-plane moment at the root (ElastoDyn's ``RootMyc``, coned frame) is the aerodynamic
    moment less the modal and the hub's d'Alembert terms, plus what the rotation and the weight
    give a coned blade on a tilted shaft (precone β, tilt τ, flap direction ``n = cos β x_shaft −
    sin β e_r``):

    * centrifugal ``−Ω² cos β (sin β ∫ μ x r dx + cos β Σ_j q_j ∫ μ r φ_j dx)``: the precone's
      (positive for a blade coned upwind) and the deflected blade's, which pulls it back;
    * weight ``∫ μ x dx · g (−sin τ cos β + cos τ sin β cos ψ)``: along the tilted shaft (downwind
      for an upwind end up) and, through the cone, once per revolution.
    """
    q_c, collective_acceleration = collective
    rotor_speed, rotor_acceleration = rotor_motion
    fa_acceleration, ss_acceleration = hub_acceleration
    n = blades.n_blades
    spin = rotor_speed * rotor_speed * blades.cone_cos
    for b in range(3):
        flap = 0.0
        edge = 0.0
        if b < n and blades.root_loads:
            psi = _blade_azimuth(azimuth, b, blades)
            edge_acceleration = state[_index(b, EDGE, ACCELERATION)] + collective_acceleration
            deflection = (blades.axis_participation[0] * state[_index(b, 0, DISPLACEMENT)]
                          + blades.axis_participation[1] * state[_index(b, 1, DISPLACEMENT)])  # fmt: skip
            flap = (
                loads[blade_load_index(b, BLADE_FLAP)]
                - blades.root_participation[0] * state[_index(b, 0, ACCELERATION)]
                - blades.root_participation[1] * state[_index(b, 1, ACCELERATION)]
                - blades.first_moment * fa_acceleration
                - spin * (blades.cone_sin * blades.axis_moment + blades.cone_cos * deflection)
                + blades.first_moment * _flap_gravity(azimuth, b, blades)
            )
            edge = (
                loads[blade_load_index(b, BLADE_EDGE)]
                + blades.gravity_factor * blades.first_moment * math.sin(psi)
                - blades.root_participation[EDGE] * edge_acceleration
                - blades.axis_moment * rotor_acceleration
                - blades.first_moment * ss_acceleration * math.cos(psi)
            )
        if b == 0:
            row[channels.blade1_root_flap_moment] = flap
            row[channels.blade1_root_edge_moment] = edge
        elif b == 1:
            row[channels.blade2_root_flap_moment] = flap
            row[channels.blade2_root_edge_moment] = edge
        else:
            row[channels.blade3_root_flap_moment] = flap
            row[channels.blade3_root_edge_moment] = edge
    row[channels.blade1_tip_flap_deflection] = state[_index(0, 0, DISPLACEMENT)] + state[_index(0, 1, DISPLACEMENT)]
    row[channels.blade1_tip_edge_deflection] = state[_index(0, EDGE, DISPLACEMENT)] + q_c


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

    ``V = −g cos τ s_e Σ_b sin ψ_b (a_b + q_c) − Σ_b (g·n)_b Σ_j s_j q_bj`` with the flap
    direction's weight ``(g·n)_b = −g sin τ cos β + g cos τ sin β cos ψ_b``;
    ``collective_deflection`` q_c [m] and ``azimuth`` of blade 1 [rad] broadcast with the
    state's leading axes. The forces ``−∂V/∂q`` are the room's; ``V`` also changes with the
    azimuth, ``∂V/∂ψ Ω``: the deflected blades' weight moment about the shaft, which the
    drivetrain receives (:func:`edge_gravity_torque`).
    """
    q, _ = _modal_arrays(state, blades)
    psi = np.asarray(azimuth, dtype=float)[..., None] + 2.0 * math.pi * np.arange(blades.n_blades) / blades.n_blades
    edge = q[..., EDGE] + np.asarray(collective_deflection, dtype=float)[..., None]
    flap_weight = blades.shaft_gravity * blades.cone_cos + blades.gravity_factor * blades.cone_sin * np.cos(psi)
    flap = blades.mass_participation[0] * q[..., 0] + blades.mass_participation[1] * q[..., 1]
    return -np.sum(blades.gravity_factor * blades.mass_participation[EDGE] * np.sin(psi) * edge + flap_weight * flap,
                   axis=-1)  # fmt: skip


def blade_tower_kinetic_coupling(state, collective_rate, azimuth, top_velocity, blades: BladeModel):
    """Cross kinetic energy of the blade modes and the tower top's translation [J].

    ``Σ_b (s_1 q̇_b1 + s_2 q̇_b2) v_fa + s_e (q̇_c + ȧ_b) cos ψ_b v_ss`` with ``top_velocity =
    (v_fa, v_ss)`` (downwind; towards −y) [m/s]: the mass-matrix coupling that the time loop
    exchanges once per step (the blades' base excitation and their inertia on the hub).
    """
    _, rate = _modal_arrays(state, blades)
    v_fa, v_ss = (np.asarray(v, dtype=float) for v in top_velocity)
    psi = np.asarray(azimuth, dtype=float)[..., None] + 2.0 * math.pi * np.arange(blades.n_blades) / blades.n_blades
    flap = np.sum(blades.mass_participation[:2] * rate[..., :2], axis=(-2, -1))
    edge = rate[..., EDGE] + np.asarray(collective_rate, dtype=float)[..., None]
    return flap * v_fa + blades.mass_participation[EDGE] * np.sum(edge * np.cos(psi), axis=-1) * v_ss
