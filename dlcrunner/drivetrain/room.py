"""The drivetrain room of the time loop: a linear torsional model stepped exactly.

Contract (as every kernel room): a parameter record :class:`DrivetrainModel` (the discretised
model of :data:`dlcrunner.drivetrain.MODELS`), its builder :func:`drivetrain_model` from the
validated turbine and case, the initial state :func:`drivetrain_initial_state` (steady operation),
and the numba functions :func:`step_drivetrain`, :func:`lss_torque`, :func:`drivetrain_status`
and :func:`write_drivetrain_channels`.

The inputs are ``u = [aerodynamic torque on the rotor [N m] (LSS), generator electromagnetic
torque [N m] (HSS, positive = braking), the blades' collective edge modal force [N]]``
(:data:`dlcrunner.drivetrain.INPUT_NAMES` plus the last), held over the step:
``x ← Φ x + Γ u`` (zero-order hold), exact for every mode, however stiff. With flexible blades the
collective edge mode is part of this system (:mod:`.edge_coupling`: its two states follow the
model's own, ``n_mechanical`` of them); without, the third input has no effect.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from dlcrunner import status
from dlcrunner.drivetrain.analysis import steady_state
from dlcrunner.drivetrain.edge_coupling import couple_collective_edge
from dlcrunner.drivetrain.models import LinearDrivetrain, build_drivetrain
from dlcrunner.drivetrain.parameters import DrivetrainParameters
from dlcrunner.numerics import step_linear_inputs, zero_order_hold

__all__ = [
    "INPUT_NAMES",
    "angular_momentum_row",
    "roll_acceleration_column",
    "DrivetrainModel",
    "collective_edge_of",
    "drivetrain_initial_state",
    "drivetrain_model",
    "drivetrain_parameters",
    "drivetrain_status",
    "generator_speed_of",
    "lss_torque",
    "nacelle_roll_moment",
    "rotor_speed_of",
    "rotor_speed_response",
    "step_drivetrain",
    "write_drivetrain_channels",
]

AERO_INPUT, GENERATOR_INPUT, EDGE_INPUT, ROLL_INPUT = range(4)
INPUT_NAMES = ("rotor_torque", "generator_torque", "collective_edge_force", "nacelle_roll_acceleration")
"""The kernel's drivetrain inputs ``u``: the rotor's torque about the shaft [N m], the generator torque [N m]
(HSS), the collective edge modal force [N] and the nacelle's roll acceleration about the shaft [rad/s^2]."""

OVERSPEED_FACTOR = 3.0
"""A rotor faster than this times its rated speed has diverged [-]."""
REVERSE_FACTOR = 0.05
"""A rotor turning backwards faster than this times its rated speed has diverged [-]."""


class DrivetrainModel(NamedTuple):
    """A linear torsional drivetrain discretised for one mechanical step."""

    state_matrix: np.ndarray  # [1/s …] the continuous A, (n, n)
    input_matrix: np.ndarray  # [state unit / (s input unit)] the continuous B, (n, 4)
    transition: np.ndarray  # [-] Φ, (n, n)
    input_gain: np.ndarray  # [state unit / input unit] Γ, (n, 4): inputs u of INPUT_NAMES
    rotor_speed_index: int  # index of the rotor speed [rad/s] in the state
    generator_speed_index: int  # index of the generator speed [rad/s] in the state
    lss_torque_row: np.ndarray  # [N m / state unit] LSS torque = row · x + input_row · u, (n,)
    lss_torque_input_row: np.ndarray  # [-] (4,)
    rated_rotor_speed: float  # [rad/s] for the divergence bounds
    gear_ratio: float  # [-] N
    momentum_rate_row: np.ndarray  # [N m per state unit] ḣ = row · x + input_row · u, h the angular momentum (n,)
    momentum_rate_input_row: np.ndarray  # [-] (4,), none from the roll acceleration
    added_roll_inertia: float  # [kg m^2] the drivetrain's share of the nacelle's roll inertia (rigid gearing)
    n_mechanical: int  # [-] states of the drivetrain model proper (then q_c, q̇_c with flexible blades)
    edge_index: int  # [-] index of q_c (-1: rigid blades)


