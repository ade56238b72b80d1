"""Aggregate job records into the campaign's long-format Parquet tables.

Rows follow the job-matrix order and, within a job, the channel-glossary order, so the same table
gives the same bytes whatever the worker count or completion order.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Iterator, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from dlcrunner import __version__
from dlcrunner.campaign.part_columns import (
    EXTREME_KEYS,
    FLAT_KINDS,
    NESTED_PREFIX,
    batch_tables,
    channel_slices,
    extreme_frame,
    merged_parts,
    part_table,
    tables_frame,
)
from dlcrunner.campaign.runner import is_representative
from dlcrunner.campaign.tables import Job, jobs_frame
from dlcrunner.channels import CHANNEL_UNITS
from dlcrunner.post.comparison import comparison_table
from dlcrunner.post.extreme_events import extreme_event_table
from dlcrunner.post.extremes import characteristic_extremes
from dlcrunner.post.lifetime import wind_class_mean_speed
from dlcrunner.post.lifetime_spectra import lifetime_damage_table, lifetime_lrd_table
from dlcrunner.post.lifetime_table import lifetime_table
from dlcrunner.post.markov import cell_edges
from dlcrunner.post.paired_kpi import paired_kpi_table
from dlcrunner.post.paired_loads import paired_load_table
from dlcrunner.results import (
    EVENT_PREFIX,
    KPI_UNITS,
    PAIRED_KPI_UNITS,
    REDUCTION_COLUMNS,
    RESULT_KINDS,
)

JOB_SCALARS = ("window_start", "window_end", "simulated_ti", "status", "error", "wall_time")
"""Columns of ``jobs.parquet`` taken from each job's record, after the job matrix's own."""

EVENT_ANALYSES = ("fatigue", "ultimate")
"""Analyses whose events per year enter the lifetime: an event classed ``ultimate`` for its extremes still
does its fatigue damage N times a year; the lifetime's event groups (with the normal production of the same
controller and gearbox) tell what the support costs against the same events without it."""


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
        for row in record.get(f"{prefix}ldd") or ():
            columns = {"level": row["level"], "time_at_or_above": row["time_at_or_above"]}
            kinds[f"{prefix}ldd"].block({**job, "channel": row["channel"]}, columns)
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


STREAMED_KINDS = tuple(kind for kind in REDUCTION_COLUMNS if kind != "kpi")
"""Kinds written :data:`BATCH_JOBS` jobs at a time (:func:`campaign_tables`), never whole in memory: every
per-job table but ``kpi`` (one row per event job, kept for the paired KPIs)."""

LARGE_KINDS = ("ldd", "event_ldd", "markov")
"""The streamed kinds with most rows (50 levels a channel, the Markov cells), flattened one at a time per batch [-]."""

CHANNEL_KINDS = ("stats", "event_stats", "del", "event_del", "damage")
"""Streamed kinds the final reductions read back one channel at a time (:data:`CHANNEL_REDUCTIONS`), from
the aggregation's spool (:class:`dlcrunner.io.spool.TableSpool`) [-]."""

