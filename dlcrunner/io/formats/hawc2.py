"""HAWC2 result files: the ``.sel`` channel list beside its ``.dat`` data, ASCII or binary.

The ``.sel`` (as HAWC2 writes it; other tools read it by line number and column):

* line 9: scans, channels, the duration ``Time [sec]`` and the format, ``ASCII`` or ``BINARY``;
* from line 13, one line per channel: number, then the variable name in columns 13–43, its unit
  in 44–54 and its description from column 55 (names hold spaces and repeat, one per output point);
* in a binary file, after the ``Scale factors:`` line, one factor per channel.

A binary ``.dat`` holds int16 samples channel after channel (all scans of channel 1 first),
value = int16 × scale factor; HAWC2 sets each factor to max|x| / 32000. An ASCII ``.dat`` holds
one whitespace-separated row per scan.

Time is a channel like any other, so in a binary file it is quantised to its scale factor (up to
duration/64000). The reader rebuilds an equally spaced time ``t_0 + i Δt`` with
``Δt = duration/scans`` from the ``.sel`` (the output rate HAWC2 gives it) and ``t_0`` the stored
first time, when every stored time lies within one scale factor of it; otherwise it keeps the
stored time.
"""

from __future__ import annotations

import io
import re
from pathlib import Path

import numpy as np

from dlcrunner.errors import InputError
from dlcrunner.io.formats.series import TimeSeries, unique_names, write_bytes_atomic

RULE = "_" * 120
NAME_COLUMNS, UNIT_COLUMNS, DESCRIPTION_COLUMN = slice(12, 43), slice(43, 54), 54
INT16_FULL_SCALE = 32000.0
"""HAWC2's scale factor is max|x| / 32000 (int16 holds ±32767)."""
FORMATS = ("ASCII", "BINARY")
_CHANNEL_LINE = re.compile(r"^\s*\d+\s")


def pair_paths(path: Path) -> tuple[Path, Path]:
    """The ``.sel`` and ``.dat`` of a HAWC2 result, from either of them [-]."""
    path = Path(path)
    return path.with_suffix(".sel"), path.with_suffix(".dat")


def _parse_sel(sel: Path) -> tuple[int, int, float, str, list[tuple[str, str, str]], np.ndarray | None, str]:
    source = str(sel)
    if not sel.is_file():
        raise InputError(source, "", "no such file: a HAWC2 .dat is read with the .sel beside it")
    lines = Path(sel).read_text(encoding="latin-1").splitlines()
    at = next((i for i, line in enumerate(lines) if "Scans" in line and "Channels" in line), None)
    if at is None or at + 1 >= len(lines):
        raise InputError(source, "", "no 'Scans  Channels  Time [sec]  Format' line: not a HAWC2 .sel file")
    fields = lines[at + 1].split()
    try:
        scans, n_channels, duration, data_format = int(fields[0]), int(fields[1]), float(fields[2]), fields[3].upper()
    except (IndexError, ValueError) as error:
        message = f"{lines[at + 1].strip()!r}: expected scans, channels, time, format"
        raise InputError(source, f"line {at + 2}", message) from error
    if data_format not in FORMATS:
        raise InputError(source, "Format", f"{fields[3]!r}: allowed {', '.join(FORMATS)}")
    listed = [line for line in lines[at + 2 :] if _CHANNEL_LINE.match(line)][:n_channels]
    if len(listed) != n_channels:
        raise InputError(source, "Channels", f"{n_channels} channels announced, {len(listed)} listed")
    channels = [
        (line[NAME_COLUMNS].strip(), line[UNIT_COLUMNS].strip(), line[DESCRIPTION_COLUMN:].strip()) for line in listed
    ]
    scales = None
    if data_format == "BINARY":
        start = next((i for i, line in enumerate(lines) if line.strip().lower().startswith("scale factors")), None)
        if start is None:
            raise InputError(source, "Scale factors", "missing: a BINARY result needs one scale factor per channel")
        try:
            scales = np.array([float(v) for line in lines[start + 1 :] for v in line.split()], dtype=np.float64)
        except ValueError as error:
            raise InputError(source, "Scale factors", f"not numbers: {error}") from error
        if len(scales) != n_channels:
            raise InputError(source, "Scale factors", f"{len(scales)} factors for {n_channels} channels")
    description = "\n".join(line.strip() for line in lines[:at] if line.strip() and set(line.strip()) != {"_"})
    return scans, n_channels, duration, data_format, channels, scales, description


