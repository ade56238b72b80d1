"""Read the CSV of an imposed frequency trace (``event.kind = "frequency_trace"``, ``event.trace = PATH``).

Format: a header line naming the columns ``time`` [s after ``event_time``] and ``frequency`` [Hz]
(any order; other columns ignored; ``#`` lines are comments), then one point per line, times
increasing strictly from 0 or later. Every defect is one :class:`~dlcrunner.errors.InputError`
naming the file, the line and the column.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

from dlcrunner.errors import InputError

__all__ = ["TRACE_COLUMNS", "read_frequency_trace"]

TRACE_COLUMNS = ("time", "frequency")
"""The columns a trace file must have: time [s] after the event, frequency [Hz]."""


def read_frequency_trace(path: str | Path) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """Times [s] after the event and frequencies [Hz] of the trace file ``path``.

    Parameters
    ----------
    path : str or Path
        The CSV file (module documentation for its format) [-].

    Returns
    -------
    tuple of tuple of float
        The times [s after event_time], increasing strictly, and the frequencies [Hz].

    Raises
    ------
    InputError
        Missing or unreadable file, a missing column, a cell that is not a finite number, a
        time below 0 or not above the previous one, a frequency not above 0; named as
        ``PATH:LINE`` and the column.
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except OSError as error:
        raise InputError(str(path), "event.trace", f"cannot read the frequency trace: {error.strerror}") from error
    except UnicodeDecodeError as error:
        where = f"byte 0x{error.object[error.start]:02x} at offset {error.start}"
        text = f"not UTF-8 text ({where}): expected a CSV 'time,frequency'"
        raise InputError(str(path), "event.trace", text) from None
    lines = [(number, line) for number, line in enumerate(text.splitlines(), 1) if line.strip()]
    lines = [(number, line) for number, line in lines if not line.lstrip().startswith("#")]
    if not lines:
        raise InputError(str(path), "event.trace", "empty file; expected a header 'time,frequency' and points")
    header_line, header = lines[0][0], [cell.strip() for cell in next(csv.reader([lines[0][1]]))]
    missing = [name for name in TRACE_COLUMNS if name not in header]
    if missing:
        raise InputError(
            f"{path}:{header_line}", "", f"missing column {', '.join(missing)} in the header {header}; "
            "a trace has the columns time [s] after event_time and frequency [Hz]",
        )  # fmt: skip
    index = {name: header.index(name) for name in TRACE_COLUMNS}
    times: list[float] = []
    frequencies: list[float] = []
    for number, line in lines[1:]:
        cells = [cell.strip() for cell in next(csv.reader([line]))]
        values = {}
        for name, column in index.items():
            where = f"{path}:{number}"
            if column >= len(cells) or not cells[column]:
                raise InputError(where, name, "empty cell; expected a number")
            try:
                value = float(cells[column])
            except ValueError:
                raise InputError(where, name, f"{cells[column]!r} is not a number") from None
            if not math.isfinite(value):
                raise InputError(where, name, f"{cells[column]!r} is not a finite number")
            values[name] = value
        if values["time"] < 0.0:
            raise InputError(f"{path}:{number}", "time", f"{values['time']!r} s is before the event; must be >= 0")
        if times and values["time"] <= times[-1]:
            raise InputError(
                f"{path}:{number}", "time", f"{values['time']!r} s is not after the previous {times[-1]!r} s"
            )
        if values["frequency"] <= 0.0:
            raise InputError(f"{path}:{number}", "frequency", f"{values['frequency']!r} Hz; must be > 0")
        times.append(values["time"])
        frequencies.append(values["frequency"])
    if not times:
        raise InputError(str(path), "event.trace", "no points after the header; expected at least one")
    return tuple(times), tuple(frequencies)
