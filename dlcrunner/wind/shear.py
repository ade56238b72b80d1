"""Vertical profile of the mean wind: the power law and the logarithmic law.

* :func:`shear_factor` -- ``V(z)/V_hub`` at height ``z`` above ground for either law
  (:data:`SHEAR_MODELS`);
* :func:`shear_table` and :func:`shear_from_table` -- the same tabulated over the rotor's
  heights (spacing :data:`SHEAR_TABLE_STEP`, linear interpolation, relative error below 1e-5
  above 10 m), which the per-blade rotor reads per element and step: a power law costs a ``log``
  and an ``exp`` per call, a quarter of the rotor's time.

Notes
-----
Power law (IEC 61400-1:2019 §6.3.1, Eq. (9), normal wind profile with α = 0.2):
``V(z) = V_hub (z / z_hub)^α``. Logarithmic law (neutral surface layer):
``V(z) = V_hub ln(z / z_0) / ln(z_hub / z_0)`` with the roughness length ``z_0``. Both are
floored at ``z`` = 1 m above ground (the lowest blade tip never goes below it on the bundled
turbines; the floor only keeps the laws finite).

References
----------
IEC 61400-1:2019, *Wind energy generation systems - Part 1: Design requirements*, ed. 4, §6.3.1.
J. F. Manwell, J. G. McGowan, A. L. Rogers, *Wind Energy Explained*, 2nd ed., Wiley, 2009, §2.3.3.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

__all__ = ["SHEAR_LOG", "SHEAR_MODELS", "SHEAR_POWER", "SHEAR_TABLE_STEP", "shear_factor", "shear_from_table",
           "shear_table"]  # fmt: skip

SHEAR_POWER = 0
SHEAR_LOG = 1
SHEAR_MODELS = {"power": SHEAR_POWER, "log": SHEAR_LOG}
"""Shear laws by template name (``wind.shear_model``) and their kernel code."""

_LOWEST_HEIGHT = 1.0  # [m] floor of the height in the laws
SHEAR_TABLE_STEP = 0.25
"""Height spacing of :func:`shear_table` [m]."""


@njit(cache=True, inline="always")
def shear_factor(height, hub_height, model, exponent, roughness_length):
    """Ratio of the mean wind at ``height`` to that at the hub [-].

    Parameters
    ----------
    height : float
        Height above ground [m].
    hub_height : float
        Hub height [m].
    model : int
        :data:`SHEAR_POWER` or :data:`SHEAR_LOG` [-].
    exponent : float
        Power-law exponent α [-] (power law only).
    roughness_length : float
        Roughness length z_0 [m] (log law only).
    """
    z = max(height, _LOWEST_HEIGHT)
    if model == SHEAR_LOG:
        return math.log(z / roughness_length) / math.log(hub_height / roughness_length)
    return (z / hub_height) ** exponent


def shear_table(hub_height, half_span, model, exponent, roughness_length):
    """``(start, step, factors)``: :func:`shear_factor` on heights ``hub_height ± half_span`` [m] (plus a margin).

    Parameters
    ----------
    hub_height : float
        Hub height [m].
    half_span : float
        Largest vertical offset from the hub that is sampled (the rotor radius) [m].
    model, exponent, roughness_length
        As :func:`shear_factor`.
    """
    start = max(hub_height - half_span - 1.0, _LOWEST_HEIGHT)
    stop = hub_height + half_span + 1.0
    heights = np.arange(start, stop + SHEAR_TABLE_STEP, SHEAR_TABLE_STEP)
    factors = np.array([shear_factor(z, hub_height, model, exponent, roughness_length) for z in heights])
    return float(start), SHEAR_TABLE_STEP, np.ascontiguousarray(factors)


@njit(cache=True, inline="always")
def shear_from_table(start, step, factors, height):
    """The tabulated shear factor [-] at ``height`` [m] (linear; held at the table's ends).

    The position is taken with the reciprocal of ``step``, which the compiled time loop takes once
    for all its points; for the table's :data:`SHEAR_TABLE_STEP`, a power of two, that is the
    division exactly.
    """
    position = (height - start) * (1.0 / step)
    i = int(position)
    if position < 0.0:
        return factors[0]
    if i >= factors.shape[0] - 1:
        return factors[factors.shape[0] - 1]
    w = position - i
    return factors[i] + w * (factors[i + 1] - factors[i])