def read_hawc2(path: Path) -> TimeSeries:
    """Read a HAWC2 result (``.sel`` + ``.dat``, ASCII or binary) from either file's path.

    Returns
    -------
    TimeSeries
        Every channel as float64 under its name (repeated names made unique with ``#column``),
        with its unit; the ``.sel`` header and the channel descriptions as the description
        [channel units].

    Raises
    ------
    InputError
        A missing ``.sel`` or ``.dat``, a malformed ``.sel``, or a ``.dat`` of the wrong size.
    """
    sel, dat = pair_paths(path)
    scans, n_channels, duration, data_format, listed, scales, header = _parse_sel(sel)
    if not dat.is_file():
        raise InputError(str(dat), "", f"no such file: the data of {sel}")
    if data_format == "BINARY":
        raw = dat.read_bytes()
        if len(raw) != 2 * scans * n_channels:
            raise InputError(str(dat), "", f"{len(raw)} bytes; {sel} announces {scans} scans × {n_channels} int16")
        values = np.frombuffer(raw, dtype="<i2").reshape(n_channels, scans).T * scales
    else:
        try:
            values = np.loadtxt(dat, dtype=np.float64, ndmin=2)
        except ValueError as error:
            raise InputError(str(dat), "", f"not a table of numbers: {error}") from error
        if values.shape != (scans, n_channels):
            found = f"{values.shape[0]} rows × {values.shape[1]} columns"
            raise InputError(str(dat), "", f"{found}; {sel} announces {scans} × {n_channels}")
    names = unique_names([name for name, _, _ in listed])
    channels = {name: np.ascontiguousarray(values[:, i]) for i, name in enumerate(names)}
    if data_format == "BINARY" and names and names[0].lower() == "time" and scans > 1 and duration > 0:
        channels[names[0]] = _rebuilt_time(channels[names[0]], duration / scans, float(scales[0]))
    descriptions = "\n".join(f"{name}: {text}" for name, (_, _, text) in zip(names, listed, strict=True) if text)
    units = {name: unit for name, (_, unit, _) in zip(names, listed, strict=True)}
    return TimeSeries(channels, units, f"{header}\n{descriptions}".strip())


def _rebuilt_time(stored: np.ndarray, step: float, scale: float) -> np.ndarray:
    """``t_0 + i Δt`` when every stored (quantised) time is within one scale factor of it."""
    rebuilt = stored[0] + np.arange(len(stored)) * step
    return rebuilt if np.max(np.abs(rebuilt - stored)) <= abs(scale) * (1 + 1e-9) else stored


def sel_text(
    channels: dict[str, np.ndarray],
    units: dict[str, str],
    dat_name: str,
    binary: bool,
    scales: np.ndarray | None = None,
    descriptions: dict[str, str] | None = None,
    program: str = "dlcrunner",
) -> str:
    """The ``.sel`` of ``channels`` (the first one is the time, in equal steps) [-]."""
    names = list(channels)
    time = np.asarray(channels[names[0]], dtype=np.float64)
    step = float(time[1] - time[0]) if len(time) > 1 else 0.0
    duration = step * len(time)  # HAWC2: output rate = scans / duration
    lines = [
        RULE,
        f"  Version ID : {program}",
        " " * 60 + "Time : ",
        " " * 60 + "Date : ",
        RULE,
        f"  Result file : ./{dat_name}",
        RULE,
        "   Scans    Channels    Time [sec]      Format",
        f"{len(time):>11}{len(names):>7}{duration:>19.10g}       {'BINARY' if binary else 'ASCII'}",
        "",
        "  Channel   Variable Description               ",
        "",
    ]
    descriptions = descriptions or {}
    for number, name in enumerate(names, start=1):
        unit = units.get(name, "") or "-"
        lines.append(f"{number:>6}      {name:<31}{unit:<11}{descriptions.get(name, name)}")
    lines.append(RULE)
    if binary:
        lines.append("Scale factors:")
        lines += [f"  {scale:.5E}" for scale in scales]
    return "\n".join(lines) + "\n"


def write_hawc2(
    path: Path, channels, units, binary: bool = True, descriptions: dict[str, str] | None = None, program: str = ""
) -> tuple[Path, Path]:
    """Write ``channels`` (time first) as a HAWC2 ``.sel`` and ``.dat`` pair, atomically each.

    Parameters
    ----------
    path : Path
        Either file of the pair; both are written [-].
    channels : dict of ndarray
        Time first, in equal steps, then every channel [channel units].
    units : dict of str
        Unit of each channel (at most 10 characters) [-].
    binary : bool
        int16 with a scale factor per channel as HAWC2 sets it (max|x| / 32000, resolution
        max|x| / 32000), or ASCII with 17 significant digits (exact) [-].
    descriptions : dict of str or None
        Description of each channel (default: its name) [-].
    program : str
        Who wrote the files, after ``Version ID :`` [-].

    Raises
    ------
    InputError
        A name longer than 30 or a unit longer than 10 characters (the ``.sel``'s columns).
    """
    sel, dat = pair_paths(path)
    names = list(channels)
    for name in names:
        if len(name) > NAME_COLUMNS.stop - NAME_COLUMNS.start - 1 or len(units.get(name, "")) > 10:
            raise InputError(str(sel), name, "name longer than 30 or unit longer than 10 characters: no room in a .sel")
    data = np.column_stack([np.asarray(channels[name], dtype=np.float64) for name in names])
    scales = None
    if binary:
        peak = np.max(np.abs(data), axis=0)
        scales = np.where(peak > 0, peak / INT16_FULL_SCALE, 1.0)
        scales = np.array([float(f"{s:.5E}") for s in scales])  # the factor as the .sel states it
        packed = np.rint(data / scales).astype("<i2")
        content = packed.T.tobytes(order="C")
    else:
        buffer = io.StringIO()
        np.savetxt(buffer, data, fmt="%.16E", delimiter="  ")
        content = buffer.getvalue().encode("ascii")
    text = sel_text(channels, units, dat.name, binary, scales, descriptions, program or "dlcrunner")
    write_bytes_atomic(dat, content)
    write_bytes_atomic(sel, text.encode("latin-1", "replace"))
    return sel, dat
