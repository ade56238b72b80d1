"""OpenFAST text output (``.out``): free header lines, a row of names, a row of ``(units)``, the data.

OpenFAST writes a blank line, ``Predictions were generated on …``, `` linked with …``, a blank
line, ``Description from the FAST input file: …``, a blank line, then the names and the units
(in parentheses), tab- or space-separated, then one row per time step. The reader finds the names
row as the first row followed by a row of as many parenthesised units, so any number of header
lines is accepted. The writer writes that layout, tab-separated, with 17 significant digits
(float64 values come back bit-exact; OpenFAST itself writes 4 to 5).
"""

from __future__ import annotations

import io
import re
from pathlib import Path

import numpy as np

from dlcrunner.errors import InputError
from dlcrunner.io.formats.series import (
    TimeSeries,
    refuse_binary,
    refuse_non_ascii_names,
    strip_unit_brackets,
    unique_names,
    write_bytes_atomic,
)

_UNIT = re.compile(r"^\(.*\)$")
VALUE_FORMAT = "%.16E"
"""Format of every written value: 17 significant digits, enough for any float64 to come back exact."""


def _fields(line: str) -> list[str]:
    return [f.strip() for f in line.rstrip("\r\n").split("\t")] if "\t" in line else line.split()


def _header_row(lines: list[str]) -> int | None:
    """Index of the names row: the first row followed by as many parenthesised units."""
    for index in range(len(lines) - 1):
        names, units = _fields(lines[index]), _fields(lines[index + 1])
        while names and not names[-1]:
            names.pop()
        while units and not units[-1]:
            units.pop()
        if names and len(names) == len(units) and all(_UNIT.match(unit) for unit in units):
            return index
    return None


def read_out(path: Path) -> TimeSeries:
    """Read an OpenFAST text output file.

    Parameters
    ----------
    path : Path
        The ``.out`` file [-].

    Returns
    -------
    TimeSeries
        Every column as float64, units without their parentheses, the header lines joined as the
        description [channel units].

    Raises
    ------
    InputError
        No names row with a units row below it, or a value that is not a number.
    """
    source = str(path)
    refuse_binary(path, "an OpenFAST .out")
    text = Path(path).read_text(encoding="latin-1")
    lines = text.splitlines()
    row = _header_row(lines[:200])
    if row is None:
        raise InputError(source, "", "no row of channel names followed by a row of (units): not an OpenFAST .out file")
    names = [n for n in _fields(lines[row]) if n]
    units = [strip_unit_brackets(u) for u in _fields(lines[row + 1]) if u]
    body = "\n".join(lines[row + 2 :])
    import pandas as pd  # here: writing a series (dlc sim) needs no pandas

    try:
        table = pd.read_csv(io.StringIO(body), sep=r"\s+", header=None, dtype=np.float64, engine="c")
    except (ValueError, pd.errors.ParserError) as error:
        raise InputError(source, "", f"{_first_bad_line(lines, row + 2, len(names))}: {error}") from error
    if table.shape[1] != len(names):
        raise InputError(source, "", f"{table.shape[1]} data columns for {len(names)} channel names")
    names = unique_names(names)
    channels = {name: table.iloc[:, i].to_numpy(dtype=np.float64) for i, name in enumerate(names)}
    description = "\n".join(line.strip() for line in lines[:row] if line.strip())
    return TimeSeries(channels, dict(zip(names, units, strict=True)), description)


def _first_bad_line(lines: list[str], start: int, n_columns: int) -> str:
    """``line N`` of the first data row that is not ``n_columns`` numbers."""
    for number, line in enumerate(lines[start:], start=start + 1):
        fields = line.split()
        if not fields:
            continue
        try:
            [float(f) for f in fields]
        except ValueError:
            return f"line {number}"
        if len(fields) != n_columns:
            return f"line {number} ({len(fields)} values for {n_columns} channels)"
    return "data"


def out_text(channels: dict[str, np.ndarray], units: dict[str, str], description: str = "", program: str = "") -> str:
    """The text of an OpenFAST ``.out`` file of ``channels`` (the first one is the time).

    Parameters
    ----------
    channels : dict of ndarray
        Time first, then every channel [channel units].
    units : dict of str
        Unit of each channel, written in parentheses [-].
    description : str
        One line after ``Description from the FAST input file:`` [-].
    program : str
        Who wrote the file, e.g. ``dlcrunner 0.2.0`` [-].
    """
    names = list(channels)
    data = np.column_stack([np.asarray(channels[name], dtype=np.float64) for name in names])
    buffer = io.StringIO()
    buffer.write("\n")
    buffer.write(f"Predictions were generated using {program or 'dlcrunner'}, in OpenFAST's text output layout\n")
    buffer.write(" linked with  no OpenFAST module\n\n")
    buffer.write(f"Description from the FAST input file: {' '.join(description.split())}\n\n")
    buffer.write("\t".join(name.ljust(10) for name in names) + "\n")
    buffer.write("\t".join(f"({units.get(name, '') or '-'})".ljust(10) for name in names) + "\n")
    np.savetxt(buffer, data, fmt=VALUE_FORMAT, delimiter="\t")
    return buffer.getvalue()


def write_out(path: Path, channels, units, description: str = "", program: str = "") -> Path:
    """Write ``channels`` (time first) to an OpenFAST text output file atomically (ASCII names and units)."""
    refuse_non_ascii_names(channels, units, str(path))
    return write_bytes_atomic(path, out_text(channels, units, description, program).encode("latin-1", "replace"))