LRD_KIND = "lrd"
"""The kind spooled as the parts hold it, one row per job and channel pair with its levels as arrays
(:func:`dlcrunner.post.lifetime_spectra.lifetime_lrd_table` takes either form): 2 rows a job, not 100 [-]."""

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
    tables, series, loads = TableSpool(scratch), SeriesSpool(scratch), SeriesSpool(scratch)
    try:
        yield from _campaign_tables(jobs, records, turbine, batch_jobs or BATCH_JOBS, (tables, series, loads))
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
    done_ids, done_tables = [], []  # the batch's done jobs and their one-row part tables
    scalars: dict[str, list] = {name: [] for name in JOB_SCALARS}
    candidates: list[pd.DataFrame] = []  # the extreme events that govern within their batch
    written = set()
    start = 0

    def batch(end: int) -> Iterator[tuple[str, pd.DataFrame]]:
        candidates.append(extreme_event_candidates(lookup.iloc[start:end], batch_extreme_events(done_ids, done_tables)))
        small = [kind for kind in FLAT_KINDS if kind not in LARGE_KINDS]
        merged = merged_parts(done_tables) if done_tables else None
        parts = done_tables if merged is None else merged  # one table for the batch's calls of batch_tables
        flat = batch_tables(done_ids, parts, nested=(LRD_KIND,), kinds=small)
        for kind in CHANNEL_KINDS:
            for channel, rows in channel_slices(flat[kind]) if kind in flat else ():
                tables.append((kind, channel), rows)
        nested = flat.pop(f"{NESTED_PREFIX}{LRD_KIND}", None)
        for channel, rows in channel_slices(nested) if nested is not None else ():
            tables.append((LRD_KIND, channel), rows)
        if "kpi" in flat:
            kpi.append(flat.pop("kpi"))
        yield from streamed(flat)
        for kind in LARGE_KINDS:  # one at a time: only one of them flattened in memory (the writer has the last)
            yield from streamed(batch_tables(done_ids, parts, kinds=(kind,)))
        done_ids.clear()
        done_tables.clear()

    def streamed(flat: dict) -> Iterator[tuple[str, pd.DataFrame]]:
        for kind in STREAMED_KINDS:
            if kind in flat:
                table = flat.pop(kind)
                # the first batch as a frame (it gives the file its schema, as before); later ones as they are
                arrow = kind in written and not any(column.null_count for column in table.columns)
                yield kind, table if arrow else table.to_pandas()
                written.add(kind)

    for index, record in enumerate(records):  # one pass
        bounds = record.get("event_window") or (float("nan"), float("nan"))
        scalars["window_start"].append(float(bounds[0]))
        scalars["window_end"].append(float(bounds[1]))
        scalars["simulated_ti"].append(float(record.get("simulated_ti", float("nan"))))
        scalars["status"].append(record["status"])
        scalars["error"].append(record.get("error") or "")
        scalars["wall_time"].append(float(record.get("wall_time", float("nan"))))
        if record["status"] == "done":
            done_ids.append(record["job_id"])
            done_tables.append(part_table(record))
        if record.get("kpi_series"):
            series.put(record["job_id"], record["kpi_series"])
        if record.get("load_series"):
            loads.put(record["job_id"], record["load_series"])
        if index + 1 - start == batch_jobs:
            yield from batch(index + 1)
            start = index + 1
    yield from batch(len(scalars["status"]))
    for kind in STREAMED_KINDS:
        if kind not in written:
            yield kind, tables_frame(kind, [])
    candidates = [frame for frame in candidates if len(frame)]
    for name, values in scalars.items():
        job_table[name] = values

    frames = {"jobs": job_table, "kpi": tables_frame("kpi", kpi)}
    release_free_memory()  # the pass's freed memory, before the reductions make their own peak
    frames.update(channel_reductions(job_table, tables, turbine))
    events = pd.concat(candidates, ignore_index=True) if candidates else extreme_rows_frame([])
    frames["extreme_events"] = extreme_event_table(job_table, events)
    frames["paired_kpi"] = paired_kpi_table(job_table, frames["kpi"], series)
    frames["paired_loads"] = paired_load_table(job_table, loads)
    frames["campbell"] = campbell_frame(turbine, sorted({job.case["gearbox"] for job in jobs}))
    yield from frames.items()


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


