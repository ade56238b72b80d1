"""Summary statistics of one channel of a time series."""

from __future__ import annotations

import numpy as np


def channel_statistics(values) -> dict[str, float]:
    """Minimum, maximum, mean and standard deviation of one channel.

    Parameters
    ----------
    values : array_like
        Channel samples [channel unit].

    Returns
    -------
    dict
        ``{"min", "max", "mean", "std"}`` as Python floats [channel unit].

    Raises
    ------
    ValueError
        If ``values`` is empty.

    Notes
    -----
    The standard deviation is the population one, ``ddof = 0``:
    ``std = sqrt(Σ (x_i − mean)² / N)``, the usual choice for the statistics of a simulated record
    (the record is the population described, not a sample of it).

    Mean and deviation are those of ``x_i / s`` times ``s``, with ``s`` the power of two just above
    ``max |x_i|`` (so the scaling is exact): the sum and the squares then cannot overflow, and the result is
    finite for any finite samples (``std ≤ max |x_i|``).
    """
    values = np.asarray(values, dtype=float).ravel()
    if values.size == 0:
        raise ValueError("channel_statistics needs at least one sample")
    low, high = float(np.min(values)), float(np.max(values))
    largest = max(abs(low), abs(high))
    exponent = int(np.frexp(largest)[1]) if np.isfinite(largest) else 0
    scaled = np.ldexp(values, -exponent)
    return {
        "min": low,
        "max": high,
        "mean": float(np.ldexp(np.mean(scaled), exponent)),
        "std": float(np.ldexp(np.std(scaled, ddof=0), exponent)),
    }
