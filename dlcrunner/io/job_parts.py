"""Part files: the reductions of one job as a one-row Arrow IPC file, written by the worker that ran it.

A worker writes its job's reductions (stats, LDD, DEL, load spectra, KPIs, the compact series, …)
to ``OUTDIR/parts/<job_id>.arrow.zst`` itself, atomically, and hands back only a small status record
(``part``: the file's name, ``part_sha256``: the SHA-256 of its bytes). The ``dlc`` process keeps
that small record as the job's resume key (:mod:`dlcrunner.io.job_records`) and reads the part only
when it aggregates; a part whose bytes do not match the record's checksum (a half-written or
altered file, a part of another run) is never read: its job runs again.

The part is binary (float64 values as their 8 bytes, never as decimal text; the file zstd-compressed) and
columnar: one
column per reduction, each a list of structs (one per channel) as the worker's record holds it, so
reading it gives back exactly the record the worker reduced (:func:`read_part`).

The levels of a load-duration or load-revolution row (:data:`LEVEL_KINDS`) are ``np.linspace`` of their
first and last: a part holds only those two (:data:`LEVEL_RANGE`) when ``np.linspace`` rebuilds every level
bit for bit (:func:`compact_content`), the whole list otherwise; the reader rebuilds them (:func:`full_content`,
and :mod:`dlcrunner.campaign.part_columns` for a batch in Arrow). A load-duration row's times are whole
sample counts times the output step: a part holds the counts and the step (:data:`TIME_COUNTS`) when their
product gives every time's bits back, the times otherwise. With the compact series as byte planes
(:func:`dlcrunner.io.codecs.byte_planes`) and zstd level 9 (:data:`PART_COMPRESSION_LEVEL`), an event job's
part of ``make run``'s demo was 56.2 kB (108.8 kB in format 6, 68.6 kB in format 7); with the extreme events'
concurrent values as float32 (format 9, :data:`EXTREME_VALUES`) it is 48.6 kB (docs/campaigns-at-scale.md).
Parts of format 7 and 8 (times in full, Arrow's zstd level; every value in float64) are read as before.
"""

from __future__ import annotations

import hashlib
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np

from dlcrunner.io.atomic import write_atomically
from dlcrunner.io.codecs import byte_planes, class_edges, sample_counts, series_text, times_of
from dlcrunner.results import PARTS_FOLDER, REDUCTION_COLUMNS

PART_SUFFIX = ".arrow.zst"
"""Suffix of a part file: an Arrow IPC file in one zstd frame (``zstd -d`` gives the ``.arrow`` file) [-]."""

PART_COMPRESSION = "zstd"
"""Compression of the whole part file: a quarter of the bytes of the IPC file (115 kB to 29.5 kB on average
over a table-rotor campaign of event and fatigue jobs; 36 kB with lz4), read in 0.25 ms; the IPC format's
own compression of each buffer gave 66 kB for an event job and took 3 to 5 ms to read (hundreds of tiny
buffers) [-]."""

PART_COMPRESSION_LEVEL = 9
"""zstd level of a part (one frame of the whole IPC file, ``pyarrow.Codec.compress``; Arrow's stream
compressor takes no level and used its default, 1): ``make run``'s demo parts re-encoded, an event job's
68.6 → 61.8 kB, a fatigue job's 37.5 → 32.3 kB, 2 000 synthetic table-rotor parts 20.8 → 18.9 kB; the
compression 1.7 ms a demo part instead of 0.3 (level 19: 58.9 kB in 39 ms, too slow beside the table
rotor's 50 ms jobs); read as before (``pyarrow.CompressedInputStream``) and a little faster. The part's
values are the same bits (``tests/io/test_job_parts.py``) [-]."""

PART_KEY = "part"
"""Key of a job record holding its part file's name (relative to :data:`PARTS_FOLDER`) [-]."""

CHECKSUM_KEY = "part_sha256"
"""Key of a job record holding the SHA-256 (hex) of its part file's bytes [-]."""

TABLE_KEY = "part_table"
"""Key under which :func:`job_contents` with ``tables=True`` hands the part's reduction tables on as
one Arrow row (:data:`TABLE_COLUMNS`), never as Python objects [-]."""

TABLE_COLUMNS = frozenset((*REDUCTION_COLUMNS, "extreme_events", "extreme_event_channels"))
"""The columns of a part kept as Arrow under :data:`TABLE_KEY`: the reduction tables and the extreme events [-]."""