def channel_reductions(
    job_table: pd.DataFrame, spool, turbine, chunk_rows: int | None = None
) -> dict[str, pd.DataFrame]:
    """The reductions over all jobs of the spooled per-job tables, computed a few channels at a time.

    Every one of them groups by channel first and sorts its groups (``extremes``, ``event_extremes``,
    ``lifetime``, ``lifetime_damage``, ``lifetime_lrd``, ``comparison`` of each window), so it is the
    concatenation, over consecutive runs of channels in sorted order (:func:`channel_chunks`), of the
    same function of each run's rows: the same frame as of all rows at once
    (``tests/campaign/test_channel_reductions.py``), with about ``chunk_rows`` rows in memory at a time.

    Parameters
    ----------
    job_table : pandas.DataFrame
        The ``jobs`` table [column units].
    spool : TableSpool
        The per-job tables of :data:`CHANNEL_KINDS` and :data:`LRD_KIND` under ``(kind, channel)`` [-].
    turbine : Turbine
        The campaign's base turbine, for the fatigue assumptions [-].
    chunk_rows : int, optional
        Spooled rows per run of channels; None: :data:`CHUNK_ROWS` [-].
    """
    lifetime = {
        "mean_speed": wind_class_mean_speed(turbine.fatigue.wind_class),
        "lifetime_years": turbine.fatigue.lifetime_years,
        "combine_with_normal_production": True,
        "event_analyses": EVENT_ANALYSES,
    }
    cycles = turbine.fatigue.lifetime_equivalent_cycles

    def reductions(of):
        """The reductions of one channel's frames (``of(kind)``), in the order of their result kinds."""
        extremes = characteristic_extremes(job_table, of("stats"))
        event_extremes = characteristic_extremes(job_table, of("event_stats"))
        return {
            "extremes": extremes,
            "event_extremes": event_extremes,
            "lifetime": lifetime_table(job_table, of("del"), lifetime_equivalent_cycles=cycles, **lifetime),
            "lifetime_damage": lifetime_damage_table(job_table, of("damage"), **lifetime),
            "lifetime_lrd": lifetime_lrd_table(job_table, of(LRD_KIND), **lifetime),
            "run": comparison_table(job_table, of("stats"), of("del"), extremes, window="run"),
            "event": comparison_table(job_table, of("event_stats"), of("event_del"), event_extremes, window="event"),
        }

    kinds = (*CHANNEL_KINDS, LRD_KIND)
    empty = {kind: tables_frame(kind, []) for kind in kinds}
    parts: dict[str, list[pd.DataFrame]] = {}
    for chunk in channel_chunks(spool, kinds, chunk_rows or CHUNK_ROWS):
        frames = {kind: tables_frame(kind, chunk.pop(kind)) for kind in kinds}  # the Arrow tables freed
        for name, frame in reductions(frames.__getitem__).items():
            parts.setdefault(name, []).append(frame)
    if not parts:  # no channel of any job: the reductions of the empty tables
        parts = {name: [frame] for name, frame in reductions(empty.__getitem__).items()}
    out = {name: _joined(frames) for name, frames in parts.items()}
    comparisons = [out.pop("run"), out.pop("event")]
    out["comparison"] = pd.concat([c for c in comparisons if not c.empty] or comparisons[:1], ignore_index=True)
    return out


CHUNK_ROWS = 250_000
"""Spooled rows (of every kind of :data:`CHANNEL_KINDS` and the LRDs together) the final reductions take
at once, a run of whole channels (:func:`channel_chunks`): a 10 000-job campaign of the table rotor has
845 000 (4 runs), one of 100 000 jobs 8.45 million (34 runs). Fewer calls of the reductions cost less
(each merges the job table); fewer rows, less memory (at 100 000 jobs, runs of 1 000 000 rows peaked
at 1.35 GB, 450 MB above the pass) [-]."""


def channel_chunks(spool, kinds: Sequence[str], chunk_rows: int) -> Iterator[dict[str, list]]:
    """The spooled tables of runs of consecutive channels (sorted), each run about ``chunk_rows`` rows.

    A channel is never split; a run ends at the first channel that takes it to ``chunk_rows`` rows or more.

    Yields
    ------
    dict of list of pyarrow.Table
        Per kind, the run's channels' tables in channel order (those with rows) [-].
    """
    chunk: dict[str, list] = {kind: [] for kind in kinds}
    rows = 0
    for channel in sorted({channel for _, channel in spool.keys()}):
        for kind in kinds:
            table = spool.read((kind, channel))
            if table is not None:
                chunk[kind].append(table)
                rows += table.num_rows
        if rows >= chunk_rows:
            yield chunk
            chunk, rows = {kind: [] for kind in kinds}, 0
    if any(chunk.values()):
        yield chunk


