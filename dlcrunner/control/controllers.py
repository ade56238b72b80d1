"""The registry of frequency-support controllers: one entry per ``--controller`` name.

Every controller reads the grid frequency deviation Δω_s [pu] and produces a signal ``z`` through
one linear filter ``x' = A x + B Δω_s``, ``z = C x + D Δω_s`` (designed here, stepped by
:mod:`dlcrunner.control.frequency_support`). What ``z`` means depends on the controller's action:

- ``baseline``: nothing.
- ``inertial``: torque added to the torque set-point, ``−T_ir*`` with
  ``T_ir* = 2 H_wt dω_s/dt`` (study Eq. 10) through a first-order filter
  ``1/(T_f s + 1)``. A falling frequency gives a negative ``T_ir*``, subtracted from the
  torque set-point, i.e. more generator torque (Morren et al. 2006; Ullah et al. 2008).
- ``inertial_comp``: the same law with the compensation element ``k/(s² + 2ξω_n s + ω_n²)``
  instead of the filter (study ref. [10]).
- ``droop``: torque added, ``T_dr* = k_dr (ω0 − ω_s)`` (study Eq. 12).
- ``power_setpoint``: power added to the optimal power set-point,
  ``P_ir* = K_pf (ω0 − ω_s) − K_df dω_s/dt`` (filtered), then limited to
  ``[P_ir_min, P_ir_max]`` and in rate to ``[rate_min, rate_max]`` (study Fig. 8).
- ``deloaded``: the whole torque law is scaled by ``1 − margin`` (the rotor over-speeds in
  region 2, power is held at ``(1 − margin) P_rated`` in region 3) and the reserve is released by
  droop ``k_dr (ω0 − ω_s)``, limited to restoring the full law.

Torque and power are in per unit of the generator base: ``S_base`` [VA] and
``T_base = S_base/ω_sm`` [N m] with ``ω_sm`` the mechanical synchronous speed.

:data:`CONTROLLERS` feeds the CLI choices, the table validation, the case validation, the error
messages and docs/user-guide.md; nothing else lists the names. This module imports neither numba nor
the configuration, so every layer may use it.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np

__all__ = [
    "ACTION_DELOAD",
    "ACTION_NONE",
    "ACTION_POWER",
    "ACTION_TORQUE",
    "BASELINE",
    "CONTROLLERS",
    "CONTROLLER_NAMES",
    "Controller",
    "SupportFilter",
    "controller",
    "support_filter",
]

ACTION_NONE = 0  # no support
ACTION_TORQUE = 1  # z [pu torque] added to the torque set-point
ACTION_POWER = 2  # z [pu power] added to the power set-point, limited in value and rate
ACTION_DELOAD = 3  # de-loaded torque law, z [pu torque] releases the reserve


@dataclass(frozen=True)
class SupportFilter:
    """Linear filter of one frequency-support controller (continuous time)."""

    state_matrix: np.ndarray  # [1/s] A, (m, m)
    input_matrix: np.ndarray  # [1/s] B, (m,)
    output_matrix: np.ndarray  # [pu/state unit] C, (m,)
    feedthrough: float  # [pu/pu] D


def _no_filter(feedthrough: float) -> SupportFilter:
    return SupportFilter(np.zeros((1, 1)), np.zeros(1), np.zeros(1), feedthrough)


def _baseline_filter(control, inertia_constant: float) -> SupportFilter:
    return _no_filter(0.0)


def _inertial_filter(control, inertia_constant: float) -> SupportFilter:
    # derivative estimate d = (u − y)/T_f with y' = (u − y)/T_f; z = −2 H d
    tf = control.inertial.T_filter
    h = inertia_constant
    return SupportFilter(np.array([[-1.0 / tf]]), np.array([1.0 / tf]), np.array([2.0 * h / tf]), -2.0 * h / tf)


def _inertial_comp_filter(control, inertia_constant: float) -> SupportFilter:
    # q'' + 2 ξ ω_n q' + ω_n² q = u ; z = −2 H k q'  (= −2H k s/(s²+2ξω_n s+ω_n²) u)
    c = control.inertial_comp
    wn, xi, k = c.natural_frequency, c.damping, c.gain
    return SupportFilter(
        np.array([[0.0, 1.0], [-(wn**2), -2.0 * xi * wn]]),
        np.array([0.0, 1.0]),
        np.array([0.0, -2.0 * inertia_constant * k]),
        0.0,
    )


def _droop_filter(control, inertia_constant: float) -> SupportFilter:
    return _no_filter(-control.droop.k_dr)


def _power_setpoint_filter(control, inertia_constant: float) -> SupportFilter:
    p = control.power_setpoint
    tf = p.T_filter
    return SupportFilter(np.array([[-1.0 / tf]]), np.array([1.0 / tf]), np.array([p.K_df / tf]), -p.K_df / tf - p.K_pf)


def _deloaded_filter(control, inertia_constant: float) -> SupportFilter:
    return _no_filter(-control.deloaded.k_dr)


@dataclass(frozen=True)
class Controller:
    """One frequency-support controller: its action in the kernel and its filter design."""

    name: str
    action: int  # one of the ACTION_* codes
    design: Callable[..., SupportFilter]  # (control section, H_wt [s]) -> SupportFilter
    summary: str  # one line for help texts and docs
    torque_scale: Callable[..., float] = lambda control: 1.0  # factor on the torque law [-]


CONTROLLERS: MappingProxyType[str, Controller] = MappingProxyType(
    {
        c.name: c
        for c in (
            Controller("baseline", ACTION_NONE, _baseline_filter, "no frequency support"),
            Controller("inertial", ACTION_TORQUE, _inertial_filter, "T_ir* = 2 H_wt dω_s/dt through 1/(T_f s + 1)"),
            Controller(
                "inertial_comp", ACTION_TORQUE, _inertial_comp_filter, "inertial law with k/(s² + 2ξω_n s + ω_n²)"
            ),
            Controller("droop", ACTION_TORQUE, _droop_filter, "T_dr* = k_dr (ω0 − ω_s)"),
            Controller(
                "power_setpoint", ACTION_POWER, _power_setpoint_filter, "P_ir = K_pf (ω0 − ω_s) − K_df dω_s/dt, limited"
            ),
            Controller(
                "deloaded",
                ACTION_DELOAD,
                _deloaded_filter,
                "torque law × (1 − margin), reserve released by droop",
                torque_scale=lambda control: 1.0 - control.deloaded.margin,
            ),
        )
    }
)
"""Frequency-support controllers by name, in the order the CLI and docs list them."""

CONTROLLER_NAMES: tuple[str, ...] = tuple(CONTROLLERS)
BASELINE = "baseline"
"""The controller every other one is compared with."""


def controller(name: str) -> Controller:
    """The registry entry ``name``; ``ValueError`` listing the allowed names otherwise."""
    try:
        return CONTROLLERS[name]
    except KeyError:
        raise ValueError(f"unknown controller {name!r}; allowed: {', '.join(CONTROLLERS)}") from None


def support_filter(name: str, control, inertia_constant: float) -> SupportFilter:
    """The linear filter of controller ``name`` with the gains of the ``control`` section.

    Parameters
    ----------
    name : str
        One of :data:`CONTROLLERS` [-].
    control : Control
        Control section holding the gains [-].
    inertia_constant : float
        H_wt used by the inertial laws [s].
    """
    return controller(name).design(control, inertia_constant)
