"""Linear torsional drivetrain models (``rigid``, ``2dof``, ``4dof``) as state-space systems.

Each builder returns a :class:`LinearDrivetrain` holding ``x' = A x + B u`` with the input
``u = [aerodynamic torque on the rotor [N m] (LSS), generator electromagnetic torque [N m] (HSS,
positive = braking)]``, plus the output rows and energy matrices the time loop and its checks use.

Conventions shared by all models
--------------------------------
* Speeds are physical: each inertia's speed is on its own shaft [rad/s]; the generator speed is
  the HSS speed. The state vector always starts with ``rotor_speed`` (index 0) and
  ``generator_speed`` (index 1).
* Twist angles [rad] are measured on the shaft whose stiffness is given: the LSS twist and the
  ``2dof`` equivalent-shaft twist on the LSS; the stage-shaft twists of ``4dof`` each on its own
  shaft (s1 at eta1 x LSS speed, s2 at eta1 eta2 x LSS speed, s3 at HSS speed). A positive twist
  carries positive (driving) torque from the rotor towards the generator.
* All gear meshes are ideal (rigid, lossless, no backlash) and keep the sense of rotation; the
  only losses are the shaft dampers. The total ratio ``gear_ratio`` is taken as exact and the
  third stage ratio as ``gear_ratio / (eta1 eta2)`` (within 1e-6 of ``stage_ratios[2]``).
* Shaft torques are on their own shafts [N m]: the LSS torque at LSS speed, s1 at eta1 x LSS
  speed, and so on; in steady operation the s_i torque is ``T_aero / r_i`` with r_i the shaft's
  speed ratio.

References
----------
.. [1] "Assessment of the impact of frequency support on DFIG wind turbine loads" (the seed
   study of dlcrunner), Sec. II.C, Eqs. 4-7 (2-DOF and 4-DOF gearbox torsional models; Eq. 5's
   last term read as T2/J2, Eq. 7 rebuilt from the text).
.. [2] D. Dabrowski and A. Natarajan, "Assessment of gearbox operational loads and reliability
   under high mean wind speeds", Energy Procedia 80, 2015 (three-stage 5 MW gearbox data).
.. [3] J. Jonkman, S. Butterfield, W. Musial and G. Scott, "Definition of a 5-MW reference wind
   turbine for offshore system development", NREL/TP-500-38060, 2009, Sec. 5 (drivetrain) and
   Table 9-1.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from types import MappingProxyType

import numpy as np

from dlcrunner.drivetrain.chain import SpringSpec, assemble_chain, finish_chain_model
from dlcrunner.drivetrain.elements import (
    INPUT_NAMES,
    SHAFT_NAMES,
    LinearDrivetrain,
    LumpedInertia,
    TorsionalSpring,
    freeze,
)
from dlcrunner.drivetrain.parameters import DrivetrainParameters

# The records live in elements.py; they stay importable from here, where they were defined first.
__all__ = [
    "INPUT_NAMES",
    "SHAFT_NAMES",
    "LinearDrivetrain",
    "LumpedInertia",
    "TorsionalSpring",
    "MODELS",
    "build_drivetrain",
    "build_rigid_drivetrain",
    "build_two_inertia_drivetrain",
    "build_geared_chain_drivetrain",
    "two_inertia_equivalents",
]

_STAGE_LABELS = ("stage A", "stage B", "stage C")


def _downstream_rigid_shaft_torques(
    parameters: DrivetrainParameters,
    lss_acceleration_row: np.ndarray,
    lss_acceleration_input_row: np.ndarray,
    shafts: tuple[int, ...],
) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Shaft torques where everything on the generator side of the shaft turns rigidly.

    Parameters
    ----------
    parameters : DrivetrainParameters
        Drivetrain data.
    lss_acceleration_row : numpy.ndarray, shape (n,)
        LSS-referred acceleration of the generator-side inertias, state part [1/s^2 per state].
    lss_acceleration_input_row : numpy.ndarray, shape (2,)
        Same, input part [1/(kg m^2)].
    shafts : tuple of int
        Which shafts (0 = LSS, 1..3 = s1..s3) to return.

    Returns
    -------
    dict
        ``{shaft name: (row, input_row)}``, torque on the shaft's own basis [N m].

    Notes
    -----
    For shaft i at speed ratio q_i with the generator-side inertias J_k at ratios r_k:

    .. math:: T_i = \\Big(\\sum_k J_k \\frac{r_k^2}{q_i^2}\\Big)\\, q_i\\,\\dot\\omega_{LSS}
              + \\frac{N}{q_i} T_{gen}.
    """
    speed_ratios = parameters.shaft_speed_ratios
    gear_ratio = parameters.gear_ratio
    inertias_and_ratios = [
        (parameters.stage_inertias[0], speed_ratios[0]),
        (parameters.stage_inertias[1], speed_ratios[1]),
        (parameters.stage_inertias[2], speed_ratios[2]),
        (parameters.generator_inertia, gear_ratio),
    ]
    rows: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    for shaft in shafts:
        shaft_ratio = speed_ratios[shaft]
        downstream = inertias_and_ratios[shaft:]
        referred_inertia = sum(inertia * (ratio / shaft_ratio) ** 2 for inertia, ratio in downstream)
        row = referred_inertia * shaft_ratio * lss_acceleration_row
        input_row = referred_inertia * shaft_ratio * lss_acceleration_input_row
        input_row = input_row + np.array([0.0, gear_ratio / shaft_ratio])
        rows[SHAFT_NAMES[shaft]] = (freeze(row), freeze(input_row))
    return rows