def _joined(frames: list[pd.DataFrame]) -> pd.DataFrame:
    """The channels' frames of one reduction, one after the other (the first when none has rows)."""
    full = [frame for frame in frames if not frame.empty]
    if not full:
        return frames[0]
    return full[0] if len(full) == 1 else pd.concat(full, ignore_index=True)


def batch_extreme_events(job_ids: Sequence[str], tables: Sequence) -> pd.DataFrame:
    """The frame of :func:`extreme_event_rows` of a batch of done jobs from their part tables.

    In Arrow (:func:`dlcrunner.campaign.part_columns.extreme_frame`) when the jobs name the same channels;
    row by row otherwise.
    """
    channels = [name for name in CHANNEL_UNITS if name != "time"]
    frame = extreme_frame(job_ids, tables, channels)
    if frame is not None:
        return frame
    rows = []
    for job_id, table in zip(job_ids, tables, strict=True):
        keys = [key for key in EXTREME_KEYS if key in table.column_names]
        rows += extreme_event_rows({**table.select(keys).to_pylist()[0], "job_id": job_id, "status": "done"})
    return extreme_rows_frame(rows)


def _group_codes(*keys: np.ndarray) -> np.ndarray:
    """The group of each row of the key columns ``keys``, numbered in order of first appearance: the codes of
    ``pd.factorize`` of their tuples (a MultiIndex: 70 ms a batch building tuples), from each column's codes."""
    combined = np.zeros(len(keys[0]), dtype=np.int64)
    for key in keys:
        codes, uniques = pd.factorize(key, use_na_sentinel=False)
        combined = combined * len(uniques) + codes
    return pd.factorize(combined)[0]


def extreme_event_candidates(jobs: pd.DataFrame, rows: pd.DataFrame) -> pd.DataFrame:
    """The rows of a batch's extreme events (:func:`batch_extreme_events`) that govern within the batch.

    The governing extreme of a (channel, extreme, DLC) over the campaign is the governing one over the
    batches' governing ones (:func:`dlcrunner.post.extreme_events.extreme_event_table`: the largest
    maximum, the smallest minimum, the first in job order on a tie; batches in job order), so only
    these rows are kept from a batch. Picked here with numpy, the same rule (``np.argmax``/``np.argmin``
    of each group's own-channel values in job order): the table's pandas loop cost 0.1 s a batch.

    Parameters
    ----------
    jobs : pandas.DataFrame
        The batch's jobs: ``job_id``, ``name``, ``dlc``, ``status`` (``"done"``) [-].
    rows : pandas.DataFrame
        Their extreme events [-, -, -, s, channel units].
    """
    if rows.empty:
        return rows
    values = [name for name in rows.columns if name not in ("job_id", "channel", "extreme", "time")]
    position = rows["job_id"].map({job: index for index, job in enumerate(jobs["job_id"])})
    rows = rows[position.notna().to_numpy()]  # the batch's jobs only, as the table's merge keeps them
    if rows.empty:
        return rows
    position = position.dropna().to_numpy(int)
    own = rows[values].to_numpy(float)[np.arange(len(rows)), pd.Index(values).get_indexer(rows["channel"])]
    dlc = jobs["dlc"].to_numpy(object)[position]
    groups = _group_codes(rows["channel"].to_numpy(object), rows["extreme"].to_numpy(object), dlc)
    order = np.lexsort((position, groups))  # each group's rows in job order
    bounds = np.flatnonzero(np.diff(groups[order])) + 1
    is_max = (rows["extreme"].to_numpy(object) == "max")[order]
    picked = [
        rows_of[int(np.argmax(own[rows_of]) if is_max[first] else np.argmin(own[rows_of]))]
        for rows_of, first in zip(np.split(order, bounds), np.concatenate(([0], bounds)), strict=True)
    ]
    keep = np.zeros(len(rows), dtype=bool)
    keep[picked] = True
    return rows[keep]