LEVEL_KINDS = {
    "ldd": ("level", "time_at_or_above"),
    "event_ldd": ("level", "time_at_or_above"),
    "lrd": ("level", "revolutions"),
}
"""Kinds whose rows (one per channel) hold lists: the levels' field and the field of one value per level [-]."""

LEVEL_RANGE = ("level_low", "level_high")
"""Fields of a part's row holding its first and last level in place of its levels (:func:`compact_content`)
[channel unit]."""

COUNTED_KINDS = {"ldd": "time_at_or_above", "event_ldd": "time_at_or_above"}
"""Kinds whose rows' times a part holds as whole sample counts and one step when they rebuild every value bit
for bit (:func:`dlcrunner.io.codecs.sample_counts`), and the field of those times [-]."""

TIME_COUNTS = ("time_samples", "time_step")
"""Fields of a part's row holding its times as sample counts [-] and their step [s] (:data:`COUNTED_KINDS`)."""

EXTREME_VALUES = ("values", "value")
"""Fields of a part's extreme-event row (``extreme_events``, :func:`dlcrunner.post.extreme_events.concurrent_values`):
the concurrent values of every channel of ``extreme_event_channels`` as float32 (format 9: rounded to the
nearest float32, relative rounding at most 2⁻²⁴ ≈ 6e-8) and the row's own channel's value, its extreme,
in float64, which the reader puts back in its place: the extremes themselves, and so which job's event
governs, are those of float64 [channel units]."""

SERIES_KEYS = ("kpi_series", "load_series")
"""Keys of the compact series (:func:`dlcrunner.post.paired_kpi.compact_series`), whose channels a part holds
as the bytes of :func:`dlcrunner.io.codecs.byte_planes`, not as base64 text [-]."""


def compact_content(content: dict[str, Any]) -> dict[str, Any]:
    """``content`` as a part holds it: each row of :data:`LEVEL_KINDS` whose levels ``np.linspace`` rebuilds
    bit for bit (:func:`dlcrunner.io.codecs.class_edges` of its first and last) holding those two instead,
    the times of :data:`COUNTED_KINDS` as sample counts and a step where they rebuild bit for bit, the
    compact series' channels (:data:`SERIES_KEYS`) as byte planes, the extreme events' concurrent values as
    float32 with each row's own value in float64 (:data:`EXTREME_VALUES`)."""
    out = dict(content)
    for kind, (field, counted) in LEVEL_KINDS.items():
        if content.get(kind):
            out[kind] = [_ranged_row(row, field, counted) for row in content[kind]]
            if kind in COUNTED_KINDS:
                out[kind] = [_counted_row(row, COUNTED_KINDS[kind]) for row in out[kind]]
    for key in SERIES_KEYS:
        if isinstance(content.get(key), dict):
            channels = {name: byte_planes(text) for name, text in content[key]["channels"].items()}
            out[key] = {**content[key], "channels": channels}
    names = list(content.get("extreme_event_channels") or ())
    rows = content.get("extreme_events") or ()
    if rows and all(row["channel"] in names and len(row["values"]) == len(names) for row in rows):
        values, own = EXTREME_VALUES
        out["extreme_events"] = [
            {**row, values: np.asarray(row[values], dtype=np.float32), own: row[values][names.index(row["channel"])]}
            for row in rows
        ]
    return out


def _ranged_row(row: dict[str, Any], field: str, counted: str) -> dict[str, Any]:
    levels = np.asarray(row.get(field, ()), dtype=float)
    if levels.size < 2 or len(row.get(counted, ())) != levels.size:
        return row
    rebuilt = class_edges(levels[:1], levels[-1:], levels.size)[0]
    if not np.array_equal(rebuilt.view(np.int64), levels.view(np.int64)):  # bits, so -0.0 and 0.0 differ
        return row
    low, high = LEVEL_RANGE
    ranged = {key: value for key, value in row.items() if key != field}
    return {**ranged, low: float(levels[0]), high: float(levels[-1])}


def _counted_row(row: dict[str, Any], field: str) -> dict[str, Any]:
    counted = sample_counts(row[field]) if isinstance(row.get(field), list) else None
    if counted is None:
        return row
    samples, step = TIME_COUNTS
    kept = {key: value for key, value in row.items() if key != field}
    return {**kept, samples: counted[0].tolist(), step: counted[1]}


