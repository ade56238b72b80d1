"""Energy bookkeeping of the structural rooms' integrators, step by step and exact.

The time loop steps the tower and the drivetrain exactly for loads held over the step
(zero-order hold) and the blade modes by Newmark's average-acceleration rule. For both the
energy of the discrete solution obeys an exact identity, so a check can close the energy
balance of a run to rounding instead of to a quadrature error:

* **zero-order hold**, ``x' = A x + B u`` with ``u`` constant over ``[t_n, t_n + Δt]``: the state
  between the samples is known in closed form, so the work of a held load on a velocity,
  ``u_i ∫ x_j dt``, and the dissipation ``∫ xᵀ D x dt`` are matrices on ``z = [x_n; u_n]``
  (:func:`zoh_step_integrals`, Van Loan's block exponentials);
* **Newmark, average acceleration** (``γ = ½, β = ¼``): ``Δq = ½ Δt (v_n + v_{n+1})`` and
  ``Δv = ½ Δt (a_n + a_{n+1})`` give, with equilibrium ``m a_{n+1} + c v_{n+1} + k_n q_{n+1} = F_n``
  at the end of each step (:func:`newmark_step_terms`),

  ``E_{n+1} − E_n = ½ (F_{n−1} + F_n) Δq − c v̄² Δt + P_n``,  ``v̄ = ½ (v_n + v_{n+1})``,

  ``E_n = ½ m v_n² + ½ k_n q_n²``; ``P_n`` is the work of a stiffness that changes from step to
  step (the centrifugal stiffening ``k0 + Ω² k_cf`` at each step's rotor speed), zero for a
  constant ``k``: the scheme conserves energy exactly for a linear system.

References
----------
.. [1] C. F. Van Loan, "Computing integrals involving the matrix exponential", IEEE Trans.
   Automatic Control 23(3), 395–404, 1978.
.. [2] N. M. Newmark, "A method of computation for structural dynamics", *J. Eng. Mech. Div.
   ASCE* 85, 1959, 67–94; T. J. R. Hughes, *The Finite Element Method*, Dover, 2000, §9.3
   (energy conservation of the trapezoidal rule).
"""

from __future__ import annotations

import numpy as np
import scipy.linalg

from dlcrunner.structure.tower import modal_state_space

__all__ = ["newmark_step_terms", "tower_state_space", "zoh_step_integrals"]


def zoh_step_integrals(state_matrix, input_matrix, time_step: float, weight):
    """Integrals over one zero-order-hold step of ``x' = A x + B u``, as matrices on ``z = [x_n; u_n]``.

    Parameters
    ----------
    state_matrix : array_like, shape (n, n)
        A [1/s].
    input_matrix : array_like, shape (n, m)
        B [state unit / (s input unit)].
    time_step : float
        Δt [s].
    weight : array_like, shape (n, n)
        Symmetric W of the quadratic integral [W / state unit²].

    Returns
    -------
    state_integral : ndarray, shape (n, n + m)
        ``∫_0^Δt x dt = state_integral @ z`` [state unit s / (state or input unit)].
    quadratic_integral : ndarray, shape (n + m, n + m)
        ``∫_0^Δt xᵀ W x dt = zᵀ quadratic_integral z`` [J / (state or input unit)²].

    Notes
    -----
    With ``F = [[A, B], [0, 0]]`` (``z' = F z``): ``expm([[F, I], [0, 0]] Δt)`` holds
    ``∫ e^{F s} ds`` top right, and ``expm([[−Fᵀ, W̃], [0, F]] Δt) = [[·, G₁₂], [0, G₂₂]]`` gives
    ``∫ e^{Fᵀ s} W̃ e^{F s} ds = G₂₂ᵀ G₁₂`` (Van Loan 1978, Thm. 1), ``W̃ = diag(W, 0)``.
    """
    a = np.asarray(state_matrix, dtype=float)
    b = np.asarray(input_matrix, dtype=float)
    n, m = b.shape
    size = n + m
    f = np.zeros((size, size))
    f[:n, :n], f[:n, n:] = a, b
    augmented = np.zeros((2 * size, 2 * size))
    augmented[:size, :size], augmented[:size, size:] = f, np.eye(size)
    state_integral = scipy.linalg.expm(augmented * time_step)[:n, size:]
    w = np.zeros((size, size))
    w[:n, :n] = np.asarray(weight, dtype=float)
    van_loan = np.zeros((2 * size, 2 * size))
    van_loan[:size, :size], van_loan[:size, size:], van_loan[size:, size:] = -f.T, w, f
    block = scipy.linalg.expm(van_loan * time_step)
    quadratic = block[size:, size:].T @ block[:size, size:]
    return state_integral, 0.5 * (quadratic + quadratic.T)


def tower_state_space(tower):
    """Continuous ``(A, B)`` of the tower room's modes (states ``[q_j, q̇_j]``, inputs ``Q_j`` [N])."""
    return modal_state_space(tower.mass_inverse, tower.stiffness_matrix, tower.modal_damping)


def newmark_step_terms(forces, displacement, velocity, stiffness, damping, time_step: float):
    """The terms of the average-acceleration energy identity for the steps ``n → n + 1``, ``n = 1 … N − 2``.

    Parameters
    ----------
    forces : array_like, shape (N, ...)
        Force held over step n (the equilibrium at its end), per sample [N]; a tuple of such
        arrays gives the work of each part of the force separately.
    displacement, velocity : array_like, shape (N, ...)
        q_n [m] and v_n [m/s] at the samples.
    stiffness : array_like, shape (N, ...)
        k_n used in step n [N/m].
    damping : array_like, shape (...)
        c [N s/m].
    time_step : float
        Δt [s].

    Returns
    -------
    work : ndarray or tuple of ndarray, shape (N − 2, ...)
        ``½ (F_{n−1} + F_n)(q_{n+1} − q_n)`` [J] (one per part when ``forces`` is a tuple).
    dissipation : ndarray, shape (N − 2, ...)
        ``c v̄² Δt`` [J].
    stiffness_work : ndarray, shape (N − 2, ...)
        ``P_n = ½ k_{n+1} q_{n+1}² − ½ k_n q_n² − ½ (k_{n−1} q_n + k_n q_{n+1})(q_{n+1} − q_n)`` [J].

    Notes
    -----
    ``k_n`` is the stiffness at the start of step n, so ``E_n`` of the identity is the energy
    with the stiffness of sample n (e.g. :func:`dlcrunner.structure.blade_energy.blade_energy` at the
    sample's rotor speed).
    """
    q = np.asarray(displacement, dtype=float)
    v = np.asarray(velocity, dtype=float)
    k = np.asarray(stiffness, dtype=float)
    step = q[2:] - q[1:-1]

    def work_of(f):
        f = np.asarray(f, dtype=float)
        return 0.5 * (f[:-2] + f[1:-1]) * step

    work = tuple(work_of(f) for f in forces) if isinstance(forces, tuple) else work_of(forces)
    mean_rate = 0.5 * (v[1:-1] + v[2:])
    dissipation = np.asarray(damping, dtype=float) * mean_rate**2 * time_step
    stiffness_work = (
        0.5 * k[2:] * q[2:] ** 2 - 0.5 * k[1:-1] * q[1:-1] ** 2 - 0.5 * (k[:-2] * q[1:-1] + k[1:-1] * q[2:]) * step
    )
    return work, dissipation, stiffness_work
