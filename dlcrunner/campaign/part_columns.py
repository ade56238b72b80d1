"""The long tables of a batch of jobs, flattened from their one-row part tables in Arrow.

A part file (:mod:`dlcrunner.io.job_parts`) is one row: one column per reduction, each a list of
structs (one per channel). The aggregation concatenates the part tables of a batch of jobs and
flattens each reduction column with Arrow compute (``list_flatten``, ``list_parent_indices``,
``take``) into the long table of its kind, with no Python object per value; the frames are those
the row-by-row path of :class:`dlcrunner.campaign.aggregate._Columns` built from the same values
(same columns, dtypes and values, bit for bit: float64 values are moved, never converted).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import pandas as pd

from dlcrunner.io.codecs import class_edges, times_of
from dlcrunner.io.job_parts import COUNTED_KINDS, LEVEL_KINDS, LEVEL_RANGE, TIME_COUNTS  # rows holding lists
from dlcrunner.post.markov import batch_cell_edges
from dlcrunner.results import LIST_COLUMNS, REDUCTION_COLUMNS

MARKOV_KIND = "markov"
"""The kind whose rows hold compact cells (:func:`dlcrunner.post.markov.cell_edges`) [-]."""

KPI_KIND = "kpi"
"""The kind held as one struct per job (null for a job without an event), not a list [-]."""

FLAT_KINDS = tuple(REDUCTION_COLUMNS)
"""The kinds flattened here: every reduction table [-]."""

CHANNEL_KINDS = ("stats", "event_stats", "del", "event_del", "damage")
"""Kinds the aggregation's final reductions read back one channel at a time
(:func:`dlcrunner.campaign.channel_reductions.channel_reductions`), from its spool
(:class:`dlcrunner.io.spool.TableSpool`) [-]."""

LRD_KIND = "lrd"
"""The kind spooled as the parts hold it, one row per job and channel pair with its levels as arrays
(:func:`dlcrunner.post.lifetime_spectra.lifetime_lrd_table` takes either form): 2 rows a job, not 100 [-]."""

EXTREME_KEYS = ("extreme_events", "extreme_event_channels")
"""A part's extreme events (channel, extreme, time, the concurrent values) and the channels of the values [-]."""


def part_table(record: dict[str, Any]):
    """The one-row Arrow table of a done record's reductions of :data:`FLAT_KINDS`.

    A record read by :func:`dlcrunner.io.job_parts.job_contents` with ``tables=True`` carries its
    part's table (:data:`dlcrunner.io.job_parts.TABLE_KEY`); a record of reductions in memory (the
    tests, ``dlc tune``) is made one as the worker makes its part (``pyarrow.Table.from_pylist``).
    """
    import pyarrow as pa

    from dlcrunner.io.job_parts import TABLE_KEY

    table = record.get(TABLE_KEY)
    if table is None:
        keys = (*FLAT_KINDS, *EXTREME_KEYS)
        table = pa.Table.from_pylist([{key: record[key] for key in keys if key in record}])
    return table


def batch_tables(
    job_ids: Sequence[str], tables: Sequence, nested: Sequence[str] = (), kinds: Sequence[str] = FLAT_KINDS
) -> dict[str, Any]:
    """The long tables of the kinds ``kinds`` (all of :data:`FLAT_KINDS`) of a batch of done jobs, as Arrow tables.

    Parameters
    ----------
    job_ids : sequence of str
        The batch's done jobs, in job order [-].
    tables : sequence of pyarrow.Table, or pyarrow.Table
        Their one-row part tables (:func:`part_table`), same order, or those tables as one
        (:func:`merged_parts`: made once for the calls of a batch) [-].
    nested : sequence of str
        Kinds of :data:`LEVEL_KINDS` also given as they are in the part, one row per job and channel
        with the list fields as lists, under ``"nested_<kind>"`` [-].
    kinds : sequence of str
        The kinds made [-].

    Returns
    -------
    dict of pyarrow.Table
        Only the kinds with rows; columns of :data:`dlcrunner.results.REDUCTION_COLUMNS`.
    """
    import pyarrow as pa

    ids = pa.array(list(job_ids), pa.string())
    out = {}
    for kind in kinds:
        column, owners = _merged_column(kind, tables) if isinstance(tables, pa.Table) else _batch_column(kind, tables)
        if column is None:
            continue
        if kind in COUNTED_KINDS:
            column = _full_times(column, COUNTED_KINDS[kind])
        if kind in LEVEL_KINDS:
            column = _full_levels(column, *LEVEL_KINDS[kind])
        owner_ids = ids.take(pa.array(owners, pa.int64()))
        flat = _flat(kind, column, owner_ids)
        if flat is not None and flat.num_rows:
            out[kind] = flat
            if kind in nested:
                out[f"{NESTED_PREFIX}{kind}"] = _flat(NESTED_PREFIX, column, owner_ids, REDUCTION_COLUMNS[kind])
    return out


