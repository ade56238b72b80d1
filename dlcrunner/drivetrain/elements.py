"""The records of a linear torsional drivetrain model: its inertias, its shafts and the model.

:class:`LinearDrivetrain` holds ``x' = A x + B u`` with its output rows and energy matrices;
:class:`LumpedInertia` and :class:`TorsionalSpring` describe the chain it was built from. The
builders are in :mod:`dlcrunner.drivetrain.models`, the conventions (shafts, twists, signs) in its
module documentation.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

__all__ = [
    "INPUT_NAMES",
    "SHAFT_NAMES",
    "LinearDrivetrain",
    "LumpedInertia",
    "TorsionalSpring",
    "freeze",
]

INPUT_NAMES: tuple[str, str] = ("aerodynamic_torque", "generator_torque")
"""Names of the two inputs, in input-matrix column order."""

SHAFT_NAMES: tuple[str, str, str, str] = (
    "low_speed_shaft",
    "stage_shaft_1",
    "stage_shaft_2",
    "stage_shaft_3",
)
"""Keys of :attr:`LinearDrivetrain.shaft_torque_rows`: the LSS and gearbox shafts s1, s2, s3."""


def freeze(array: np.ndarray) -> np.ndarray:
    """Return a float copy of ``array`` that cannot be written to.

    Parameters
    ----------
    array : numpy.ndarray
        Matrix or row of a model [any unit].

    Returns
    -------
    numpy.ndarray
        A float copy with the ``writeable`` flag cleared [same unit].
    """
    frozen = np.array(array, dtype=float)
    frozen.setflags(write=False)
    return frozen


@dataclass(frozen=True, eq=False)
class LumpedInertia:
    """One rigid inertia of a drivetrain model.

    Parameters
    ----------
    name : str
        Identifier, e.g. ``"rotor"``, ``"stage_a"``, ``"generator"`` [-].
    label : str
        Name for people, used in mode names, e.g. ``"stage A"`` [-].
    inertia : float
        Inertia about its own shaft, at its own speed [kg m^2].
    speed_ratio : float
        Its speed per unit rotor speed in rigid-body rotation [-] (1 for the rotor and stage A,
        N for the generator).
    speed_index : int
        Index of its speed in the state vector [-].
    """

    name: str
    label: str
    inertia: float
    speed_ratio: float
    speed_index: int


@dataclass(frozen=True, eq=False)
class TorsionalSpring:
    """One shaft (spring and damper in parallel) between two inertias of a chain.

    Parameters
    ----------
    name : str
        Identifier, e.g. ``"low_speed_shaft"``, ``"stage_shaft_1"``, or
        ``"drivetrain_equivalent_shaft"`` for ``2dof`` [-].
    label : str
        Name for people, used in mode names, e.g. ``"stage A-B"`` [-].
    role : str
        ``"drivetrain"`` for the shaft from the rotor (the LSS or its ``2dof`` equivalent),
        ``"gearbox"`` for a stage shaft [-].
    stiffness : float
        Stiffness on the basis of its twist [N m/rad].
    damping : float
        Damping on the basis of its twist [N m s/rad].
    twist_index : int
        Index of its twist angle in the state vector [-].
    upstream_inertia : int
        Index, into :attr:`LinearDrivetrain.inertias`, of the rotor-side inertia [-].
    downstream_inertia : int
        Index of the generator-side inertia [-].
    upstream_factor : float
        a in ``twist = a phi_up - b phi_down`` (the mesh ratio for a stage shaft) [-].
    downstream_factor : float
        b in the same relation (1/N for the ``2dof`` equivalent shaft) [-].
    """

    name: str
    label: str
    role: str
    stiffness: float
    damping: float
    twist_index: int
    upstream_inertia: int
    downstream_inertia: int
    upstream_factor: float
    downstream_factor: float


@dataclass(frozen=True, eq=False)
class LinearDrivetrain:
    """A linear torsional drivetrain model ``x' = A x + B u``.

    Parameters
    ----------
    name : str
        Model name, one of the keys of :data:`MODELS` [-].
    state_matrix : numpy.ndarray, shape (n, n)
        A [1/s between speeds, 1/s^2 from twists to speeds, - from speeds to twists].
    input_matrix : numpy.ndarray, shape (n, 2)
        B [1/(kg m^2)] (speed rows; zero in the twist rows); columns follow
        :data:`INPUT_NAMES`: aerodynamic torque on the rotor [N m] (LSS) and generator
        electromagnetic torque [N m] (HSS, positive = braking).
    state_names : tuple of str
        Name of every state, e.g. ``("rotor_speed", "generator_speed", "drivetrain_twist")``.
    rotor_speed_index : int
        ``x[rotor_speed_index]`` is the rotor speed [rad/s] (LSS).
    generator_speed_index : int
        ``x[generator_speed_index]`` is the generator speed at the HSS [rad/s] (physical, not
        LSS-referred).
    lss_torque_row : numpy.ndarray, shape (n,)
        LSS torque [N m] = ``lss_torque_row @ x + lss_torque_input_row @ u``.
    lss_torque_input_row : numpy.ndarray, shape (2,)
        Feed-through of the LSS torque [-]; nonzero only for ``rigid``, where the shaft torque is
        algebraic: ``T_lss = T_aero - J_rot * rotor acceleration``.
    shaft_torque_rows : Mapping[str, tuple[numpy.ndarray, numpy.ndarray]]
        For each of :data:`SHAFT_NAMES`, ``(row, input_row)`` with shaft torque [N m] on its own
        shaft ``= row @ x + input_row @ u``. Where a model has no spring for a shaft (``rigid``,
        and s1..s3 in ``2dof``) the torque is the one that accelerates the rigid inertias on the
        generator side of that shaft and balances the generator torque.
    dissipation_matrix : numpy.ndarray, shape (n, n)
        Symmetric D: damper power loss [W] = ``x @ D @ x``.
    kinetic_energy_matrix : numpy.ndarray, shape (n, n)
        Kinetic energy [J] = ``0.5 x @ K @ x``.
    potential_energy_matrix : numpy.ndarray, shape (n, n)
        Spring energy [J] = ``0.5 x @ P @ x``.
    gear_ratio : float
        Total gear ratio N [-]; the steady generator torque is ``aero_torque / gear_ratio``.
    rigid_body_mode : numpy.ndarray, shape (n,)
        State of unit rotor speed in rigid rotation: each speed equals its speed ratio, every
        twist is zero [rad/s per rad/s]. ``A @ rigid_body_mode = 0``.
    inertias : tuple of LumpedInertia
        The model's inertias, rotor to generator.
    springs : tuple of TorsionalSpring
        The model's shafts, rotor to generator (empty for ``rigid``).

    Notes
    -----
    Power balance, for any state x and input u of a chain model:

    .. math:: \\frac{d}{dt}\\Big(\\tfrac12 x^T K x + \\tfrac12 x^T P x\\Big)
              = T_{aero}\\,\\omega_{rot} - T_{gen}\\,\\omega_{gen} - x^T D x .

    For ``rigid`` it holds on states with ``generator_speed = N rotor_speed``.
    """

    name: str
    state_matrix: np.ndarray
    input_matrix: np.ndarray
    state_names: tuple[str, ...]
    rotor_speed_index: int
    generator_speed_index: int
    lss_torque_row: np.ndarray
    lss_torque_input_row: np.ndarray
    shaft_torque_rows: Mapping[str, tuple[np.ndarray, np.ndarray]]
    dissipation_matrix: np.ndarray
    kinetic_energy_matrix: np.ndarray
    potential_energy_matrix: np.ndarray
    gear_ratio: float
    rigid_body_mode: np.ndarray
    inertias: tuple[LumpedInertia, ...]
    springs: tuple[TorsionalSpring, ...]

    @property
    def state_count(self) -> int:
        """Number of states n [-]."""
        return len(self.state_names)

    @property
    def twist_indices(self) -> tuple[int, ...]:
        """State indices of the twist angles, rotor to generator [-]."""
        return tuple(spring.twist_index for spring in self.springs)

    def total_energy(self, state: np.ndarray) -> float:
        """Kinetic plus spring energy [J] of ``state`` (the state vector [rad/s, rad])."""
        state = np.asarray(state, dtype=float)
        return 0.5 * float(state @ (self.kinetic_energy_matrix + self.potential_energy_matrix) @ state)
