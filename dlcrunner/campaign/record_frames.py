"""The row-by-row path of the reduction tables: long frames from job records of Python values.

What ``dlc tune`` and ``dlc post`` use (records in memory), and the reference the Arrow flattening of
the aggregation (:mod:`dlcrunner.campaign.part_columns`) is tested against: the same columns, dtypes
and values, bit for bit. Moved out of :mod:`dlcrunner.campaign.aggregate` unchanged.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
import pandas as pd

from dlcrunner.channels import CHANNEL_UNITS
from dlcrunner.post.markov import cell_edges
from dlcrunner.results import EVENT_PREFIX, LIST_COLUMNS, REDUCTION_COLUMNS


class _Columns:
    """The columns of one result kind, filled job by job and made a frame once (linear in the rows).

    Every job appends to each column's list (:meth:`rows` for a list of row dicts, :meth:`block` for
    columns of equal length); :meth:`frame` builds the frame once at the end, so the work grows with
    the number of rows, never with rows × jobs as a frame grown by concatenation in the loop would.
    """

    def __init__(self, names):
        self.values: dict[str, list] = {name: [] for name in names}
        self.n_rows = 0
        self.blocks = 0  # appends: one per job and row list (the aggregation-linearity test counts them)

    def rows(self, fixed: dict[str, Any], rows) -> None:
        """Append row dicts, each with the ``fixed`` columns."""
        rows = list(rows)
        if not rows:
            return
        for name, column in self.values.items():
            if name in fixed:
                column.extend([fixed[name]] * len(rows))
            elif all(name in row for row in rows):
                column.extend([row[name] for row in rows])
            else:  # a key a row lacks is NaN, as in a frame of row dicts
                column.extend([row.get(name, math.nan) for row in rows])
        self.n_rows += len(rows)
        self.blocks += 1

    def block(self, fixed: dict[str, Any], columns: dict[str, Any]) -> None:
        """Append equal-length columns (sequences), each row with the ``fixed`` columns."""
        lengths = {len(values) for values in columns.values()}
        if len(lengths) != 1:
            raise ValueError(f"columns of unequal length {sorted(lengths)}")
        n = lengths.pop()
        for name, column in self.values.items():
            if name in fixed:
                column.extend([fixed[name]] * n)
            else:
                values = columns[name]
                column.extend(values.tolist() if hasattr(values, "tolist") else values)
        self.n_rows += n
        self.blocks += 1

    def frame(self) -> pd.DataFrame:
        if not self.n_rows:
            return pd.DataFrame([], columns=list(self.values))
        return pd.DataFrame(self.values, columns=list(self.values))


def record_columns(records: Sequence[dict[str, Any]]) -> dict[str, _Columns]:
    """The columns of every kind of :data:`dlcrunner.results.REDUCTION_COLUMNS` from the done job records, in order."""
    kinds = {kind: _Columns(columns) for kind, columns in REDUCTION_COLUMNS.items()}
    for record in records:
        add_reductions(kinds, record)
    return kinds


def add_reductions(kinds: dict[str, _Columns], record: dict[str, Any]) -> None:
    """Append a done job record's reductions to the columns of each kind (nothing for a failed job)."""
    if record["status"] != "done":
        return
    job = {"job_id": record["job_id"]}
    for prefix in ("", EVENT_PREFIX):
        kinds[f"{prefix}stats"].rows(job, record.get(f"{prefix}stats") or ())
        kind = f"{prefix}ldd"  # a row per channel, its levels and times as arrays (LIST_COLUMNS)
        arrays = LIST_COLUMNS[kind]
        lists = [{"channel": row["channel"], **{name: np.asarray(row[name], dtype=float) for name in arrays}}
                 for row in record.get(kind) or ()]  # fmt: skip
        kinds[kind].rows(job, lists)
        kinds[f"{prefix}del"].rows(job, record.get(f"{prefix}del") or ())
    for row in record.get("lrd") or ():
        fixed = {**job, "channel": row["channel"], "speed_channel": row["speed_channel"]}
        columns = {"level": row["level"], "revolutions": row["revolutions"]}
        kinds["lrd"].block({**fixed, "record_time": row["record_time"]}, columns)
    for row in record.get("markov") or ():
        kinds["markov"].block({**job, "channel": row["channel"]}, cell_edges(row))
    kinds["damage"].rows(job, record.get("damage") or ())
    if record.get("kpi"):
        kinds["kpi"].rows(job, [record["kpi"]])


def record_frames(records: Sequence[dict[str, Any]]) -> dict[str, pd.DataFrame]:
    """Long-format frames of the reductions of the done job records, in order, keyed by kind.

    Parameters
    ----------
    records : sequence of dict
        Job records (``job_id``, ``status`` and, when done, the reductions of
        ``campaign.reduce``; the ``event_`` ones only for event jobs) [-].

    Returns
    -------
    dict of pandas.DataFrame
        Every kind of :data:`dlcrunner.results.REDUCTION_COLUMNS` (empty where no record has it).

    Notes
    -----
    Column by column (:class:`_Columns`): one pass over the records, each frame built once, so the
    work is linear in the rows (a test counts it for N and 4N jobs).
    """
    return {kind: columns.frame() for kind, columns in record_columns(records).items()}


def extreme_event_rows(record: dict[str, Any]) -> list[dict[str, Any]]:
    """A done job record's channel extremes with their concurrent values, one dict per extreme."""
    if record["status"] != "done":
        return []
    names = record.get("extreme_event_channels") or ()
    rows = []
    for row in record.get("extreme_events") or ():
        fixed = {"job_id": record["job_id"], "channel": row["channel"], "extreme": row["extreme"]}
        rows.append({**fixed, "time": row["time"], **dict(zip(names, row["values"], strict=True))})
    return rows


def extreme_rows_frame(rows: list[dict[str, Any]]) -> pd.DataFrame:
    """The frame of :func:`extreme_event_rows`' dicts, one column per channel in glossary order."""
    channels = [name for name in CHANNEL_UNITS if name != "time"]
    return pd.DataFrame(rows, columns=["job_id", "channel", "extreme", "time", *channels])
