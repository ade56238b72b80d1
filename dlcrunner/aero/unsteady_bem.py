"""Blade-element momentum with the induction as a state: Øye's dynamic inflow, no iteration per step.

The per-blade rotor (:mod:`dlcrunner.aero.blade_rotor`) calls, per blade element and step:

* :func:`prandtl_loss` -- Prandtl's tip and hub loss factor at the element's inflow angle;
* :func:`high_induction_factor` -- the factor ``f_g`` of the momentum velocity ``V₀ − f_g W_a``
  that makes the momentum balance follow Buhl's empirical thrust curve above ``a`` = 0.4 (the
  same correction as the steady BEM of :mod:`dlcrunner.aero.bem`);
* :func:`quasi_steady_induction` -- the induced velocities that the element's current lift
  would sustain in a steady wake;
* :func:`inflow_time_constant`, :func:`second_time_constant_factor` and
  :func:`dynamic_inflow_step` -- Øye's two-time-constant filter from those towards the induced
  velocities carried as states.

Notes
-----
Per element at radius ``r`` with ``B`` blades, lift per span ``l`` at inflow angle ``φ``, loss
factor ``F``, free-stream normal speed ``V₀`` and axial induced velocity ``W_a`` (Hansen 2015,
§10.1, written for the axial and tangential components):

.. math::
    W_{a,qs} = \\frac{B\\,l\\cos\\phi}{4\\pi\\rho r F\\,(V_0 - f_g W_a)},\\qquad
    W_{t,qs} = \\frac{B\\,l\\sin\\phi}{4\\pi\\rho r F\\,(V_0 - f_g W_a)}

with ``f_g = 1`` for ``a = W_a/V₀ ≤ 0.4`` and, above, ``f_g = (1 − C_T,B/(4Fa))/a`` with Buhl's
``C_T,B = 8/9 + (4F − 40/9) a + (50/9 − 4F) a²``, so that the fixed point ``W = W_qs`` is the
steady BEM solution with Buhl's correction (AeroDyn's ``AIDrag = TIDrag = False``: lift only).
Øye's filter (Snel & Schepers 1995; Hansen 2015 §10.2):

.. math::
    W_{int} + \\tau_1 \\dot W_{int} = W_{qs} + k\\,\\tau_1 \\dot W_{qs},\\qquad
    W + \\tau_2 \\dot W = W_{int},

``k = 0.6``, ``τ₁ = 1.1/(1 − 1.3 a) · R/V₀`` (``a`` ≤ 0.5), ``τ₂ = (0.39 − 0.26 (r/R)²) τ₁``,
integrated exactly for its input held over the step (with the backward difference of
``W_qs``), so the step is stable for any ``Δt``.

References
----------
.. [1] M. O. L. Hansen, *Aerodynamics of Wind Turbines*, 3rd ed., Routledge, 2015, ch. 10
   (unsteady BEM, dynamic inflow).
.. [2] H. Snel, J. G. Schepers, *Joint investigation of dynamic inflow effects and
   implementation of an engineering method*, ECN-C--94-107, 1995.
.. [3] M. L. Buhl, *A new empirical relationship between thrust coefficient and induction
   factor for the turbulent windmill state*, NREL/TP-500-36834, 2005.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

__all__ = [
    "OYE_K",
    "dynamic_inflow_step",
    "dynamic_inflow_step_of",
    "high_induction_factor",
    "decay",
    "inflow_time_constant",
    "second_time_constant_factor",
    "prandtl_coefficients",
    "prandtl_factor_table",
    "prandtl_loss",
    "prandtl_loss_of",
    "quasi_steady_induction",
    "quasi_steady_induction_of",
]

OYE_K = 0.6
"""Øye's weight of the quasi-steady rate in the first filter stage [-]."""

_BUHL_INDUCTION = 0.4  # [-] axial induction above which Buhl's thrust curve replaces momentum theory
_MIN_SPEED = 0.1  # [m/s] floor of the momentum velocity
_MIN_LOSS = 1e-3  # [-] floor of Prandtl's factor in the momentum balance
_MAX_TIME_CONSTANT_INDUCTION = 0.5  # [-] induction at which τ₁'s formula is frozen


@njit(cache=True, inline="always")
def decay(x):
    """``exp(−x)`` [-] for ``x`` ≥ 0: its Taylor series to ``x⁸`` below 0.2 (relative error < 2e-12), cheaper.

    Horner's form ``1 − x(1 − x/2 (1 − x/3 (…)))`` with the reciprocals as constants: multiplications only.
    """
    if x < 0.2:
        s = 1.0 - x * (1.0 / 8.0)
        s = 1.0 - x * (1.0 / 7.0) * s
        s = 1.0 - x * (1.0 / 6.0) * s
        s = 1.0 - x * (1.0 / 5.0) * s
        s = 1.0 - x * (1.0 / 4.0) * s
        s = 1.0 - x * (1.0 / 3.0) * s
        s = 1.0 - x * 0.5 * s
        return 1.0 - x * s
    return math.exp(-x)


