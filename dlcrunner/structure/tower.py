"""The tower room of the time loop: first fore-aft and side-to-side bending modes.

Contract (as every kernel room): a parameter record :class:`TowerModel`, its builder
:func:`tower_model` from the validated turbine, the initial state :func:`tower_initial_state`
(steady deflection under the mean thrust and drivetrain reaction) and the numba functions
:func:`tower_top_velocity`, :func:`step_tower`, :func:`tower_status` and
:func:`write_tower_channels`.

Each direction is one mode of :mod:`.tower_modes` (unit top displacement ``q``)::

    m* q̈ + 2 ζ m* ω q̇ + k* q = Q,

fore-aft ``Q = F (φ(H) + (h_hub − H) φ'(H))`` from the rotor thrust ``F`` at the hub, side-to-side
``Q = M_x φ'(H)`` from the drivetrain's roll moment on the nacelle ``M_x = N T_em`` (the reaction
of the gearbox housing and the generator stator: ElastoDyn's tower-top slope coupling, the
path from an inertial-response torque to the tower-top side moment). Both are stepped exactly
for loads held over the step (zero-order hold). The rotor sees the tower-top velocity in its
relative wind, so aerodynamic damping of the fore-aft mode arises by itself.

Loads (ElastoDyn's sign conventions: x downwind, z up, moments right-handed):

* tower-top roll moment (``YawBrMxp``): ``N T_em``;
* tower-base fore-aft moment (``TwrBsMyt``): ``F h_hub − S q̈ + W q`` and side-to-side
  (``TwrBsMxt``): ``M_x − S q̈ + W q``, with the inertial first moment ``S = Σ m z φ`` and the
  weight moment ``W = g Σ m φ`` of the mode (d'Alembert plus P-Δ; one mode, so higher modes'
  quasi-static contributions are in ``F h_hub`` and ``M_x`` but not their dynamics).

Not modelled: the second modes, the rotor-nacelle assembly's rotary inertia and mass offsets,
the tower-top rotation's feedback into the drivetrain and rotor speed, tower shadow.

References
----------
.. [1] J. M. Jonkman, M. L. Buhl, *FAST User's Guide*, NREL/EL-500-38230, 2005 (ElastoDyn
   degrees of freedom and output channels).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from dlcrunner import status
from dlcrunner.numerics import step_linear_inputs, zero_order_hold
from dlcrunner.structure.tower_modes import tower_mode

__all__ = [
    "TOWER_STATE_SIZE",
    "TowerModel",
    "step_tower",
    "tower_initial_state",
    "tower_model",
    "tower_status",
    "tower_top_velocity",
    "write_tower_channels",
]

FA_DISPLACEMENT, FA_VELOCITY, SS_DISPLACEMENT, SS_VELOCITY = 0, 1, 2, 3  # tower state block [m], [m/s]
TOWER_STATE_SIZE = 4
DEFLECTION_LIMIT = 0.2
"""Largest plausible top deflection as a share of the tower height [-]."""


class TowerModel(NamedTuple):
    """The tower's two modes discretised for one step, with their load coefficients."""

    transition: np.ndarray  # [-] Φ (4, 4) of [q_fa, q̇_fa, q_ss, q̇_ss]
    input_gain: np.ndarray  # [m/N, (m/s)/N] Γ (4, 2) for the generalised forces [Q_fa, Q_ss] [N]
    thrust_factor: float  # [-] Q_fa per unit thrust: φ(H) + (h_hub − H) φ'(H)
    roll_factor: float  # [1/m] Q_ss per unit roll moment: φ'(H)
    modal_mass: np.ndarray  # [kg] (fa, ss)
    modal_stiffness: np.ndarray  # [N/m] (fa, ss)
    modal_damping: np.ndarray  # [N s/m] (fa, ss)
    first_moment: np.ndarray  # [kg m] (fa, ss) S
    weight_moment: np.ndarray  # [N] (fa, ss) W
    hub_height: float  # [m] thrust arm about the tower base
    height: float  # [m] tower height, for the deflection bound


def _oscillator(mass, damping, stiffness):
    return np.array([[0.0, 1.0], [-stiffness / mass, -damping / mass]]), np.array([0.0, 1.0 / mass])