def drivetrain_parameters(turbine) -> DrivetrainParameters:
    """Drivetrain parameters of ``turbine`` for the model registry."""
    d = turbine.drivetrain
    return DrivetrainParameters(
        rotor_inertia=turbine.rotor.inertia,
        generator_inertia=d.generator_inertia,
        gear_ratio=d.gear_ratio,
        lss_stiffness=d.lss_stiffness,
        lss_damping=d.lss_damping,
        stage_ratios=tuple(d.stage_ratios),
        stage_inertias=tuple(d.stage_inertias),
        stage_shaft_stiffness=tuple(d.stage_shaft_stiffness),
        stage_shaft_damping=tuple(d.stage_shaft_damping),
    )


def drivetrain_model(turbine, case, time_step: float, edge=None) -> tuple[DrivetrainModel, LinearDrivetrain]:
    """Discretise the drivetrain model ``case.gearbox`` of ``turbine`` (with the blades' collective ``edge`` mode).

    Parameters
    ----------
    turbine : Turbine
        Validated turbine (rotor, drivetrain, control rated speed) [-].
    case : SimulationCase
        Selects the model by ``case.gearbox`` [-].
    time_step : float
        Mechanical step [s].
    edge : CollectiveEdge, optional
        The blades' collective edge mode (:mod:`.edge_coupling`); none: rigid blades [SI].

    Returns
    -------
    DrivetrainModel
        The kernel's record.
    LinearDrivetrain
        The continuous model it came from (names, matrices, energy), for set-up and checks.
    """
    model = build_drivetrain(case.gearbox, drivetrain_parameters(turbine))
    n = model.state_matrix.shape[0]
    rho = model.rotor_speed_index
    roll = roll_acceleration_column(model)
    rotor_inertia = (1.0 - model.lss_torque_input_row[0]) / model.input_matrix[rho, 0]  # T_lss = T_a − J Ω̇ (rigid)
    if edge is None:
        state_matrix = model.state_matrix
        input_matrix = np.column_stack([model.input_matrix, np.zeros(n), roll])
        lss_row = model.lss_torque_row
        lss_input_row = np.append(model.lss_torque_input_row, [0.0, -rotor_inertia * (roll[rho] + 1.0)])
    else:  # the couple's inputs [aero, generator, roll, Q_c] reordered to the kernel's [aero, generator, Q_c, roll]
        state_matrix, coupled, lss_row, lss_coupled = couple_collective_edge(
            model.state_matrix, np.column_stack([model.input_matrix, roll]), rho, edge
        )
        input_matrix = coupled[:, [0, 1, 3, 2]]
        lss_input_row = lss_coupled[[0, 1, 3, 2]]
        # the edge mode's own d'Alembert force −S α per blade, and the rotor's −J α in the LSS torque
        input_matrix[:, ROLL_INPUT] -= edge.participation * input_matrix[:, EDGE_INPUT]
        lss_input_row[ROLL_INPUT] -= edge.participation * lss_input_row[EDGE_INPUT] + rotor_inertia
    transition, input_gain = zero_order_hold(state_matrix, input_matrix, time_step)
    momentum = angular_momentum_row(model, state_matrix.shape[0], edge)
    momentum_inputs = momentum @ input_matrix
    # the nacelle's roll inertia that the drivetrain adds at once: Σ J_i less what turns with the roll
    added_roll_inertia = sum(inertia.inertia for inertia in model.inertias) + momentum_inputs[ROLL_INPUT]
    momentum_inputs[ROLL_INPUT] = 0.0  # that part is in the tower's mass matrix (nacelle_roll_moment)
    rated_generator_speed = turbine.control.rated_generator_speed * (math.pi / 30.0)  # rpm to rad/s
    record = DrivetrainModel(
        state_matrix=np.ascontiguousarray(state_matrix, dtype=np.float64),
        input_matrix=np.ascontiguousarray(input_matrix, dtype=np.float64),
        transition=np.ascontiguousarray(transition),
        input_gain=np.ascontiguousarray(input_gain),
        rotor_speed_index=int(model.rotor_speed_index),
        generator_speed_index=int(model.generator_speed_index),
        lss_torque_row=np.ascontiguousarray(lss_row, dtype=np.float64),
        lss_torque_input_row=np.ascontiguousarray(lss_input_row, dtype=np.float64),
        rated_rotor_speed=rated_generator_speed / turbine.drivetrain.gear_ratio,
        gear_ratio=float(turbine.drivetrain.gear_ratio),
        momentum_rate_row=np.ascontiguousarray(momentum @ state_matrix),
        momentum_rate_input_row=np.ascontiguousarray(momentum_inputs),
        added_roll_inertia=float(max(added_roll_inertia, 0.0)),
        n_mechanical=n,
        edge_index=-1 if edge is None else n,
    )
    return record, model