_PRANDTL_CUTOFF = 20.0  # [-] beyond this exponent a factor is 1 (within 1.3e-9 of it)
_PRANDTL_INTERVALS = 512  # [-] of the factor's table in sqrt(f) over [0, sqrt(cutoff)]


def prandtl_factor_table(intervals: int = _PRANDTL_INTERVALS, cutoff: float = _PRANDTL_CUTOFF) -> np.ndarray:
    """Values and step-scaled slopes of ``h(x) = (2/π) acos(e^{−x²})`` at ``x_i = i sqrt(cutoff)/intervals`` [-].

    ``h`` is Prandtl's factor of the exponent ``f = x²``; in ``x = sqrt(f)`` it is smooth up to
    the tip (``h ≈ (2/π) sqrt(2) x`` near 0, where in ``f`` it has a square-root cusp), so a cubic
    Hermite interpolant on an even grid holds it to 3e-11 with 512 intervals (the factor's own
    cut-off at ``f`` = 20 leaves 1.3e-9). The values are taken as ``(4/π) asin(sqrt(−expm1(−x²)/2))``,
    the same function without the cancellation of ``acos`` near 1; the slopes are
    ``h'(x) Δx = (2/π) 2x e^{−x²} / sqrt(1 − e^{−2x²}) Δx`` (``(2/π) sqrt(2) Δx`` at 0).

    Returns
    -------
    ndarray
        ``(intervals + 1, 2)``: ``h(x_i)``, ``h'(x_i) Δx`` [-].
    """
    x = np.linspace(0.0, math.sqrt(cutoff), intervals + 1)
    step = x[1] - x[0]
    values = 4.0 / math.pi * np.arcsin(np.sqrt(-np.expm1(-x * x) / 2.0))
    slopes = np.full_like(x, 2.0 / math.pi * math.sqrt(2.0))
    inner = x > 0.0
    xi = x[inner]
    slopes[inner] = 2.0 / math.pi * 2.0 * xi * np.exp(-xi * xi) / np.sqrt(-np.expm1(-2.0 * xi * xi))
    return np.ascontiguousarray(np.stack([values, slopes * step], axis=1))


_PRANDTL_TABLE = prandtl_factor_table()
_PRANDTL_TABLE.setflags(write=False)
_PRANDTL_INVERSE_STEP = _PRANDTL_INTERVALS / math.sqrt(_PRANDTL_CUTOFF)  # [-] 1/Δx of the table


@njit(cache=True, inline="always")
def _prandtl_factor(exponent):
    # (2/π) acos(e^{-f}) for f > 0: 1 beyond the cut-off, else the cubic Hermite interpolant of
    # prandtl_factor_table in x = sqrt(f) (one square root where the closed form takes an exp and an acos)
    if exponent > _PRANDTL_CUTOFF:
        return 1.0
    p = math.sqrt(exponent) * _PRANDTL_INVERSE_STEP
    i = min(int(p), _PRANDTL_INTERVALS - 1)
    t = p - i
    s = 1.0 - t
    table = _PRANDTL_TABLE
    return s * s * ((1.0 + 2.0 * t) * table[i, 0] + t * table[i, 1]) + t * t * (
        (3.0 - 2.0 * t) * table[i + 1, 0] - s * table[i + 1, 1]
    )


def prandtl_coefficients(radius, hub_radius, tip_radius, n_blades):
    """Prandtl's tip and hub exponents times ``sin φ`` [-] per element: ``B(R−r)/(2r)``, ``B(r−R_h)/(2R_h)``.

    Parameters
    ----------
    radius : ndarray
        Element radii from the rotor axis [m].
    hub_radius, tip_radius : float
        [m].
    n_blades : int
        [-].
    """
    tip = 0.5 * n_blades * (tip_radius - radius) / radius
    hub = 0.5 * n_blades * (radius - hub_radius) / hub_radius
    return tip, hub


@njit(cache=True, inline="always")
def prandtl_loss_of(tip_coefficient, hub_coefficient, sin_inflow):
    """Prandtl's factor ``F`` [-] from the element's :func:`prandtl_coefficients` and ``sin φ`` [-]."""
    inverse = 1.0 / max(abs(sin_inflow), 1e-6)
    tip = tip_coefficient * inverse
    hub = hub_coefficient * inverse
    if tip <= 0.0 or hub <= 0.0:
        return 0.0
    return _prandtl_factor(tip) * _prandtl_factor(hub)


@njit(cache=True, inline="always")
def prandtl_loss(radius, hub_radius, tip_radius, n_blades, sin_inflow):
    """Prandtl's combined tip and hub loss factor ``F`` [-] (0 at the tip and at the hub).

    Parameters
    ----------
    radius, hub_radius, tip_radius : float
        Element, hub and tip radius from the rotor axis [m].
    n_blades : int
        Number of blades [-].
    sin_inflow : float
        Sine of the inflow angle [-].

    Notes
    -----
    ``F = (2/π) acos(e^{−B(R−r)/(2r sin φ)}) · (2/π) acos(e^{−B(r−R_h)/(2R_h sin φ)})`` (Hansen 2015, §6),
    each factor from :func:`prandtl_factor_table`'s interpolant (within 3e-11; 1 beyond an exponent of 20).
    """
    tip = 0.5 * n_blades * (tip_radius - radius) / radius
    hub = 0.5 * n_blades * (radius - hub_radius) / hub_radius
    return prandtl_loss_of(tip, hub, sin_inflow)


