"""Campaign files: the aggregated Parquet tables (the JSON job records: :mod:`dlcrunner.io.job_records`)."""

from __future__ import annotations

import functools
import json
import os
import tempfile
from pathlib import Path
from typing import Any

import pandas as pd
import pyarrow as pa

from dlcrunner.channels import CHANNEL_UNITS
from dlcrunner.errors import InputError
from dlcrunner.io.atomic import TEMPORARY_SUFFIX, replacing
from dlcrunner.io.job_records import (  # noqa: F401  (the job records' own module; imported here too)
    FINISHED_RECORD_REDUCTIONS,
    job_record_path,
    read_job_record,
    write_job_record,
)
from dlcrunner.io.timeseries import (
    METADATA_KEY,
    parquet_options,
    read_parquet_table,
    table_metadata,
    write_table_atomic,
)
from dlcrunner.results import (
    CHANNEL_UNIT,
    COLUMN_DESCRIPTIONS,
    COLUMN_UNITS,
    TUNE_PARAMS_PREFIX,
    required_columns,
    result_path,
)

ENVELOPE_REQUIRED_COLUMNS = ("kind", "channel", "key", "value")


def check_writable_folders(folders) -> None:
    """Create each folder (and its parents) and write and remove a probe file in it.

    Run before a campaign's first job, so that a folder that cannot be written is named at once
    instead of after hours of simulation.

    Raises
    ------
    InputError
        Naming the folder: it exists as a file, or cannot be created or written (read-only, …).
    """
    for folder in map(Path, folders):
        try:
            folder.mkdir(parents=True, exist_ok=True)
        except FileExistsError:
            raise InputError(str(folder), "", "exists and is not a folder: give another -o/--outdir") from None
        except OSError as error:
            raise InputError(str(folder), "", f"cannot create the folder: {error.strerror or error}") from None
        if not folder.is_dir():  # a file on the way, e.g. OUTDIR/jobs is a file
            raise InputError(str(folder), "", "exists and is not a folder: give another -o/--outdir")
        try:
            handle, probe = tempfile.mkstemp(prefix=PROBE_PREFIX, dir=folder)
            os.close(handle)
            os.unlink(probe)
        except OSError as error:
            raise InputError(str(folder), "", f"cannot write into the folder: {error.strerror or error}") from None


PROBE_PREFIX = ".dlcrunner-write-check."
"""Start of the probe file :func:`check_writable_folders` writes and removes."""


def stale_temporaries(folder: Path) -> list[Path]:
    """Temporary files a killed ``dlc run`` can leave in ``folder``: the atomic writers' ``.<name>.*.tmp``
    (:func:`dlcrunner.io.atomic.replacing`) and the writability probe."""
    folder = Path(folder)
    if not folder.is_dir():
        return []
    return sorted(
        path
        for path in folder.iterdir()
        if path.name.startswith(".")
        and (path.name.endswith(TEMPORARY_SUFFIX) or path.name.startswith(PROBE_PREFIX))
        and path.is_file()
    )


def remove_stale_temporaries(folders, min_age: float | None = None) -> list[Path]:
    """Remove what :func:`stale_temporaries` finds in each folder (one ``dlc run`` per OUTDIR at a time).

    Parameters
    ----------
    folders : iterable of Path
        Folders to sweep [-].
    min_age : float, optional
        Remove only files not modified for this long: in a folder other campaigns may be writing
        at the same time (a shared ``--wind-cache``) [s].

    Returns
    -------
    list of Path
        The files removed [-].
    """
    import time

    removed = []
    for folder in folders:
        for path in stale_temporaries(folder):
            try:
                if min_age is not None and time.time() - path.stat().st_mtime < min_age:
                    continue
                path.unlink()
            except FileNotFoundError:
                continue
            except OSError:  # another user's, in a shared folder
                continue
            removed.append(path)
    return removed


@functools.cache
def _template_key_units() -> dict[str, str]:
    """Unit of every dotted template key (the columns of the load-case tables that set one)."""
    from dlcrunner.config.fields import describe
    from dlcrunner.config.turbine import Turbine

    return {key: unit for key, _, unit, _ in describe(Turbine)}


