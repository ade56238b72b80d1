"""The support's own load pulse: its load channels against the same-seed baseline (``paired_loads.parquet``).

The maximum of a load over the event window depends on where the support's pulse falls in the gusts:
on a low-torque phase the window's maximum hardly moves although the support added the same pulse.
The difference of the two series of the same seed, ``Δx(t) = x_s(t) − x_b(t)``, cancels the
turbulence (both jobs see the identical wind) and leaves the support's pulse. Each event job's record
carries :data:`dlcrunner.results.PAIRED_LOAD_CHANNELS` over its event window at the output step
(``load_series``, :func:`dlcrunner.post.paired_kpi.compact_series`), so the pulse is computed when
the campaign is aggregated, from what the records keep.

Definitions (support job ``s``, baseline job ``b``, event at ``t_ev``, the common samples ``t`` of the
two event-window series):

* ``peak_increment = max_t (x_s(t) − x_b(t))`` [channel unit];
* ``time_of_peak_increment`` = the ``t`` of that maximum minus ``t_ev`` [s after the event];
* ``baseline_window_mean = mean_t x_b(t)`` [channel unit];
* ``relative_peak_increment = peak_increment / baseline_window_mean`` [-], NaN where
  ``|baseline_window_mean|`` is below :data:`dlcrunner.results.NEAR_ZERO_SHARE` of ``max_t |x_b(t)|``
  (a near-zero mean, e.g. of a moment that swings about zero, makes a percentage meaningless).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING

import numpy as np

from dlcrunner.channels import CHANNEL_INDEX
from dlcrunner.config.case import BASELINE as BASELINE_CONTROLLER
from dlcrunner.post.paired_kpi import decode_series
from dlcrunner.results import NEAR_ZERO_SHARE, PAIRED_LOAD_CHANNELS, PAIRED_LOAD_COLUMNS

if TYPE_CHECKING:
    import pandas as pd


def load_pulse(support, baseline, event_time: float) -> dict[str, dict[str, float]]:
    """The peak increment of every load channel the two series share.

    Parameters
    ----------
    support, baseline : tuple
        ``(time, channels)`` of :func:`dlcrunner.post.paired_kpi.decode_series` [s, channel units].
    event_time : float
        Time of the event [s].

    Returns
    -------
    dict
        Channel → ``peak_increment``, ``time_of_peak_increment``, ``baseline_window_mean``,
        ``relative_peak_increment`` (module documentation); channels with fewer than 2 common samples
        are left out; in the glossary's channel order.
    """
    (time, own), (base_time, base) = support, baseline
    start, end = max(time[0], base_time[0]), min(time[-1], base_time[-1])
    keep = (time >= start - 1e-6) & (time <= end + 1e-6)
    t = time[keep]
    figures = {}
    if t.size < 2:
        return figures
    # glossary order, not the record's: a record read back from its JSON file has its keys sorted
    for name in sorted(own, key=lambda channel: (CHANNEL_INDEX.get(channel, len(CHANNEL_INDEX)), channel)):
        if name not in base:
            continue
        reference = np.interp(t, base_time, base[name])
        increment = own[name][keep] - reference
        index = int(np.argmax(increment))
        mean = float(np.mean(reference))
        meaningful = abs(mean) >= NEAR_ZERO_SHARE * float(np.max(np.abs(reference))) and mean != 0.0
        figures[name] = {
            "peak_increment": float(increment[index]),
            "time_of_peak_increment": float(t[index] - event_time),
            "baseline_window_mean": mean,
            "relative_peak_increment": float(increment[index] / mean) if meaningful else np.nan,
        }
    return figures


def paired_load_table(
    jobs: pd.DataFrame, series: Mapping[str, Mapping], baseline_controller: str = BASELINE_CONTROLLER
) -> pd.DataFrame:
    """The load pulse of every done support event job against its same-seed baseline job.

    Parameters
    ----------
    jobs : pandas.DataFrame
        One row per job, the ``jobs`` schema of :mod:`dlcrunner.post.variants` with ``event_time`` [column units].
    series : mapping
        ``load_series`` of the job records by job id (event jobs) [-].
    baseline_controller : str
        Name of the reference controller [-].

    Returns
    -------
    pandas.DataFrame
        :data:`dlcrunner.results.PAIRED_LOAD_COLUMNS`, one row per pair and channel of
        :data:`dlcrunner.results.PAIRED_LOAD_CHANNELS` the records carry, in the order of ``jobs`` and
        of the glossary; pairs from
        :func:`dlcrunner.post.comparison.pair_with_baseline`.
    """
    import pandas as pd

    from dlcrunner.post.comparison import pair_with_baseline
    from dlcrunner.post.variants import done_jobs

    columns = list(PAIRED_LOAD_COLUMNS)
    events = done_jobs(jobs)
    events = events[events["event_size"] != 0.0]
    if events.empty:
        return pd.DataFrame(columns=columns)
    pairs = pair_with_baseline(events, baseline_controller)
    event_times = dict(zip(jobs["job_id"], jobs["event_time"], strict=True))
    order = {job_id: index for index, job_id in enumerate(jobs["job_id"])}
    # column by column, not a dict per row: at 100 000 jobs the 175 000 rows' dicts took 100 MB at the
    # aggregation's peak
    table: dict[str, list] = {name: [] for name in columns}
    ordered = sorted(zip(pairs["job_id"], pairs["baseline_job_id"], strict=True), key=lambda pair: order[pair[0]])
    for job_id, baseline_id in ordered:
        if job_id not in series or baseline_id not in series:
            continue
        support, baseline = decode_series(series[job_id]), decode_series(series[baseline_id])
        # only the schema's channels, whatever an older record carried (blade channels were dropped)
        support = (support[0], {name: v for name, v in support[1].items() if name in PAIRED_LOAD_CHANNELS})
        for name, figures in load_pulse(support, baseline, float(event_times[job_id])).items():
            row = (job_id, baseline_id, name, *(figures[column] for column in columns[3:]))
            for column, value in zip(columns, row, strict=True):
                table[column].append(value)
    # no rows: object columns, as a frame of no records has (empty lists would make them float64)
    frame = pd.DataFrame(table, columns=columns) if table["job_id"] else pd.DataFrame(columns=columns)
    return frame.astype({name: float for name in columns[3:]})