@njit(cache=True, inline="always")
def high_induction_factor(induction, loss):
    """Glauert-type factor ``f_g`` [-] of the momentum velocity for the axial ``induction`` [-] and ``loss`` F [-]."""
    a = induction
    if a <= _BUHL_INDUCTION:
        return 1.0
    f = max(loss, _MIN_LOSS)
    thrust = 8.0 / 9.0 + (4.0 * f - 40.0 / 9.0) * a + (50.0 / 9.0 - 4.0 * f) * a * a
    return (1.0 - thrust / (4.0 * f * a)) / a


@njit(cache=True, inline="always")
def quasi_steady_induction(lift, sin_inflow, cos_inflow, radius, loss, normal_speed, axial_induced, n_blades, density):
    """Axial and tangential induced velocities [m/s] that the element's ``lift`` [N/m] sustains.

    Parameters
    ----------
    lift : float
        Lift per unit span [N/m].
    sin_inflow, cos_inflow : float
        Sine and cosine of the inflow angle [-].
    radius : float
        Element radius from the rotor axis [m].
    loss : float
        Prandtl factor F [-].
    normal_speed : float
        Free-stream speed normal to the rotor plane, relative to the element [m/s].
    axial_induced : float
        Current axial induced velocity W_a [m/s].
    n_blades : int
        Number of blades [-].
    density : float
        Air density [kg/m^3].
    """
    gain = n_blades / (4.0 * math.pi * density * radius)
    return quasi_steady_induction_of(lift, sin_inflow, cos_inflow, gain, loss, normal_speed, axial_induced)


@njit(cache=True, inline="always")
def quasi_steady_induction_of(lift, sin_inflow, cos_inflow, gain, loss, normal_speed, axial_induced):
    """:func:`quasi_steady_induction` with the element's ``gain`` = ``B/(4πρr)`` [1/(kg/m^2)] precomputed.

    The high-induction factor is only evaluated above ``a`` = 0.4, where it differs from 1.
    """
    v0 = max(normal_speed, _MIN_SPEED)
    f = max(loss, _MIN_LOSS)
    factor = 1.0
    if axial_induced > _BUHL_INDUCTION * v0:
        factor = high_induction_factor(axial_induced / v0, f)
    momentum_speed = max(v0 - factor * axial_induced, _MIN_SPEED)
    scale = gain * lift / (f * momentum_speed)
    return scale * cos_inflow, scale * sin_inflow


@njit(cache=True, inline="always")
def dynamic_inflow_step(induced, intermediate, previous_qs, quasi_steady, tau1, decay1, decay2, time_step):
    """One exact step of Øye's filter; returns the new ``(induced, intermediate)`` [m/s].

    Parameters
    ----------
    induced, intermediate : float
        W and W_int at the start of the step [m/s].
    previous_qs, quasi_steady : float
        W_qs of the previous and of this step [m/s].
    tau1 : float
        First time constant [s].
    decay1, decay2 : float
        ``exp(−Δt/τ₁)`` and ``exp(−Δt/τ₂)`` [-].
    time_step : float
        Step Δt [s].
    """
    return dynamic_inflow_step_of(induced, intermediate, previous_qs, quasi_steady, OYE_K * tau1 / time_step, decay1,
                                  decay2)  # fmt: skip


@njit(cache=True, inline="always")
def dynamic_inflow_step_of(induced, intermediate, previous_qs, quasi_steady, rate_weight, decay1, decay2):
    """:func:`dynamic_inflow_step` with ``rate_weight`` = ``k τ₁/Δt`` [-] taken once per step for every element."""
    forcing = quasi_steady + rate_weight * (quasi_steady - previous_qs)
    intermediate_new = forcing + (intermediate - forcing) * decay1
    mean_intermediate = 0.5 * (intermediate + intermediate_new)
    induced_new = mean_intermediate + (induced - mean_intermediate) * decay2
    return induced_new, intermediate_new


@njit(cache=True, inline="always")
def inflow_time_constant(tip_radius, mean_speed, mean_induction):
    """Øye's ``τ₁`` [s] for the rotor's ``tip_radius`` [m], ``mean_speed`` [m/s] and ``mean_induction`` [-]."""
    a = min(max(mean_induction, 0.0), _MAX_TIME_CONSTANT_INDUCTION)
    return 1.1 / (1.0 - 1.3 * a) * tip_radius / max(mean_speed, 1.0)


@njit(cache=True, inline="always")
def second_time_constant_factor(radius, tip_radius):
    """``τ₂/τ₁ = 0.39 − 0.26 (r/R)²`` [-] at ``radius`` [m]."""
    x = radius / tip_radius
    return 0.39 - 0.26 * x * x