def build_rigid_drivetrain(parameters: DrivetrainParameters) -> LinearDrivetrain:
    """Build the ``rigid`` model: one inertia, every shaft rigid.

    Parameters
    ----------
    parameters : DrivetrainParameters
        Drivetrain data.

    Returns
    -------
    LinearDrivetrain
        States ``("rotor_speed", "generator_speed")`` [rad/s].

    Notes
    -----
    With :math:`J = J_{rot} + J_A + \\eta_1^2 J_B + (\\eta_1\\eta_2)^2 J_C + N^2 J_{gen}`:

    .. math:: J\\,\\dot\\omega_{rot} = T_{aero} - N T_{gen}, \\qquad
              \\dot\\omega_{gen} = N\\,\\dot\\omega_{rot}.

    The generator speed is carried as a second state, always equal to N times the rotor speed
    when started so (the zero-order-hold step keeps the ratio to rounding), so that every model
    offers the same outputs. It adds no degree of freedom: A = 0.

    The LSS torque is algebraic,
    :math:`T_{lss} = T_{aero} - J_{rot}\\dot\\omega_{rot}`; the stage-shaft torques are found the
    same way from the inertias on their generator side.
    """
    gear_ratio = parameters.gear_ratio
    total_inertia = parameters.rigid_inertia
    acceleration_input_row = np.array([1.0, -gear_ratio]) / total_inertia
    state_matrix = np.zeros((2, 2))
    input_matrix = np.vstack([acceleration_input_row, gear_ratio * acceleration_input_row])
    zero_row = np.zeros(2)
    shaft_torque_rows = _downstream_rigid_shaft_torques(
        parameters, zero_row, acceleration_input_row, shafts=(0, 1, 2, 3)
    )
    lss_row, lss_input_row = shaft_torque_rows["low_speed_shaft"]
    upstream_inertia = total_inertia - gear_ratio**2 * parameters.generator_inertia
    inertias = (
        LumpedInertia("rotor", "rotor and gearbox (rigid)", upstream_inertia, 1.0, 0),
        LumpedInertia("generator", "generator", parameters.generator_inertia, gear_ratio, 1),
    )
    return LinearDrivetrain(
        name="rigid",
        state_matrix=freeze(state_matrix),
        input_matrix=freeze(input_matrix),
        state_names=("rotor_speed", "generator_speed"),
        rotor_speed_index=0,
        generator_speed_index=1,
        lss_torque_row=lss_row,
        lss_torque_input_row=lss_input_row,
        shaft_torque_rows=MappingProxyType(shaft_torque_rows),
        dissipation_matrix=freeze(np.zeros((2, 2))),
        kinetic_energy_matrix=freeze(np.diag([upstream_inertia, parameters.generator_inertia])),
        potential_energy_matrix=freeze(np.zeros((2, 2))),
        gear_ratio=gear_ratio,
        rigid_body_mode=freeze(np.array([1.0, gear_ratio])),
        inertias=inertias,
        springs=(),
    )


