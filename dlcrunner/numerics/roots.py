"""Brent's bracketing root finder, in reverse communication for compiled callers (numba).

numba cannot cache a function that receives another module's compiled function as an argument,
so the solver does not call the function itself: the caller owns the loop and evaluates its own
function where the solver asks::

    state = np.empty(BRENT_STATE_SIZE)
    brent_start(lower, upper, f_lower, f_upper, state)
    for _ in range(max_iterations):
        done, x = brent_advance(state, tolerance)
        if done:
            break
        state[BRENT_F_CURRENT] = f(x)
    root = state[BRENT_X_CURRENT]

The iterates are those of ``scipy.optimize.brentq``.

References
----------
.. [1] R. P. Brent, *Algorithms for Minimization without Derivatives*, Prentice-Hall, 1973, ch. 4.
"""

from __future__ import annotations

from numba import njit

__all__ = ["BRENT_F_CURRENT", "BRENT_STATE_SIZE", "BRENT_X_CURRENT", "brent_advance", "brent_start"]

_X_PREVIOUS, _F_PREVIOUS, BRENT_X_CURRENT, BRENT_F_CURRENT, _X_BLOCK, _F_BLOCK, _STEP_PREVIOUS, _STEP_CURRENT = range(8)
BRENT_STATE_SIZE = 8


@njit(cache=True)
def brent_start(lower, upper, f_lower, f_upper, state):
    """Initialise the solver on a bracket.

    Parameters
    ----------
    lower, upper : float
        Bracket ends [x unit]; the function values there must not have the same sign.
    f_lower, f_upper : float
        Function values at the bracket ends [f unit].
    state : numpy.ndarray, shape (BRENT_STATE_SIZE,)
        Solver state, written [-].
    """
    state[_X_PREVIOUS] = lower
    state[_F_PREVIOUS] = f_lower
    state[BRENT_X_CURRENT] = upper
    state[BRENT_F_CURRENT] = f_upper
    state[_X_BLOCK] = 0.0
    state[_F_BLOCK] = 0.0
    state[_STEP_PREVIOUS] = 0.0
    state[_STEP_CURRENT] = 0.0
    if f_lower == 0.0:
        state[BRENT_X_CURRENT] = lower
        state[BRENT_F_CURRENT] = 0.0


@njit(cache=True)
def brent_advance(state, tolerance):
    """One Brent iteration up to the next function evaluation.

    Parameters
    ----------
    state : numpy.ndarray, shape (BRENT_STATE_SIZE,)
        Solver state with ``state[BRENT_F_CURRENT]`` the function value at
        ``state[BRENT_X_CURRENT]`` [-]; updated.
    tolerance : float
        Absolute tolerance on the root [x unit].

    Returns
    -------
    done : bool
        The root is ``state[BRENT_X_CURRENT]`` within ``tolerance`` (or exact).
    x : float
        Where to evaluate the function next (when not done) [x unit].

    Notes
    -----
    Inverse quadratic interpolation or a secant step, falling back to bisection when the
    interpolated step would not shrink the bracket fast enough; the bracket always contains the
    root, so convergence is guaranteed.
    """
    x_previous, f_previous = state[_X_PREVIOUS], state[_F_PREVIOUS]
    x_current, f_current = state[BRENT_X_CURRENT], state[BRENT_F_CURRENT]
    x_block, f_block = state[_X_BLOCK], state[_F_BLOCK]
    step_previous, step_current = state[_STEP_PREVIOUS], state[_STEP_CURRENT]
    if f_current == 0.0:
        return True, x_current
    opposite = (f_previous < 0.0) != (f_current < 0.0)
    if f_previous != 0.0 and f_current != 0.0 and opposite:
        x_block, f_block = x_previous, f_previous
        step_previous = x_current - x_previous
        step_current = step_previous
    if abs(f_block) < abs(f_current):
        x_previous, x_current, x_block = x_current, x_block, x_current
        f_previous, f_current, f_block = f_current, f_block, f_current
    delta = 0.5 * tolerance
    bisection = 0.5 * (x_block - x_current)
    done = f_current == 0.0 or abs(bisection) < delta
    if not done:
        if abs(step_previous) > delta and abs(f_current) < abs(f_previous):
            if x_previous == x_block:
                trial = -f_current * (x_current - x_previous) / (f_current - f_previous)
            else:
                slope_previous = (f_previous - f_current) / (x_previous - x_current)
                slope_block = (f_block - f_current) / (x_block - x_current)
                numerator = f_block * slope_block - f_previous * slope_previous
                trial = -f_current * numerator / (slope_block * slope_previous * (f_block - f_previous))
            if 2.0 * abs(trial) < min(abs(step_previous), 3.0 * abs(bisection) - delta):
                step_previous = step_current
                step_current = trial
            else:
                step_previous = bisection
                step_current = bisection
        else:
            step_previous = bisection
            step_current = bisection
        x_previous, f_previous = x_current, f_current
        if abs(step_current) > delta:
            x_current += step_current
        else:
            x_current += delta if bisection > 0.0 else -delta
    state[_X_PREVIOUS], state[_F_PREVIOUS] = x_previous, f_previous
    state[BRENT_X_CURRENT], state[BRENT_F_CURRENT] = x_current, f_current
    state[_X_BLOCK], state[_F_BLOCK] = x_block, f_block
    state[_STEP_PREVIOUS], state[_STEP_CURRENT] = step_previous, step_current
    return done, x_current