def field_metadata(column: str) -> dict[bytes, bytes]:
    """Arrow field metadata of a result column: its ``unit`` (:data:`dlcrunner.results.COLUMN_UNITS`, a
    template key's unit), with ``unit_key = channel`` for a figure in its row's channel unit and a
    ``description`` where :data:`dlcrunner.results.COLUMN_DESCRIPTIONS` has one; ``{}`` for a column of
    unknown unit."""
    unit = COLUMN_UNITS.get(column) or CHANNEL_UNITS.get(column) or _template_key_units().get(column)
    if unit is None and column.startswith(TUNE_PARAMS_PREFIX):  # dlc tune's searched template keys
        unit = _template_key_units().get(column.removeprefix(TUNE_PARAMS_PREFIX))
    if unit is None:
        return {}
    metadata = {b"unit": unit.encode()}
    if unit == CHANNEL_UNIT:
        metadata[b"unit_key"] = b"channel"
    if column in COLUMN_DESCRIPTIONS:
        metadata[b"description"] = COLUMN_DESCRIPTIONS[column].encode()
    return metadata


def with_field_units(table: pa.Table) -> pa.Table:
    """``table`` with the unit of each known column in its field's metadata."""
    fields = [field.with_metadata({**(field.metadata or {}), **field_metadata(field.name)}) for field in table.schema]
    return table.cast(pa.schema(fields, metadata=table.schema.metadata))


def frame_table(frame: pd.DataFrame, metadata: dict[str, Any] | None = None) -> pa.Table:
    """``frame`` as an Arrow table with the unit of every column in its field's metadata and dlcrunner
    metadata (units, …) in the schema: what :func:`write_frame` writes."""
    table = with_field_units(pa.Table.from_pandas(frame, preserve_index=False))
    return table.replace_schema_metadata(with_dlcrunner_metadata(table.schema.metadata, metadata))


def with_dlcrunner_metadata(schema_metadata, metadata: dict[str, Any] | None) -> dict:
    """A schema's metadata (``pandas``', …) with the dlcrunner ``metadata`` as JSON under :data:`METADATA_KEY`."""
    return {**(schema_metadata or {}), METADATA_KEY: json.dumps(metadata or {}, sort_keys=True).encode()}


def write_frame(frame: pd.DataFrame, path: Path, metadata: dict[str, Any] | None = None) -> Path:
    """Write ``frame`` as Parquet atomically (:func:`frame_table`)."""
    return write_table_atomic(frame_table(frame, metadata), Path(path))


def read_frame(path: Path) -> tuple[pd.DataFrame, dict[str, Any]]:
    """Read a Parquet table and its dlcrunner metadata (``InputError`` when unreadable)."""
    table = read_parquet_table(path)
    return table.to_pandas(), table_metadata(table, path)


CAMPAIGN_ID_KEY = "campaign_id"
"""Key of the campaign id in every result file's dlcrunner metadata: the files of one result set share it."""

STAGING_FOLDER = ".staging"
"""Folder of ``OUTDIR`` where a new result set is written before it replaces the old one."""

COMMIT_FILE = "COMMIT"
"""File of the staging folder written once every staged table is complete: the set may be moved in."""


