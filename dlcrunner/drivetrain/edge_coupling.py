"""The blades' collective edgewise mode in the drivetrain's linear model (rotor–edge mass coupling).

* :func:`couple_collective_edge` -- extends ``x' = A x + B u`` of any drivetrain model of
  :data:`dlcrunner.drivetrain.MODELS` by the collective edge mode ``q_c`` of ``B`` blades and a
  third input, the collective edge modal force ``Q_c`` [N].

Notes
-----
The rotor (inertia ``J``, blades included as rigid) and the collective edge mode (modal mass
``m``, damping ``c``, stiffness ``k`` at the operating rotor speed, moment participation
``S = ∫ μ r φ dx`` about the rotor axis) share a mass matrix (ElastoDyn's rotor–blade coupling):

.. math::
    J\\dot\\Omega + B S\\,\\ddot q_c = \\tau = T_{aero} - T_{shaft},\\qquad
    m\\,\\ddot q_c + S\\,\\dot\\Omega + c\\,\\dot q_c + k\\,q_c = Q_c,

with ``τ = J (A_ρ x + B_ρ u)`` the rotor row of the uncoupled model. Solving the 2 × 2 mass
matrix (determinant ``Δ = J m − B S²`` > 0 by the Cauchy–Schwarz inequality, since ``J`` holds
the blades' inertia) gives the coupled rows; the LSS torque is ``T_aero − J Ω̇ − B S q̈_c`` for
every model (the shaft spring's torque where there is one). A speed the uncoupled model ties
to the rotor's (the ``rigid`` model's generator, ``N Ω``) gets the rotor's coupled row times
its ratio, so it stays tied. This coupling is strong
(``B S²/(J m)`` ≈ 0.86 for the NREL 5 MW rotor), so it is solved with the drivetrain in one
exactly discretised system rather than exchanged between rooms: it lowers the 5 MW
locked-generator torsion mode from about 0.75 Hz (rigid rotor on the shaft spring) towards
0.62 Hz (Jonkman 2009, Table 9-1). The asymmetric edge modes do not couple with the rotor speed
(their moments about the axis cancel) and stay in the blade room. With the blades' structural
twist the flap modes move in the rotor plane too and carry their own, much weaker participation
``T_j = ∫ μ r a_y,j dx`` (``B T_1²/(J m_1)`` ≈ 0.014 for the NREL 5 MW); they stay in the blade
room, coupled with the tower, and reach the rotor through the implicit blade–tower exchange with
the rotor speed as its fourth coordinate (:mod:`dlcrunner.structure.blade_tower`).

References
----------
.. [1] J. M. Jonkman, M. L. Buhl, *FAST User's Guide*, NREL/EL-500-38230, 2005 (ElastoDyn's
   rotor and blade degrees of freedom).
.. [2] J. Jonkman et al., *Definition of a 5-MW Reference Wind Turbine*, NREL/TP-500-38060,
   2009, Table 9-1.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

__all__ = ["CollectiveEdge", "collective_edge_energy", "couple_collective_edge"]


class CollectiveEdge(NamedTuple):
    """The collective edge mode as the drivetrain sees it."""

    modal_mass: float  # [kg] m
    damping: float  # [N s/m] c
    stiffness: float  # [N/m] k at the operating rotor speed
    participation: float  # [kg m] S = ∫ μ r φ dx about the rotor axis
    n_blades: int  # [-] B


def couple_collective_edge(state_matrix, input_matrix, rotor_speed_index, edge: CollectiveEdge):
    """Coupled ``(A', B', lss_row, lss_input_row)`` with the states ``[x, q_c, q̇_c]`` and inputs ``[u, Q_c]``.

    Parameters
    ----------
    state_matrix, input_matrix : ndarray
        ``A`` (n, n) and ``B`` (n, k) of the uncoupled drivetrain [SI]; the first column of ``B``
        is the aerodynamic torque on the rotor, the others any torques the model takes.
    rotor_speed_index : int
        Row of the rotor speed [-].
    edge : CollectiveEdge
        The mode [SI].

    Returns
    -------
    state_matrix, input_matrix : ndarray
        ``A'`` (n + 2, n + 2) and ``B'`` (n + 2, k + 1), ``Q_c`` the last input [SI].
    lss_row, lss_input_row : ndarray
        LSS torque ``= lss_row · x' + lss_input_row · u'`` [N m per state unit], (n + 2,) and (k + 1,).
    """
    a = np.asarray(state_matrix, dtype=float)
    b = np.asarray(input_matrix, dtype=float)
    n, k_inputs = a.shape[0], b.shape[1]
    rho = rotor_speed_index
    inertia = 1.0 / b[rho, 0]  # the aerodynamic torque enters the rotor row as 1/J
    m, c, k, s = edge.modal_mass, edge.damping, edge.stiffness, edge.participation
    coupling = edge.n_blades * s
    determinant = inertia * m - coupling * s
    if determinant <= 0.0:
        raise ValueError(f"rotor inertia {inertia:g} kg m^2 is smaller than its blades' edge participation")
    tau_x, tau_u = inertia * a[rho], inertia * b[rho]
    a_new = np.zeros((n + 2, n + 2))
    b_new = np.zeros((n + 2, k_inputs + 1))
    a_new[:n, :n] = a
    b_new[:n, :k_inputs] = b
    q, rate = n, n + 1
    a_new[rho, :n] = m * tau_x / determinant
    a_new[rho, q] = coupling * k / determinant
    a_new[rho, rate] = coupling * c / determinant
    b_new[rho, :k_inputs] = m * tau_u / determinant
    b_new[rho, k_inputs] = -coupling / determinant
    a_new[q, rate] = 1.0
    a_new[rate, :n] = -s * tau_x / determinant
    a_new[rate, q] = -inertia * k / determinant
    a_new[rate, rate] = -inertia * c / determinant
    b_new[rate, :k_inputs] = -s * tau_u / determinant
    b_new[rate, k_inputs] = inertia / determinant
    for i in range(n):  # a speed tied to the rotor's (the rigid model's generator) stays tied with the edge
        ratio = b[i, 0] / b[rho, 0]
        if i != rho and ratio != 0.0 and np.allclose(a[i], ratio * a[rho]) and np.allclose(b[i], ratio * b[rho]):
            a_new[i], b_new[i] = ratio * a_new[rho], ratio * b_new[rho]
    lss_row = -inertia * a_new[rho] - coupling * a_new[rate]
    lss_input_row = -inertia * b_new[rho] - coupling * b_new[rate]
    lss_input_row[0] += 1.0
    return a_new, b_new, lss_row, lss_input_row


def collective_edge_energy(deflection, rate, rotor_speed, edge: CollectiveEdge):
    """Energy of the collective edge mode in the drivetrain [J], beyond the rigid rotor's ``½ J Ω²``.

    ``B (½ m q̇_c² + ½ k q_c² + S Ω q̇_c)`` for the deflection q_c [m], rate q̇_c [m/s] and rotor
    speed Ω [rad/s] (any broadcasting shapes): the strain energy and the kinetic energy of the
    mode with its cross term against the rotation (the coupled mass matrix of the module notes).
    With the drivetrain model's own energy it is the ``x' = A' x + B' u`` system's storage:
    its rate is ``T_aero Ω − T_shaft Ω + B Q_c q̇_c − B c q̇_c²``.
    """
    q, v, omega = (np.asarray(a, dtype=float) for a in (deflection, rate, rotor_speed))
    m, k, s = edge.modal_mass, edge.stiffness, edge.participation
    return edge.n_blades * (0.5 * m * v**2 + 0.5 * k * q**2 + s * omega * v)
