"""The aggregation's scratch files: per-job tables and series set aside on disk until the final reductions.

The aggregation (:func:`dlcrunner.campaign.aggregate.campaign_tables`) makes one pass over the part
files in job order and writes every per-job table to the result set batch by batch. The reductions over
all jobs (characteristic extremes, lifetime tables, comparison, paired tables) need a channel's rows of
every job, or a pair's two series, only at the end. Rather than keeping them in memory (6.5 GB at
100 000 jobs), the pass appends them here, to files in a temporary folder, and the reductions read back
one channel (:class:`TableSpool`) or one job's series (:class:`SeriesSpool`) at a time. The folder is
removed when the spool is closed (the aggregation's end, or its generator closed by an error or a
signal); one a ``kill -9`` left behind is removed by the next aggregation on the machine
(:func:`sweep_stale`: the spool's name holds its process id).
"""

from __future__ import annotations

import os
import pickle
import shutil
import tempfile
from collections.abc import Hashable, Iterator, Mapping
from pathlib import Path
from typing import Any

from dlcrunner.io.wind_cache import process_alive

SPOOL_PREFIX = ".dlc-aggregate-"
"""Prefix of the spool's folder and files (hidden in the campaign's output folder) [-]."""

SPOOL_COMPRESSION = "lz4"
"""Compression of the spooled Arrow buffers: fast enough to cost little against the pass, and the
tables of a batch are large buffers (tens of thousands of rows) [-]."""


def spool_prefix() -> str:
    """The name prefix of this process's spool files: :data:`SPOOL_PREFIX` and the process id [-]."""
    return f"{SPOOL_PREFIX}{os.getpid()}-"


def sweep_stale(folder: Path | None = None) -> list[Path]:
    """Remove the spool files of processes that no longer run (a ``kill -9`` during an aggregation).

    Parameters
    ----------
    folder : Path, optional
        Where the spools are made; None: the system's temporary folder [-].

    Returns
    -------
    list of Path
        What was removed [-].
    """
    removed = []
    for path in Path(folder or tempfile.gettempdir()).glob(f"{SPOOL_PREFIX}*"):
        pid = path.name[len(SPOOL_PREFIX) :].partition("-")[0]
        if not pid.isdigit() or process_alive(int(pid)):
            continue
        if path.is_dir():
            shutil.rmtree(path, ignore_errors=True)
        else:
            path.unlink(missing_ok=True)
        removed.append(path)
    return removed


class TableSpool:
    """Arrow tables appended under a key and read back, concatenated in the order appended, per key.

    Each key's tables go to Arrow IPC stream files (one per run of equal schemas: a table of another
    schema starts a new file, and :meth:`read` unifies them as ``pyarrow.concat_tables`` with permissive
    promotion does).

    Parameters
    ----------
    folder : Path, optional
        Where the temporary folder is made; None: the system's temporary folder [-].
    """

    def __init__(self, folder: Path | None = None):
        self.path = Path(tempfile.mkdtemp(prefix=spool_prefix(), dir=folder))
        self._files: dict[Hashable, list[Path]] = {}
        self._open: dict[Hashable, tuple[Any, Any, Any]] = {}  # key -> (stream, writer, schema) of its last file

    def append(self, key: Hashable, table) -> None:
        """Append the Arrow ``table`` to the tables of ``key``."""
        import pyarrow as pa
        import pyarrow.ipc

        current = self._open.get(key)
        if current is not None and not current[2].equals(table.schema):
            self._finish(key)
            current = None
        if current is None:
            files = self._files.setdefault(key, [])
            path = self.path / f"{len(self._files)}-{len(files)}.arrows"
            stream = open(path, "wb")  # noqa: SIM115 (closed by _finish); pyarrow's OSFile takes UTF-8 paths only
            options = pa.ipc.IpcWriteOptions(compression=SPOOL_COMPRESSION)
            current = (stream, pa.ipc.new_stream(stream, table.schema, options=options), table.schema)
            files.append(path)
            self._open[key] = current
        current[1].write_table(table)

    def keys(self) -> list[Hashable]:
        """The keys appended to, in the order of their first table."""
        return list(self._files)

    def read(self, key: Hashable):
        """The tables of ``key`` as one Arrow table, or None when none was appended."""
        import pyarrow as pa
        import pyarrow.ipc

        if key not in self._files:
            return None
        self._finish(key)
        tables = []
        for path in self._files[key]:
            with open(path, "rb") as stream:  # a folder whose name is not UTF-8 (pyarrow's OSFile refuses it)
                tables.append(pa.ipc.open_stream(stream).read_all())
        return tables[0] if len(tables) == 1 else pa.concat_tables(tables, promote_options="permissive")

    def _finish(self, key: Hashable) -> None:
        current = self._open.pop(key, None)
        if current is not None:
            current[1].close()
            current[0].close()

    def close(self) -> None:
        """Close every file and remove the folder."""
        for key in list(self._open):
            self._finish(key)
        shutil.rmtree(self.path, ignore_errors=True)


class SeriesSpool(Mapping):
    """A mapping of job id to a job's compact series (JSON-like values), kept in one file, not in memory.

    :meth:`put` appends the value's pickle to the file and remembers its place; reading a key reads
    that value back (``os.pread`` at its place, after a flush of what is buffered). Only this process
    writes and reads the file (a temporary one of its own). The end is counted here, not asked of the
    file: a ``seek`` to the end and a ``tell`` per put flushed the buffer each time (60 µs a put, 6 s at
    100 000 jobs for the two series spools).

    Parameters
    ----------
    folder : Path, optional
        Where the temporary file is made; None: the system's temporary folder [-].
    """

    def __init__(self, folder: Path | None = None):
        handle, name = tempfile.mkstemp(prefix=spool_prefix(), suffix=".series", dir=folder)
        self.path = Path(name)
        self._file = open(handle, "wb")  # noqa: SIM115 (closed by close()); only appended to
        self._places: dict[str, tuple[int, int]] = {}
        self._end = 0  # bytes written (buffered or not)
        self._flushed = True

    def put(self, key: str, value: Any) -> None:
        """Set ``key`` to ``value`` (a later put of the same key replaces it)."""
        self.put_pickled(key, pickle.dumps(value, protocol=pickle.HIGHEST_PROTOCOL))

    def put_pickled(self, key: str, data: bytes) -> None:
        """Set ``key`` to the value whose pickle is ``data`` (made by another process: a reader of the pass)."""
        self._places[key] = (self._end, len(data))
        self._file.write(data)
        self._end += len(data)
        self._flushed = False

    def __getitem__(self, key: str) -> Any:
        offset, length = self._places[key]
        if not self._flushed:
            self._file.flush()
            self._flushed = True
        return pickle.loads(os.pread(self._file.fileno(), length, offset))  # noqa: S301 (this process's own file)

    def __contains__(self, key: object) -> bool:
        return key in self._places

    def __iter__(self) -> Iterator[str]:
        return iter(self._places)

    def __len__(self) -> int:
        return len(self._places)

    def __bool__(self) -> bool:
        return bool(self._places)

    def close(self) -> None:
        """Close and remove the file."""
        self._file.close()
        self.path.unlink(missing_ok=True)
