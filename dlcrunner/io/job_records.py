"""Job records: one JSON file per job, written atomically by the ``dlc`` process, read on resume.

Plain ``json`` only (no pandas, no pyarrow): a worker encodes its own record
(:func:`job_record_text`), so this is what a worker process imports of the campaign files.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from dlcrunner.io.atomic import replacing
from dlcrunner.results import job_record_path as job_record_path  # where the runner looks for it

__all__ = ["FINISHED_RECORD_REDUCTIONS", "job_record_path", "job_record_text", "read_job_record", "write_job_record"]


def job_record_text(record: dict[str, Any]) -> str:
    """A job record as the JSON text :func:`write_job_record` writes (keys sorted, NaN allowed)."""
    # json.dumps, not json.dump: dump streams through the pure-Python encoder, about 20x slower on a
    # record's thousands of floats
    return json.dumps(record, sort_keys=True, allow_nan=True)


def write_job_record(path: Path, record: dict[str, Any], text: str | None = None) -> None:
    """Write a job record atomically (temporary file in the same folder, then rename).

    ``text`` is the record's :func:`job_record_text` when the worker encoded it already (the
    encoding of a record's ~15 000 floats is the largest part of writing it, and the ``dlc`` process
    that writes every record is the campaign's one serial process).
    """
    text = job_record_text(record) if text is None else text
    with replacing(path) as temporary, temporary.open("w") as stream:
        stream.write(text)


FINISHED_RECORD_REDUCTIONS = ("stats", "ldd", "del")
"""Lists every record with status ``done`` holds (the reductions of the analysed run)."""

_JSON_TYPES = {list: "array", str: "string", int: "number", float: "number", bool: "true/false", type(None): "null"}


def read_job_record(path: Path) -> tuple[dict[str, Any] | None, str | None]:
    """The record at ``path`` and, when it cannot be used, why.

    Returns
    -------
    (dict or None, str or None)
        ``(record, None)`` for a job record; ``(None, None)`` when there is no file; ``(None, reason)``
        when the file is unreadable, not JSON, not a JSON object, without a status ``done`` or
        ``failed``, or ``done`` without its reductions. Such a record holds nothing the campaign can
        use, so the caller runs the job again (and says so) rather than stopping the campaign.
    """
    try:
        with path.open() as stream:
            record = json.load(stream)
    except FileNotFoundError:
        return None, None
    except OSError as error:
        return None, f"cannot read the job record: {error.strerror or error}"
    except ValueError as error:
        return None, f"not valid JSON ({error}): a job record cut short?"
    if not isinstance(record, dict):
        return None, f"not a job record: a JSON {_JSON_TYPES.get(type(record), 'value')} instead of an object"
    if record.get("status") not in ("done", "failed"):
        return None, f"not a job record: status {record.get('status')!r}, expected 'done' or 'failed'"
    if record["status"] == "done":
        missing = [key for key in FINISHED_RECORD_REDUCTIONS if not isinstance(record.get(key), list)]
        if missing:
            return None, "a finished job record without its reductions " + ", ".join(map(repr, missing))
    return record, None