def write_result_set(outdir: Path, frames, metadata) -> list[Path]:
    """Write a campaign's result tables so that a kill at any moment leaves the old set or the new one.

    Each table is first written to ``OUTDIR/.staging/<kind>.parquet``; then ``.staging/COMMIT`` (the
    campaign id and the file names) is written atomically; only then are the staged files renamed
    into ``OUTDIR`` (:func:`commit_staged`) and the staging folder removed. A kill before ``COMMIT``
    leaves the old set untouched (the next ``dlc run`` discards the partial staging folder); a kill
    after it leaves a set that :func:`recover_result_set` completes, and that the readers refuse
    until then, as they refuse files of two campaign ids.

    Parameters
    ----------
    outdir : Path
        Campaign folder [-].
    frames : dict of pandas.DataFrame, or iterable of (str, pandas.DataFrame)
        Tables by kind, written in this order; as pairs, a kind given again is more rows of the same
        table (the row groups of a table streamed in batches of jobs; the first batch's schema: a later
        batch may be a ``pyarrow.Table`` of the same columns, cast to it) [-].
    metadata : dict or callable
        The dlcrunner metadata of every file; must hold :data:`CAMPAIGN_ID_KEY`. A callable is called once,
        after the last of ``frames``: the campaign id of a set whose tables are written while its jobs
        still run is known only then (:func:`dlcrunner.campaign.streamed_run.run_and_aggregate`) [-].

    Notes
    -----
    The metadata goes into each file's footer when it is closed (:func:`close_with_metadata`), so the
    row groups can be written before it is known; the files are the bytes ``pyarrow.parquet.ParquetWriter``
    writes with the metadata given at the start.
    """
    import pyarrow.parquet as pq

    outdir = Path(outdir)
    staging = outdir / STAGING_FOLDER
    _remove_staging(staging)
    staging.mkdir(parents=True)
    writers: dict[str, tuple[Any, pq.ParquetWriter, dict]] = {}
    with _BackgroundWrites() as background:  # the compression and writing overlap the next table's making
        try:  # no atomic writes needed inside the staging folder: nothing of it is used before COMMIT
            for kind, frame in frames.items() if isinstance(frames, dict) else frames:
                if isinstance(frame, pa.Table) and kind in writers:
                    table = frame  # a later batch of a streamed table: the first one's schema, below
                else:  # its schema's metadata (pandas', ours) goes into the footer at the end, ours complete
                    table = frame_table(frame if not isinstance(frame, pa.Table) else frame.to_pandas())
                if kind not in writers:
                    # a Python file, not the path: Arrow cannot encode a file name that is not UTF-8 (surrogates)
                    stream = open(staging / result_path(outdir, kind).name, "wb")  # noqa: SIM115 (closed below)
                    schema = table.schema.remove_metadata()  # the footer's metadata only when closed
                    writer = pq.ParquetWriter(stream, schema, store_schema=False, **parquet_options(schema))
                    writers[kind] = (stream, writer, dict(table.schema.metadata or {}))
                writer = writers[kind][1]
                background.submit(writer.write_table, table.cast(writer.schema))
            background.wait()
            metadata = metadata() if callable(metadata) else metadata
            for _, writer, own in writers.values():
                close_with_metadata(writer, with_dlcrunner_metadata(own, metadata))
        finally:
            try:
                background.wait()  # after an error: the writes handed over end before their files close
            finally:
                for stream, writer, _ in writers.values():
                    writer.close()
                    stream.close()
    names = [result_path(outdir, kind).name for kind in writers]
    with replacing(staging / COMMIT_FILE) as temporary:
        temporary.write_text(json.dumps({CAMPAIGN_ID_KEY: metadata[CAMPAIGN_ID_KEY], "files": names}))
    return commit_staged(outdir)


def close_with_metadata(writer, metadata: dict) -> None:
    """Put a table's schema metadata into the footer of a Parquet ``writer`` opened with ``store_schema=False``
    and its schema without metadata, as the writer opened with that metadata puts it: the serialised Arrow
    schema (``ARROW:schema``, base64 of the IPC schema message, the fields' units in it) and each key, one
    at a time in sorted order (the order Arrow's writer gives them). The file is then the same bytes as one
    written with the metadata known from the start; ``writer`` must still be closed."""
    import base64

    schema = writer.schema.with_metadata(metadata)
    entries = {ARROW_SCHEMA_KEY: base64.b64encode(schema.serialize().to_pybytes()), **metadata}
    for key in sorted(entries, key=lambda key: key.encode() if isinstance(key, str) else key):
        writer.add_key_value_metadata({key: entries[key]})


ARROW_SCHEMA_KEY = b"ARROW:schema"
"""Key of a Parquet footer holding the serialised Arrow schema, which pyarrow reads the schema from [-]."""


WRITES_AHEAD = 1
"""Tables :func:`write_result_set` hands to its writer thread before it waits for it [-]."""