def drivetrain_initial_state(
    model: LinearDrivetrain, rotor_speed: float, aero_torque: float, record: DrivetrainModel | None = None,
    edge_deflection: float = 0.0,
) -> np.ndarray:  # fmt: skip
    """Steady state at ``rotor_speed`` [rad/s] under ``aero_torque`` [N m]: speeds, preloaded twists (and q_c [m])."""
    x = steady_state(model, rotor_speed, aero_torque)
    if record is not None and record.edge_index >= 0:
        x = np.concatenate([x, [edge_deflection, 0.0]])
    return np.ascontiguousarray(x, dtype=np.float64)


@njit(cache=True, inline="always")
def collective_edge_of(state, drive):
    """Collective edge displacement [m] and velocity [m/s] (0 with rigid blades)."""
    if drive.edge_index < 0:
        return 0.0, 0.0
    return state[drive.edge_index], state[drive.edge_index + 1]


@njit(cache=True, inline="always")
def rotor_speed_of(state, drive):
    """Rotor (LSS) speed [rad/s] of the drivetrain ``state``."""
    return state[drive.rotor_speed_index]


@njit(cache=True, inline="always")
def rotor_speed_response(state, inputs, drive):
    """The rotor speed's change over the next step, affine in an added torque on the rotor held over it.

    Returns ``(ΔΩ_0, t_Ω)``: ``ΔΩ_0 = (Φ x + Γ u)_ρ − x_ρ`` [rad/s] with the step's ``inputs`` but
    the nacelle's roll acceleration (which the tower gives after the blades' exchange, and which
    the blade modes in the blade room do not see), and ``t_Ω = Γ_ρ,0`` [rad/(s N m)], the change
    per N m added to the rotor's torque ``u_0`` (:func:`dlcrunner.structure.blade_tower.solve_interface`:
    the twisted flap modes' in-plane inertia against the rotation).
    """
    rho = drive.rotor_speed_index
    change = -state[rho]
    for i in range(state.shape[0]):
        change += drive.transition[rho, i] * state[i]
    for j in range(inputs.shape[0]):
        if j != ROLL_INPUT:
            change += drive.input_gain[rho, j] * inputs[j]
    return change, drive.input_gain[rho, AERO_INPUT]


@njit(cache=True, inline="always")
def generator_speed_of(state, drive):
    """Generator (HSS) speed [rad/s] of the drivetrain ``state``."""
    return state[drive.generator_speed_index]


@njit(cache=True, inline="always")
def lss_torque(state, inputs, drive):
    """Low-speed-shaft torsional moment [N m] for ``state`` and the step's ``inputs`` [N m]."""
    torque = 0.0
    for i in range(state.shape[0]):
        torque += drive.lss_torque_row[i] * state[i]
    for j in range(inputs.shape[0]):
        torque += drive.lss_torque_input_row[j] * inputs[j]
    return torque


def roll_acceleration_column(model: LinearDrivetrain) -> np.ndarray:
    """Input column of the nacelle's roll acceleration ``α`` for the model's relative states [per rad/s^2].

    Notes
    -----
    The states are speeds relative to the nacelle; each body turns in space at its speed plus the
    nacelle's roll rate, so a roll acceleration puts the d'Alembert torque ``−J_i α`` on each
    body ``i`` (own shaft). On the rotor and the generator that is ``−J α`` times their torque
    columns (the generator's is a braking torque: ``+J_g α``); an intermediate stage's speed row
    takes torques only through its shafts, so its unit torque is ``e_i / J_i``. A rigid gearing
    thus turns the drivetrain against the roll with ``(J_0 + N J_g)/(J_0 + N² J_g)``.
    """
    column = np.zeros(model.state_count)
    last = len(model.inertias) - 1
    for index, inertia in enumerate(model.inertias):
        if index == 0:
            column -= inertia.inertia * model.input_matrix[:, 0]
        elif index == last:
            column += inertia.inertia * model.input_matrix[:, 1]
        else:
            column[inertia.speed_index] -= 1.0
    return column


