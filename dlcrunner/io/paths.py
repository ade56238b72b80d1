"""File names as text."""

from __future__ import annotations

from pathlib import Path


def path_text(path: Path | str) -> str:
    """A file name as text every writer takes: a byte that is not UTF-8 written ``\\xff``.

    Python keeps such a byte of a name from the command line as a lone surrogate
    (``surrogateescape``), which Arrow, Parquet metadata and strict UTF-8 streams refuse; here it
    becomes its escape, so messages, job sources and result columns name the file readably.

    Parameters
    ----------
    path : Path or str
        A file name [-].

    Returns
    -------
    str
        The name, valid UTF-8 [-].
    """
    return str(path).encode("utf-8", "surrogateescape").decode("utf-8", "backslashreplace")