class _BackgroundWrites:
    """One thread that runs the submitted writes in order; the first error is raised by :meth:`wait`."""

    def __init__(self):
        from concurrent.futures import ThreadPoolExecutor

        self._pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="dlc-parquet")
        self._pending: list = []

    def submit(self, function, *arguments) -> None:
        self._pending.append(self._pool.submit(function, *arguments))
        while len(self._pending) > WRITES_AHEAD:  # a bounded queue: the tables waiting stay few
            self._pending.pop(0).result()

    def wait(self) -> None:
        pending, self._pending = self._pending, []
        for future in pending:
            future.result()

    def __enter__(self):
        return self

    def __exit__(self, *exc_info) -> None:
        self._pool.shutdown(wait=True)


def commit_staged(outdir: Path) -> list[Path]:
    """Move a committed staging folder's files into ``outdir`` (again, after a kill) and remove it."""
    outdir = Path(outdir)
    staging = outdir / STAGING_FOLDER
    commit = json.loads((staging / COMMIT_FILE).read_text())
    moved = []
    for name in commit["files"]:
        if (staging / name).is_file():  # already moved when a kill came mid-way
            os.replace(staging / name, outdir / name)
        moved.append(outdir / name)
    _remove_staging(staging)
    return moved


def recover_result_set(outdir: Path) -> str | None:
    """Finish or discard what a killed aggregation left in ``outdir``.

    Returns
    -------
    str or None
        ``"completed"`` when a committed set was moved in, ``"discarded"`` when an uncommitted
        staging folder was removed, None when there was nothing to do [-].
    """
    staging = Path(outdir) / STAGING_FOLDER
    if (staging / COMMIT_FILE).is_file():
        commit_staged(outdir)
        return "completed"
    if staging.is_dir():
        _remove_staging(staging)
        return "discarded"
    return None


def _remove_staging(staging: Path) -> None:
    if staging.is_dir():
        (staging / COMMIT_FILE).unlink(missing_ok=True)  # first: a half-removed folder is never "committed"
        for path in staging.iterdir():
            path.unlink()
        staging.rmdir()


def read_result_tables(outdir: Path, kinds) -> dict[str, tuple[pd.DataFrame, dict[str, Any]]]:
    """Read ``outdir/<kind>.parquet`` for each kind of a finished ``dlc run``, all of one result set.

    Raises
    ------
    InputError
        A table is missing (naming the file), unreadable, or without a column readers need
        (:func:`dlcrunner.results.required_columns`); a file has no campaign id; two files have
        different ones (a mixed set); or a new set was being moved in when ``dlc run`` was killed
        (its next run completes it).
    """
    outdir = Path(outdir)
    if (outdir / STAGING_FOLDER / COMMIT_FILE).is_file():
        raise InputError(
            str(outdir), "", "a `dlc run` was killed while writing its results: run it again to complete them"
        )
    tables = {}
    first = None
    for kind in kinds:
        path = result_path(outdir, kind)
        if not path.is_file():
            raise InputError(str(outdir), path.name, "not found: is this the folder of a finished `dlc run`?")
        frame, metadata = read_frame(path)
        missing = [column for column in required_columns(kind) if column not in frame.columns]
        if missing:
            raise InputError(
                str(path), ", ".join(missing), f"missing column{'s' if len(missing) > 1 else ''}: not a `dlc run` table"
            )
        tables[kind] = (frame, metadata)
        campaign = metadata.get(CAMPAIGN_ID_KEY) if isinstance(metadata, dict) else None
        if not campaign:
            raise InputError(
                str(path), CAMPAIGN_ID_KEY, "missing: not written by `dlc run` of this version; run it again"
            )
        if first is None:
            first = (path, campaign)
        elif campaign != first[1]:
            raise InputError(
                str(path),
                CAMPAIGN_ID_KEY,
                f"{campaign!r}, but {first[0].name} is of campaign {first[1]!r}: files of two campaigns "
                "(an interrupted `dlc run`?); run the campaign again",
            )
    return tables


def read_envelope(path: Path) -> pd.DataFrame:
    """Read a load envelope written by ``dlc envelope``.

    Raises
    ------
    InputError
        The file lacks the envelope columns ``kind, channel, key, value`` or is unreadable.
    """
    envelope, _ = read_frame(Path(path))
    missing = set(ENVELOPE_REQUIRED_COLUMNS) - set(envelope.columns)
    if missing:
        raise InputError(str(path), ", ".join(sorted(missing)), "missing columns: not an envelope from `dlc envelope`")
    return envelope
