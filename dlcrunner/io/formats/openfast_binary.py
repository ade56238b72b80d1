"""OpenFAST binary output (``.outb``): the layout of NWTC Library's ``WrBinFAST``, read and written.

Layout (little-endian), by ``FileFmtID``:

====================  =======================================================================
int16                 FileFmtID: 1 with time, 2 without time, 3 without time and uncompressed,
                      4 (``ChanLen_In``) as 2 with the name length given next
int16 (4 only)        LenName, characters per name and unit (10 for 1–3)
int32, int32          NumOutChans (time excluded), NT (time steps)
float64 × 2           1: TimeScl, TimeOff of the packed time; 2–4: TimeOut1, TimeIncr
float32 × N, × N      ColScl, ColOff of each channel (not in 3)
int32, char × LenDesc the description
char × L (N+1) × 2    channel names then units (``(kN-m)``), time first, blank-padded
int32 × NT (1 only)   packed time: time = (packed − TimeOff) / TimeScl
int16 or float64      the channels, NT × N, time step by time step: int16 with
                      value = (packed − ColOff) / ColScl, float64 as is in 3
====================  =======================================================================

The reader takes 1–4. The writer writes 3 by default (float64 channels, time as its first value
and increment): bit-exact values, read by openfast_io (OpenFAST's Python reader), OpenFAST's
MATLAB ``ReadFASTbinary`` and weio/pyDatView's buffered reader (weio 2.0.0's default unbuffered
path fails on any FileFmtID 3 file: it broadcasts a (N, 1) scale against (NT, N) data). Its names
hold 10 characters; a longer name is cut in the name block and the full names follow
:data:`FULL_NAMES_MARK` at the end of the description, where this reader takes them back. With
``compressed`` it writes 4, int16 as OpenFAST packs them (1/65535 of each channel's range) with
names at full length, the layout weio writes and every reader takes.
"""

from __future__ import annotations

import struct
from pathlib import Path

import numpy as np

from dlcrunner.errors import InputError
from dlcrunner.io.formats.series import (
    TimeSeries,
    refuse_non_ascii_names,
    strip_unit_brackets,
    unique_names,
    write_bytes_atomic,
)

WITH_TIME, WITHOUT_TIME, NO_COMPRESS_WITHOUT_TIME, CHAN_LEN_IN = 1, 2, 3, 4
FILE_FORMAT_IDS = (WITH_TIME, WITHOUT_TIME, NO_COMPRESS_WITHOUT_TIME, CHAN_LEN_IN)
NAME_LENGTH = 10
"""Characters per channel name and unit in FileFmtID 1–3."""
FULL_NAMES_MARK = " | dlcrunner channel names:"
"""Starts the tab-separated full channel names at the end of a written description."""


class _Cursor:
    """Reads the little-endian fields of one file in order; a short file is bad input."""

    def __init__(self, data: bytes, source: str):
        self.data, self.offset, self.source = data, 0, source

    def take(self, dtype: str, count: int = 1) -> np.ndarray:
        size = np.dtype(dtype).itemsize * count
        if count < 0 or self.offset + size > len(self.data):
            raise InputError(
                self.source,
                "",
                f"truncated OpenFAST binary file: needs {self.offset + size} bytes, has {len(self.data)}",
            )
        values = np.frombuffer(self.data, dtype=dtype, count=count, offset=self.offset)
        self.offset += size
        return values

    def text(self, count: int) -> str:
        return self.take("u1", count).tobytes().decode("latin-1")