def two_inertia_equivalents(parameters: DrivetrainParameters) -> tuple[float, float, float]:
    """Generator-side inertia and series shaft stiffness and damping of the ``2dof`` model.

    Parameters
    ----------
    parameters : DrivetrainParameters
        Drivetrain data.

    Returns
    -------
    generator_side_inertia : float
        J2, generator plus gearbox stages, referred to the HSS [kg m^2].
    equivalent_stiffness : float
        k, the LSS in series with the LSS-referred shafts s1..s3 [N m/rad] (LSS).
    equivalent_damping : float
        c, the matching damping [N m s/rad] (LSS).

    Notes
    -----
    With the shaft speed ratios :math:`q = (1, \\eta_1, \\eta_1\\eta_2, N)` and the LSS-referred
    :math:`k_i' = q_i^2 k_i`, :math:`c_i' = q_i^2 c_i`:

    .. math:: J_2 = J_{gen} + \\frac{J_A + \\eta_1^2 J_B + (\\eta_1\\eta_2)^2 J_C}{N^2},\\qquad
              \\frac1k = \\sum_i \\frac1{k_i'},\\qquad
              c = k^2 \\sum_i \\frac{c_i'}{k_i'^2}.

    Each shaft is a spring and damper in parallel (impedance :math:`k_i' + c_i' s`); in series
    the impedances add reciprocally. The damping above is the first-order (low-frequency)
    expansion of that series impedance, :math:`k + c s + O(s^2)`, exact when every shaft has the
    same ratio c_i/k_i. It keeps the LSS damping when the gearbox shafts become rigid, which a
    plain series sum of the dampers (:math:`1/c = \\sum 1/c_i'`) would not, and the error is of
    order (f_1 / f_gearbox)^2 for the first drivetrain mode f_1.
    """
    speed_ratios = parameters.shaft_speed_ratios
    stiffnesses = (parameters.lss_stiffness, *parameters.stage_shaft_stiffness)
    dampings = (parameters.lss_damping, *parameters.stage_shaft_damping)
    referred_stiffness = [q**2 * k for q, k in zip(speed_ratios, stiffnesses, strict=True)]
    referred_damping = [q**2 * c for q, c in zip(speed_ratios, dampings, strict=True)]
    equivalent_stiffness = 1.0 / sum(1.0 / k for k in referred_stiffness)
    equivalent_damping = equivalent_stiffness**2 * sum(
        (c / k) / k for c, k in zip(referred_damping, referred_stiffness, strict=True)
    )
    eta1, eta2, _ = parameters.stage_ratios
    inertia_a, inertia_b, inertia_c = parameters.stage_inertias
    generator_side_inertia = (
        parameters.generator_inertia
        + (inertia_a + eta1**2 * inertia_b + (eta1 * eta2) ** 2 * inertia_c) / parameters.gear_ratio**2
    )
    return generator_side_inertia, equivalent_stiffness, equivalent_damping


