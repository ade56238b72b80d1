"""Job records: one small JSON file per job (status, fingerprint, its part file's name and checksum),
written atomically by the job's worker after its part (by the ``dlc`` process when the worker could not, or
for a lost job), read on resume; the job's reductions are in its part file
(:mod:`dlcrunner.io.job_parts`), checked here (:func:`record_content_problem`).

Plain ``json`` only (no pandas, no pyarrow).
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

from dlcrunner.io.atomic import write_atomically
from dlcrunner.results import EVENT_PREFIX, LOAD_SPECTRUM_KINDS
from dlcrunner.results import job_record_path as job_record_path  # where the runner looks for it

__all__ = [
    "FINISHED_RECORD_REDUCTIONS",
    "OLDER_VERSION",
    "job_record_path",
    "read_job_record",
    "record_content_problem",
    "write_job_record",
]


def write_job_record(path: Path, record: dict[str, Any]) -> None:
    """Write a job record atomically (temporary file in the same folder, then rename), as JSON with sorted keys."""
    write_atomically(path, json.dumps(record, sort_keys=True, allow_nan=True).encode("utf-8"))


FINISHED_RECORD_REDUCTIONS = ("stats", "ldd", "del")
"""Lists every finished job's reductions hold (the reductions of the analysed run, in its part file)."""

FINISHED_RECORD_KEYS = ("part", "part_sha256")
"""Text every record with status ``done`` holds: its part file's name and SHA-256
(:data:`dlcrunner.io.job_parts.PART_KEY`, :data:`dlcrunner.io.job_parts.CHECKSUM_KEY`)."""

PART_FILES_VERSION = 6
"""The first result format (a record's ``version``) whose finished records name a part file [-]."""

RANGED_LEVELS_VERSION = 7
"""The first result format whose parts hold a row's levels as their range
(:func:`dlcrunner.io.job_parts.compact_content`); a finished record of an older one is run again [-]."""

OLDER_VERSION = "a finished job record of an older dlcrunner version (an older result format)"
"""The problem :func:`read_job_record` gives for a finished record of a format before
:data:`RANGED_LEVELS_VERSION` (its reductions inline, or a part of format 6): the runner counts them
and says so once for the folder, not once per job."""

_JSON_TYPES = {list: "array", str: "string", int: "number", float: "number", bool: "true/false", type(None): "null"}


def read_job_record(path: Path) -> tuple[dict[str, Any] | None, str | None]:
    """The record at ``path`` and, when it cannot be used, why.

    Returns
    -------
    (dict or None, str or None)
        ``(record, None)`` for a job record; ``(None, None)`` when there is no file; ``(None, reason)``
        when the file is unreadable, not JSON, not a JSON object, without a status ``done`` or
        ``failed``, or ``done`` without its part file's name and checksum (:data:`FINISHED_RECORD_KEYS`).
        Such a record holds nothing the campaign can use, so the caller runs the job again (and says
        so) rather than stopping the campaign; the part itself is checked by
        :func:`dlcrunner.io.job_parts.record_part`.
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
        missing = [key for key in FINISHED_RECORD_KEYS if not isinstance(record.get(key), str)]
        version = record.get("version")
        number = isinstance(version, int) and not isinstance(version, bool)
        if missing:
            if not number or version < PART_FILES_VERSION:
                return None, OLDER_VERSION
            return None, "a finished job record without " + ", ".join(map(repr, missing))
        if number and version < RANGED_LEVELS_VERSION:  # a part of format 6: every level in full
            return None, OLDER_VERSION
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