CAMPBELL_COLUMNS = ("gearbox", "wind_speed", "rotor_speed", "mode", "frequency")
"""Columns of ``campbell.parquet``: drivetrain model [-], wind speed [m/s], steady rotor speed [rpm],
mode name [-], its undamped natural frequency [Hz]."""


def campbell_frame(turbine, gearboxes: Sequence[str]) -> pd.DataFrame:
    """The Campbell diagram of the campaign's turbine with each of its gearbox models, long format.

    The full-system modes along the baseline operating curve, cut-in to rated in 1 m/s steps
    (:func:`dlcrunner.structure.campbell.baseline_campbell_diagram`, what ``dlc modes --campbell`` prints),
    so the report can draw them against the rotor harmonics. A turbine the full-system model does
    not cover (not three blades) gives an empty table.

    Parameters
    ----------
    turbine : Turbine
        The campaign's base turbine [-].
    gearboxes : sequence of str
        Drivetrain models of the campaign's jobs [-].

    Returns
    -------
    pandas.DataFrame
        :data:`CAMPBELL_COLUMNS`, one row per gearbox, operating point and mode.
    """
    from dlcrunner.structure.campbell import baseline_campbell_diagram

    rows = []
    for gearbox in gearboxes:
        try:
            diagram = baseline_campbell_diagram(turbine, gearbox)  # cached by content, in memory and on disk
        except ValueError:
            continue
        rows += [
            (gearbox, float(v), float(omega * 30.0 / math.pi), name, float(f))
            for v, omega, frequencies in zip(diagram.wind_speed, diagram.rotor_speed, diagram.frequency, strict=True)
            for name, f in zip(diagram.names, frequencies, strict=True)
            if math.isfinite(f)
        ]
    frame = pd.DataFrame(rows, columns=list(CAMPBELL_COLUMNS))
    return frame.astype({"gearbox": str, "wind_speed": float, "rotor_speed": float, "mode": str, "frequency": float})


def campaign_id(records: Sequence[dict[str, Any]], context: dict[str, Any]) -> str:
    """Identity of a result set: a digest of the command's context and each job's id, fingerprint and status.

    The same campaign aggregated twice gets the same id (the files stay bit-identical); another
    table, template, override or outcome of any job gets another, so the readers can tell the
    files of two campaigns apart.
    """
    import hashlib
    import json

    jobs = [[r["job_id"], r.get("fingerprint"), r["status"], r.get("error")] for r in records]
    text = json.dumps({"context": context, "jobs": jobs}, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def write_campaign(outdir: Path, frames, context: dict[str, Any], records: Sequence[dict[str, Any]] = ()) -> list[Path]:
    """Write every table of :data:`dlcrunner.results.RESULT_KINDS` to ``outdir/<kind>.parquet`` with channel
    and KPI units and the campaign id (:func:`campaign_id` of ``records``) in the metadata, as one set
    that a kill leaves old or new (:func:`dlcrunner.io.campaign.write_result_set`).

    ``frames`` is a dict of frames by kind, or :func:`campaign_tables`' ``(kind, frame)`` pairs, written
    as they come (the streamed kinds batch by batch).
    """
    from dlcrunner.io.campaign import CAMPAIGN_ID_KEY, write_result_set

    metadata = {
        "channel_units": CHANNEL_UNITS,
        "kpi_units": KPI_UNITS,
        "paired_kpi_units": PAIRED_KPI_UNITS,
        "dlcrunner_version": __version__,
        **context,
        CAMPAIGN_ID_KEY: campaign_id(records, context),
    }
    if isinstance(frames, dict):
        frames = {kind: frames[kind] for kind in RESULT_KINDS}
    else:
        frames = ((kind, frame) for kind, frame in frames if kind in RESULT_KINDS)
    return write_result_set(outdir, frames, metadata)