def build_two_inertia_drivetrain(parameters: DrivetrainParameters) -> LinearDrivetrain:
    """Build the ``2dof`` model: rotor and generator side joined by one equivalent shaft.

    Parameters
    ----------
    parameters : DrivetrainParameters
        Drivetrain data.

    Returns
    -------
    LinearDrivetrain
        States ``("rotor_speed" [rad/s] LSS, "generator_speed" [rad/s] HSS,
        "drivetrain_equivalent_shaft_twist" [rad] LSS basis)``.

    Notes
    -----
    The seed study's Eqs. 4-6 with the last term of Eq. 5 read as T2/J2; J1 = J_rot, J2, k and c
    from :func:`two_inertia_equivalents`, :math:`\\vartheta = \\varphi_1 - \\varphi_2/N`:

    .. math::
        \\dot\\omega_1 &= -\\frac{c}{J_1}\\omega_1 + \\frac{c}{N J_1}\\omega_2
                         - \\frac{k}{J_1}\\vartheta + \\frac{T_{aero}}{J_1} \\\\
        \\dot\\omega_2 &= \\frac{c}{N J_2}\\omega_1 - \\frac{c}{N^2 J_2}\\omega_2
                         + \\frac{k}{N J_2}\\vartheta - \\frac{T_{gen}}{J_2} \\\\
        \\dot\\vartheta &= \\omega_1 - \\frac{\\omega_2}{N}

    Undamped, the free-free frequency is
    :math:`f = \\frac1{2\\pi}\\sqrt{k(1/J_1 + 1/(N^2 J_2))}`. The LSS torque is the equivalent
    shaft's :math:`k\\vartheta + c(\\omega_1 - \\omega_2/N)`; the s1..s3 torques are those that
    accelerate the (rigid) generator-side inertias downstream of each shaft.
    """
    gear_ratio = parameters.gear_ratio
    generator_side_inertia, stiffness, damping = two_inertia_equivalents(parameters)
    inertia_specs = [
        ("rotor", "rotor", parameters.rotor_inertia, 1.0),
        ("generator", "generator", generator_side_inertia, gear_ratio),
    ]
    spring_specs = [
        SpringSpec(
            name="drivetrain_equivalent_shaft",
            label="low-speed shaft in series with gearbox shafts",
            role="drivetrain",
            stiffness=stiffness,
            damping=damping,
            upstream_factor=1.0,
            downstream_factor=1.0 / gear_ratio,
        )
    ]
    state_matrix, input_matrix, pieces = assemble_chain("2dof", gear_ratio, inertia_specs, spring_specs)
    generator_speed_index = 1
    lss_acceleration_row = state_matrix[generator_speed_index] / gear_ratio
    lss_acceleration_input_row = input_matrix[generator_speed_index] / gear_ratio
    shaft_torque_rows = {
        "low_speed_shaft": (
            freeze(pieces["spring_torque_rows"]["drivetrain_equivalent_shaft"]),  # type: ignore[index]
            freeze(np.zeros(2)),
        )
    }
    shaft_torque_rows.update(
        _downstream_rigid_shaft_torques(parameters, lss_acceleration_row, lss_acceleration_input_row, shafts=(1, 2, 3))
    )
    return finish_chain_model("2dof", state_matrix, input_matrix, pieces, shaft_torque_rows)