def full_content(content: dict[str, Any]) -> dict[str, Any]:
    """``content`` read from a part (Python values) with the levels of its ranged rows and the times of its
    counted rows rebuilt, its series' channels as base64 text and each extreme event's own value in its place
    (the inverse of :func:`compact_content`): the worker's reductions, but for the extreme events' other
    concurrent values, rounded to float32 (:data:`EXTREME_VALUES`)."""
    low, high = LEVEL_RANGE
    samples, step = TIME_COUNTS
    for kind, (field, counted) in LEVEL_KINDS.items():
        for row in content.get(kind) or ():
            counts, every = row.pop(samples, None), row.pop(step, None)  # None: a row kept whole
            if counts is not None:  # before the levels, which count its values
                row[COUNTED_KINDS[kind]] = times_of(counts, every).tolist()
            first, last = row.pop(low, None), row.pop(high, None)
            if first is not None:
                row[field] = class_edges(np.array([first]), np.array([last]), len(row[counted]))[0].tolist()
    for key in SERIES_KEYS:
        channels = content[key]["channels"] if isinstance(content.get(key), dict) else {}
        for name, value in channels.items():
            if isinstance(value, bytes):
                channels[name] = series_text(value)
    names = content.get("extreme_event_channels") or []
    values, own = EXTREME_VALUES
    for row in content.get("extreme_events") or ():
        extreme = row.pop(own, None)
        if extreme is not None:  # format 9: the float32 values, the own channel's back in float64
            row[values][names.index(row["channel"])] = extreme
    return content


def part_path(outdir: Path, job_id: str) -> Path:
    """Where the part file of ``job_id`` lives in the campaign folder ``outdir``."""
    return Path(outdir) / PARTS_FOLDER / f"{job_id}{PART_SUFFIX}"


def part_bytes(content: dict[str, Any]) -> bytes:
    """``content`` (a job's reductions: JSON-like values) as a one-row Arrow IPC file, zstd-compressed."""
    import pyarrow as pa
    import pyarrow.ipc

    return table_part_bytes(pa.Table.from_pylist([compact_content(content)]))


def table_part_bytes(table) -> bytes:
    """A part's one-row Arrow ``table`` (:func:`compact_content` of a job's reductions) as the bytes of its file."""
    import pyarrow as pa
    import pyarrow.ipc

    sink = pa.BufferOutputStream()
    with pa.ipc.new_file(sink, table.schema) as writer:
        writer.write_table(table)
    return pa.Codec(PART_COMPRESSION, compression_level=PART_COMPRESSION_LEVEL).compress(sink.getvalue(), asbytes=True)


def write_part(path: Path, content: dict[str, Any]) -> str:
    """Write ``content`` to the part file ``path`` atomically (temporary file, then rename).

    Returns
    -------
    str
        The SHA-256 (hex) of the bytes written, for the job record [-].
    """
    data = part_bytes(content)
    write_atomically(path, data)
    return hashlib.sha256(data).hexdigest()


def read_part(path: Path, checksum: str) -> tuple[dict[str, Any] | None, str | None]:
    """The content of the part file at ``path`` and, when it cannot be used, why.

    Parameters
    ----------
    path : Path
        The part file [-].
    checksum : str
        The SHA-256 (hex) its job record holds [-].

    Returns
    -------
    (dict or None, str or None)
        ``(content, None)``, or ``(None, reason)`` when the file is missing, unreadable, its bytes do not
        match ``checksum`` (cut short by a kill, altered, another run's) or it is not an Arrow IPC file.
    """
    table, problem = read_part_table(path, checksum)
    return (None, problem) if problem is not None else (full_content(table.to_pylist()[0]), None)


def read_part_table(path: Path, checksum: str):
    """The one-row Arrow table of the part file at ``path`` and, when it cannot be used, why (:func:`read_part`)."""
    import pyarrow as pa
    import pyarrow.ipc

    try:
        data = Path(path).read_bytes()
    except FileNotFoundError:
        return None, f"its part file {path} is missing"
    except OSError as error:
        return None, f"cannot read its part file {path}: {error.strerror or error}"
    if hashlib.sha256(data).hexdigest() != checksum:
        return None, f"its part file {path} does not match the record's checksum"
    try:
        ipc = pa.CompressedInputStream(pa.BufferReader(data), PART_COMPRESSION).read()
        table = pa.ipc.open_file(ipc).read_all()
    except (pa.ArrowInvalid, OSError) as error:
        return None, f"its part file {path} is not a zstd-compressed Arrow IPC file ({error})"
    if table.num_rows != 1:
        return None, f"its part file {path} holds {table.num_rows} rows, expected 1"
    return table, None


