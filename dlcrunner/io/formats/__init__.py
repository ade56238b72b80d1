"""Time-series files of dlcrunner and of other simulators, chosen by extension.

=============  ==============================================  ======  =======
extension      format                                          read    written
=============  ==============================================  ======  =======
``.parquet``   dlcrunner's: units and the case in the metadata  yes     yes
``.csv``       delimited text, units in the header or a row    yes     yes
``.txt/.tsv``  delimited text, as ``.csv``                     yes     no
``.out``       OpenFAST text output                            yes     yes
``.outb``      OpenFAST binary output (FileFmtID 1–4; writes 3) yes     yes
``.sel/.dat``  HAWC2 result pair, ASCII or binary              yes     binary
=============  ==============================================  ======  =======

dlcrunner's own readers and writers cover these (one module each): they are small, exact, fast
(numpy over whole blocks) and need nothing beyond dlcrunner's dependencies. Any other file (Bladed,
FLEX, TurbSim, …) is read through weio, the reader behind pyDatView, when it is installed
(``pip install 'dlcrunner[io]'``); without it, such a file is bad input that says so.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import NamedTuple

import numpy as np

from dlcrunner.errors import InputError
from dlcrunner.io.formats.delimited import read_delimited, write_delimited
from dlcrunner.io.formats.hawc2 import read_hawc2, write_hawc2
from dlcrunner.io.formats.openfast_binary import read_outb, write_outb
from dlcrunner.io.formats.openfast_text import read_out, write_out
from dlcrunner.io.formats.series import TimeSeries, split_unit
from dlcrunner.io.paths import path_text


class Format(NamedTuple):
    """One file format: its name, extensions, reader and (optional) writer."""

    name: str
    suffixes: tuple[str, ...]
    reader: Callable[[Path], TimeSeries]
    writer: Callable[..., object] | None


def _read_parquet(path: Path) -> TimeSeries:
    from dlcrunner.io.timeseries import read_timeseries

    frame, units, metadata = read_timeseries(path)
    import pandas as pd

    numeric = [c for c in frame.columns if pd.api.types.is_numeric_dtype(frame[c])]
    text = tuple(str(c) for c in frame.columns if c not in numeric)
    channels = {c: frame[c].to_numpy(dtype=float, na_value=np.nan) for c in numeric}  # nullable NA → NaN
    return TimeSeries(channels, units, "", metadata, text)


def _write_parquet(path, channels, units, metadata, description, program, compressed=False):
    from dlcrunner.io.timeseries import write_timeseries

    return write_timeseries(path, channels, units, metadata)


def _write_csv(path, channels, units, metadata, description, program, compressed=False):
    return write_delimited(path, channels, units)


def _write_out(path, channels, units, metadata, description, program, compressed=False):
    return write_out(path, channels, units, description, program)


def _write_outb(path, channels, units, metadata, description, program, compressed=False):
    text = f"{program}: {description}" if program else description
    return write_outb(path, channels, units, text, compressed=compressed)


def _write_hawc2(path, channels, units, metadata, description, program, compressed=False):
    return write_hawc2(path, channels, units, binary=True, program=program)


FORMATS = (
    Format("Parquet", (".parquet",), _read_parquet, _write_parquet),
    Format("CSV", (".csv",), read_delimited, _write_csv),
    Format("delimited text", (".txt", ".tsv"), read_delimited, None),
    Format("OpenFAST text", (".out",), read_out, _write_out),
    Format("OpenFAST binary", (".outb",), read_outb, _write_outb),
    Format("HAWC2", (".sel", ".dat"), read_hawc2, _write_hawc2),
)
"""Every format dlcrunner reads, by extension (lower case)."""

_BY_SUFFIX = {suffix: fmt for fmt in FORMATS for suffix in fmt.suffixes}
READ_SUFFIXES = tuple(_BY_SUFFIX)
WRITE_SUFFIXES = tuple(s for s, fmt in _BY_SUFFIX.items() if fmt.writer is not None)
WEIO_MISSING = "install the optional reader for other simulators' files with: pip install 'dlcrunner[io]' (weio)"


def read_series(path: Path) -> TimeSeries:
    """Read one time-series file of any supported format (:data:`FORMATS`), chosen by extension.

    Other extensions are read through weio when it is installed.

    Raises
    ------
    InputError
        A missing file, an unreadable one, or an extension no reader takes.
    """
    path = Path(path)
    fmt = _BY_SUFFIX.get(path.suffix.lower())
    if fmt is None:
        return _read_with_weio(path)
    if fmt.name != "HAWC2" and not path.is_file():
        raise InputError(str(path), "", "no such file")
    try:
        return fmt.reader(path)
    except UnicodeDecodeError as error:
        raise InputError(str(path), "", f"not a {fmt.name} file (not text: {error.reason})") from error


def write_series(
    path: Path,
    channels: dict[str, np.ndarray],
    units: dict[str, str],
    metadata: dict | None = None,
    description: str = "",
    program: str = "",
    compressed: bool = False,
) -> Path:
    """Write a time series (time first) in the format of ``path``'s extension (:data:`WRITE_SUFFIXES`).

    Parameters
    ----------
    path : Path
        File to write; a HAWC2 ``.sel`` or ``.dat`` writes both (binary) [-].
    channels : dict of ndarray
        Time first, then every channel [channel units].
    units : dict of str
        Unit of each channel [-].
    metadata : dict or None
        The resolved case, kept in Parquet's metadata (the other formats have no room for it) [-].
    description : str
        One line of free text for the formats' description header [-].
    program : str
        Who wrote the file, e.g. ``dlcrunner 0.2.0`` [-].
    compressed : bool
        ``.outb`` only: int16 channels (FileFmtID 4) instead of exact float64 (FileFmtID 3) [-].

    Raises
    ------
    InputError
        An extension no writer takes.
    """
    path = Path(path)
    fmt = _BY_SUFFIX.get(path.suffix.lower())
    if fmt is None or fmt.writer is None:
        raise InputError(str(path), "extension", f"{path.suffix or '(none)'!r}: allowed {', '.join(WRITE_SUFFIXES)}")
    fmt.writer(path, channels, units, metadata or {}, description, program, compressed)
    return path


def _read_with_weio(path: Path) -> TimeSeries:
    """Any other format through weio, whose columns are named ``Name_[unit]``."""
    try:
        import weio
    except ImportError:
        allowed = ", ".join(READ_SUFFIXES)
        message = f"{path.suffix or '(none)'!r} is not one of {allowed}; {WEIO_MISSING}"
        raise InputError(str(path), "extension", message) from None
    if not path.is_file():
        raise InputError(str(path), "", "no such file")
    try:
        frame = weio.read(str(path)).toDataFrame()
    except Exception as error:  # weio raises its own types (and plain Exception) for unknown files
        raise InputError(str(path), "", f"weio cannot read it: {error}") from error
    if isinstance(frame, dict):  # a file with several tables: the first one
        frame = next(iter(frame.values()))
    channels, units = {}, {}
    for column in frame.columns:
        name, unit = split_unit(str(column))
        if np.issubdtype(frame[column].dtype, np.number):
            channels[name] = frame[column].to_numpy(dtype=float)
            units[name] = unit or ""
    return TimeSeries(channels, units, f"read by weio {getattr(weio, '__version__', '')}".strip())


def expand_paths(patterns: list[str]) -> list[Path]:
    """Files named by ``patterns`` (paths or globs, ``*``, ``?``, ``[…]``, ``**``), in order, each once.

    A HAWC2 result counts once whether its ``.sel``, its ``.dat`` or both are named.

    Raises
    ------
    InputError
        A path that does not exist or a glob that matches no file.
    """
    import glob

    found: dict[Path, Path] = {}
    for pattern in patterns:
        if glob.has_magic(pattern):
            matches = sorted(Path(p) for p in glob.glob(pattern, recursive=True) if Path(p).is_file())
            if not matches:
                raise InputError(pattern, "", "no file matches this pattern")
        else:
            matches = [Path(pattern)]
            _check_file(matches[0], pattern)
        for path in matches:
            key = path.with_suffix(".sel") if path.suffix.lower() in (".sel", ".dat") else path
            found.setdefault(key, path)
    return list(found.values())


def _check_file(path: Path, pattern: str) -> None:
    """Refuse a path that is not a readable regular file, saying what it is instead."""
    import stat

    try:
        mode = path.stat().st_mode
    except FileNotFoundError:
        raise InputError(pattern, "", "no such file") from None
    except OSError as error:  # a symlink loop, a permission refused on the way
        raise InputError(pattern, "", f"cannot read the file: {error.strerror or error}") from None
    if stat.S_ISDIR(mode):
        raise InputError(pattern, "", "a directory, not a file: name its files, or a glob such as DIR/*.parquet")
    if not stat.S_ISREG(mode):
        raise InputError(pattern, "", "not a regular file (a device, socket or pipe)")


__all__ = [
    "FORMATS",
    "READ_SUFFIXES",
    "WRITE_SUFFIXES",
    "TimeSeries",
    "expand_paths",
    "path_text",
    "read_series",
    "write_series",
]
