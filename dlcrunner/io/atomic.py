"""Atomic file writes: a temporary file beside the target, renamed onto it when complete.

A reader never sees half a file, and a write that fails leaves the old file (or none) and no
temporary file. The file gets the mode a plain ``open`` would give (``0o666`` less the umask,
0644 typically), not ``mkstemp``'s private 0600: results are meant to be shared.
"""

from __future__ import annotations

import errno
import os
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

TEMPORARY_SUFFIX = ".tmp"
"""Suffix of the temporary file beside the target (``.<name>.<random>.tmp``) [-]."""

NEW_FILE_MODE = 0o666
"""Mode of a new file before the umask, as ``open`` creates it [-]."""


def current_umask() -> int:
    """The process's umask (read by setting it and putting it back) [-]."""
    mask = os.umask(0o077)
    os.umask(mask)
    return mask


@contextmanager
def replacing(path: Path) -> Iterator[Path]:
    """A temporary file beside ``path`` to write, renamed onto ``path`` when the block succeeds.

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
    path.parent.mkdir(parents=True, exist_ok=True)
    try:
        handle, temporary = tempfile.mkstemp(prefix=f".{path.name}.", suffix=TEMPORARY_SUFFIX, dir=path.parent)
    except OSError as error:  # name the file the user asked for, not the temporary one
        raise OSError(error.errno, error.strerror, str(path)) from None
    try:
        try:
            os.fchmod(handle, NEW_FILE_MODE & ~current_umask())
        finally:
            os.close(handle)
        yield Path(temporary)
        os.replace(temporary, path)
    except OSError as error:
        Path(temporary).unlink(missing_ok=True)
        if error.filename is None or error.filename == temporary:  # a full disk: name the file being written
            raise OSError(error.errno, error.strerror, str(path)) from None
        raise
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


TEMPORARY_TRIES = 8
"""Random temporary names :func:`write_atomically` tries before it gives up (one is taken only when another
writer, or a killed one's leftover, has that very name) [-]."""


def write_atomically(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` as :func:`replacing` does, in one call: the file a job record or a part is.

    The same contract (a reader never sees half a file; a failed write leaves the old file or none and no
    temporary file; the mode a plain ``open`` gives; an ``OSError`` names ``path``) with less CPU (a job
    record: 0.28 ms instead of 0.39–0.42, alternated, beside the test suite): the temporary file is created with
    ``os.open(O_CREAT | O_EXCL, 0o666)``, whose mode the kernel filters through the umask itself, so
    neither ``mkstemp``'s 0600 nor its ``fchmod`` and umask reads are needed, and the folder is made only
    when the first try finds it missing.

    Parameters
    ----------
    path : Path
        File to write; its folder is created when missing [-].
    data : bytes
        The file's content [-].
    """
    path = Path(path)
    flags = os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_BINARY", 0)
    for attempt in range(TEMPORARY_TRIES):
        # random, not pid + counter: writers on other hosts of a shared folder have the same pids
        temporary = path.parent / f".{path.name}.{os.urandom(6).hex()}{TEMPORARY_SUFFIX}"
        try:
            handle = os.open(temporary, flags, NEW_FILE_MODE)
            break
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
    else:
        raise OSError(errno.EEXIST, f"no free temporary name after {TEMPORARY_TRIES} tries", str(path))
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