NESTED_PREFIX = "nested_"
"""Prefix of the kinds :func:`batch_tables` gives as the part holds them (one row per job and channel) [-]."""


def merged_parts(tables: Sequence):
    """The one-row part tables of a batch as one table, one row per job (a column a part lacks, or a fatigue
    job's empty event lists of no type, made null or typed by ``promote_options="permissive"``); None when
    their types cannot be unified (:func:`batch_tables` then takes them part by part).

    One ``concat_tables`` per batch in place of, for every kind, a look at each part's column (about a
    third of :func:`batch_tables`' time, 28 µs a part and kind, in the Python wrappers of nested types).
    The parts of one schema are concatenated as they are (0.6 ms for 500 parts), and only the few tables of
    distinct schemas with promotion, their rows then put back in job order (``take``): promotion part by
    part unified the schemas 500 times (6 to 40 ms a batch). The same rows, values and schema as the
    permissive concatenation of every part (``tests/campaign/test_part_columns.py``, event and fatigue jobs
    in one batch); only the chunks differ, which :func:`_merged_column` combines.
    """
    return merged_batch(tables)[0]


def merged_batch(tables: Sequence):
    """:func:`merged_parts` of ``tables`` and whether every part has one schema (then concatenated as they are).

    Grouping the parts by schema hashes each nested schema (5 µs a part); the concatenation as they are,
    tried first, compares them in Arrow's C++ and refuses any difference.
    """
    import pyarrow as pa

    try:
        return pa.concat_tables(tables), True
    except (pa.ArrowInvalid, pa.ArrowTypeError, pa.ArrowNotImplementedError):
        pass
    groups: dict = {}
    for index, table in enumerate(tables):
        groups.setdefault(table.schema, []).append(index)
    try:
        merged = pa.concat_tables(
            [pa.concat_tables([tables[i] for i in rows]) for rows in groups.values()], promote_options="permissive"
        )
    except (pa.ArrowInvalid, pa.ArrowTypeError, pa.ArrowNotImplementedError):
        return None, False
    order = np.concatenate([np.asarray(rows, dtype=np.int64) for rows in groups.values()])
    position = np.empty(len(order), dtype=np.int64)
    position[order] = np.arange(len(order))
    return merged.take(pa.array(position)), len(groups) == 1


def _merged_column(kind: str, merged):
    """:func:`_batch_column` of the batch's :func:`merged_parts`: every job's row (a null or empty list has no
    items), ``(None, [])`` when no job has rows of ``kind``."""
    import pyarrow as pa

    if kind not in merged.column_names:
        return None, []
    column = merged.column(kind).combine_chunks()
    if column.null_count == len(column) or pa.types.is_null(_item_type(column.type)):
        return None, []
    return column, np.arange(len(column))


