"""Linear time-invariant systems ``x' = A x + B u``: exact discretisation and the compiled step.

The discretisers run once per simulation in the set-up (:func:`zero_order_hold` for inputs held
over the step, :func:`first_order_hold` for inputs varying linearly over it); the time loop then
steps every linear subsystem (drivetrain, support filters, power system) with the small numba
functions :func:`step_linear`, :func:`step_linear_inputs` and :func:`step_linear_ramp`, written
as explicit loops so that no BLAS call is made per step and numba inlines them.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg
from numba import njit

__all__ = ["first_order_hold", "step_linear", "step_linear_inputs", "step_linear_ramp", "zero_order_hold"]


def zero_order_hold(
    state_matrix: np.ndarray, input_matrix: np.ndarray, time_step: float
) -> tuple[np.ndarray, np.ndarray]:
    """Discretise ``x' = A x + B u`` exactly for an input held constant over each step.

    Parameters
    ----------
    state_matrix : numpy.ndarray, shape (n, n)
        A [1/s].
    input_matrix : numpy.ndarray, shape (n, m)
        B [state unit / (s input unit)].
    time_step : float
        Step length dt [s], > 0.

    Returns
    -------
    transition_matrix : numpy.ndarray, shape (n, n)
        Phi = exp(A dt) [-].
    input_transition_matrix : numpy.ndarray, shape (n, m)
        Gamma = (integral from 0 to dt of exp(A s) ds) B [state unit / input unit], so that
        ``x[k+1] = Phi @ x[k] + Gamma @ u[k]``.

    Raises
    ------
    ValueError
        If the shapes do not match or ``time_step`` is not a finite number > 0.

    Notes
    -----
    Both matrices come from one matrix exponential of the augmented matrix (Van Loan 1978):

    .. math:: \\exp\\left(\\begin{bmatrix} A & B \\\\ 0 & 0 \\end{bmatrix} \\Delta t\\right)
              = \\begin{bmatrix} \\Phi & \\Gamma \\\\ 0 & I \\end{bmatrix}.

    The step is exact for every eigenvalue, whatever ``|lambda| dt``: no stability limit and no
    numerical damping or phase error, so stiff gearbox modes above 100 Hz are reproduced
    exactly at the samples with dt = 0.01 s (they are of course not resolved between samples).
    A singular A (the drivetrain's rigid-body mode) needs no special treatment.

    References
    ----------
    .. [1] G. F. Franklin, J. D. Powell and M. L. Workman, *Digital Control of Dynamic
       Systems*, 3rd ed., Addison-Wesley, 1998, Sec. 4.3 (zero-order-hold equivalent).
    .. [2] K. Ogata, *Discrete-Time Control Systems*, 2nd ed., Prentice Hall, 1995, Sec. 5-5
       (discretisation of continuous-time state-space equations).
    .. [3] C. F. Van Loan, "Computing integrals involving the matrix exponential", IEEE Trans.
       Automatic Control 23(3), 395-404, 1978.
    """
    state_matrix = np.asarray(state_matrix, dtype=float)
    input_matrix = np.asarray(input_matrix, dtype=float)
    if state_matrix.ndim != 2 or state_matrix.shape[0] != state_matrix.shape[1]:
        raise ValueError(f"state_matrix must be square, got shape {state_matrix.shape}")
    if input_matrix.ndim != 2 or input_matrix.shape[0] != state_matrix.shape[0]:
        raise ValueError(f"input_matrix must have shape ({state_matrix.shape[0]}, m), got {input_matrix.shape}")
    if (
        isinstance(time_step, bool)
        or not isinstance(time_step, int | float | np.floating | np.integer)
        or not np.isfinite(time_step)
        or time_step <= 0.0
    ):
        raise ValueError(f"time_step must be a finite number > 0 [s], got {time_step!r}")
    state_count, input_count = input_matrix.shape
    augmented = np.zeros((state_count + input_count, state_count + input_count))
    augmented[:state_count, :state_count] = state_matrix
    augmented[:state_count, state_count:] = input_matrix
    exponential = scipy.linalg.expm(augmented * float(time_step))
    return (
        exponential[:state_count, :state_count].copy(),
        exponential[:state_count, state_count:].copy(),
    )


def first_order_hold(
    state_matrix: np.ndarray, input_matrix: np.ndarray, time_step: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Discretise ``x' = A x + B u`` exactly for an input varying linearly over each step.

    Parameters
    ----------
    state_matrix : numpy.ndarray, shape (n, n)
        A [1/s].
    input_matrix : numpy.ndarray, shape (n, m)
        B [state unit / (s input unit)].
    time_step : float
        Step length dt [s], > 0.

    Returns
    -------
    transition_matrix : numpy.ndarray, shape (n, n)
        Phi = exp(A dt) [-].
    input_transition_matrix : numpy.ndarray, shape (n, m)
        Gamma0, the zero-order-hold part [state unit / input unit].
    ramp_transition_matrix : numpy.ndarray, shape (n, m)
        Gamma1, so that ``x[k+1] = Phi x[k] + Gamma0 u[k] + Gamma1 (u[k+1] − u[k])``
        [state unit / input unit].

    Notes
    -----
    The ramp-invariant (triangle-hold) equivalent: with the input a straight line between its
    samples, the augmented system ``z = [x, u, u']``, ``z' = [[A, B, 0], [0, 0, I], [0, 0, 0]] z``
    has ``exp(M dt) = [[Phi, Gamma0, E13], …]`` and ``Gamma1 = E13 / dt`` (Van Loan 1978;
    Franklin, Powell & Workman 1998, Sec. 6.3.2). A smooth input such as the grid frequency is then
    followed without the half-step lag a staircase (zero-order hold) of it would add, which
    matters to a filtered derivative such as the inertial-response law.
    """
    transition, input_transition = zero_order_hold(state_matrix, input_matrix, time_step)
    state_count, input_count = np.asarray(input_matrix).shape
    size = state_count + 2 * input_count
    augmented = np.zeros((size, size))
    augmented[:state_count, :state_count] = state_matrix
    augmented[:state_count, state_count : state_count + input_count] = input_matrix
    augmented[state_count : state_count + input_count, state_count + input_count :] = np.eye(input_count)
    exponential = scipy.linalg.expm(augmented * float(time_step))
    ramp = exponential[:state_count, state_count + input_count :] / float(time_step)
    return transition, input_transition, ramp.copy()


@njit(cache=True, inline="always")
def step_linear(transition, state, input_gain, value, out):
    """One zero-order-hold step with a scalar input: ``out = Φ state + Γ value``.

    Parameters
    ----------
    transition : numpy.ndarray, shape (n, n)
        Φ [-].
    state : numpy.ndarray, shape (n,)
        State at the start of the step [state unit].
    input_gain : numpy.ndarray, shape (n,)
        Γ [state unit / input unit].
    value : float
        Input held over the step [input unit].
    out : numpy.ndarray, shape (n,)
        State at the end of the step [state unit] (written; must not be ``state``).
    """
    n = state.shape[0]
    for i in range(n):
        acc = input_gain[i] * value
        for j in range(n):
            acc += transition[i, j] * state[j]
        out[i] = acc


@njit(cache=True, inline="always")
def step_linear_inputs(transition, state, input_gain, inputs, out):
    """One zero-order-hold step with an input vector: ``out = Φ state + Γ inputs``.

    Parameters
    ----------
    transition : numpy.ndarray, shape (n, n)
        Φ [-].
    state : numpy.ndarray, shape (n,)
        State at the start of the step [state unit].
    input_gain : numpy.ndarray, shape (n, m)
        Γ [state unit / input unit].
    inputs : numpy.ndarray, shape (m,)
        Inputs held over the step [input unit].
    out : numpy.ndarray, shape (n,)
        State at the end of the step [state unit] (written; must not be ``state``).
    """
    n = state.shape[0]
    m = inputs.shape[0]
    for i in range(n):
        acc = 0.0
        for j in range(m):
            acc += input_gain[i, j] * inputs[j]
        for j in range(n):
            acc += transition[i, j] * state[j]
        out[i] = acc


@njit(cache=True, inline="always")
def step_linear_ramp(transition, state, input_gain, ramp_gain, start, end, scratch):
    """One first-order-hold step with a scalar input, in place.

    Parameters
    ----------
    transition, input_gain, ramp_gain : numpy.ndarray
        Φ (n, n), Γ0 (n,), Γ1 (n,) of :func:`first_order_hold` [-].
    state : numpy.ndarray, shape (n,)
        State, advanced in place [state unit].
    start, end : float
        Input at the start and at the end of the step [input unit].
    scratch : numpy.ndarray, shape (n,)
        Work array [state unit].

    Notes
    -----
    ``x ← Φ x + Γ0 u_start + Γ1 (u_end − u_start)``, exact for an input varying linearly over
    the step.
    """
    step_linear(transition, state, input_gain, start, scratch)
    for i in range(state.shape[0]):
        state[i] = scratch[i] + ramp_gain[i] * (end - start)
