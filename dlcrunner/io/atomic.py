"""Atomic file writes: a temporary file beside the target, renamed onto it when complete.

A reader never sees half a file, and a write that fails leaves the old file (or none) and no
temporary file. The file gets the mode a plain ``open`` would give (``0o666`` less the umask,
0644 typically), not ``mkstemp``'s private 0600: results are meant to be shared.
"""

from __future__ import annotations

import errno
import os
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

TEMPORARY_SUFFIX = ".tmp"
"""Suffix of the temporary file beside the target (``.<name>.<random>.tmp``) [-]."""

NEW_FILE_MODE = 0o666
"""Mode of a new file before the umask, as ``open`` creates it [-]."""


@contextmanager
def replacing(path: Path) -> Iterator[Path]:
    """A temporary file beside ``path`` to write, renamed onto ``path`` when the block succeeds.

    For writers that stream into a file of their own (Parquet, a box's arrays); a job record or a part,
    whose bytes are ready, takes :func:`write_atomically`. Both make their temporary file with
    :func:`open_temporary`.

    Parameters
    ----------
    path : Path
        File to write; its folder is created when missing [-].

    Yields
    ------
    Path
        The (empty, closed) temporary file, already with the umask's mode [-]; it is removed when
        the block raises. An ``OSError`` of the temporary file or of no file (``ENOSPC`` from a write)
        is raised again naming ``path``, the file the caller asked for.
    """
    path = Path(path)
    handle, temporary = open_temporary(path)
    os.close(handle)
    try:
        yield temporary
        os.replace(temporary, path)
    except OSError as error:
        temporary.unlink(missing_ok=True)
        if error.filename is None or error.filename == str(temporary):  # a full disk: name the file being written
            raise OSError(error.errno, error.strerror, str(path)) from None
        raise
    except BaseException:
        temporary.unlink(missing_ok=True)
        raise


TEMPORARY_TRIES = 8
"""Random temporary names :func:`open_temporary` tries before it gives up (one is taken only when another
writer, or a killed one's leftover, has that very name) [-]."""


def open_temporary(path: Path) -> tuple[int, Path]:
    """A new temporary file beside ``path``, open for writing: its descriptor and its path.

    Created with ``os.open(O_CREAT | O_EXCL, 0o666)``, whose mode the kernel filters through the umask
    itself (the mode a plain ``open`` gives, not ``mkstemp``'s 0600 and its ``fchmod``), under a random
    name (``.<name>.<12 hex digits>.tmp``; random, not pid and counter: writers on other hosts of a
    shared folder have the same pids; a name taken is never opened). The folder is made only when the
    first try finds it missing. An ``OSError`` names ``path``, the file the caller asked for.
    """
    path = Path(path)
    flags = os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_BINARY", 0)
    for attempt in range(TEMPORARY_TRIES):
        temporary = path.parent / f".{path.name}.{os.urandom(6).hex()}{TEMPORARY_SUFFIX}"
        try:
            return os.open(temporary, flags, NEW_FILE_MODE), temporary
        except FileNotFoundError:
            if attempt > 0:  # the folder was made, and is gone again
                raise OSError(errno.ENOENT, os.strerror(errno.ENOENT), str(path)) from None
            try:
                path.parent.mkdir(parents=True, exist_ok=True)
            except OSError as error:
                raise OSError(error.errno, error.strerror, str(path)) from None
        except FileExistsError:
            continue
        except OSError as error:  # name the file the user asked for, not the temporary one
            raise OSError(error.errno, error.strerror, str(path)) from None
    raise OSError(errno.EEXIST, f"no free temporary name after {TEMPORARY_TRIES} tries", str(path))


def write_atomically(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` as :func:`replacing` does, in one call: the file a job record or a part is.

    The same contract (a reader never sees half a file; a failed write leaves the old file or none and no
    temporary file; the mode a plain ``open`` gives; an ``OSError`` names ``path``) and the same temporary
    file (:func:`open_temporary`), written with ``os.write`` (a job record: 0.28 ms of CPU instead of
    0.39–0.42 through ``mkstemp``, ``fchmod`` and a Python file, alternated, beside the test suite).

    Parameters
    ----------
    path : Path
        File to write; its folder is created when missing [-].
    data : bytes
        The file's content [-].
    """
    path = Path(path)
    handle, temporary = open_temporary(path)
    try:
        try:
            view = memoryview(data)
            while view:  # os.write may write less than asked (a signal, a pipe-like file system)
                view = view[os.write(handle, view) :]
        finally:
            os.close(handle)
        os.replace(temporary, path)
    except OSError as error:
        temporary.unlink(missing_ok=True)
        raise OSError(error.errno, error.strerror, str(path)) from None
    except BaseException:
        temporary.unlink(missing_ok=True)
        raise
