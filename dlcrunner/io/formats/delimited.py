"""Delimited text (``.csv``, ``.txt``, ``.tsv``): a header row, optionally a units row, then numbers.

Units are read from the header (``Name_[unit]``, ``Name [unit]``, ``Name (unit)``, ``Name_(unit)``,
the conventions of pyDatView/weio, pCrunch and spreadsheets) or from a second row with no number in
it (``s, kN-m, (rpm)``). Comma, semicolon, tab and whitespace separate; lines starting with ``#`` are
comments. Columns that are not numbers (labels, dates) are left out. The writer writes a comma-
separated file headed ``name [unit]`` with 17 significant digits, so float64 values come back exact.
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np

from dlcrunner.errors import InputError
from dlcrunner.io.formats.series import (
    TimeSeries,
    refuse_binary,
    split_unit,
    strip_unit_brackets,
    unique_names,
    write_bytes_atomic,
)

VALUE_FORMAT = "%.17g"
"""Format of every written value: enough digits for any float64 to come back exact."""


def _separator(line: str) -> str | None:
    """The separator of a header line: tab, semicolon or comma; ``None`` for whitespace."""
    for candidate in ("\t", ";", ","):
        if candidate in line:
            return candidate
    return None


def _split(line: str, separator: str | None) -> list[str]:
    fields = line.split(separator) if separator else line.split()
    return [f.strip().strip('"').strip() for f in fields]


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def read_delimited(path: Path) -> TimeSeries:
    """Read a delimited text file with units in its header or in a units row.

    Returns
    -------
    TimeSeries
        Every numeric column as float64 [column units].

    Raises
    ------
    InputError
        An empty file, a header with an empty name, or no numeric column.
    """
    source = str(path)
    refuse_binary(path, "a delimited (CSV)")
    text = Path(path).read_text(encoding="utf-8-sig")
    lines = [line for line in text.splitlines() if line.strip() and not line.lstrip().startswith("#")]
    if not lines:
        raise InputError(source, "", "empty file: expected a header row of channel names")
    separator = _separator(lines[0])
    headers = _split(lines[0], separator)
    names, units = [], []
    for column, header in enumerate(headers, start=1):
        name, unit = split_unit(header)
        if not name:
            raise InputError(source, f"column {column}", "empty channel name in the header")
        names.append(name)
        units.append(unit or "")
    body_start = 1
    if len(lines) > 1:
        second = _split(lines[1], separator)
        if len(second) == len(names) and not any(_is_number(field) for field in second):
            units = [strip_unit_brackets(field) or unit for field, unit in zip(second, units, strict=True)]
            body_start = 2
    names = unique_names(names)
    body = "\n".join(lines[body_start:])
    import pandas as pd  # here: writing a series (dlc sim) needs no pandas

    try:
        table = pd.read_csv(
            io.StringIO(body),
            sep=separator if separator else r"\s+",
            header=None,
            names=names,
            skipinitialspace=True,
            engine="c",
        )
    except (ValueError, pd.errors.ParserError) as error:
        raise InputError(source, "", f"not a table of {len(names)} columns: {error}") from error
    numeric = [name for name in names if pd.api.types.is_numeric_dtype(table[name])]
    if not numeric:
        raise InputError(source, "", f"no numeric column; columns: {', '.join(names)}")
    channels = {name: table[name].to_numpy(dtype=np.float64) for name in numeric}
    unit_of = dict(zip(names, units, strict=True))
    text = tuple(name for name in names if name not in numeric)
    return TimeSeries(channels, {name: unit_of[name] for name in numeric}, text_columns=text)


def csv_text(channels: dict[str, np.ndarray], units: dict[str, str]) -> str:
    """Comma-separated text headed ``name [unit]``, one row per sample [-]."""
    names = list(channels)
    data = np.column_stack([np.asarray(channels[name], dtype=np.float64) for name in names])
    buffer = io.StringIO()
    buffer.write(",".join(f"{name} [{units.get(name, '') or '-'}]" for name in names) + "\n")
    np.savetxt(buffer, data, fmt=VALUE_FORMAT, delimiter=",")
    return buffer.getvalue()


def write_delimited(path: Path, channels, units) -> Path:
    """Write ``channels`` as comma-separated text with units in the header, atomically."""
    for name in channels:
        if "," in name:
            raise InputError(str(path), name, "a channel name with a comma cannot head a CSV column")
    return write_bytes_atomic(path, csv_text(channels, units).encode("utf-8"))
