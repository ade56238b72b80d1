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


def file_problem(path: Path) -> str | None:
    """Why ``path`` cannot be read as a regular file, in words; None when it can.

    Parameters
    ----------
    path : Path
        A file name [-].

    Returns
    -------
    str or None
        ``"not found"``, ``"a directory, not a file"``, ``"a symbolic link loop"``, … [-].
    """
    import errno
    import stat

    try:
        mode = path.stat().st_mode
    except FileNotFoundError:
        return "a symbolic link to a missing file" if path.is_symlink() else "not found"
    except OSError as error:  # a symlink loop, a permission refused on the way, a name too long
        if error.errno == errno.ELOOP:
            return "a symbolic link loop, not a file"
        return f"cannot be read: {error.strerror or error}"
    if stat.S_ISDIR(mode):
        return "a directory, not a file"
    if not stat.S_ISREG(mode):
        return "not a regular file (a device, socket or pipe)"
    return None
