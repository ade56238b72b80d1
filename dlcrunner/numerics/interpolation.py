"""Allocation-free scalar interpolation for the time loop (numba)."""

from __future__ import annotations

import math

from numba import njit

__all__ = ["interpolate_scalar"]


@njit(cache=True, inline="always")
def interpolate_scalar(x, xp, fp):
    """``np.interp(x, xp, fp)`` for one scalar ``x``, without allocating.

    Parameters
    ----------
    x : float
        Where to interpolate [xp unit].
    xp : numpy.ndarray, shape (n,)
        Increasing sample points, n ≥ 1 [xp unit].
    fp : numpy.ndarray, shape (n,)
        Values at the sample points [fp unit].

    Returns
    -------
    float
        The piecewise-linear interpolant at ``x``, held at the end values outside ``xp``
        [fp unit]; bit-identical to ``np.interp`` (same formula and edge cases: NaN in, NaN out
        unless the table has one point; exact sample points return their value).

    Notes
    -----
    ``f = s (x − x_j) + f_j`` with ``s = (f_{j+1} − f_j)/(x_{j+1} − x_j)`` and
    ``x_j ≤ x < x_{j+1}`` found by a linear scan (the tables here are short). ``np.interp`` on a
    scalar allocates two arrays per call in numba, which dominated the controller's step.
    """
    n = xp.shape[0]
    if n == 1:
        return fp[0]
    if math.isnan(x):
        return x
    if x < xp[0]:
        return fp[0]
    if x > xp[n - 1]:
        return fp[n - 1]
    if x == xp[n - 1]:
        return fp[n - 1]
    j = 0
    while j < n - 2 and xp[j + 1] <= x:
        j += 1
    if xp[j] == x:
        return fp[j]
    slope = (fp[j + 1] - fp[j]) / (xp[j + 1] - xp[j])
    value = slope * (x - xp[j]) + fp[j]
    if math.isnan(value):
        value = slope * (x - xp[j + 1]) + fp[j + 1]
        if math.isnan(value) and fp[j] == fp[j + 1]:
            value = fp[j]
    return value
