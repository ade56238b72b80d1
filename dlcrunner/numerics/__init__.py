"""Shared numerics of the kernel rooms: LTI discretisation and stepping, root finding.

Public API
----------
:func:`zero_order_hold`, :func:`first_order_hold`
    Exact discretisation of ``x' = A x + B u`` (set-up, numpy/scipy).
:func:`step_linear`, :func:`step_linear_inputs`, :func:`step_linear_ramp`
    The compiled steps of a discretised system (numba, no allocation).
:func:`interpolate_scalar`
    ``np.interp`` of one scalar without allocation (numba).
:func:`brent_start`, :func:`brent_advance`
    Brent's bracketing root finder in reverse communication for compiled callers (numba).
"""

from dlcrunner.numerics.interpolation import interpolate_scalar
from dlcrunner.numerics.lti import (
    first_order_hold,
    step_linear,
    step_linear_inputs,
    step_linear_ramp,
    zero_order_hold,
)
from dlcrunner.numerics.roots import BRENT_F_CURRENT, BRENT_STATE_SIZE, BRENT_X_CURRENT, brent_advance, brent_start

__all__ = [
    "BRENT_F_CURRENT",
    "BRENT_STATE_SIZE",
    "BRENT_X_CURRENT",
    "brent_advance",
    "brent_start",
    "first_order_hold",
    "interpolate_scalar",
    "step_linear",
    "step_linear_inputs",
    "step_linear_ramp",
    "zero_order_hold",
]
