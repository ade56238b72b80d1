"""Frequency-support figures of a support job against the baseline job on the identical wind and event.

A job's own KPIs (:mod:`dlcrunner.post.kpi`) carry the plant's turbulence: the energy above the
pre-event power is about the same for every controller, because the turbulent power swings dominate
it. Paired with the baseline job of the same case and seed, the turbulence cancels. The nadir and
RoCoF differences come from each job's full-resolution KPIs; the figures that need both series come
from a compact event-window series of a few channels that each event job returns
(:func:`compact_series`, decoded by :func:`decode_series`).

Definitions (support job ``s``, baseline job ``b``, event at ``t_ev``, window end ``t_end``):

* ``delta_nadir = nadir_s − nadir_b`` [Hz]: positive lifts the nadir;
* ``delta_rocof_500ms = RoCoF500_s − RoCoF500_b``, ``delta_max_rocof`` likewise with the steepest
  sample slope [Hz/s]: positive slows an under-frequency fall;
* ``extra_energy = ∫_{t_ev}^{t_ev + t_nadir,s} (P_plant,s − P_plant,b) dt`` [kWh]: the plant energy
  delivered beyond the baseline's while the frequency falls, until the support job's nadir;
* ``net_extra_energy``: the same integral up to ``t_end`` [kWh], the recovery's payback included;
* ``rotor_speed_dip = min_{t >= t_ev} (ω_s − ω_b)`` [rpm]: negative, the rotor slowed by the support;
* ``recovery_dip = min_{t > t_peak} (P_e,s − P_e,b)`` [kW] with ``t_peak`` the time of the largest
  ``P_e,s − P_e,b`` in the 10 s after the event, and ``recovery_dip_time`` its time after the event [s].

Integrals are trapezoidal on the common samples of the two series, the end point at the nadir
interpolated linearly.
"""

from __future__ import annotations

import base64
from collections.abc import Mapping
from typing import TYPE_CHECKING

import numpy as np

from dlcrunner.config.case import BASELINE as BASELINE_CONTROLLER
from dlcrunner.io.codecs import series_samples
from dlcrunner.results import KPI_SERIES_CHANNELS, KPI_SERIES_STEP, PAIRED_KPI_UNITS

if TYPE_CHECKING:  # pandas only for the campaign's table: a worker's job (compact_series) runs without it
    import pandas as pd

PEAK_SEARCH = 10.0
"""Time after the event in which the support's power peak is looked for [s]."""

MW_S_PER_KWH = 3.6
"""MW·s in one kWh [MW s/kWh]."""

SERIES_FIGURES = ("extra_energy", "net_extra_energy", "rotor_speed_dip", "recovery_dip", "recovery_dip_time")
"""The paired figures computed from the two compact series, not from the jobs' own KPIs."""


def compact_series(
    channels: Mapping[str, np.ndarray],
    bounds: tuple[float, float],
    step: float = KPI_SERIES_STEP,
    names: tuple[str, ...] = KPI_SERIES_CHANNELS,
):
    """Channels over the event window, decimated to ``step``, as float32 base64 text (JSON-safe).

    Parameters
    ----------
    channels : mapping of ndarray
        The run's channels, ``time`` included, at a uniform output step [channel units].
    bounds : tuple of float
        Absolute bounds of the event window [s].
    step : float
        Wanted sample step, rounded to a whole multiple of the output step (at least one; 0 keeps every
        output sample) [s].
    names : tuple of str
        The channels kept; those the run lacks are left out [-].

    Returns
    -------
    dict
        ``start`` (time of the first sample [s]), ``step`` [s], ``length`` [-] and ``channels``: name →
        base64 of the little-endian float32 samples (by default :data:`dlcrunner.results.KPI_SERIES_CHANNELS`).
    """
    time = np.asarray(channels["time"], dtype=float)
    stride = max(1, round(step / float(time[1] - time[0])))
    inside = np.flatnonzero((time >= bounds[0] - 1e-9) & (time <= bounds[1] + 1e-9))[::stride]
    return {
        "start": float(time[inside[0]]),
        "step": float(time[inside[1]] - time[inside[0]]) if inside.size > 1 else float(step),
        "length": int(inside.size),
        "channels": {
            name: base64.b64encode(np.asarray(channels[name], dtype="<f4")[inside].tobytes()).decode("ascii")
            for name in names
            if name in channels
        },
    }


def decode_series(series: Mapping) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """Time [s] and channels [channel units] of a :func:`compact_series` record (a channel as its base64
    text, or as the byte planes of :func:`dlcrunner.io.codecs.byte_planes` when read from a part file)."""
    time = series["start"] + series["step"] * np.arange(series["length"])
    channels = {name: series_samples(value).astype(float) for name, value in series["channels"].items()}
    return time, channels


def _integral(time, values, end) -> float:
    """Trapezoidal ∫ values dt from time[0] to ``end`` (interpolated) [unit s]."""
    keep = time <= end + 1e-9
    t, v = time[keep], values[keep]
    if t.size and t[-1] < end - 1e-9 and keep.size > t.size:
        t, v = np.append(t, end), np.append(v, np.interp(end, time, values))
    return float(np.trapezoid(v, t)) if t.size > 1 else 0.0


