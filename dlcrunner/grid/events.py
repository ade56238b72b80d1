"""The grid events a case can carry (``event.kind``): one registry for templates, tables, docs and errors.

``step`` is the generation loss of the coupled frequency model (:mod:`dlcrunner.grid.power_system`).
The two *imposed* kinds drive the plant with a prescribed frequency instead, the grid model not
coupled (a grid-code style test: the turbine meets a frequency it cannot change):

* ``frequency_trace``: a CSV of ``time`` [s] after ``event_time`` and ``frequency`` [Hz],
  linear between its points, holding the first value between ``event_time`` and the first point
  and the last value after the last point;
* ``frequency_ramp``: a fall at ``event.rocof`` [Hz/s] from ``f0`` until ``f0 − event.depth`` [Hz]
  is reached, then held (a negative depth is a rise).

Before ``event_time`` the imposed frequency is ``f0``. As for the step, a case has its event when
``event_size ≠ 0`` (the switch every post-processing stage reads); for an imposed kind only that
switch matters, not the value.
"""

from __future__ import annotations

from types import MappingProxyType

import numpy as np

__all__ = ["EVENT_KINDS", "IMPOSED_KINDS", "STEP", "imposed_frequency"]

STEP = "step"
FREQUENCY_TRACE = "frequency_trace"
FREQUENCY_RAMP = "frequency_ramp"

EVENT_KINDS: MappingProxyType[str, str] = MappingProxyType(
    {
        STEP: "generation loss of event_size [pu] in the coupled frequency model",
        FREQUENCY_TRACE: "frequency imposed at the plant from the CSV event.trace (time [s], frequency [Hz])",
        FREQUENCY_RAMP: "frequency imposed at the plant: a fall at event.rocof [Hz/s] to f0 - event.depth [Hz]",
    }
)
"""Event kinds and what each does."""

IMPOSED_KINDS = (FREQUENCY_TRACE, FREQUENCY_RAMP)
"""Kinds whose frequency is imposed at the plant (the grid model not coupled)."""


def imposed_frequency(event, time, event_time: float, nominal_frequency: float) -> np.ndarray:
    """The imposed grid frequency of an imposed ``event`` at the times ``time``.

    Parameters
    ----------
    event : Event
        The template's ``[event]`` (``kind`` one of :data:`IMPOSED_KINDS`) [-].
    time : array_like
        Absolute times [s].
    event_time : float
        Start of the event [s].
    nominal_frequency : float
        ``f0`` [Hz].

    Returns
    -------
    ndarray
        Frequency [Hz]: ``f0`` before ``event_time``; after it, the trace interpolated linearly at
        ``t − event_time`` (held beyond its ends), or ``f0 − sign(d) min(r (t − t_ev), |d|)`` for
        the ramp of RoCoF ``r`` and depth ``d``.

    Notes
    -----
    The ramp is the RoCoF/depth test signal of grid codes such as ENTSO-E RfG (EU 2016/631, Art. 13
    and 21) and National Grid ESO's Grid Code ECC.6.3.7 for fast frequency response.
    """
    time = np.asarray(time, dtype=float)
    after = time - event_time
    if event.kind == FREQUENCY_TRACE:
        values = np.interp(after, np.asarray(event.trace_time), np.asarray(event.trace_frequency))
    elif event.kind == FREQUENCY_RAMP:
        values = nominal_frequency - np.sign(event.depth) * np.minimum(event.rocof * after, abs(event.depth))
    else:
        raise ValueError(f"{event.kind!r} is not an imposed event kind")
    return np.where(after >= 0.0, values, nominal_frequency)