def _batch_column(kind: str, tables: Sequence):
    """The column ``kind`` of the batch's part tables concatenated (one item per job with rows) and the
    indices of those jobs; ``(None, [])`` when no job has rows of it."""
    import pyarrow as pa

    chunks, owners = [], []
    for index, table in enumerate(tables):
        if kind not in table.column_names:
            continue
        column = table.column(kind)
        if column.null_count == len(column) or pa.types.is_null(_item_type(column.type)):
            continue  # no rows (a fatigue job's event kinds, an empty list)
        chunks.append(column.chunk(0) if column.num_chunks == 1 else column.combine_chunks())
        owners.append(index)
    if not chunks:
        return None, []
    try:  # one type in every part (comparing nested types part by part cost 10 s at 100 000 jobs)
        return pa.concat_arrays(chunks), owners
    except (pa.ArrowInvalid, pa.ArrowTypeError, pa.ArrowNotImplementedError):  # differing types: unify them
        merged = pa.concat_tables([pa.table({kind: chunk}) for chunk in chunks], promote_options="permissive")
        return merged.column(kind).combine_chunks(), owners


def _full_times(column, field: str):
    """The list-of-struct ``column`` with the times of its counted rows (:data:`TIME_COUNTS`, written by
    :func:`dlcrunner.io.job_parts.compact_content`) rebuilt as ``field``: each row's counts times its step
    (:func:`dlcrunner.io.codecs.times_of`, the product the part was checked with, bit for bit); the rows
    kept whole copied."""
    import pyarrow as pa
    import pyarrow.compute as pc

    items = pc.list_flatten(column)
    names = [items.type.field(i).name for i in range(items.type.num_fields)]
    samples, step = TIME_COUNTS
    if step not in names:
        return column  # every time in the part (format 7, a record in memory)

    def lengths(name):
        if name not in names:
            return np.zeros(len(items), dtype=np.int64)
        return pc.fill_null(pc.list_value_length(items.field(name)), 0).to_numpy(zero_copy_only=False).astype(np.int64)

    counted = pc.is_valid(items.field(step)).to_numpy(zero_copy_only=False)
    steps = items.field(step).to_numpy(zero_copy_only=False)
    n_counted, n_whole = lengths(samples), lengths(field)
    sizes = np.where(counted, n_counted, n_whole)
    in_counted = np.repeat(counted, sizes)  # each value's row counted or not, rows in order
    values = np.empty(int(sizes.sum()))
    counts = pc.list_flatten(items.field(samples)).to_numpy(zero_copy_only=False)
    values[in_counted] = times_of(counts, np.repeat(steps[counted], n_counted[counted]))
    if field in names:
        values[~in_counted] = pc.list_flatten(items.field(field)).to_numpy(zero_copy_only=False)
    offsets = np.concatenate(([0], np.cumsum(sizes))).astype(np.int32)
    fields = {name: items.field(name) for name in names if name not in (*TIME_COUNTS, field)}
    fields[field] = pa.ListArray.from_arrays(pa.array(offsets), pa.array(values))
    rebuilt = pa.StructArray.from_arrays(list(fields.values()), names=list(fields))
    first = column.offsets[0].as_py()
    return pa.ListArray.from_arrays(pc.subtract(column.offsets, first), rebuilt)


def _full_levels(column, field: str, counted: str):
    """The list-of-struct ``column`` with the levels of its ranged rows (:data:`LEVEL_RANGE`, written by
    :func:`dlcrunner.io.job_parts.compact_content`) rebuilt as ``field``: ``np.linspace`` of each row's first and
    last level (:func:`dlcrunner.io.codecs.class_edges`, bit for bit), as many as its ``counted`` values."""
    import pyarrow as pa
    import pyarrow.compute as pc

    items = pc.list_flatten(column)
    names = [items.type.field(i).name for i in range(items.type.num_fields)]
    low, high = LEVEL_RANGE
    if low not in names:
        return column  # every level in the part (a part of format 6, a record in memory)
    counts = pc.list_value_length(items.field(counted)).to_numpy(zero_copy_only=False).astype(np.int64)
    offsets = np.concatenate(([0], np.cumsum(counts)))
    ranged = pc.is_valid(items.field(low)).to_numpy(zero_copy_only=False)
    lows = items.field(low).to_numpy(zero_copy_only=False)
    highs = items.field(high).to_numpy(zero_copy_only=False)
    values = np.empty(int(offsets[-1]))
    for n in np.unique(counts[ranged]):
        rows = np.flatnonzero(ranged & (counts == n))
        values[offsets[rows][:, None] + np.arange(n)] = class_edges(lows[rows], highs[rows], int(n))
    for row in np.flatnonzero(~ranged):  # rows whose levels np.linspace does not rebuild: stored whole
        values[offsets[row] : offsets[row + 1]] = items.field(field)[int(row)].values.to_numpy(zero_copy_only=False)
    levels = pa.ListArray.from_arrays(pa.array(offsets.astype(np.int32)), pa.array(values))
    fields = {name: items.field(name) for name in names if name not in LEVEL_RANGE}
    fields[field] = levels
    rebuilt = pa.StructArray.from_arrays(list(fields.values()), names=list(fields))
    first = column.offsets[0].as_py()
    return pa.ListArray.from_arrays(pc.subtract(column.offsets, first), rebuilt)


