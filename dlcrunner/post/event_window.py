"""The window around a frequency event: its bounds in a run and the channels cut to it.

The study reads the loads of a support action from the time series around the event, not from the
whole turbulent record, where a one-second pulse rarely sets the maximum. An event job is therefore
reduced twice: over the whole analysed run and over ``[event_time + start, event_time + end]``
(template section ``[analysis]``, default −10…+40 s), cut to the analysed run.
"""

from __future__ import annotations

import numpy as np

DEFAULT_EVENT_WINDOW = (-10.0, 40.0)
"""Start and end of the event window relative to the event time [s]: the template's ``[analysis]`` defaults."""


def event_window_bounds(time, event_time: float, start: float, end: float) -> tuple[float, float]:
    """Absolute bounds of the event window, cut to the sampled run.

    Parameters
    ----------
    time : array_like
        Sample times of the analysed run (transient removed), increasing [s].
    event_time : float
        Time of the event [s].
    start, end : float
        Window relative to the event, ``start <= 0 < end`` [s].

    Returns
    -------
    tuple of float
        ``(max(t_first, event_time + start), min(t_last, event_time + end))`` [s].

    Raises
    ------
    ValueError
        When ``start > end`` or the window leaves fewer than 3 samples.
    """
    time = np.asarray(time, dtype=float)
    if start > end:
        raise ValueError(f"event window start {start!r} s is after its end {end!r} s")
    first, last = max(float(time[0]), event_time + start), min(float(time[-1]), event_time + end)
    if np.count_nonzero(window_mask(time, (first, last))) < 3:
        raise ValueError(f"the event window {first:g}…{last:g} s holds fewer than 3 samples of the run")
    return first, last


def window_mask(time, bounds: tuple[float, float]) -> np.ndarray:
    """Samples of ``time`` inside ``bounds`` (both ends included, to 1e-9 s) [-]."""
    time = np.asarray(time, dtype=float)
    return (time >= bounds[0] - 1e-9) & (time <= bounds[1] + 1e-9)


def cut_to_window(channels: dict[str, np.ndarray], bounds: tuple[float, float]) -> dict[str, np.ndarray]:
    """Every channel (``time`` included) cut to the samples inside ``bounds`` [channel units]."""
    keep = window_mask(channels["time"], bounds)
    return {name: np.asarray(values)[keep] for name, values in channels.items()}