def angular_momentum_row(model: LinearDrivetrain, n_states: int, edge=None) -> np.ndarray:
    """Row ``L`` of the drivetrain's angular momentum about the shaft relative to the nacelle, ``h = L · x`` [N m s].

    Parameters
    ----------
    model : LinearDrivetrain
        The model: each inertia ``J_i`` at its own speed ``x[speed_index]`` [kg m^2].
    n_states : int
        Length of the state the kernel steps (with the collective edge mode: ``n + 2``) [-].
    edge : CollectiveEdge, optional
        The blades' collective edge mode [SI].

    Returns
    -------
    ndarray, shape (n_states,)
        ``L`` [kg m^2 on the speeds, kg m on the edge rate].

    Notes
    -----
    ``h = Σ_i J_i ω_i + B S q̇_c``: every body turns about an axis parallel to the shaft at its
    own speed (co-rotating stages), and the blades' collective edge motion carries the
    moment participation ``S`` of each of the ``B`` blades (:mod:`.edge_coupling`).
    """
    row = np.zeros(n_states)
    for inertia in model.inertias:
        row[inertia.speed_index] += inertia.inertia
    if edge is not None:
        row[model.state_count + 1] = edge.n_blades * edge.participation
    return row


@njit(cache=True, inline="always")
def nacelle_roll_moment(state, inputs, drive):
    """Roll moment of the drivetrain and the rotor on the nacelle about the shaft [N m], ``u_0 − ḣ``.

    Parameters
    ----------
    state : ndarray
        Drivetrain state [rad/s, rad, m, m/s].
    inputs : ndarray, shape (4,)
        The step's inputs (:data:`INPUT_NAMES`): the rotor's torque about the shaft (aerodynamic
        plus the deflected blades' weight) [N m], the generator torque [N m] (HSS), the collective
        edge force [N], the nacelle's roll acceleration [rad/s^2].

    Notes
    -----
    The angular-momentum balance of everything that turns relative to the nacelle (rotor,
    gear stages, generator rotor, the blades' collective edge motion): the external torque on it
    less the rate of its angular momentum ``h`` (:func:`angular_momentum_row`) is what the
    bearings, the gearbox housing and the generator stator pass to the nacelle. In steady
    rotation it is ``N T_em`` (the generator torque's reaction); while the generator accelerates
    the geared inertias add ``N (N − 1) J_g ω̇_r`` and the like.
    The nacelle's roll acceleration ``α`` turns the bodies in space; what it costs at once,
    ``(Σ J_i + L b_α) α`` (``added_roll_inertia``: zero for a chain of shafts, the geared generator's
    for ``rigid``), is left out here and carried by the tower's roll inertia instead, so the
    exchange between the rooms stays explicit.
    """
    rate = 0.0
    for i in range(state.shape[0]):
        rate += drive.momentum_rate_row[i] * state[i]
    for j in range(inputs.shape[0]):
        rate += drive.momentum_rate_input_row[j] * inputs[j]
    return inputs[0] - rate


@njit(cache=True, inline="always")
def step_drivetrain(state, inputs, drive, scratch):
    """Advance ``state`` in place over one step with ``inputs`` held [N m]; ``scratch`` has its shape."""
    step_linear_inputs(drive.transition, state, drive.input_gain, inputs, scratch)
    for i in range(state.shape[0]):
        state[i] = scratch[i]


@njit(cache=True, inline="always")
def drivetrain_status(state, drive):
    """``status.OK`` or why the drivetrain state has diverged (not finite, overspeed, reverse)."""
    speed = state[drive.rotor_speed_index]
    if not math.isfinite(speed):
        return status.NOT_FINITE
    if speed > OVERSPEED_FACTOR * drive.rated_rotor_speed:
        return status.OVERSPEED
    if speed < -REVERSE_FACTOR * drive.rated_rotor_speed:
        return status.REVERSE
    return status.OK


@njit(cache=True, inline="always")
def write_drivetrain_channels(row, channels, state, inputs, drive):
    """Write the drivetrain's channels (SI) into one output ``row``."""
    row[channels.rotor_speed] = state[drive.rotor_speed_index]
    row[channels.generator_speed] = state[drive.generator_speed_index]
    row[channels.lss_torque] = lss_torque(state, inputs, drive)
