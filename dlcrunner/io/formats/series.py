"""One time series read from any format, and what every reader and writer shares.

A :class:`TimeSeries` holds the columns in file order (the time column among them), the unit of
each column as the file spells it and the file's free-text description. The helpers here split
``Name_[unit]``, ``Name [unit]`` and ``Name (unit)`` headers, make duplicated channel names unique,
write a file atomically and turn a series into what ``dlc stats`` analyses: the time column found,
the transient trimmed, the channels chosen and the time checked for equal steps.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

from dlcrunner.errors import InputError
from dlcrunner.io.atomic import write_atomically

TIME_NAMES = ("time", "t")
"""Names (any case) of the column taken as time when ``--time-column`` is not given."""

_UNIT_IN_NAME = re.compile(r"^(?P<name>.*?)[\s_]*(?:\[(?P<square>[^\]]*)\]|\((?P<round>[^)]*)\))\s*$")


class TimeSeries(NamedTuple):
    """Columns of one file, in file order.

    Attributes
    ----------
    channels : dict of ndarray
        Every column, the time column included, as float64 [unit of each column].
    units : dict of str
        Unit of each column as the file gives it, ``""`` when it gives none [-].
    description : str
        The file's free-text description or header, ``""`` when it has none [-].
    metadata : dict
        Anything else the format carries (dlcrunner's Parquet metadata: the resolved case) [-].
    text_columns : tuple of str
        Columns the file holds as words, not numbers, left out of ``channels`` [-].
    """

    channels: dict[str, np.ndarray]
    units: dict[str, str]
    description: str = ""
    metadata: dict[str, Any] = {}
    text_columns: tuple[str, ...] = ()


class AnalysedSeries(NamedTuple):
    """What ``dlc stats`` analyses of one file.

    Attributes
    ----------
    channels : dict of ndarray
        ``time`` first (renamed from the file's time column), then the chosen channels, after the
        transient [s, channel units].
    units : dict of str
        Unit of each chosen channel [-].
    time_column : str
        The file's name of the time column [-].
    """

    channels: dict[str, np.ndarray]
    units: dict[str, str]
    time_column: str


def split_unit(header: str) -> tuple[str, str | None]:
    """Split ``Name_[unit]``, ``Name [unit]``, ``Name (unit)`` or ``Name_(unit)`` into name and unit.

    Parameters
    ----------
    header : str
        A column header [-].

    Returns
    -------
    tuple
        ``(name, unit)``; ``unit`` is ``None`` when the header carries none [-].
    """
    match = _UNIT_IN_NAME.match(header.strip())
    if match is None or not match.group("name"):
        return header.strip(), None
    unit = match.group("square") if match.group("square") is not None else match.group("round")
    return match.group("name").strip(), unit.strip()


def strip_unit_brackets(unit: str) -> str:
    """``"(kN-m)"`` or ``"[kN-m]"`` → ``"kN-m"``; a bare unit is returned stripped [-]."""
    unit = unit.strip()
    if len(unit) >= 2 and (unit[0], unit[-1]) in (("(", ")"), ("[", "]")):
        return unit[1:-1].strip()
    return unit


def unique_names(names: list[str]) -> list[str]:
    """Names made unique: the second and later ``x`` become ``x#k`` with ``k`` its 1-based column [-].

    HAWC2 result files, for one, repeat a variable name for every point it is output at.
    """
    counts: dict[str, int] = {}
    result = []
    for column, name in enumerate(names, start=1):
        counts[name] = counts.get(name, 0) + 1
        result.append(name if counts[name] == 1 else f"{name}#{column}")
    return result


def write_bytes_atomic(path: Path, data: bytes) -> Path:
    """Write ``data`` to ``path`` through a temporary file in the same folder, then rename."""
    path = Path(path)
    write_atomically(path, data)
    return path


def equal_steps(time: np.ndarray) -> bool:
    """Whether ``time`` has at least 3 samples increasing in equal steps (rtol 1e-6) [-]."""
    if len(time) < 3:
        return False
    steps = np.diff(time)
    return bool(steps[0] > 0 and np.allclose(steps, steps[0], rtol=1e-6, atol=1e-9))


def find_time_column(series: TimeSeries, source: str, time_column: str | None) -> str:
    """The time column: ``time_column`` when given, else the first column named ``time`` or ``t`` (any case).

    Raises
    ------
    InputError
        The column is missing.
    """
    columns = list(series.channels)
    for name in series.text_columns:
        if name == time_column or (time_column is None and name.lower() in TIME_NAMES):
            raise InputError(source, name, "the time column holds text, not numbers [s]")
    if time_column is not None:
        if time_column not in series.channels:
            raise InputError(source, time_column, f"no such time column; columns: {', '.join(columns)}")
        return time_column
    for name in columns:
        if name.lower() in TIME_NAMES:
            return name
    raise InputError(source, "time", f"no time column (named time or t, any case); columns: {', '.join(columns)}")


def select_channels(available: list[str], text: str | None, source: str) -> list[str]:
    """Channels named in a comma-separated ``text`` (all of ``available`` when ``None``).

    A name may itself hold commas (HAWC2's ``WSP gl. coo.,Vy``): consecutive pieces are joined
    until they name a channel.

    Raises
    ------
    InputError
        A piece names no channel.
    """
    if not text:
        return list(available)
    known = set(available)
    pieces = [piece.strip() for piece in text.split(",")]
    chosen, start = [], 0
    while start < len(pieces):
        for end in range(start + 1, len(pieces) + 1):
            candidate = ",".join(pieces[start:end])
            if candidate in known:
                chosen.append(candidate)
                start = end
                break
        else:
            raise InputError(source, pieces[start], f"no such numeric channel; channels: {', '.join(available)}")
    return chosen


BINARY_PROBE_BYTES = 1 << 16
"""Bytes at the start of a text file looked at for a NUL, the mark of binary data [B]."""


def refuse_binary(path: Path, kind: str) -> None:
    """Refuse a file whose first :data:`BINARY_PROBE_BYTES` bytes hold a NUL: binary, not ``kind`` text
    (``kind`` with its article: ``"a delimited (CSV)"``).

    Checked before the whole file is read, so a large binary or sparse file is refused at once
    instead of being split into lines (and named in full as a column).

    Raises
    ------
    InputError
        Naming the file, the NUL's byte offset and the kind of text expected.
    """
    with open(path, "rb") as stream:
        nul = stream.read(BINARY_PROBE_BYTES).find(b"\x00")
    if nul >= 0:
        raise InputError(str(path), "", f"a NUL byte at byte {nul}: binary data, not {kind} text file")


def analysed_series(
    series: TimeSeries,
    source: str,
    time_column: str | None = None,
    channels: str | None = None,
    transient: float = 0.0,
) -> AnalysedSeries:
    """The part of ``series`` that ``dlc stats`` analyses.

    Parameters
    ----------
    series : TimeSeries
        One file's columns [channel units].
    source : str
        The file, for error messages [-].
    time_column : str or None
        Name of the time column; ``None`` finds it (:func:`find_time_column`) [-].
    channels : str or None
        Comma-separated channels; ``None``: every column but the time [-].
    transient : float
        Samples with time < ``transient`` are discarded, as ``dlc run``'s ``transient`` column and
        pCrunch's ``trim_data(tmin=transient)`` do [s].

    Raises
    ------
    InputError
        No time column, an unknown channel, a negative transient, fewer than 3 samples left, a
        time that does not increase in equal steps, a channel with a NaN or an infinity, or one whose
        range ``max − min`` overflows float64.
    """
    time_name = find_time_column(series, source, time_column)
    numeric = [name for name in series.channels if name != time_name]
    for name in series.text_columns:
        if channels is not None and name in channels.split(","):
            raise InputError(source, name, "the channel holds text, not numbers")
    if not numeric:
        text = f" (text columns left out: {', '.join(series.text_columns)})" if series.text_columns else ""
        raise InputError(source, "", f"no numeric channel besides the time column {time_name!r}{text}")
    chosen = select_channels(numeric, channels, source)
    if "time" in chosen:
        raise InputError(source, "time", f"a channel is named time but the time column is {time_name!r}")
    if not (np.isfinite(transient) and transient >= 0):
        raise InputError("command line", "--transient", f"{transient!r} s must be a number >= 0")
    time = np.asarray(series.channels[time_name], dtype=float)
    keep = time >= transient - 1e-9
    if int(keep.sum()) < 3:
        raise InputError(
            source,
            time_name,
            f"{int(keep.sum())} samples at or after the transient {transient!r} s (the series spans "
            f"{time[0] if len(time) else float('nan'):g}..{time[-1] if len(time) else float('nan'):g} s); need >= 3",
        )
    kept_time = time[keep]
    if not equal_steps(kept_time):
        raise InputError(source, time_name, "time must increase in equal steps")
    kept = {"time": kept_time, **{name: np.asarray(series.channels[name], dtype=float)[keep] for name in chosen}}
    for name in chosen:
        bad = np.flatnonzero(~np.isfinite(kept[name]))
        if bad.size:
            raise InputError(
                source, name, f"{kept[name][bad[0]]} at {time_name} = {kept_time[bad[0]]:g} s; channels must be finite"
            )
        low, high = float(kept[name].min()), float(kept[name].max())
        if not np.isfinite(high - low):  # every range, rainflow and bin width would overflow
            raise InputError(
                source,
                name,
                f"spans {low:g}..{high:g}, a range beyond float64's {np.finfo(float).max:.4g}; rescale the channel",
            )
    units = {name: series.units.get(name, "") for name in chosen}
    return AnalysedSeries(kept, {"time": series.units.get(time_name, "s") or "s", **units}, time_name)


def refuse_non_ascii_names(names, units: dict[str, str], source: str) -> None:
    """Refuse a channel name or unit an OpenFAST file cannot hold (ASCII only: it would be written as ``?``).

    Parameters
    ----------
    names : iterable of str
        Channel names [-].
    units : dict of str
        Unit of each channel [-].
    source : str
        The file written, for the message [-].

    Raises
    ------
    InputError
        Naming the channel and the text.
    """
    for name in names:
        for what, text in (("name", name), ("unit", units.get(name, ""))):
            if not text.isascii():
                raise InputError(source, name, f"channel {what} {text!r}: OpenFAST files hold ASCII names and units")