def channel_slices(table) -> list[tuple[str, Any]]:
    """The rows of each channel of a long Arrow table, in their order, channels in order of first row.

    Parameters
    ----------
    table : pyarrow.Table
        A long table with a ``channel`` column [-].

    Returns
    -------
    list of (str, pyarrow.Table)
        Each channel and its rows (the rows' order kept) [-].
    """
    ordered, runs = channel_runs(table)
    return [(name, ordered.slice(start, length)) for name, start, length in runs]


def channel_runs(table) -> tuple[Any, list[tuple[str, int, int]]]:
    """``table``'s rows ordered by channel (stable) and each channel's run of them, as :func:`channel_slices`
    gives them: the table and ``(channel, first row, rows)`` per channel in order of first row [-].

    One channel: the table itself. The slices are made where they are spooled.
    """
    import pyarrow as pa

    encoded = table.column("channel").combine_chunks().dictionary_encode()
    codes = encoded.indices.to_numpy(zero_copy_only=False)
    names = encoded.dictionary.to_pylist()  # in order of first appearance
    if len(names) == 1:
        return table, [(names[0], 0, table.num_rows)]
    order = np.argsort(codes, kind="stable")
    ordered = table.take(pa.array(order))
    bounds = np.concatenate(([0], np.cumsum(np.bincount(codes, minlength=len(names)))))
    return ordered, [(name, int(bounds[i]), int(bounds[i + 1] - bounds[i])) for i, name in enumerate(names)]


def _item_type(type_):
    import pyarrow as pa

    return type_.value_type if pa.types.is_list(type_) or pa.types.is_large_list(type_) else type_


def _flat(kind: str, column, ids, names: Sequence[str] | None = None):
    """The long table of ``kind`` of the concatenated column (one item per job) and its jobs' ids.

    ``kind`` :data:`NESTED_PREFIX`: one row per struct item, the columns ``names``, lists kept.
    """
    import pyarrow as pa
    import pyarrow.compute as pc

    names = names or REDUCTION_COLUMNS[kind]
    if kind == KPI_KIND:  # one struct per job or null
        keep = pc.is_valid(column)
        items, jobs = column.filter(keep), ids.filter(keep)
        return _assemble(names, {"job_id": jobs}, items, len(items))
    items = pc.list_flatten(column)
    jobs = ids.take(pc.list_parent_indices(column))
    if kind == MARKOV_KIND:
        return _markov(names, items, jobs)
    if kind == NESTED_PREFIX or kind in LIST_COLUMNS:  # a row per job and channel, the lists as they are
        return _assemble(names, {"job_id": jobs}, items, len(items))
    if kind in LEVEL_KINDS:
        lists = LEVEL_KINDS[kind]
        first = items.field(lists[0])
        parents = pc.list_parent_indices(first)
        columns = {"job_id": jobs.take(parents)}
        for name in names:
            if name in lists:
                columns[name] = pc.list_flatten(items.field(name))
            elif name != "job_id":
                columns[name] = items.field(name).take(parents)
        return pa.table({name: columns[name] for name in names})
    return _assemble(names, {"job_id": jobs}, items, len(items))


