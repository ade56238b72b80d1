"""Aggregate job records into the campaign's long-format Parquet tables: the one pass over the parts.

Rows follow the job-matrix order and, within a job, the channel-glossary order, so the same table
gives the same bytes whatever the worker count or completion order. The pass reads the parts and
flattens them a batch of jobs at a time (:func:`batch_items`) while a thread writes the previous batch; the
reductions over all jobs then read the spool (:mod:`dlcrunner.campaign.channel_reductions`).
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence
from pathlib import Path
from typing import Any

import pandas as pd

from dlcrunner.campaign.aggregate_batches import (
    JOB_SCALARS,
    LARGE_KINDS,  # noqa: F401
    SPOOLED_SERIES,
    STREAMED_KINDS,
    batch_items,
    record_scalars,
    release_free_memory,
    use_jemalloc_pool,
)
from dlcrunner.campaign.channel_reductions import (  # noqa: F401  (their names, kept importable from here)
    CHANNEL_KINDS,
    CHUNK_ROWS,
    EVENT_ANALYSES,
    LRD_KIND,
    channel_chunks,
    channel_reductions,
)
from dlcrunner.campaign.extreme_candidates import (  # noqa: F401
    _group_codes,
    batch_extreme_events,
    extreme_event_candidates,
)
from dlcrunner.campaign.part_columns import part_table, tables_frame
from dlcrunner.campaign.record_frames import (  # noqa: F401
    _Columns,
    add_reductions,
    extreme_event_rows,
    extreme_rows_frame,
    record_columns,
    record_frames,
)
from dlcrunner.campaign.result_set import CAMPBELL_COLUMNS, campaign_id, campbell_frame, write_campaign  # noqa: F401
from dlcrunner.campaign.runner import is_representative
from dlcrunner.campaign.tables import Job, jobs_frame
from dlcrunner.post.extreme_events import extreme_event_table
from dlcrunner.post.paired_kpi import paired_kpi_table
from dlcrunner.post.paired_loads import paired_load_table

BATCH_JOBS = 500
"""Jobs per batch of the streamed kinds: a row group of their Parquet files holds at most this many jobs [-]."""


def campaign_frames(jobs: Sequence[Job], records: Iterable[dict[str, Any]], turbine) -> dict[str, pd.DataFrame]:
    """All result tables of a campaign in memory, keyed by kind (:func:`campaign_tables`' batches joined)."""
    batches: dict[str, list[pd.DataFrame]] = {}
    for kind, frame in campaign_tables(jobs, records, turbine):
        batches.setdefault(kind, []).append(batch_frame(frame))
    return {
        kind: frames[0] if len(frames) == 1 else pd.concat(frames, ignore_index=True)
        for kind, frames in batches.items()
    }


def batch_frame(table) -> pd.DataFrame:
    """A value of :func:`campaign_tables`' pairs as a pandas frame (a streamed kind's later batches are
    Arrow tables: the frame ``Table.to_pandas`` gives, as the first batch's)."""
    return table if isinstance(table, pd.DataFrame) else table.to_pandas()


def campaign_tables(
    jobs: Sequence[Job],
    records: Iterable[dict[str, Any]],
    turbine,
    batch_jobs: int | None = None,
    scratch: Path | None = None,
) -> Iterator[tuple[str, pd.DataFrame]]:
    """All result tables of a campaign as ``(kind, frame)`` pairs, from one pass over the records.

    The kinds of :data:`STREAMED_KINDS` come batch by batch as the pass reaches them (a kind given
    again is more rows of the same table, in job order; its first batch a pandas frame, the later ones,
    without nulls, the Arrow tables that frame was made of, written with the first one's schema: no
    round trip through pandas, :func:`batch_frame`); every other kind comes once, at the end.
    Within a batch only its extreme events that can govern (:func:`extreme_event_candidates`) are kept.
    The rows the final reductions need (:data:`CHANNEL_KINDS`, the LRDs, the compact series) are set
    aside on disk as the pass goes (:mod:`dlcrunner.io.spool`) and read back a channel, or a job's
    series, at a time: memory does not grow with the rows.

    Parameters
    ----------
    jobs : sequence of Job
        Job matrix, in its order [-].
    records : iterable of dict
        One record per job, same order, each with its reductions when done (see ``worker.execute_job``):
        read once, one at a time, so an iterator over the part files
        (:func:`dlcrunner.io.job_parts.job_contents`) holds one job's reductions at a time [-].
    turbine : Turbine
        The campaign's base turbine, for the fatigue assumptions and the Campbell diagram [-].
    batch_jobs : int, optional
        Jobs per batch of the streamed kinds; None: :data:`BATCH_JOBS` [-].
    scratch : Path, optional
        Folder of the spool (the campaign's output folder: on the disk the results go to, not a
        cluster node's small or memory-backed temporary folder); None: the system's temporary folder [-].
    """
    from dlcrunner.io.spool import SeriesSpool, TableSpool, sweep_stale

    sweep_stale(scratch)  # what a killed aggregation left
    use_jemalloc_pool()  # Arrow's pool that gives freed memory back (the process's peak, not its results)
    tables, series, loads = TableSpool(scratch), SeriesSpool(scratch), SeriesSpool(scratch)
    try:
        spools = (tables, series, loads)
        yield from _campaign_tables(jobs, records, turbine, batch_jobs or BATCH_JOBS, spools)
    finally:
        for spool in (tables, series, loads):
            spool.close()


def _campaign_tables(jobs, records, turbine, batch_jobs: int, spools):
    """:func:`campaign_tables` with its spools (per-job tables, KPI series, load series) open."""
    tables, series, loads = spools
    job_table = jobs_frame(jobs)
    job_table["seed_index"] = [job.seed_index for job in jobs]
    job_table["representative"] = [is_representative(job) for job in jobs]
    lookup = job_table[["job_id", "name", "dlc"]].assign(status="done")
    kpi: list = []  # the batches' kpi tables (one row per event job)
    scalars: list[tuple] = []  # record_scalars of each job
    candidates: list[pd.DataFrame] = []  # the extreme events that govern within their batch
    written = set()

    def take(item) -> Iterator[tuple[str, Any]]:
        """One of :func:`batch_items`: spooled, kept, or handed on to be written."""
        if item[0] == "candidates":
            candidates.append(item[1])
        elif item[0] == "spool":
            _, kind, ordered, runs = item
            for channel, first, rows in runs:
                tables.append((kind, channel), ordered.slice(first, rows))
        elif item[0] == "kpi":
            kpi.append(item[1])
        else:
            _, kind, table = item
            # the first batch as a frame (it gives the file its schema, as before); later ones as they are
            arrow = kind in written and not any(column.null_count for column in table.columns)
            yield kind, table if arrow else table.to_pandas()
            written.add(kind)

    for batch_scalars, batch_series, items in _batches(records, lookup, batch_jobs):
        scalars += batch_scalars
        for job_id, *values in batch_series:
            for spool, value in zip((series, loads), values, strict=True):
                if value is not None:
                    spool.put_pickled(job_id, value)
        for item in items:
            yield from take(item)
    for kind in STREAMED_KINDS:
        if kind not in written:
            yield kind, tables_frame(kind, [])
    candidates = [frame for frame in candidates if len(frame)]
    for name, values in zip(JOB_SCALARS, zip(*scalars, strict=True) if scalars else [()] * 6, strict=True):
        job_table[name] = list(values)

    frames = {"jobs": job_table, "kpi": tables_frame("kpi", kpi)}
    release_free_memory()  # the pass's freed memory, before the reductions make their own peak
    frames.update(channel_reductions(job_table, tables, turbine))
    events = pd.concat(candidates, ignore_index=True) if candidates else extreme_rows_frame([])
    frames["extreme_events"] = extreme_event_table(job_table, events)
    frames["paired_kpi"] = paired_kpi_table(job_table, frames["kpi"], series)
    frames["paired_loads"] = paired_load_table(job_table, loads)
    frames["campbell"] = campbell_frame(turbine, sorted({job.case["gearbox"] for job in jobs}))
    yield from frames.items()


def _batches(records, lookup, batch_jobs: int) -> Iterator[tuple[list, list, Iterator]]:
    """The pass's batches made here: each batch's :func:`record_scalars`, its compact series (job id and the
    pickles of :data:`SPOOLED_SERIES`) and its :func:`batch_items`, made as they are taken."""
    import pickle

    scalars, series, done_ids, done_tables = [], [], [], []
    start = 0
    for index, record in enumerate(records):  # one pass
        scalars.append(record_scalars(record))
        if record["status"] == "done":
            done_ids.append(record["job_id"])
            done_tables.append(part_table(record))
        kept = [record.get(key) for key in SPOOLED_SERIES]
        if any(kept):
            series.append(
                (record["job_id"], *(pickle.dumps(v, protocol=pickle.HIGHEST_PROTOCOL) if v else None for v in kept))
            )
        if index + 1 - start == batch_jobs:
            yield scalars, series, batch_items(done_ids, done_tables, lookup.iloc[start : index + 1])
            scalars, series, done_ids, done_tables = [], [], [], []
            start = index + 1
    yield scalars, series, batch_items(done_ids, done_tables, lookup.iloc[start:])