def read_outb(path: Path) -> TimeSeries:
    """Read an OpenFAST binary output file (FileFmtID 1, 2, 3 or 4).

    Parameters
    ----------
    path : Path
        The ``.outb`` file [-].

    Returns
    -------
    TimeSeries
        ``Time`` then every channel as float64, units without their parentheses [channel units].

    Raises
    ------
    InputError
        Unknown FileFmtID, a truncated file or trailing bytes.
    """
    source = str(path)
    cursor = _Cursor(Path(path).read_bytes(), source)
    file_id = int(cursor.take("<i2")[0])
    if file_id not in FILE_FORMAT_IDS:
        raise InputError(source, "FileFmtID", f"{file_id}: not an OpenFAST binary output file (allowed: 1, 2, 3, 4)")
    name_length = int(cursor.take("<i2")[0]) if file_id == CHAN_LEN_IN else NAME_LENGTH
    n_channels, n_steps = (int(v) for v in cursor.take("<i4", 2))
    if n_channels < 0 or n_steps < 0 or name_length <= 0:
        raise InputError(source, "header", f"{n_channels} channels, {n_steps} steps: not a valid OpenFAST binary file")
    _check_size(cursor, file_id, name_length, n_channels, n_steps)
    time_a, time_b = (float(v) for v in cursor.take("<f8", 2))
    if file_id != NO_COMPRESS_WITHOUT_TIME:
        slopes = cursor.take("<f4", n_channels).astype(np.float64)
        offsets = cursor.take("<f4", n_channels).astype(np.float64)
    description = cursor.text(int(cursor.take("<i4")[0]))
    names = [cursor.text(name_length).strip() for _ in range(n_channels + 1)]
    units = [strip_unit_brackets(cursor.text(name_length)) for _ in range(n_channels + 1)]
    if file_id == WITH_TIME:
        time = (cursor.take("<i4", n_steps).astype(np.float64) - time_b) / time_a
    else:
        time = time_a + np.arange(n_steps) * time_b
    if file_id == NO_COMPRESS_WITHOUT_TIME:
        values = cursor.take("<f8", n_steps * n_channels).reshape(n_steps, n_channels).astype(np.float64)
    else:
        packed = cursor.take("<i2", n_steps * n_channels).reshape(n_steps, n_channels).astype(np.float64)
        values = (packed - offsets) / slopes
    if cursor.offset != len(cursor.data):
        extra = len(cursor.data) - cursor.offset
        raise InputError(source, "", f"{extra} bytes after the data: not an OpenFAST binary file")
    names, description = _full_names(names, description)
    names = unique_names(names)
    channels = {names[0]: time, **{name: values[:, i].copy() for i, name in enumerate(names[1:])}}
    return TimeSeries(channels, dict(zip(names, units, strict=True)), description)


def _check_size(cursor: _Cursor, file_id: int, name_length: int, n_channels: int, n_steps: int) -> None:
    """Refuse a header whose counts need more bytes than the file has, before anything is allocated.

    The least size after the counts is the time fields (16), the scaling (8 per channel, not in
    FileFmtID 3), the description length (4), the names and units (2 ``LenName`` (N + 1)), the
    packed time (4 NT, FileFmtID 1) and the channels (NT N × 8 in 3, × 2 otherwise), in Python
    integers (no overflow).
    """
    scaling = 0 if file_id == NO_COMPRESS_WITHOUT_TIME else 8 * n_channels
    packed_time = 4 * n_steps if file_id == WITH_TIME else 0
    value_size = 8 if file_id == NO_COMPRESS_WITHOUT_TIME else 2
    needed = cursor.offset + 16 + scaling + 4 + 2 * name_length * (n_channels + 1)
    needed += packed_time + value_size * n_steps * n_channels
    if needed > len(cursor.data):
        raise InputError(
            cursor.source,
            "header",
            f"{n_channels} channels × {n_steps} steps need at least {needed} bytes, the file has {len(cursor.data)}: "
            "truncated or not an OpenFAST binary file",
        )


def _full_names(names: list[str], description: str) -> tuple[list[str], str]:
    """Names from the description's :data:`FULL_NAMES_MARK` when they extend the cut ones."""
    at = description.rfind(FULL_NAMES_MARK)
    if at < 0:
        return names, description
    full = description[at + len(FULL_NAMES_MARK) :].split("\t")
    if len(full) == len(names) and all(f.startswith(n) for f, n in zip(full, names, strict=True)):
        return full, description[:at]
    return names, description