def _assemble(names, fixed, items, n_rows):
    """A table of ``names``: the ``fixed`` columns, the others the struct ``items``' fields (NaN where missing)."""
    import pyarrow as pa

    fields = {items.type.field(i).name for i in range(items.type.num_fields)}
    columns = {}
    for name in names:
        if name in fixed:
            columns[name] = fixed[name]
        elif name in fields:
            columns[name] = items.field(name)
        else:  # a key a row lacks is NaN, as in a frame of row dicts
            columns[name] = pa.array(np.full(n_rows, np.nan))
    return pa.table(columns)


def _markov(names, items, jobs):
    """The Markov cells' long table: every channel row's cells with their class edges at once
    (:func:`dlcrunner.post.markov.batch_cell_edges`: the edges of :func:`cell_edges`, bit for bit)."""
    import pyarrow as pa
    import pyarrow.compute as pc

    if not len(items):
        return None
    cells = {name: pc.list_flatten(items.field(name)).to_numpy(zero_copy_only=False)
             for name in ("spans", "first", "second", "cycles")}  # fmt: skip
    cells["n_bins"] = items.field("n_bins").to_numpy(zero_copy_only=False)
    cells["parents"] = pc.list_parent_indices(items.field("cycles")).to_numpy(zero_copy_only=False)
    edges = batch_cell_edges(cells)
    parents = pa.array(cells["parents"])
    columns = {"job_id": jobs.take(parents), "channel": items.field("channel").take(parents)}
    for name, values in edges.items():
        columns[name] = pa.array(values.astype(float, copy=False))
    return pa.table({name: columns[name] for name in names})


def tables_frame(kind: str, tables: Sequence) -> pd.DataFrame:
    """The frame of ``kind`` from its long tables of the batches (none: the empty frame of its columns)."""
    import pyarrow as pa

    names = list(REDUCTION_COLUMNS[kind])
    if not tables:
        return pd.DataFrame([], columns=names)
    table = tables[0] if len(tables) == 1 else pa.concat_tables(tables, promote_options="permissive")
    return table.to_pandas()


def extreme_frame(job_ids: Sequence[str], tables: Sequence, channels: Sequence[str], merged=None):
    """The extreme events of a batch of done jobs, one row per (job, channel, extreme), in Arrow.

    Columns ``job_id``, ``channel``, ``extreme``, ``time`` [s], then one per name of ``channels`` (the
    concurrent value [channel unit]; NaN for a channel a job did not record), as the frame of
    :func:`dlcrunner.campaign.aggregate.extreme_event_rows` gives them, as a ``pyarrow.Table`` (its
    ``to_pandas`` that frame; an empty frame when no job has events). None when the jobs' parts do not
    all name the same channels (the caller then takes the row-by-row path).

    ``merged``, the batch's parts concatenated as they are (:func:`merged_batch` of parts of one schema, the
    usual batch), is read as one table: the channels each part names compared at once (a part at a time,
    0.1 s a batch of 500 in the Python wrappers); without it, or when it does not decide, the parts one at
    a time, the same frame.
    """
    if merged is not None and len(tables) == merged.num_rows:
        frame = _merged_extremes(job_ids, merged, channels)
        if frame is not NotImplemented:
            return frame
    return _part_extremes(job_ids, tables, channels)


def _merged_extremes(job_ids: Sequence[str], merged, channels: Sequence[str]):
    """:func:`extreme_frame` of the merged table of parts of one schema; ``NotImplemented`` when a part with
    events names no channels (left to :func:`_part_extremes`)."""
    import pyarrow as pa
    import pyarrow.compute as pc

    columns = ["job_id", "channel", "extreme", "time", *channels]
    if EXTREME_KEYS[0] not in merged.column_names or EXTREME_KEYS[1] not in merged.column_names:
        return pd.DataFrame([], columns=columns)
    column = merged.column(EXTREME_KEYS[0]).combine_chunks()
    if pa.types.is_null(_item_type(column.type)) or column.null_count == len(column):
        return pd.DataFrame([], columns=columns)
    owners = np.flatnonzero(pc.is_valid(column).to_numpy(zero_copy_only=False))  # the parts a loop keeps
    named = merged.column(EXTREME_KEYS[1]).combine_chunks().take(pa.array(owners))
    if named.null_count:
        return NotImplemented
    names = named[0].as_py()
    counts = pc.list_value_length(named).to_numpy(zero_copy_only=False)
    every = pc.list_flatten(named)
    if (counts != len(names)).any() or not pc.all(pc.equal(every, pa.array(names * len(owners), every.type))).as_py():
        return None  # the parts name other channels
    if len(set(names)) != len(names):
        return None
    return _extreme_table(job_ids, column.take(pa.array(owners)), owners, names, channels)