def build_geared_chain_drivetrain(parameters: DrivetrainParameters) -> LinearDrivetrain:
    """Build the ``4dof`` model: rotor, gear stages A, B, C and generator on four shafts.

    Parameters
    ----------
    parameters : DrivetrainParameters
        Drivetrain data.

    Returns
    -------
    LinearDrivetrain
        Nine states: ``rotor_speed``, ``generator_speed`` (HSS), ``stage_a_speed`` (LSS speed),
        ``stage_b_speed`` (eta1 x LSS), ``stage_c_speed`` (eta1 eta2 x LSS) [rad/s], then
        ``low_speed_shaft_twist`` (LSS), ``stage_shaft_1_twist`` (own shaft, eta1 x LSS),
        ``stage_shaft_2_twist`` (eta1 eta2 x LSS), ``stage_shaft_3_twist`` (HSS) [rad].

    Notes
    -----
    The seed study's 4-DOF gearbox (stages A, B, C and the generator; its Eq. 7, rebuilt from
    the description) plus the rotor as a fifth inertia, because here no aeroelastic code models
    it: rotor -LSS(k, c)- A -s1- B -s2- C -s3- generator. Ideal meshes raise the speed by
    eta1 from A into s1, eta2 from B into s2 and eta3 from C into s3. With every shaft torque
    on its own shaft:

    .. math::
        T_{lss} &= k(\\varphi_r - \\varphi_A) + c(\\omega_r - \\omega_A), \\quad
        T_{1} = k_1(\\eta_1\\varphi_A - \\varphi_B) + c_1(\\eta_1\\omega_A - \\omega_B),
        \\;\\ldots \\\\
        J_{rot}\\dot\\omega_r &= T_{aero} - T_{lss}, \\qquad
        J_A\\dot\\omega_A = T_{lss} - \\eta_1 T_1, \\qquad
        J_B\\dot\\omega_B = T_1 - \\eta_2 T_2, \\\\
        J_C\\dot\\omega_C &= T_2 - \\eta_3 T_3, \\qquad
        J_{gen}\\dot\\omega_g = T_3 - T_{gen}.

    Referred to the LSS (multiply each stage equation by its speed ratio) this is the lumped
    chain with inertias :math:`(J_{rot}, J_A, \\eta_1^2 J_B, (\\eta_1\\eta_2)^2 J_C, N^2 J_{gen})`
    and stiffnesses :math:`(k, \\eta_1^2 k_1, (\\eta_1\\eta_2)^2 k_2, N^2 k_3)`; with all shafts
    rigid it is one inertia equal to the ``rigid`` model's.

    Keep the data physical: the state matrix spans the first drivetrain mode (about 2 Hz) to the
    stiffest gearbox mode, and a spread of more than about 1e8 between them (say a "rigid"
    1e30 N m/rad shaft on a 1e-9 kg m^2 stage) leaves the first mode below the rounding of the
    eigenvalue solver and of the matrix exponential. For a rigid gearbox use ``2dof``.
    """
    eta1, eta2, eta3 = parameters.effective_stage_ratios
    speed_ratios = parameters.shaft_speed_ratios
    inertia_a, inertia_b, inertia_c = parameters.stage_inertias
    stiffness_1, stiffness_2, stiffness_3 = parameters.stage_shaft_stiffness
    damping_1, damping_2, damping_3 = parameters.stage_shaft_damping
    inertia_specs = [
        ("rotor", "rotor", parameters.rotor_inertia, 1.0),
        ("stage_a", _STAGE_LABELS[0], inertia_a, speed_ratios[0]),
        ("stage_b", _STAGE_LABELS[1], inertia_b, speed_ratios[1]),
        ("stage_c", _STAGE_LABELS[2], inertia_c, speed_ratios[2]),
        ("generator", "generator", parameters.generator_inertia, speed_ratios[3]),
    ]
    spring_specs = [
        SpringSpec(
            "low_speed_shaft", "low-speed shaft", "drivetrain",
            parameters.lss_stiffness, parameters.lss_damping, 1.0, 1.0,
        ),
        SpringSpec("stage_shaft_1", "stage A-B", "gearbox", stiffness_1, damping_1, eta1, 1.0),
        SpringSpec("stage_shaft_2", "stage B-C", "gearbox", stiffness_2, damping_2, eta2, 1.0),
        SpringSpec(
            "stage_shaft_3", "stage C-generator", "gearbox", stiffness_3, damping_3, eta3, 1.0
        ),
    ]  # fmt: skip
    state_matrix, input_matrix, pieces = assemble_chain("4dof", parameters.gear_ratio, inertia_specs, spring_specs)
    spring_torque_rows: dict[str, np.ndarray] = pieces["spring_torque_rows"]  # type: ignore[assignment]
    shaft_torque_rows = {
        shaft_name: (freeze(spring_torque_rows[shaft_name]), freeze(np.zeros(2))) for shaft_name in SHAFT_NAMES
    }
    return finish_chain_model("4dof", state_matrix, input_matrix, pieces, shaft_torque_rows)


MODELS: Mapping[str, Callable[[DrivetrainParameters], LinearDrivetrain]] = MappingProxyType(
    {
        "rigid": build_rigid_drivetrain,
        "2dof": build_two_inertia_drivetrain,
        "4dof": build_geared_chain_drivetrain,
    }
)
"""The one registry of drivetrain models: name -> builder."""

DEFAULT_MODEL = "2dof"
"""The drivetrain model of a case that names none (the study's two-mass model)."""


def build_drivetrain(name: str, parameters: DrivetrainParameters) -> LinearDrivetrain:
    """Build the drivetrain model registered under ``name``.

    Parameters
    ----------
    name : str
        One of ``"rigid"``, ``"2dof"``, ``"4dof"`` (the keys of :data:`MODELS`) [-].
    parameters : DrivetrainParameters
        Drivetrain data.

    Returns
    -------
    LinearDrivetrain
        The linear model.

    Raises
    ------
    ValueError
        If ``name`` is not registered; the message names it and the allowed names.
    """
    try:
        builder = MODELS[name]
    except (KeyError, TypeError):
        allowed = ", ".join(repr(model_name) for model_name in MODELS)
        raise ValueError(f"unknown drivetrain model {name!r}; allowed models are {allowed}") from None
    return builder(parameters)
