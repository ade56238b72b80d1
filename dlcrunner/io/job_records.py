"""Job records: one JSON file per job, written atomically by the ``dlc`` process, read on resume.

Plain ``json`` only (no pandas, no pyarrow): a worker encodes its own record
(:func:`job_record_text`), so this is what a worker process imports of the campaign files.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

from dlcrunner.io.atomic import replacing
from dlcrunner.results import EVENT_PREFIX, LOAD_SPECTRUM_KINDS
from dlcrunner.results import job_record_path as job_record_path  # where the runner looks for it

__all__ = [
    "FINISHED_RECORD_REDUCTIONS",
    "job_record_path",
    "job_record_text",
    "read_job_record",
    "record_content_problem",
    "write_job_record",
]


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
        problem = record_content_problem(record)
        if problem is not None:
            return None, f"a finished job record the tables cannot use: {problem}"
    return record, None


ROW_KINDS = (
    *FINISHED_RECORD_REDUCTIONS,
    *(EVENT_PREFIX + kind for kind in FINISHED_RECORD_REDUCTIONS),
    *LOAD_SPECTRUM_KINDS,
    "extreme_events",
)
"""Keys of a finished record holding a list of rows (one object per channel, or per channel and slope)."""

TEXT_FIELDS = frozenset({"channel", "unit", "speed_channel", "extreme"})
"""Fields of a row holding text; every other field of a row holds a finite number or a list of them."""


def record_content_problem(record: dict[str, Any]) -> str | None:
    """Where a finished job record holds a value the result tables cannot use, or None.

    Every row of :data:`ROW_KINDS` must be an object whose :data:`TEXT_FIELDS` are strings and
    whose other fields are finite numbers or lists of finite numbers; ``kpi`` an object of finite
    numbers (or null: no event); ``event_window`` two finite numbers [s]. NaN or infinity in a
    statistic, a load level or a KPI would pass into ``event_stats``, the envelope and ``dlc check``
    as a maximum nobody can compare against; a string in their place would stop the aggregation
    with a traceback.

    Returns
    -------
    str or None
        ``kind[row] (channel 'name') field: the value, what is allowed`` for the first bad value [-].
    """
    for kind in ROW_KINDS:
        rows = record.get(kind, [])
        if not isinstance(rows, list):
            return f"{kind}: {_json_type(rows)}, expected an array of rows"
        for index, row in enumerate(rows):
            if not isinstance(row, dict):
                return f"{kind}[{index}]: {_json_type(row)}, expected an object"
            for field, value in row.items():
                problem = _text_problem(value) if field in TEXT_FIELDS else _number_problem(value)
                if problem is not None:
                    channel = f" (channel {row['channel']!r})" if isinstance(row.get("channel"), str) else ""
                    return f"{kind}[{index}]{channel} {field}: {problem}"
    kpi = record.get("kpi") or {}  # null: a job without an event
    if not isinstance(kpi, dict):
        return f"kpi: {_json_type(kpi)}, expected an object"
    for name, value in kpi.items():
        problem = _number_problem(value, lists=False)
        if problem is not None:
            return f"kpi {name}: {problem}"
    window = record.get("event_window", [0.0, 0.0])  # absent: a job without an event
    if not isinstance(window, list) or len(window) != 2 or _number_problem(window) is not None:
        return f"event_window: {window!r}, expected two finite numbers [s]"
    return None


def _json_type(value: Any) -> str:
    return "an object" if isinstance(value, dict) else f"a JSON {_JSON_TYPES.get(type(value), 'value')}"


def _text_problem(value: Any) -> str | None:
    return None if isinstance(value, str) else f"{value!r} is {_json_type(value)}, expected a string"


def _number_problem(value: Any, lists: bool = True) -> str | None:
    """Why ``value`` is not a finite number (or, with ``lists``, a list of finite numbers), or None."""
    if lists and isinstance(value, list):
        try:  # at C speed for the usual list of floats; item by item to name a bad one
            if set(map(type, value)) <= {float, int} and math.isfinite(math.fsum(value)):
                return None
        except OverflowError:  # finite values whose sum overflows
            pass
        for item in value:
            problem = _number_problem(item, lists=True)
            if problem is not None:
                return problem
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return f"{value!r} is {_json_type(value)}, expected a number"
    if not math.isfinite(value):
        return f"{value!r}, expected a finite number"
    return None
