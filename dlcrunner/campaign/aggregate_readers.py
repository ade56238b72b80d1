"""The aggregation's batches, and reader processes that make them while the ``dlc`` process writes.

The pass over a campaign's parts (:func:`dlcrunner.campaign.aggregate.campaign_tables`) takes the jobs a
batch at a time: the batch's parts are read (the checksum, the zstd frame, the IPC file), concatenated and
flattened into its long tables (:func:`batch_items`), which the ``dlc`` process then writes to the result
set's Parquet files and sets aside in its spool. At 100 000 jobs the reading and flattening were about
half of the aggregation's CPU, in the one process that also writes. With :class:`ReaderPool`, other
processes read and flatten the coming batches (batch ``b`` by reader ``b mod n``)
while the ``dlc`` process writes the current one; each batch comes back in job order as Arrow IPC files
in the spool's folder (no compression, memory-mapped by the ``dlc`` process: no copy, no decoding), the
compact series as the pickles :class:`dlcrunner.io.spool.SeriesSpool` stores. The items are those the
same function makes in the ``dlc`` process, in the same order, so the result files are the same bytes
(``tests/campaign/test_aggregate_readers.py``).

A reader ends with the ``dlc`` process: its parent's death sends it ``SIGKILL`` (Linux ``PR_SET_PDEATHSIG``),
and it ends when its pipe closes; the ``dlc`` process ends its readers when the aggregation ends or fails.
"""

from __future__ import annotations

import os
import pickle
from collections.abc import Iterator, Sequence
from pathlib import Path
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

LARGE_KINDS = ("ldd", "event_ldd", "markov")
"""The streamed kinds with most rows (50 levels a channel, the Markov cells), flattened one at a time per batch [-]."""

SPOOLED_SERIES = ("kpi_series", "load_series")
"""The compact series of a record set aside for the paired tables, in the order of the spools [-]."""

READERS = 0
"""Reader processes of a large campaign's aggregation (:class:`ReaderPool`); 0: none, the pass in the ``dlc``
process. None by default: on this 2-core machine shared with other work, 100 000 synthetic parts took
286 s wall, 219 s CPU of both processes (69 s of it the kernel's, moving about 150 MB a batch through the
page cache) and 1 051 MB of their summed memory with one reader, against 253 s, 167 s and 970 MB without
(docs/campaigns-at-scale.md); ``readers=`` of :func:`dlcrunner.campaign.aggregate.campaign_tables` asks
for them [-]."""

READER_JOBS = 2000
"""Jobs from which the aggregation reads and flattens in reader processes (a process starts in about a second) [-]."""

BATCHES_AHEAD = 2
"""Batches each reader may have made or be making beyond the one the ``dlc`` process takes [-]."""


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


def read_batch(outdir: Path, records: Sequence[dict[str, Any]], lookup, folder: Path, index: int) -> dict[str, Any]:
    """A batch made by a reader: its parts read, its items' tables written to IPC files in ``folder``.

    Returns
    -------
    dict
        ``scalars`` (:func:`record_scalars` of each record), ``series`` (per job with any, its id and the
        pickles of :data:`SPOOLED_SERIES`, None where it has none) and ``items`` (those of :func:`batch_items`,
        each table as the name of its file) [-].
    """
    from dlcrunner.campaign.part_columns import part_table
    from dlcrunner.io.job_parts import job_contents

    scalars, series, done_ids, done_tables = [], [], [], []
    for record in job_contents(outdir, records, tables=True):
        scalars.append(record_scalars(record))
        if record["status"] == "done":
            done_ids.append(record["job_id"])
            done_tables.append(part_table(record))
        kept = [_pickled(record.get(key)) for key in SPOOLED_SERIES]
        if any(value is not None for value in kept):
            series.append((record["job_id"], *kept))
    items = []
    for number, item in enumerate(batch_items(done_ids, done_tables, lookup)):
        if item[0] in ("spool", "stream"):
            name = f"{index}-{number}.arrow"
            _write_table(folder / name, item[2])
            item = (*item[:2], name, *item[3:])
        items.append(item)
    return {"scalars": scalars, "series": series, "items": items}


def _pickled(value) -> bytes | None:
    """``value`` as :meth:`dlcrunner.io.spool.SeriesSpool.put` stores it, or None for no series."""
    return pickle.dumps(value, protocol=pickle.HIGHEST_PROTOCOL) if value else None


def _write_table(path: Path, table) -> None:
    import pyarrow as pa
    import pyarrow.ipc

    with open(path, "wb") as stream:  # a Python file: Arrow refuses a path that is not UTF-8
        with pa.ipc.new_file(stream, table.schema) as writer:
            writer.write_table(table)


def read_table(path: Path):
    """The table of an IPC file :func:`read_batch` wrote, memory-mapped (no copy), the file then removed."""
    import mmap

    import pyarrow as pa
    import pyarrow.ipc

    with open(path, "rb") as stream:
        mapped = mmap.mmap(stream.fileno(), 0, access=mmap.ACCESS_READ)
    os.unlink(path)  # the mapping stays until the table is freed
    return pa.ipc.open_file(pa.BufferReader(pa.py_buffer(mapped))).read_all()


