"""Each blade's azimuth sine and cosine from blade 1's, by the fixed rotation between the blades.

The aerodynamic and the structural rooms need ``sin ψ_b`` and ``cos ψ_b`` of every blade, with
``ψ_b = ψ + 2π b / B`` (0-based ``b``), at every step. Taken directly they are ``2B`` sines and
cosines per azimuth; by the angle sum with the constant offsets ``2π b / B`` they are two::

    sin ψ_b = sin ψ cos θ_b + cos ψ sin θ_b,    cos ψ_b = cos ψ cos θ_b − sin ψ sin θ_b,

``θ_b = 2π b / B``. Blade 1 (``θ_0 = 0``: ``sin θ_0 = 0``, ``cos θ_0 = 1``) gets ``sin ψ`` and
``cos ψ`` exactly; the others agree with the direct sine and cosine within a few units in the
last place (1e-16). Both rooms take their values from :func:`blade_trig_of`, so they see the same
bits.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

__all__ = ["azimuth_offsets", "blade_trig_of"]


def azimuth_offsets(n_blades: int) -> np.ndarray:
    """``(sin θ_b, cos θ_b)`` [-] of each blade's azimuth offset ``θ_b = 2π b / B``, shape (n_blades, 2).

    Parameters
    ----------
    n_blades : int
        Number of blades ``B`` [-].
    """
    offsets = np.empty((int(n_blades), 2))
    for b in range(int(n_blades)):
        theta = 2.0 * math.pi * b / n_blades
        offsets[b] = (math.sin(theta), math.cos(theta))
    offsets[0] = (0.0, 1.0)
    return offsets


@njit(cache=True, inline="always")
def blade_trig_of(sin_first, cos_first, offsets, blade):
    """``(sin ψ_b, cos ψ_b)`` [-] of ``blade`` (0-based) from blade 1's ``sin ψ``, ``cos ψ`` [-].

    Parameters
    ----------
    sin_first, cos_first : float
        ``sin ψ`` and ``cos ψ`` of blade 1's azimuth ψ [-].
    offsets : ndarray
        :func:`azimuth_offsets` of the rotor, (n_blades, 2) [-].
    blade : int
        Blade index ``b`` [-].

    Notes
    -----
    The angle sum ``sin(ψ + θ_b) = sin ψ cos θ_b + cos ψ sin θ_b``, ``cos(ψ + θ_b) = cos ψ cos θ_b − sin ψ sin θ_b``.
    """
    s, c = offsets[blade, 0], offsets[blade, 1]
    return sin_first * c + cos_first * s, cos_first * c - sin_first * s
