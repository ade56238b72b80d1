"""The aggregation's batches: what a batch of jobs' parts gives the pass, in the order it takes it.

The pass over a campaign's parts (:func:`dlcrunner.campaign.aggregate.campaign_tables`) takes the jobs a
batch at a time: the batch's parts (read ahead by :func:`dlcrunner.io.job_parts.job_contents`' threads) are
concatenated and flattened into its long tables (:func:`batch_items`), which the pass then writes to the
result set's Parquet files and sets aside in its spool.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from typing import Any

from dlcrunner.campaign.extreme_candidates import batch_extreme_events, extreme_event_candidates
from dlcrunner.campaign.part_columns import (
    CHANNEL_KINDS,
    FLAT_KINDS,
    LRD_KIND,
    NESTED_PREFIX,
    batch_tables,
    channel_runs,
    merged_batch,
)
from dlcrunner.results import REDUCTION_COLUMNS

JOB_SCALARS = ("window_start", "window_end", "simulated_ti", "status", "error", "wall_time")
"""Columns of ``jobs.parquet`` taken from each job's record, after the job matrix's own."""

STREAMED_KINDS = tuple(kind for kind in REDUCTION_COLUMNS if kind != "kpi")
"""Kinds written a batch of jobs at a time (:func:`dlcrunner.campaign.aggregate.campaign_tables`), never whole
in memory: every per-job table but ``kpi`` (one row per event job, kept for the paired KPIs)."""

LARGE_KINDS = ("markov",)
"""The streamed kinds with most rows (the Markov cells: about 100 a job), flattened one at a time per batch
(``ldd`` and ``event_ldd`` were, at 2 200 rows a job, before their rows became a job's channels) [-]."""

SPOOLED_SERIES = ("kpi_series", "load_series")
"""The compact series of a record set aside for the paired tables, in the order of the spools [-]."""


def record_scalars(record: dict[str, Any]) -> tuple:
    """The :data:`JOB_SCALARS` of a job record with its part's values [s, s, -, -, -, s]."""
    bounds = record.get("event_window") or (float("nan"), float("nan"))
    return (
        float(bounds[0]),
        float(bounds[1]),
        float(record.get("simulated_ti", float("nan"))),
        record["status"],
        record.get("error") or "",
        float(record.get("wall_time", float("nan"))),
    )


def batch_items(done_ids: Sequence[str], done_tables: Sequence, lookup) -> Iterator[tuple]:
    """What a batch of done jobs gives the aggregation, in the order it takes them.

    Parameters
    ----------
    done_ids : sequence of str
        The batch's done jobs, in job order [-].
    done_tables : sequence of pyarrow.Table
        Their one-row part tables (:func:`dlcrunner.campaign.part_columns.part_table`) [-].
    lookup : pandas.DataFrame
        The batch's jobs: ``job_id``, ``name``, ``dlc``, ``status`` [-].

    Yields
    ------
    tuple
        ``("candidates", frame)``: the batch's extreme events that can govern; ``("spool", kind, table, runs)``:
        the rows of a kind of :data:`CHANNEL_KINDS` (or the LRDs as the parts hold them) ordered by channel, and
        each channel's ``(channel, first row, rows)`` (:func:`dlcrunner.campaign.part_columns.channel_runs`);
        ``("kpi", table)``; ``("stream", kind, table)``: a batch of a streamed kind, the large kinds last and
        made one at a time [-].
    """
    merged, uniform = merged_batch(done_tables) if done_tables else (None, False)
    events = batch_extreme_events(done_ids, done_tables, merged if uniform else None)
    yield "candidates", extreme_event_candidates(lookup, events)
    small = [kind for kind in FLAT_KINDS if kind not in LARGE_KINDS]
    parts = done_tables if merged is None else merged  # one table for the batch's calls of batch_tables
    flat = batch_tables(done_ids, parts, nested=(LRD_KIND,), kinds=small)
    for kind in CHANNEL_KINDS:
        if kind in flat:
            yield "spool", kind, *channel_runs(flat[kind])
    nested = flat.pop(f"{NESTED_PREFIX}{LRD_KIND}", None)
    if nested is not None:
        yield "spool", LRD_KIND, *channel_runs(nested)
    if "kpi" in flat:
        yield "kpi", flat.pop("kpi")
    for kind in STREAMED_KINDS:
        if kind in flat:
            yield "stream", kind, flat.pop(kind)
    for kind in LARGE_KINDS:  # one at a time: only one of them flattened in memory (the writer has the last)
        for made, table in batch_tables(done_ids, parts, kinds=(kind,)).items():
            yield "stream", made, table


def use_jemalloc_pool() -> None:
    """Make Arrow's jemalloc pool the default one, where this pyarrow has it (Linux and macOS wheels).

    pyarrow's default pool (mimalloc) keeps more of the memory the pass frees than jemalloc does: at
    100 000 synthetic parts the pass left 837 MB resident, with jemalloc 728-761 MB, and the whole
    aggregation (runs of one channel) peaked at 922-992 MB in seven runs, main's at 1 022-1 061 MB
    (20 000 parts: 643-671 → 570-612 MB; the system allocator 842 MB); the same results, bit for bit
    (``benchmarks/aggregate_scale.py``, docs/campaigns-at-scale.md). The buffers already made keep their pool.
    """
    import pyarrow as pa

    try:
        pa.set_memory_pool(pa.jemalloc_memory_pool())
    except (NotImplementedError, pa.ArrowNotImplementedError):  # a pyarrow built without it: its default pool
        pass


def release_free_memory() -> None:
    """Hand the memory freed by the pass back to the system: Arrow's pool and, on glibc, ``malloc_trim``.

    Both allocators keep freed pages for reuse; at 100 000 jobs the final reductions then peaked on
    top of the pass's 840 MB of mostly freed memory (1 059 MB), and after this at 979 MB.
    """
    import ctypes

    import pyarrow as pa

    pa.default_memory_pool().release_unused()
    try:
        ctypes.CDLL("libc.so.6").malloc_trim(0)
    except (OSError, AttributeError):  # not glibc (macOS, musl): nothing to trim
        pass