def opened_items(message: dict[str, Any], folder: Path) -> Iterator[tuple]:
    """The items of a batch a reader made (:func:`read_batch`), their tables read (:func:`read_table`)."""
    for item in message["items"]:
        if item[0] in ("spool", "stream"):
            item = (*item[:2], read_table(folder / item[2]), *item[3:])
        yield item


def reader_main(connection, outdir: Path, folder: Path, parent: int) -> None:
    """A reader process: make each batch asked for (:func:`read_batch`) and send it back, until told to stop.

    Ends when its parent does (``PR_SET_PDEATHSIG``, and its pipe closed) and on ``None``.
    """
    import queue
    import threading

    _die_with_parent(parent)
    tasks: queue.Queue = queue.Queue()

    def receive():  # always reading, so the dlc process never waits on a send while this one sends a batch
        while True:
            try:
                task = connection.recv()
            except (EOFError, OSError):
                task = None
            tasks.put(task)
            if task is None:
                return

    threading.Thread(target=receive, daemon=True, name="dlc-reader-tasks").start()
    while True:
        task = tasks.get()
        if task is None:
            return
        index, records, lookup = task
        try:
            reply = ("batch", read_batch(outdir, records, lookup, folder, index))
        except Exception as error:  # handed to the dlc process, which raises it
            reply = ("error", _error_parts(error))
        release_free_memory()  # a batch's flattening, freed: not kept by the allocators beside the next one's
        try:
            connection.send(reply)
        except (BrokenPipeError, OSError):
            return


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


def _error_parts(error: Exception) -> tuple:
    from dlcrunner.errors import InputError

    if isinstance(error, InputError):
        return ("input", error.source, error.key, error.message)
    import traceback

    return ("other", "".join(traceback.format_exception(error)))


def raise_reader_error(parts: tuple) -> None:
    """Raise in the ``dlc`` process what a reader's batch raised (:func:`reader_main`)."""
    from dlcrunner.errors import InputError

    if parts[0] == "input":
        raise InputError(*parts[1:])
    raise RuntimeError(f"an aggregation reader process failed:\n{parts[1]}")


def _die_with_parent(parent: int) -> None:
    import ctypes
    import signal

    try:
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):  # not Linux: the closed pipe ends it
        pass
    if os.getppid() != parent:  # the parent died before the line above
        os._exit(1)


class ReaderPool:
    """Reader processes (:func:`reader_main`) making the batches of a pass, taken back in order.

    Parameters
    ----------
    outdir : Path
        The campaign folder (the parts) [-].
    folder : Path
        Where the readers write the batches' IPC files (the spool's folder) [-].
    readers : int
        Processes [-].
    """

    def __init__(self, outdir: Path, folder: Path, readers: int):
        import multiprocessing

        context = multiprocessing.get_context("spawn")  # no fork of a process with threads
        self.folder = Path(folder)
        self.folder.mkdir(parents=True, exist_ok=True)
        self._processes, self._connections = [], []
        for _ in range(readers):
            mine, theirs = context.Pipe()
            process = context.Process(
                target=reader_main, args=(theirs, Path(outdir), self.folder, os.getpid()), daemon=True
            )
            process.start()
            theirs.close()
            self._processes.append(process)
            self._connections.append(mine)
        self.submitted = 0  # batches asked for [-]
        self._taken = 0

    def submit(self, records: Sequence[dict[str, Any]], lookup) -> None:
        """Ask for the next batch (its records and jobs), of reader ``batch mod readers``."""
        index = self.submitted
        self._connections[index % len(self._connections)].send((index, list(records), lookup))
        self.submitted += 1

    def in_flight(self) -> int:
        """Batches asked for and not taken [-]."""
        return self.submitted - self._taken

    def take(self) -> dict[str, Any]:
        """The next batch in order (:func:`read_batch`'s message); raises what its reader raised."""
        index = self._taken
        connection = self._connections[index % len(self._connections)]
        try:
            kind, body = connection.recv()
        except (EOFError, OSError):
            code = self._processes[index % len(self._processes)].exitcode
            raise RuntimeError(f"an aggregation reader process ended (exit code {code})") from None
        self._taken += 1
        if kind == "error":
            raise_reader_error(body)
        return body

    def close(self) -> None:
        """End the readers (told to stop, then killed if still running)."""
        for connection in self._connections:
            try:
                connection.send(None)
            except (BrokenPipeError, OSError):
                pass
        for process in self._processes:
            process.join(timeout=5)
            if process.is_alive():
                process.kill()
                process.join()
        for connection in self._connections:
            connection.close()

    def kill(self) -> None:
        """End the readers at once (the aggregation failed or was stopped)."""
        for process in self._processes:
            if process.is_alive():
                process.kill()
        for process in self._processes:
            process.join()
        for connection in self._connections:
            connection.close()
