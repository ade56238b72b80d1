"""Assembly of a chain drivetrain model: rotor - shaft - inertia - ... - shaft - generator.

:func:`assemble_chain` builds A, B and the energy matrices of any such chain from its inertias
and shafts (the ``2dof`` and ``4dof`` models); :func:`finish_chain_model` wraps them into a
read-only :class:`LinearDrivetrain`. Conventions as in :mod:`dlcrunner.drivetrain.models`.
"""

from __future__ import annotations

from dataclasses import dataclass
from types import MappingProxyType

import numpy as np

from dlcrunner.drivetrain.elements import LinearDrivetrain, LumpedInertia, TorsionalSpring, freeze

__all__ = ["SpringSpec", "assemble_chain", "finish_chain_model"]


@dataclass(frozen=True)
class SpringSpec:
    """What a chain builder says about one shaft; :func:`assemble_chain` adds the indices.

    Parameters
    ----------
    name : str
        Identifier, e.g. ``"low_speed_shaft"`` [-].
    label : str
        Name for people, used in mode names [-].
    role : str
        ``"drivetrain"`` or ``"gearbox"`` (see :class:`TorsionalSpring`) [-].
    stiffness : float
        Stiffness on the basis of its twist [N m/rad].
    damping : float
        Damping on the basis of its twist [N m s/rad].
    upstream_factor : float
        a in ``twist = a phi_up - b phi_down`` [-].
    downstream_factor : float
        b in the same relation [-].
    """

    name: str
    label: str
    role: str
    stiffness: float
    damping: float
    upstream_factor: float
    downstream_factor: float