def tower_model(turbine, case, time_step: float) -> TowerModel:
    """The first fore-aft and side-to-side modes of ``turbine.tower`` for ``time_step`` [s]."""
    tower = turbine.tower
    modes = [tower_mode(tower, tower.top_mass, "fore_aft"), tower_mode(tower, tower.top_mass, "side_side")]
    mass = np.array([m.modal_mass for m in modes])
    stiffness = np.array([m.modal_stiffness for m in modes])
    damping = 2.0 * tower.damping_ratio * np.sqrt(stiffness * mass)
    state_matrix = np.zeros((4, 4))
    input_matrix = np.zeros((4, 2))
    for i in range(2):
        a, b = _oscillator(mass[i], damping[i], stiffness[i])
        state_matrix[2 * i : 2 * i + 2, 2 * i : 2 * i + 2] = a
        input_matrix[2 * i : 2 * i + 2, i] = b
    transition, input_gain = zero_order_hold(state_matrix, input_matrix, time_step)
    overhang = turbine.rotor.hub_height - tower.height
    return TowerModel(
        transition=np.ascontiguousarray(transition),
        input_gain=np.ascontiguousarray(input_gain),
        thrust_factor=1.0 + overhang * modes[0].top_slope,
        roll_factor=modes[1].top_slope,
        modal_mass=mass,
        modal_stiffness=stiffness,
        modal_damping=damping,
        first_moment=np.array([m.first_moment for m in modes]),
        weight_moment=np.array([m.weight_moment for m in modes]),
        hub_height=float(turbine.rotor.hub_height),
        height=float(tower.height),
    )


def tower_initial_state(tower: TowerModel, thrust: float, roll_moment: float) -> np.ndarray:
    """Steady deflection under ``thrust`` [N] and the drivetrain's ``roll_moment`` [N m], at rest."""
    state = np.zeros(TOWER_STATE_SIZE)
    state[FA_DISPLACEMENT] = tower.thrust_factor * thrust / tower.modal_stiffness[0]
    state[SS_DISPLACEMENT] = tower.roll_factor * roll_moment / tower.modal_stiffness[1]
    return state


@njit(cache=True, inline="always")
def tower_top_velocity(state):
    """Fore-aft velocity of the tower top [m/s] (downwind positive), seen by the rotor."""
    return state[FA_VELOCITY]


@njit(cache=True, inline="always")
def _modal_accelerations(state, thrust, roll_moment, tower):
    forces = (tower.thrust_factor * thrust, tower.roll_factor * roll_moment)
    fa = forces[0] - tower.modal_damping[0] * state[FA_VELOCITY] - tower.modal_stiffness[0] * state[FA_DISPLACEMENT]
    ss = forces[1] - tower.modal_damping[1] * state[SS_VELOCITY] - tower.modal_stiffness[1] * state[SS_DISPLACEMENT]
    return fa / tower.modal_mass[0], ss / tower.modal_mass[1]


@njit(cache=True, inline="always")
def step_tower(state, thrust, roll_moment, tower, inputs, scratch):
    """Advance the tower ``state`` in place with ``thrust`` [N] and ``roll_moment`` [N m] held over the step."""
    inputs[0] = tower.thrust_factor * thrust
    inputs[1] = tower.roll_factor * roll_moment
    step_linear_inputs(tower.transition, state, tower.input_gain, inputs, scratch)
    for i in range(state.shape[0]):
        state[i] = scratch[i]


@njit(cache=True, inline="always")
def tower_status(state, tower):
    """``status.OK``, or ``NOT_FINITE`` / ``TOWER_DEFLECTION`` when a top deflection is absurd."""
    for i in range(state.shape[0]):
        if not math.isfinite(state[i]):
            return status.NOT_FINITE
    limit = DEFLECTION_LIMIT * tower.height
    if abs(state[FA_DISPLACEMENT]) > limit or abs(state[SS_DISPLACEMENT]) > limit:
        return status.TOWER_DEFLECTION
    return status.OK


@njit(cache=True, inline="always")
def write_tower_channels(row, channels, state, thrust, roll_moment, tower):
    """Write the tower's channels (SI) into one output ``row``: top deflections [m], top and base moments [N m]."""
    fa_acceleration, ss_acceleration = _modal_accelerations(state, thrust, roll_moment, tower)
    row[channels.tower_top_fa_displacement] = state[FA_DISPLACEMENT]
    row[channels.tower_top_ss_displacement] = state[SS_DISPLACEMENT]
    row[channels.tower_top_side_moment] = roll_moment
    row[channels.tower_base_fa_moment] = (
        thrust * tower.hub_height
        - tower.first_moment[0] * fa_acceleration
        + tower.weight_moment[0] * state[FA_DISPLACEMENT]
    )
    row[channels.tower_base_ss_moment] = (
        roll_moment - tower.first_moment[1] * ss_acceleration + tower.weight_moment[1] * state[SS_DISPLACEMENT]
    )
