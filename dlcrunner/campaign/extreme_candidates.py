"""The extreme events of a batch of jobs and those of them that can govern over the campaign.

The aggregation (:mod:`dlcrunner.campaign.aggregate`) keeps, of each batch's extreme events, only the
rows that govern within the batch; the governing extreme over the campaign is the governing one of
those (:func:`dlcrunner.post.extreme_events.extreme_event_table`). Moved out of
:mod:`dlcrunner.campaign.aggregate` unchanged.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd

from dlcrunner.campaign.part_columns import EXTREME_KEYS, extreme_frame
from dlcrunner.campaign.record_frames import extreme_event_rows, extreme_rows_frame
from dlcrunner.channels import CHANNEL_UNITS
from dlcrunner.io.job_parts import full_content


def batch_extreme_events(job_ids: Sequence[str], tables: Sequence, merged=None):
    """The frame of :func:`extreme_event_rows` of a batch of done jobs from their part tables.

    In Arrow (:func:`dlcrunner.campaign.part_columns.extreme_frame`, from ``merged``, the batch's parts of
    one schema concatenated, when given) when the jobs name the same channels, then as its Arrow table
    (:func:`extreme_event_candidates` takes either); row by row otherwise.
    """
    channels = [name for name in CHANNEL_UNITS if name != "time"]
    frame = extreme_frame(job_ids, tables, channels, merged)
    if frame is not None:
        return frame
    rows = []
    for job_id, table in zip(job_ids, tables, strict=True):
        keys = [key for key in EXTREME_KEYS if key in table.column_names]
        content = full_content(table.select(keys).to_pylist()[0])  # the own values in place (format 9)
        rows += extreme_event_rows({**content, "job_id": job_id, "status": "done"})
    return extreme_rows_frame(rows)


def _group_codes(*keys: np.ndarray) -> np.ndarray:
    """The group of each row of the key columns ``keys``, numbered in order of first appearance: the codes of
    ``pd.factorize`` of their tuples (a MultiIndex: 70 ms a batch building tuples), from each column's codes."""
    combined = np.zeros(len(keys[0]), dtype=np.int64)
    for key in keys:
        codes, uniques = pd.factorize(key, use_na_sentinel=False)
        combined = combined * len(uniques) + codes
    return pd.factorize(combined)[0]


def extreme_event_candidates(jobs: pd.DataFrame, rows) -> pd.DataFrame:
    """The rows of a batch's extreme events (:func:`batch_extreme_events`) that govern within the batch.

    The governing extreme of a (channel, extreme, DLC) over the campaign is the governing one over the
    batches' governing ones (:func:`dlcrunner.post.extreme_events.extreme_event_table`: the largest
    maximum, the smallest minimum, the first in job order on a tie; batches in job order), so only
    these rows are kept from a batch. Picked here with numpy, the same rule (``np.argmax``/``np.argmin``
    of each group's own-channel values in job order): the table's pandas loop cost 0.1 s a batch.
    The rows as an Arrow table (the usual batch) are picked in it and only the kept ones made a frame:
    making every row's frame and picking in pandas cost 48 ms a batch of 500 event jobs (88 rows a job).

    Parameters
    ----------
    jobs : pandas.DataFrame
        The batch's jobs: ``job_id``, ``name``, ``dlc``, ``status`` (``"done"``) [-].
    rows : pandas.DataFrame or pyarrow.Table
        Their extreme events [-, -, -, s, channel units].
    """
    if not isinstance(rows, pd.DataFrame):
        return _table_candidates(jobs, rows)
    if rows.empty:
        return rows
    values = [name for name in rows.columns if name not in EVENT_KEYS]
    position = rows["job_id"].map({job: index for index, job in enumerate(jobs["job_id"])})
    rows = rows[position.notna().to_numpy()]  # the batch's jobs only, as the table's merge keeps them
    if rows.empty:
        return rows
    position = position.dropna().to_numpy(int)
    own = rows[values].to_numpy(float)[np.arange(len(rows)), pd.Index(values).get_indexer(rows["channel"])]
    keys = (rows["channel"].to_numpy(object), rows["extreme"].to_numpy(object))
    keep = _governing(position, keys, jobs["dlc"].to_numpy(object), own, keys[1] == "max")
    return rows[keep]


EVENT_KEYS = ("job_id", "channel", "extreme", "time")
"""The columns of an extreme-event row before its concurrent values [-, -, -, s]."""


def _table_candidates(jobs: pd.DataFrame, rows) -> pd.DataFrame:
    """:func:`extreme_event_candidates` of the rows as an Arrow table: picked in it, the kept rows made a frame."""
    import pyarrow as pa
    import pyarrow.compute as pc

    ids = pa.array([str(job) for job in jobs["job_id"]], pa.string())
    position = pc.index_in(rows.column("job_id"), value_set=ids)
    if position.null_count:  # the batch's jobs only, as the table's merge keeps them
        valid = pc.is_valid(position)
        rows, position = rows.filter(valid), position.filter(valid)
    if not rows.num_rows:
        return rows.to_pandas()
    values = [name for name in rows.column_names if name not in EVENT_KEYS]
    channel = rows.column("channel").combine_chunks().dictionary_encode()
    codes = channel.indices.to_numpy(zero_copy_only=False)
    names = channel.dictionary.to_pylist()
    if not set(names) <= set(values):  # a row of a channel without its column: as the frame's rule takes it
        return extreme_event_candidates(jobs, rows.to_pandas())
    own = np.empty(rows.num_rows)
    for code, name in enumerate(names):
        mine = codes == code
        own[mine] = rows.column(name).to_numpy()[mine]
    extreme = rows.column("extreme").to_numpy(zero_copy_only=False).astype(object)
    position = position.to_numpy(zero_copy_only=False).astype(np.int64)
    keep = _governing(position, (codes, extreme), jobs["dlc"].to_numpy(object), own, extreme == "max")
    return rows.filter(pa.array(keep)).to_pandas()


def _governing(position: np.ndarray, keys: tuple, dlc: np.ndarray, own: np.ndarray, is_max: np.ndarray) -> np.ndarray:
    """Which rows govern their (channel, extreme, DLC): each group's largest maximum or smallest minimum of its
    own-channel values ``own``, the first in job order (``position``) on a tie; ``keys`` the channel and extreme
    of each row, ``dlc`` the batch's jobs' DLCs [-]."""
    groups = _group_codes(*keys, dlc[position])
    order = np.lexsort((position, groups))  # each group's rows in job order
    bounds = np.flatnonzero(np.diff(groups[order])) + 1
    is_max = is_max[order]
    picked = [
        rows_of[int(np.argmax(own[rows_of]) if is_max[first] else np.argmin(own[rows_of]))]
        for rows_of, first in zip(np.split(order, bounds), np.concatenate(([0], bounds)), strict=True)
    ]
    keep = np.zeros(len(position), dtype=bool)
    keep[picked] = True
    return keep
