"""Frequency-support figures of one time series."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def refined_minimum(time, values) -> tuple[float, float]:
    """Time [s] and value of the minimum of a sampled signal, refined by a parabola.

    Parameters
    ----------
    time : array_like
        Sample times, uniform [s].
    values : array_like
        Samples [any unit].

    Notes
    -----
    Through the smallest sample and its two neighbours ``y_{-1}, y_0, y_1`` the vertex of the
    parabola lies at ``t_0 + h (y_{-1} − y_1) / (2 (y_{-1} − 2 y_0 + y_1))``; this recovers the
    extremum of a smooth signal to ``O(h³)`` instead of ``O(h)``.
    """
    time = np.asarray(time, dtype=float)
    values = np.asarray(values, dtype=float)
    i = int(np.argmin(values))
    if i == 0 or i == len(values) - 1:
        return float(time[i]), float(values[i])
    y0, y1, y2 = values[i - 1], values[i], values[i + 1]
    curvature = y0 - 2.0 * y1 + y2
    if curvature <= 0.0:
        return float(time[i]), float(y1)
    h = time[i + 1] - time[i]
    offset = 0.5 * (y0 - y2) / curvature
    return float(time[i] + offset * h), float(y1 - 0.25 * (y0 - y2) * offset)


@dataclass(frozen=True)
class FrequencyResponse:
    """Frequency-support figures after an event."""

    nadir: float  # [Hz]
    nadir_time: float  # [s] after the event
    max_rocof: float  # [Hz/s] largest magnitude of df/dt after the event (sign kept)
    final_deviation: float  # [Hz] mean deviation over the last `settle_window` s


def frequency_response(time, frequency, event_time, nominal_frequency, settle_window=10.0) -> FrequencyResponse:
    """Nadir, its time, the largest RoCoF and the final deviation after ``event_time``.

    Parameters
    ----------
    time : array_like
        Sample times [s].
    frequency : array_like
        Grid frequency [Hz].
    event_time : float
        Time of the event [s].
    nominal_frequency : float
        f0 [Hz].
    settle_window : float
        Length of the window at the end of the series averaged for the final deviation [s].
    """
    time = np.asarray(time, dtype=float)
    frequency = np.asarray(frequency, dtype=float)
    after = time >= event_time - 1e-9
    t, f = time[after], frequency[after]
    nadir_time, nadir_value = refined_minimum(t, f)
    rate = np.diff(f) / np.diff(t)
    max_rocof = float(rate[np.argmax(np.abs(rate))]) if rate.size else 0.0
    tail = t >= t[-1] - settle_window
    return FrequencyResponse(
        nadir=nadir_value,
        nadir_time=nadir_time - event_time,
        max_rocof=max_rocof,
        final_deviation=float(np.mean(f[tail]) - nominal_frequency),
    )


ROCOF_WINDOW = 0.5
"""Measurement window of the RoCoF KPI [s]: the 500 ms of the usual protection-relay setting."""


def windowed_rocof(time, frequency, event_time, window=ROCOF_WINDOW) -> float:
    """Largest rate of change of frequency over a sliding window after the event, sign kept.

    Parameters
    ----------
    time : array_like
        Sample times, increasing [s].
    frequency : array_like
        Grid frequency [Hz].
    event_time : float
        Time of the event [s].
    window : float
        Length of the measurement window [s].

    Returns
    -------
    float
        ``(f(t + T_w) − f(t)) / T_w`` of the largest magnitude over ``t_ev <= t <= t_end − T_w`` [Hz/s];
        ``f(t + T_w)`` interpolated linearly between samples (exact when ``T_w`` is a multiple of the step).

    Notes
    -----
    The steepest sample slope (``max_rocof``) is the instant after the event before any support can act,
    the same for every controller; over 500 ms the support's first action already counts.
    """
    time = np.asarray(time, dtype=float)
    frequency = np.asarray(frequency, dtype=float)
    starts = (time >= event_time - 1e-9) & (time + window <= time[-1] + 1e-9)
    if not starts.any():
        return 0.0
    rate = (np.interp(time[starts] + window, time, frequency) - frequency[starts]) / window
    return float(rate[np.argmax(np.abs(rate))])


MIN_SAMPLES_AFTER_EVENT = 3
"""Samples at or after the event the figures need (a nadir, its neighbours, a final deviation) [-]."""

PRE_EVENT_WINDOW = 5.0
"""Length of the window before the event whose means are the pre-event powers [s]."""


def event_samples(time, event_time: float, pre_event_window: float = PRE_EVENT_WINDOW) -> tuple[np.ndarray, np.ndarray]:
    """The samples before the event (the pre-event means) and those at or after it.

    Parameters
    ----------
    time : array_like
        Sample times of the analysed run [s].
    event_time : float
        Time of the event [s].
    pre_event_window : float
        Length of the window before the event [s].

    Returns
    -------
    before, after : numpy.ndarray of bool
        ``t_ev − window ≤ t < t_ev`` and ``t ≥ t_ev`` [-].

    Raises
    ------
    ValueError
        No sample in the window before the event, or fewer than :data:`MIN_SAMPLES_AFTER_EVENT`
        at or after it, saying how many there are.
    """
    time = np.asarray(time, dtype=float)
    before = (time >= event_time - pre_event_window) & (time < event_time)
    after = time >= event_time
    if not before.any() or after.sum() < MIN_SAMPLES_AFTER_EVENT:
        raise ValueError(
            f"the event at {event_time:g} s leaves {int(before.sum())} samples in the {pre_event_window:g} s "
            f"before it and {int(after.sum())} at or after it; the frequency figures need at least 1 and "
            f"{MIN_SAMPLES_AFTER_EVENT}"
        )
    return before, after


def support_figures(
    time,
    frequency,
    plant_power,
    power_electric,
    rotor_speed,
    event_time,
    nominal_frequency,
    pre_event_window=PRE_EVENT_WINDOW,
) -> dict:
    """Frequency-support figures of one run after the event at ``event_time``.

    Parameters
    ----------
    time : array_like
        Sample times [s].
    frequency : array_like
        Grid frequency [Hz].
    plant_power : array_like
        Wind power plant electrical power [MW].
    power_electric : array_like
        Turbine electrical power [kW].
    rotor_speed : array_like
        Rotor speed [rpm].
    event_time : float
        Time of the event [s].
    nominal_frequency : float
        f0 [Hz].
    pre_event_window : float
        Length of the window before the event whose mean is the pre-event power [s].

    Returns
    -------
    dict
        ``frequency_nadir`` [Hz], ``nadir_time`` [s after the event], ``max_rocof`` [Hz/s] (steepest
        sample slope), ``rocof_500ms`` [Hz/s] (:func:`windowed_rocof`, last in the dict),
        ``steady_state_deviation`` [Hz] (mean over the last 10 s), ``energy_delivered`` [MWh]
        (plant energy above its pre-event mean from the event to the end),
        ``min_rotor_speed`` [rpm] (after the event), ``recovery_power_dip`` [kW] (lowest turbine
        power below its pre-event mean after the support peak; negative when power dips).

    Notes
    -----
    ``E = ∫_{t_ev}^{t_end} (P_plant − P̄_pre) dt``; the recovery ("second") dip is
    ``min_{t > t_peak} (P_e − P̄_e,pre)`` with ``t_peak`` the time of the largest turbine power in
    the 10 s after the event.
    """
    time = np.asarray(time, dtype=float)
    plant_power = np.asarray(plant_power, dtype=float)
    power_electric = np.asarray(power_electric, dtype=float)
    before, after = event_samples(time, event_time, pre_event_window)
    response = frequency_response(time, frequency, event_time, nominal_frequency)
    plant_pre = plant_power[before].mean()
    turbine_pre = power_electric[before].mean()
    energy = np.trapezoid(plant_power[after] - plant_pre, time[after]) / 3600.0
    early = after & (time <= event_time + 10.0)
    peak_time = time[early][np.argmax(power_electric[early])]
    recovery = time > peak_time
    dip = float(np.min(power_electric[recovery] - turbine_pre)) if recovery.any() else 0.0
    return {
        "frequency_nadir": response.nadir,
        "nadir_time": response.nadir_time,
        "max_rocof": response.max_rocof,
        "steady_state_deviation": response.final_deviation,
        "energy_delivered": float(energy),
        "min_rotor_speed": float(np.min(np.asarray(rotor_speed, dtype=float)[after])),
        "recovery_power_dip": dip,
        "rocof_500ms": windowed_rocof(time, frequency, event_time),
    }