def assemble_chain(
    name: str,
    gear_ratio: float,
    inertia_specs: list[tuple[str, str, float, float]],
    spring_specs: list[SpringSpec],
) -> tuple[np.ndarray, np.ndarray, dict[str, object]]:
    """Assemble A, B and the energy matrices of a chain rotor - ... - generator.

    Parameters
    ----------
    name : str
        Model name, for messages [-].
    gear_ratio : float
        Total gear ratio [-].
    inertia_specs : list of (name, label, inertia [kg m^2], speed ratio [-])
        Inertias in chain order, the rotor first and the generator last.
    spring_specs : list of SpringSpec
        ``len(inertia_specs) - 1`` shafts, spring i joining inertia i to inertia i + 1.

    Returns
    -------
    state_matrix, input_matrix, pieces
        A, B and a dict of the other model fields.

    Notes
    -----
    Shaft i with twist :math:`\\theta_i = a_i\\varphi_i - b_i\\varphi_{i+1}` carries the torque
    :math:`T_i = k_i\\theta_i + c_i(a_i\\omega_i - b_i\\omega_{i+1})` on its own basis; by
    virtual work it acts with :math:`-a_i T_i` on inertia i and :math:`+b_i T_i` on inertia
    i + 1:

    .. math:: J_i\\dot\\omega_i = b_{i-1}T_{i-1} - a_i T_i \\;(+T_{aero}\\text{ on the rotor},
              -T_{gen}\\text{ on the generator}),\\qquad
              \\dot\\theta_i = a_i\\omega_i - b_i\\omega_{i+1}.
    """
    if len(spring_specs) != len(inertia_specs) - 1:
        raise ValueError(f"{name}: a chain needs one spring fewer than inertias")
    inertia_count = len(inertia_specs)
    state_count = inertia_count + len(spring_specs)
    # State order: rotor speed, generator speed, the other speeds in chain order, the twists.
    speed_indices = [0] + list(range(2, inertia_count)) + [1]
    chain_speed_names = [f"{spec[0]}_speed" for spec in inertia_specs]
    state_names = [""] * state_count
    for chain_index, state_index in enumerate(speed_indices):
        state_names[state_index] = chain_speed_names[chain_index]
    inertias = tuple(
        LumpedInertia(spec[0], spec[1], spec[2], spec[3], speed_indices[chain_index])
        for chain_index, spec in enumerate(inertia_specs)
    )

    state_matrix = np.zeros((state_count, state_count))
    input_matrix = np.zeros((state_count, 2))
    kinetic = np.zeros((state_count, state_count))
    potential = np.zeros((state_count, state_count))
    dissipation = np.zeros((state_count, state_count))
    rigid_body_mode = np.zeros(state_count)
    for inertia in inertias:
        kinetic[inertia.speed_index, inertia.speed_index] = inertia.inertia
        rigid_body_mode[inertia.speed_index] = inertia.speed_ratio

    springs = []
    spring_torque_rows: dict[str, np.ndarray] = {}
    for spring_index, spec in enumerate(spring_specs):
        twist_index = inertia_count + spring_index
        state_names[twist_index] = f"{spec.name}_twist"
        upstream, downstream = inertias[spring_index], inertias[spring_index + 1]
        relative_speed_row = np.zeros(state_count)
        relative_speed_row[upstream.speed_index] += spec.upstream_factor
        relative_speed_row[downstream.speed_index] -= spec.downstream_factor
        torque_row = spec.damping * relative_speed_row
        torque_row[twist_index] += spec.stiffness
        state_matrix[twist_index] += relative_speed_row
        state_matrix[upstream.speed_index] -= spec.upstream_factor * torque_row / upstream.inertia
        state_matrix[downstream.speed_index] += spec.downstream_factor * torque_row / downstream.inertia
        potential[twist_index, twist_index] = spec.stiffness
        dissipation += spec.damping * np.outer(relative_speed_row, relative_speed_row)
        spring_torque_rows[spec.name] = torque_row
        springs.append(
            TorsionalSpring(
                name=spec.name,
                label=spec.label,
                role=spec.role,
                stiffness=spec.stiffness,
                damping=spec.damping,
                twist_index=twist_index,
                upstream_inertia=spring_index,
                downstream_inertia=spring_index + 1,
                upstream_factor=spec.upstream_factor,
                downstream_factor=spec.downstream_factor,
            )
        )
    rotor, generator = inertias[0], inertias[-1]
    input_matrix[rotor.speed_index, 0] = 1.0 / rotor.inertia
    input_matrix[generator.speed_index, 1] = -1.0 / generator.inertia
    pieces: dict[str, object] = {
        "state_names": tuple(state_names),
        "inertias": inertias,
        "springs": tuple(springs),
        "kinetic": kinetic,
        "potential": potential,
        "dissipation": dissipation,
        "rigid_body_mode": rigid_body_mode,
        "spring_torque_rows": spring_torque_rows,
        "gear_ratio": gear_ratio,
    }
    return state_matrix, input_matrix, pieces


def finish_chain_model(
    name: str,
    state_matrix: np.ndarray,
    input_matrix: np.ndarray,
    pieces: dict[str, object],
    shaft_torque_rows: dict[str, tuple[np.ndarray, np.ndarray]],
) -> LinearDrivetrain:
    """Wrap assembled chain matrices into a read-only :class:`LinearDrivetrain`."""
    lss_row, lss_input_row = shaft_torque_rows["low_speed_shaft"]
    return LinearDrivetrain(
        name=name,
        state_matrix=freeze(state_matrix),
        input_matrix=freeze(input_matrix),
        state_names=pieces["state_names"],  # type: ignore[arg-type]
        rotor_speed_index=0,
        generator_speed_index=1,
        lss_torque_row=lss_row,
        lss_torque_input_row=lss_input_row,
        shaft_torque_rows=MappingProxyType(dict(shaft_torque_rows)),
        dissipation_matrix=freeze(pieces["dissipation"]),  # type: ignore[arg-type]
        kinetic_energy_matrix=freeze(pieces["kinetic"]),  # type: ignore[arg-type]
        potential_energy_matrix=freeze(pieces["potential"]),  # type: ignore[arg-type]
        gear_ratio=float(pieces["gear_ratio"]),  # type: ignore[arg-type]
        rigid_body_mode=freeze(pieces["rigid_body_mode"]),  # type: ignore[arg-type]
        inertias=pieces["inertias"],  # type: ignore[arg-type]
        springs=pieces["springs"],  # type: ignore[arg-type]
    )