def series_figures(support, baseline, event_time: float, nadir_time: float) -> dict[str, float]:
    """The series-based paired figures of one support job against its baseline.

    Parameters
    ----------
    support, baseline : tuple
        ``(time, channels)`` of :func:`decode_series` [s, channel units].
    event_time : float
        Time of the event [s].
    nadir_time : float
        The support job's nadir, after the event [s].

    Returns
    -------
    dict
        ``extra_energy``, ``net_extra_energy`` [kWh], ``rotor_speed_dip`` [rpm], ``recovery_dip`` [kW],
        ``recovery_dip_time`` [s after the event] (module documentation); NaN when the series share
        fewer than 3 samples after the event.
    """
    (time, own), (base_time, base) = support, baseline
    start, end = max(event_time, time[0], base_time[0]), min(time[-1], base_time[-1])
    keep = (time >= start - 1e-6) & (time <= end + 1e-6)
    t = time[keep]
    if t.size < 3:
        return dict.fromkeys(SERIES_FIGURES, np.nan)

    def difference(name):
        return own[name][keep] - np.interp(t, base_time, base[name])

    plant, power, speed = difference("plant_power"), difference("power_electric"), difference("rotor_speed")
    early = t <= event_time + PEAK_SEARCH + 1e-9
    peak_time = t[early][np.argmax(power[early])]
    later = t > peak_time
    dip_index = np.argmin(np.where(later, power, np.inf)) if later.any() else None
    return {
        "extra_energy": _integral(t, plant, event_time + nadir_time) / MW_S_PER_KWH,
        "net_extra_energy": _integral(t, plant, t[-1]) / MW_S_PER_KWH,
        "rotor_speed_dip": float(np.min(speed)),
        "recovery_dip": float(power[dip_index]) if dip_index is not None else 0.0,
        "recovery_dip_time": float(t[dip_index] - event_time) if dip_index is not None else np.nan,
    }


DELTA_FIGURES = {"delta_nadir": "frequency_nadir", "delta_rocof_500ms": "rocof_500ms", "delta_max_rocof": "max_rocof"}
"""The paired figures that are the support job's KPI minus its baseline's: figure → KPI of ``kpi.parquet``."""


def paired_kpi_table(
    jobs: pd.DataFrame,
    kpi: pd.DataFrame,
    series: Mapping[str, Mapping],
    baseline_controller: str = BASELINE_CONTROLLER,
) -> pd.DataFrame:
    """Every done event job of a support controller against its same-seed baseline (``paired_kpi.parquet``).

    Parameters
    ----------
    jobs : pandas.DataFrame
        One row per job, the ``jobs`` schema of :mod:`dlcrunner.post.variants` with ``event_time`` [column units].
    kpi : pandas.DataFrame
        ``kpi.parquet``: job_id and :data:`dlcrunner.results.KPI_UNITS` [KPI units].
    series : mapping
        Compact series of :func:`compact_series` by job id (event jobs) [-].
    baseline_controller : str
        Name of the reference controller [-].

    Returns
    -------
    pandas.DataFrame
        job_id, baseline_job_id, then :data:`dlcrunner.results.PAIRED_KPI_UNITS` (module documentation),
        in the order of ``jobs``; pairs from :func:`dlcrunner.post.comparison.pair_with_baseline`
        (same dlc, wind speed, seed, gearbox, event size and time, template keys equal or unset on
        the baseline).
    """
    columns = ["job_id", "baseline_job_id", *PAIRED_KPI_UNITS]
    import pandas as pd

    from dlcrunner.post.comparison import pair_with_baseline
    from dlcrunner.post.variants import done_jobs

    events = done_jobs(jobs)
    events = events[events["event_size"] != 0.0]
    if events.empty:
        return pd.DataFrame(columns=columns)
    pairs = pair_with_baseline(events, baseline_controller)
    jobs_of_kpi = pd.Index(kpi["job_id"])  # one row per event job
    own_rows = jobs_of_kpi.get_indexer(pairs["job_id"])
    reference_rows = jobs_of_kpi.get_indexer(pairs["baseline_job_id"])
    both = (own_rows >= 0) & (reference_rows >= 0)  # the pairs whose two jobs have figures
    own_rows, reference_rows = own_rows[both], reference_rows[both]
    deltas = {  # the figure of the support job minus its baseline's, per pair (a row of kpi each: ``loc``, 50 µs)
        delta: kpi[name].to_numpy(float)[own_rows] - kpi[name].to_numpy(float)[reference_rows]
        for delta, name in DELTA_FIGURES.items()
    }
    nadir_times = kpi["nadir_time"].to_numpy(float)[own_rows]
    event_times = dict(zip(jobs["job_id"], jobs["event_time"], strict=True))
    order = {job_id: index for index, job_id in enumerate(jobs["job_id"])}
    rows = []
    paired = zip(pairs["job_id"].to_numpy()[both], pairs["baseline_job_id"].to_numpy()[both], strict=True)
    for index, (job_id, baseline_id) in enumerate(paired):
        row = {"job_id": job_id, "baseline_job_id": baseline_id}
        row |= {name: float(deltas[name][index]) for name in deltas}
        if job_id in series and baseline_id in series:
            row |= series_figures(
                decode_series(series[job_id]),
                decode_series(series[baseline_id]),
                float(event_times[job_id]),
                float(nadir_times[index]),
            )
        rows.append(row)
    rows.sort(key=lambda row: order[row["job_id"]])
    return pd.DataFrame(rows, columns=columns).astype({name: float for name in PAIRED_KPI_UNITS})