def _part_extremes(job_ids: Sequence[str], tables: Sequence, channels: Sequence[str]):
    """:func:`extreme_frame` a part at a time."""
    import pyarrow as pa

    chunks, owners, names = [], [], None
    for index, table in enumerate(tables):
        if EXTREME_KEYS[0] not in table.column_names or EXTREME_KEYS[1] not in table.column_names:
            continue
        column = table.column(EXTREME_KEYS[0])
        if column.null_count == len(column) or pa.types.is_null(_item_type(column.type)):
            continue
        own = table.column(EXTREME_KEYS[1])[0].as_py()
        if names is None:
            names = own
        elif own != names:
            return None
        chunks.append(column.combine_chunks())
        owners.append(index)
    if not chunks:
        return pd.DataFrame([], columns=["job_id", "channel", "extreme", "time", *channels])
    if len({chunk.type for chunk in chunks}) > 1 or len(set(names)) != len(names):
        return None
    return _extreme_table(job_ids, pa.concat_arrays(chunks), owners, names, channels)


def _extreme_table(job_ids: Sequence[str], column, owners, names: Sequence[str], channels: Sequence[str]):
    """The table of :func:`extreme_frame` of the parts' concatenated ``extreme_events`` (``owners``: their
    indices in the batch), whose values are of the channels ``names``; None when a row has other than
    ``len(names)`` values."""
    import pyarrow as pa
    import pyarrow.compute as pc

    columns = ["job_id", "channel", "extreme", "time", *channels]
    items = pc.list_flatten(column)
    jobs = pa.array(list(job_ids), pa.string()).take(pa.array(owners, pa.int64())).take(pc.list_parent_indices(column))
    lengths = pc.list_value_length(items.field("values")).to_numpy(zero_copy_only=False)
    if (lengths != len(names)).any():
        return None
    values = pc.list_flatten(items.field("values")).to_numpy(zero_copy_only=False).reshape(len(items), len(names))
    values = values.astype(float, copy=False)  # float32 in a part of format 9: widened exactly
    _own_values(values, items, names)
    position = {name: index for index, name in enumerate(names)}
    out = {"job_id": jobs, "channel": items.field("channel"), "extreme": items.field("extreme")}
    out["time"] = items.field("time")
    for name in channels:
        out[name] = values[:, position[name]] if name in position else np.full(len(items), np.nan)
    return pa.table({name: out[name] for name in columns})


def _own_values(values: np.ndarray, items, names: Sequence[str]) -> None:
    """Put each extreme-event row's own value (float64, :data:`dlcrunner.io.job_parts.EXTREME_VALUES`) back in
    its channel's place of ``values`` (rows × ``names``), as :func:`dlcrunner.io.job_parts.full_content` does."""
    import pyarrow as pa
    import pyarrow.compute as pc

    from dlcrunner.io.job_parts import EXTREME_VALUES

    own = EXTREME_VALUES[1]
    if items.type.get_field_index(own) < 0:
        return  # a part of format 8 or before: every value in float64
    extreme = items.field(own)
    place = pc.index_in(items.field("channel"), value_set=pa.array(list(names), pa.string()))
    keep = (pc.is_valid(extreme).to_numpy(zero_copy_only=False)) & (pc.is_valid(place).to_numpy(zero_copy_only=False))
    rows = np.flatnonzero(keep)
    columns = pc.fill_null(place, 0).to_numpy(zero_copy_only=False).astype(np.int64)[rows]
    values[rows, columns] = pc.fill_null(extreme, 0.0).to_numpy(zero_copy_only=False)[rows]
