"""One ``dlc run`` per campaign folder: an exclusive lock on ``OUTDIR/.dlcrunner.lock`` naming its holder.

Two runs on one folder would write the same job records and stage the same result set at once
(the second removing the first's staging folder mid-write: a set with ``lifetime``, ``del``, …
missing). The lock is the kernel's ``flock(2)`` on the lock file, taken without blocking:

* it is released by the kernel when its process ends, however it ends (``kill -9`` included),
  so a lock is never left behind and there is no stale-lock guessing (a pid file would need it);
* the holder writes ``host pid start-time`` into the file once it holds the lock, so a refused run
  names who holds the folder; the file is opened without truncation, so a refused opener never
  erases that line;
* the holder removes the file as it ends (still holding it); a process that locked the file just
  before it was removed sees that the path names another file now and starts again, so two
  processes never hold two files of one path;
* on Linux, NFS clients map ``flock`` onto the server's byte-range locks, so the lock also holds
  across the machines of a cluster sharing the folder.

Why not the ``filelock`` package (evaluated: 4.7): its native lock is the same ``flock``, but its
lock file records no holder (a refused run could not say who holds the folder), and it costs
46-48 ms of import (``python -X importtime``) in a command whose start-up is measured in
``make bench``; the 40 lines here need the standard library only.
"""

from __future__ import annotations

import contextlib
import os
import socket
import time
from collections.abc import Callable, Iterator
from pathlib import Path

from dlcrunner.errors import InputError
from dlcrunner.results import LOCK_FILE

__all__ = ["LOCK_FILE", "WAIT_POLL", "holder_text", "lock_path", "outdir_lock"]

WAIT_POLL = 0.5
"""Interval at which a run started with ``--wait`` tries the lock again [s]."""


def lock_path(outdir: Path) -> Path:
    """Where the lock of campaign folder ``outdir`` lives."""
    return Path(outdir) / LOCK_FILE


def holder_text() -> str:
    """How this process names itself in the lock file: ``host pid since <UTC time>``."""
    since = time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())
    return f"host {socket.gethostname()} pid {os.getpid()} since {since}"


def _try_lock(descriptor: int) -> bool:
    import fcntl

    try:
        fcntl.flock(descriptor, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        return False
    return True


def _holder(descriptor: int) -> str:
    """The holder line of a locked file (read through our own descriptor, without the lock)."""
    try:
        text = os.pread(descriptor, 4096, 0).decode(errors="replace").strip()
    except OSError:
        text = ""
    return text or "a process that has not written its name yet"


@contextlib.contextmanager
def outdir_lock(
    outdir: Path, *, wait: bool = False, on_wait: Callable[[str], None] | None = None, command: str = "dlc run"
) -> Iterator[Path]:
    """Hold ``outdir``'s lock for the block; refuse, or wait, while another process holds it.

    Parameters
    ----------
    outdir : Path
        Campaign folder; created when missing [-].
    wait : bool
        Wait (polling every :data:`WAIT_POLL`) until the holder ends instead of refusing [-].
    on_wait : callable, optional
        Called once, with the holder's line, when the lock is held by another process and ``wait`` [-].
    command : str
        The command that takes the lock, for the refusal; only ``dlc run`` offers ``--wait`` [-].

    Yields
    ------
    Path
        The lock file, removed when the block ends [-].

    Raises
    ------
    InputError
        Another process holds the folder (naming its host and pid) and ``wait`` is false; or the
        folder cannot be created or the lock file not opened.
    """
    path = lock_path(outdir)
    told = False
    while True:
        descriptor = _open(path, outdir)
        try:
            locked = _try_lock(descriptor)
            if locked and _same_file(descriptor, path):
                break
        except BaseException:
            os.close(descriptor)
            raise
        holder = _holder(descriptor)
        os.close(descriptor)
        if locked:  # the file was removed by its holder as it ended: try the new one
            continue
        if not wait:
            hint = ", or add --wait to start when it has" if command == "dlc run" else ""
            raise InputError(
                str(outdir), "", f"another `{command}` is using this folder ({holder}); wait for it to end{hint}"
            )
        if on_wait and not told:
            on_wait(holder)
            told = True
        time.sleep(WAIT_POLL)
    try:
        os.ftruncate(descriptor, 0)
        os.pwrite(descriptor, (holder_text() + "\n").encode(), 0)
        yield path
    finally:
        path.unlink(missing_ok=True)  # still locked: whoever opens the path from now on gets a new file
        os.close(descriptor)  # releases the lock


def _open(path: Path, outdir: Path) -> int:
    import errno

    try:
        Path(outdir).mkdir(parents=True, exist_ok=True)
        # no O_TRUNC: keep the holder's line; no link followed: the holder truncates and writes the file it
        # opened, and a link planted at the lock's name would have it overwrite the file the link names
        return os.open(path, os.O_RDWR | os.O_CREAT | os.O_NOFOLLOW, 0o644)
    except (FileExistsError, NotADirectoryError):
        raise InputError(str(outdir), "", "exists and is not a folder: give another -o/--outdir") from None
    except OSError as error:
        if error.errno == errno.ELOOP:
            raise InputError(str(path), "", "is a symbolic link, not dlc run's lock file: remove it") from None
        reason = f"cannot take the campaign folder's lock: {error.strerror or error}"
        raise InputError(str(outdir), "", reason) from None


def _same_file(descriptor: int, path: Path) -> bool:
    """Whether ``path`` still names the file of ``descriptor`` (a holder removes it as it ends)."""
    try:
        named = os.stat(path)
    except FileNotFoundError:
        return False
    opened = os.fstat(descriptor)
    return (named.st_dev, named.st_ino) == (opened.st_dev, opened.st_ino)