def outb_bytes(
    channels: dict[str, np.ndarray],
    units: dict[str, str],
    description: str = "",
    source: str = "output",
    compressed: bool = False,
) -> bytes:
    """The bytes of an ``.outb`` of ``channels`` (the first one is the time).

    Parameters
    ----------
    channels : dict of ndarray
        Time first, in equal steps, then every channel [channel units].
    units : dict of str
        Unit of each channel, written in parentheses [-].
    description : str
        Free text of the header (ASCII) [-].
    source : str
        The file written, for error messages [-].
    compressed : bool
        ``False``: FileFmtID 3, float64 channels, exact. ``True``: FileFmtID 4, int16 channels
        packed as OpenFAST packs them, ``ColScl = 65535/(max − min)``,
        ``ColOff = −32768 − ColScl min`` (resolution (max − min)/65535), names at full length [-].

    Raises
    ------
    InputError
        A channel name or unit that is not ASCII, time not in equal steps, fewer than 2 samples,
        (FileFmtID 3) a unit longer than 8
        characters, or (FileFmtID 4) a channel int16 cannot hold (NaN, inf, a range float32 cannot scale).
    """
    names = list(channels)
    refuse_non_ascii_names(names, units, source)
    time = np.asarray(channels[names[0]], dtype=np.float64)
    steps = np.diff(time)
    if len(time) < 2 or not (steps[0] > 0 and np.allclose(steps, steps[0], rtol=1e-9, atol=0.0)):
        raise InputError(source, names[0], "an OpenFAST binary file needs a time in equal increasing steps")
    increment = float((time[-1] - time[0]) / (len(time) - 1))
    if np.array_equal(time, time[0] + np.arange(len(time)) * float(steps[0])):
        increment = float(steps[0])  # exact: the reader rebuilds the same time
    data = np.empty((len(time), len(names) - 1), dtype=np.float64)
    for column, name in enumerate(names[1:]):
        data[:, column] = channels[name]
    unit_texts = [f"({units.get(name, '') or '-'})" for name in names]
    if compressed:
        file_id = CHAN_LEN_IN
        length = max(NAME_LENGTH, *(len(n) for n in names), *(len(u) for u in unit_texts))
        with np.errstate(all="ignore"):  # a range int16 cannot hold is refused just below
            slopes, offsets = _int16_scaling(data)
            packed = np.rint(data * slopes.astype(np.float64) + offsets.astype(np.float64))
        _check_packable(data, packed, slopes, offsets, names[1:], time, source)
        payload = np.clip(packed, -32768, 32767).astype("<i2").tobytes(order="C")
        scaling = slopes.tobytes() + offsets.tobytes()
        header = struct.pack("<hhiidd", file_id, length, len(names) - 1, len(time), float(time[0]), increment)
    else:
        file_id, length = NO_COMPRESS_WITHOUT_TIME, NAME_LENGTH
        for name, unit in zip(names, unit_texts, strict=True):
            if len(unit) > NAME_LENGTH:
                raise InputError(source, name, f"unit {unit!r} is longer than the {NAME_LENGTH} characters of an .outb")
        if any(len(name) > NAME_LENGTH for name in names):
            description = f"{description}{FULL_NAMES_MARK}" + "\t".join(names)
        payload, scaling = data.astype("<f8").tobytes(order="C"), b""
        header = struct.pack("<hiidd", file_id, len(names) - 1, len(time), float(time[0]), increment)
    text = description.encode("ascii", errors="replace")
    name_block = b"".join(name[:length].ljust(length).encode("ascii", errors="replace") for name in names)
    unit_block = b"".join(unit[:length].ljust(length).encode("ascii", errors="replace") for unit in unit_texts)
    return header + scaling + struct.pack("<i", len(text)) + text + name_block + unit_block + payload


def _check_packable(data, packed, slopes, offsets, names: list[str], time: np.ndarray, source: str) -> None:
    """Refuse a channel int16 cannot hold: NaN or inf (one poisons the range: every value decoded NaN), or a
    range whose float32 ``ColScl``/``ColOff`` overflow or cannot resolve it (±1e308: decoded as −inf)."""
    with np.errstate(all="ignore"):
        decoded = (packed - offsets.astype(np.float64)) / slopes.astype(np.float64)
        span = data.max(axis=0) - data.min(axis=0)
        tolerance = np.where(span > 0, span / 65535.0, np.abs(data[0]) * 2.0**-23)  # a count, or float32's rounding
        bad = ~np.isfinite(data)  # named first: the value itself
        if not bad.any():
            bad = ~np.isfinite(span) | ~(np.abs(decoded - data) <= tolerance)  # a range the scaling cannot hold
    if bad.any():
        row, column = (int(i[0]) for i in np.nonzero(bad))
        raise InputError(
            source, names[column], f"{float(data[row, column])!r} at t = {time[row]:g} s cannot be packed in int16 "
            "(NaN, inf, or a range beyond float32's scale and offset); write the exact float64 file instead "
            "(dlc sim --outb-format float64)",
        )  # fmt: skip


def _int16_scaling(data: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """ColScl and ColOff (float32) that map each column's range onto int16 as OpenFAST does.

    ``ColOff`` is stored as float32, which may move it by half its float32 spacing; the range is
    narrowed by that margin so the packed extremes never leave int16 (no clipping), and the
    decoded value is within half a count, ``0.5/ColScl``, of the original. A constant column is
    packed as 0 with ``ColScl = 1`` and ``ColOff = −value``.
    """
    low, high = data.min(axis=0), data.max(axis=0)
    span = high - low
    margin = np.zeros_like(span)
    for _ in range(2):  # the margin depends on the offset, which depends (weakly) on the margin
        slopes = np.where(span > 0, (65535.0 - 2 * margin) / np.where(span > 0, span, 1.0), 1.0)
        offsets = -32768.0 + margin - slopes * low
        margin = 1.0 + np.spacing(np.abs(offsets).astype(np.float32)).astype(np.float64)
    slopes = slopes.astype("<f4")
    offsets = (-32768.0 + margin - slopes.astype(np.float64) * low).astype("<f4")
    constant = span == 0  # packed as 0 with ColScl 1: decoded as float32(value)
    offsets[constant] = -low[constant]
    return slopes, offsets


def write_outb(path: Path, channels, units, description: str = "", compressed: bool = False) -> Path:
    """Write ``channels`` (time first) to an OpenFAST binary file atomically (see :func:`outb_bytes`)."""
    return write_bytes_atomic(path, outb_bytes(channels, units, description, str(path), compressed))
