"""Extreme events with the concurrent values of every other channel (pCrunch's extreme table).

A design extreme alone does not tell a component designer what came with it: the LSS torque's maximum
matters with the thrust and the tower moments of the same instant (a combined load case). Each job keeps,
for each channel's maximum and minimum over the analysed run, the time and the values of every channel
at that sample (:func:`concurrent_values`); the campaign keeps, per channel, extreme and DLC, the job
whose extreme governs, with its readable name (:func:`extreme_event_table`).

References
----------
NREL pCrunch, ``LoadsAnalysis`` / ``get_extreme_events``: the extreme table of a set of OpenFAST runs
(for each channel, the run and the values of the other channels at its extreme).
IEC 61400-1:2019, §7.6.2 (ultimate loads: components from the same load case and time).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # pandas only for the campaign's table: a worker's job (concurrent_values) runs without it
    import pandas as pd

EXTREMES = ("max", "min")
"""The two extremes of a channel kept with their concurrent values [-]."""

EXTREME_EVENT_FIXED_COLUMNS = ("channel", "extreme", "dlc", "job_id", "name", "time")
"""Columns of ``extreme_events.parquet`` before the concurrent values (one column per channel, in its
unit): the channel whose extreme it is, ``max`` or ``min``, the load case, the governing job, its
readable name and the time of the extreme [-, -, -, -, -, s]."""


def concurrent_values(channels: dict[str, np.ndarray]) -> list[dict]:
    """Each channel's maximum and minimum with the values of every channel at that sample.

    Parameters
    ----------
    channels : dict of ndarray
        ``time`` first, then the channels of one analysed run [s, channel units].

    Returns
    -------
    list of dict
        Per channel (glossary order) and extreme (:data:`EXTREMES`): ``channel``, ``extreme``,
        ``time`` [s] and ``values``, the value of every channel but time at that sample, in the order of
        ``channels`` [channel units]. The first sample wins a tie.
    """
    names = [name for name in channels if name != "time"]
    table = np.column_stack([np.asarray(channels[name], dtype=float) for name in names])
    time = np.asarray(channels["time"], dtype=float)
    rows = []
    for column, name in enumerate(names):
        at = (np.argmax(table[:, column]), np.argmin(table[:, column]))
        for extreme, index in zip(EXTREMES, at, strict=True):
            values = table[index].tolist()
            rows.append({"channel": name, "extreme": extreme, "time": float(time[index]), "values": values})
    return rows


def extreme_event_table(jobs: pd.DataFrame, events: pd.DataFrame) -> pd.DataFrame:
    """The governing extreme of each channel and DLC with the concurrent values of the other channels.

    Parameters
    ----------
    jobs : pandas.DataFrame
        One row per job with ``job_id``, ``name``, ``dlc`` and ``status`` [-].
    events : pandas.DataFrame
        Per-job extremes: ``job_id``, ``channel``, ``extreme``, ``time`` and one column per channel
        (the concurrent values) [-, -, -, s, channel units].

    Returns
    -------
    pandas.DataFrame
        :data:`EXTREME_EVENT_FIXED_COLUMNS`, then the channel columns of ``events``; one row per
        (channel, extreme, dlc) of the done jobs: the job with the largest maximum (smallest minimum)
        of that channel; the first such job in job order on a tie.
    """
    import pandas as pd

    value_columns = [c for c in events.columns if c not in ("job_id", "channel", "extreme", "time")]
    done = jobs.loc[jobs["status"] == "done", ["job_id", "name", "dlc"]]
    merged = events.merge(done, on="job_id", how="inner")
    if merged.empty:
        return pd.DataFrame(columns=[*EXTREME_EVENT_FIXED_COLUMNS, *value_columns])
    merged["order"] = merged["job_id"].map({job: index for index, job in enumerate(jobs["job_id"])})
    columns = pd.Index(value_columns).get_indexer(merged["channel"])  # each row's own channel's column
    if (columns < 0).any():
        raise KeyError(f"no column of the channel {merged['channel'][columns < 0].iloc[0]!r}")
    merged["own"] = merged[value_columns].to_numpy(dtype=float)[np.arange(len(merged)), columns]
    picked = []
    for (_, extreme, _), group in merged.groupby(["channel", "extreme", "dlc"], sort=False):
        group = group.sort_values("order", kind="stable")
        own = group["own"].to_numpy(float)
        picked.append(group.iloc[int(np.argmax(own) if extreme == "max" else np.argmin(own))])
    table = pd.DataFrame(picked)[[*EXTREME_EVENT_FIXED_COLUMNS, *value_columns]]
    channel_order = {name: index for index, name in enumerate(value_columns)}
    table = table.assign(
        _channel=table["channel"].map(channel_order), _extreme=table["extreme"].map(EXTREMES.index)
    ).sort_values(["_channel", "_extreme", "dlc"], kind="stable")
    return table.drop(columns=["_channel", "_extreme"]).reset_index(drop=True)