def record_part(outdir: Path, record: dict[str, Any]) -> tuple[dict[str, Any] | None, str | None]:
    """The content of the part file a finished job record names, checked, and when it cannot be used, why.

    The part must match the record's checksum (:func:`read_part`) and hold only values the result
    tables can use (:func:`dlcrunner.io.job_records.record_content_problem`).
    """
    from dlcrunner.io.job_records import record_content_problem

    content, problem = read_part(Path(outdir) / PARTS_FOLDER / record[PART_KEY], record[CHECKSUM_KEY])
    if problem is None:
        problem = record_content_problem(content)
        if problem is not None:
            return None, f"a finished job record the tables cannot use: {problem}"
    return content, problem


def part_problem(outdir: Path, record: dict[str, Any]) -> str | None:
    """Why the part of a finished job record cannot be used (:func:`record_part`), or None."""
    return record_part(outdir, record)[1]


PREFETCH_PARTS = 16
"""Parts read ahead of the aggregation by :func:`job_contents`' reader threads (reading, the checksum and
the decompression release the GIL, so they overlap the aggregation's own work) [-]."""

READER_THREADS = 2
"""Threads that read parts ahead (:data:`PREFETCH_PARTS`) [-]."""


class JobContents:
    """:func:`job_contents` of ``records`` in ``outdir``: iterated (each time anew), the records with their parts'
    reductions."""

    def __init__(self, outdir: Path, records, tables: bool):
        self.outdir, self.records, self.tables = Path(outdir), records, tables

    def __iter__(self) -> Iterator[dict[str, Any]]:
        return _job_contents(self.outdir, self.records, self.tables)


def job_contents(outdir: Path, records, tables: bool = False) -> JobContents:
    """Each job record with, for a finished job, its part's reductions, read in the records' order.

    The aggregation's one pass over a campaign: at most :data:`PREFETCH_PARTS` parts are in memory at a
    time, read ahead by :data:`READER_THREADS` threads and handed on in the records' order. The part's
    bytes are checked against the record's checksum; its values are not checked again (the worker checked
    them before writing it, :func:`record_part` on resume, and the checksum tells they are those).
    With ``tables``, the reduction tables and extreme events (:data:`TABLE_COLUMNS`) stay the part's
    one Arrow row under :data:`TABLE_KEY` (the aggregation flattens them in Arrow), the rest are values,
    the compact series' channels left as the part's byte planes (:func:`dlcrunner.post.paired_kpi.decode_series`
    reads both).

    Raises
    ------
    InputError
        A finished job's part that no longer matches its record (changed since the run checked it).
    """
    return JobContents(outdir, records, tables)


def _job_contents(outdir: Path, records, tables: bool) -> Iterator[dict[str, Any]]:
    """The iteration of :func:`job_contents`."""
    from collections import deque
    from concurrent.futures import ThreadPoolExecutor

    from dlcrunner.errors import InputError

    def read(path: Path, checksum: str) -> tuple[dict[str, Any] | None, str | None]:
        """A part's values, made in a reader thread (the Python objects of its values: 0.15 ms a part, a
        sixth of the pass at 100 000 jobs when made in the aggregation's thread, which then waited on these)."""
        table, problem = read_part_table(path, checksum)
        if problem is not None:
            return None, problem
        if not tables:
            return full_content(table.to_pylist()[0]), None
        flat = [name for name in table.column_names if name in TABLE_COLUMNS]
        rest = [name for name in table.column_names if name not in TABLE_COLUMNS]
        return {**table.select(rest).to_pylist()[0], TABLE_KEY: table.select(flat)}, None

    def content(record, future):
        if future is None:
            return record
        values, problem = future.result()
        if problem is not None:
            path = Path(outdir) / PARTS_FOLDER / record[PART_KEY]
            raise InputError(str(path), "", f"{problem}: run dlc run again")
        return {**record, **values}

    with ThreadPoolExecutor(max_workers=READER_THREADS, thread_name_prefix="dlc-parts") as pool:
        pending: deque = deque()
        for record in records:
            future = None
            if record["status"] == "done" and PART_KEY in record:
                path = Path(outdir) / PARTS_FOLDER / record[PART_KEY]
                future = pool.submit(read, path, record[CHECKSUM_KEY])
            pending.append((record, future))
            if len(pending) > PREFETCH_PARTS:
                yield content(*pending.popleft())
        while pending:
            yield content(*pending.popleft())
