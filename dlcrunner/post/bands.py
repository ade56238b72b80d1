"""A channel's fluctuation by frequency band: the root of its power spectral density integrated over each band.

For comparing two codes' runs of the same wind (``docs/openfast-reference.md``: where a
damage-equivalent load differs, which band is missing) and for tests that hold such a band
against a reference run (``tests/data/openfast_reference/turbulent_8_bands.csv``).

Notes
-----
Welch's estimate of the one-sided PSD ``S(f)`` of the record less its mean, Hann-windowed segments
of ``segment`` seconds overlapping by half; a band ``[f_lo, f_hi)`` holds the amplitude
``σ_band = √(Σ_{f_lo ≤ f_k < f_hi} S(f_k) Δf)``, so the bands of the whole axis add up (in
squares) to the record's variance, up to the window's leakage. Two records sampled at different
rates give the same band amplitudes for the same signal (the segments are set in seconds).

References
----------
.. [1] P. D. Welch, "The use of fast Fourier transform for the estimation of power spectra",
   *IEEE Trans. Audio Electroacoust.* 15 (2), 1967, 70–73.
"""

from __future__ import annotations

import numpy as np
from scipy.signal import welch

__all__ = ["band_amplitudes"]

SEGMENT = 100.0
"""Welch segment length [s]: 0.01 Hz resolution, six averages over a 600 s window."""


def band_amplitudes(values, sample_rate: float, bands, segment: float = SEGMENT) -> np.ndarray:
    """The standard deviation of ``values`` within each frequency band.

    Parameters
    ----------
    values : array_like
        Channel samples, uniformly spaced [channel unit].
    sample_rate : float
        Samples per second [Hz].
    bands : sequence of (float, float)
        ``(f_lo, f_hi)`` of each band [Hz], ``f_lo ≤ f < f_hi``.
    segment : float
        Welch segment length [s] (at most the record's length).

    Returns
    -------
    ndarray, shape (len(bands),)
        ``σ_band`` of each band [channel unit] (module notes).
    """
    x = np.asarray(values, dtype=float)
    length = min(int(round(segment * sample_rate)), x.size)
    frequency, density = welch(x - x.mean(), fs=sample_rate, nperseg=length)
    step = frequency[1] - frequency[0]
    return np.array([np.sqrt(np.sum(density[(frequency >= low) & (frequency < high)]) * step) for low, high in bands])
