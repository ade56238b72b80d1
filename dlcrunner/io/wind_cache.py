"""The campaign's turbulence-box cache: one ``.npz`` per content key, written atomically.

Layout under the cache folder (``OUTDIR/wind_cache`` for a campaign)::

    boxes/<key>.npz      u, v, w (float32, time-ordered), the box's scalars and its key fields (JSON)
    stencils/<key>.npz   a Mann stencil (float32), its expected covariance sums (float64) and its scalars

The JSON header of each file holds the SHA-256 of its arrays (:func:`arrays_checksum`), verified on
every read: an entry whose values changed on disk is not used but made again, with a
:class:`CacheEntryWarning` (the zip's own CRC only guards against a damaged file, not a rewritten one).

Each file is written to a temporary name beside it and renamed when complete
(:func:`dlcrunner.io.atomic.replacing`), so a concurrent reader sees a whole file or none, and two
workers writing the same key write the same bytes. A file that cannot be read (missing, cut
short by a full disk, another version) is a cache miss: the caller regenerates. A cache that
cannot be written is skipped: the box is still used, only not kept.

Workers that need the same missing entry at once (the variants of a case start together on the
workers) would each generate it: :func:`claim_entry` lets the first one generate it while the
others wait for its file, through a claim file ``.<key>.npz.claim.tmp`` beside the entry (one
left behind by a killed process is removed by the next waiter, and by the campaign's housekeeping).
"""

from __future__ import annotations

import errno
import hashlib
import json
import os
import socket
import tempfile
import time
import warnings
import zipfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from dlcrunner.io.atomic import TEMPORARY_SUFFIX, replacing

__all__ = [
    "BOX_FOLDER",
    "CLAIM_WAIT",
    "CacheEntryWarning",
    "STENCIL_FOLDER",
    "claim_entry",
    "entry_path",
    "evict_entries",
    "read_box_entry",
    "read_stencil",
    "user_cache_folder",
    "write_box_entry",
    "write_stencil",
]

BOX_FOLDER = "boxes"
STENCIL_FOLDER = "stencils"
_MISSES = (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile, json.JSONDecodeError)


def user_cache_folder() -> Path:
    """The user's dlcrunner cache for wind stencils outside a campaign (``dlc wind``): ``$DLCRUNNER_CACHE_DIR/wind``.

    ``$DLCRUNNER_CACHE_DIR`` defaults to ``$XDG_CACHE_HOME/dlcrunner`` or ``~/.cache/dlcrunner``,
    as for the compiled kernel.
    """
    import os

    base = os.environ.get("DLCRUNNER_CACHE_DIR")
    root = Path(base) if base else Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "dlcrunner"
    return root / "wind"


CLAIM_WAIT = 120.0
"""Longest wait for another process's claim, and the age after which a claim counts as left behind [s]."""

CLAIM_POLL = 0.01
"""Interval at which a waiting process looks whether a claim ended [s]."""


@contextmanager
def claim_entry(folder: Path, kind: str, key: str, wait: float = CLAIM_WAIT) -> Iterator[bool]:
    """Hold the claim on generating the entry ``key`` of ``kind`` (:data:`BOX_FOLDER`, :data:`STENCIL_FOLDER`).

    Parameters
    ----------
    folder : Path
        The cache folder [-].
    kind : str
        Sub-folder of the entry [-].
    key : str
        Content key [-].
    wait : float
        Longest wait for another process's claim [s].

    Yields
    ------
    bool
        Whether this process holds the claim (released when the block ends). The caller reads the
        entry again inside the block and generates it only if it is still missing: after waiting
        for another holder, the entry is normally there. False (no claim: generate without one)
        when the cache cannot hold a claim (read-only, full, a file in the way, no hard links) or
        a live holder kept its claim longer than ``wait``.

    Notes
    -----
    The claim ``.<key>.npz.claim.tmp`` beside the entry holds its holder's host and process id. It
    is written to a temporary file first and linked to its name (``os.link`` fails if the name
    exists: atomic on local file systems and NFS), so a claim is never seen empty. A claim counts
    as left behind, and a waiter removes it and claims anew, when its holder on this host is no
    longer running or when it is older than :data:`CLAIM_WAIT` (a killed ``dlc sim`` or a worker on
    another host; the campaign's housekeeping removes the claims in ``OUTDIR/wind_cache`` too).
    Generating an entry twice is never wrong (a key's entry is the same bytes wherever it is made),
    only wasted work: every failure here falls back to it.
    """
    claim = Path(folder) / kind / f".{key}.npz.claim{TEMPORARY_SUFFIX}"
    held = _take_claim(claim, time.monotonic() + wait)
    try:
        yield held
    finally:
        if held:
            claim.unlink(missing_ok=True)


def _take_claim(claim: Path, deadline: float) -> bool:
    """Create ``claim``, waiting for (or removing, when left behind) another one; False when it cannot."""
    while True:
        try:
            _create_claim(claim)
            return True
        except FileExistsError:
            pass
        except OSError:
            return False
        if not _claim_ended(claim, deadline):
            return False


def _create_claim(claim: Path) -> None:
    """Write the holder's host and pid to a temporary file and link it to ``claim`` (FileExistsError if taken)."""
    try:
        claim.parent.mkdir(parents=True, exist_ok=True)
    except FileExistsError:  # a file where the folder should be: no claim can be made
        raise NotADirectoryError(errno.ENOTDIR, "not a folder", str(claim.parent)) from None
    handle, temporary = tempfile.mkstemp(prefix=f"{claim.name}.", suffix=TEMPORARY_SUFFIX, dir=claim.parent)
    try:
        with os.fdopen(handle, "w") as stream:
            stream.write(f"{socket.gethostname()} {os.getpid()}")
        os.link(temporary, claim)
    finally:
        try:
            os.unlink(temporary)
        except OSError:  # the claim (if linked) is this process's all the same; the housekeeping takes this
            pass


def _claim_ended(claim: Path, deadline: float) -> bool:
    """Wait until ``claim`` is gone (True), is left behind (removed; True), or ``deadline`` passes (False)."""
    while True:
        try:
            status = claim.stat()
        except FileNotFoundError:
            return True
        except OSError:
            return False
        try:
            host, pid = claim.read_text().split()
        except FileNotFoundError:
            return True
        except (OSError, ValueError):  # not a claim this code wrote: only its age tells
            host, pid = "", ""
        dead = host == socket.gethostname() and pid.isdigit() and not process_alive(int(pid))
        if dead or time.time() - status.st_mtime > CLAIM_WAIT:
            return _remove_if_same(claim, status)
        if time.monotonic() >= deadline:
            return False
        time.sleep(CLAIM_POLL)


def _remove_if_same(claim: Path, status: os.stat_result) -> bool:
    """Remove a left-behind claim unless a new holder replaced it; False when it cannot be removed."""
    try:
        if os.stat(claim).st_ino == status.st_ino:
            claim.unlink()
    except FileNotFoundError:
        return True
    except OSError:  # not this user's to remove: no claim to be had, generate without one
        return False
    return True


def process_alive(pid: int) -> bool:
    """Whether a process of this id runs on this machine (another user's counts) [-]."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:  # exists, another user's
        return True
    return True


class CacheEntryWarning(UserWarning):
    """A cache entry whose arrays do not match the checksum written with them: it is made again."""


def arrays_checksum(arrays: dict[str, np.ndarray]) -> str:
    """SHA-256 of named arrays: each name, dtype, shape and bytes, in name order [-]."""
    digest = hashlib.sha256()
    for name in sorted(arrays):
        array = np.ascontiguousarray(arrays[name])
        digest.update(f"{name}:{array.dtype.str}:{array.shape};".encode())
        digest.update(memoryview(array).cast("B"))
    return digest.hexdigest()


def _write(path: Path, arrays: dict[str, np.ndarray], header: dict) -> bool:
    """Write ``arrays`` and ``header`` (JSON, with the arrays' :func:`arrays_checksum`) atomically."""
    text = json.dumps({**header, "checksum": arrays_checksum(arrays)}, default=float)
    try:
        with replacing(path) as temporary, open(temporary, "wb") as handle:
            np.savez(handle, **arrays, header=text)
    except OSError:
        return False
    return True


def _read(
    path: Path, key: str, names: tuple[str, ...], dtypes: dict | None = None
) -> tuple[dict, list[np.ndarray]] | None:
    """The JSON header and arrays ``names`` (float32 unless ``dtypes`` says) of a cache file, or None.

    None when it is missing or unreadable.

    An entry whose arrays do not match the checksum written with them (changed on disk, or written
    without one) is a miss too, with a :class:`CacheEntryWarning` naming the file: it is made again.
    """
    if not path.is_file():
        return None
    try:
        with np.load(path, allow_pickle=False) as data:
            header = json.loads(str(data["header"]))
            stored = {name: data[name] for name in names}
    except _MISSES:
        return None
    if not isinstance(header, dict) or header.get("key") != key:
        return None
    if header.get("checksum") != arrays_checksum(stored):
        why = "has no checksum (an older dlcrunner's)" if "checksum" not in header else "does not match its checksum"
        warnings.warn(CacheEntryWarning(f"{path}: the cached wind {why}; it is made again"), stacklevel=3)
        return None
    _touch(path)
    dtypes = dtypes or {}
    return header, [np.ascontiguousarray(stored[name], dtype=dtypes.get(name, np.float32)) for name in names]


def _touch(path: Path) -> None:
    """Mark an entry as just used: its modification time is its last use (atime is often not kept)."""
    try:
        os.utime(path)
    except OSError:  # a read-only or another user's cache: it is still read, only its age is not renewed
        pass


def evict_entries(folder: Path, limit: int, keep: Path | None = None) -> list[Path]:
    """Remove the least recently used entries of a cache folder until its entries hold at most ``limit`` bytes.

    Parameters
    ----------
    folder : Path
        The cache folder (its :data:`BOX_FOLDER` and :data:`STENCIL_FOLDER` entries count) [-].
    limit : int
        Largest total size of the entries [B].
    keep : Path, optional
        An entry never removed here (the one just written, in use), even if it alone exceeds ``limit`` [-].

    Returns
    -------
    list of Path
        The entries removed, least recently used first [-].

    Notes
    -----
    The last use of an entry is its modification time, renewed on every read (:func:`_touch`); ties
    go by name, so the order does not depend on the listing. Another process may be evicting too:
    an entry already gone is counted as removed. A process that still reads a removed entry reads
    it whole (an open file outlives its name); one that looks for it later makes it again.
    """
    entries = []
    for kind in (BOX_FOLDER, STENCIL_FOLDER):
        for path in (Path(folder) / kind).glob("*.npz"):
            try:
                status = path.stat()
            except OSError:
                continue
            entries.append((status.st_mtime_ns, path.name, path, status.st_size))
    total = sum(entry[3] for entry in entries)
    removed = []
    for _, _, path, size in sorted(entries):
        if total <= limit:
            break
        if keep is not None and path == Path(keep):
            continue
        try:
            path.unlink()
        except FileNotFoundError:
            pass
        except OSError:  # not ours to remove
            continue
        total -= size
        removed.append(path)
    return removed


def entry_path(folder: Path, kind: str, key: str) -> Path:
    """The file of the entry ``key`` of ``kind`` (:data:`BOX_FOLDER`, :data:`STENCIL_FOLDER`)."""
    return Path(folder) / kind / f"{key}.npz"


def write_box_entry(folder: Path, key: str, box, fields: dict) -> bool:
    """Keep ``box`` (a :class:`dlcrunner.wind.box.TurbulenceBox`) under ``key``; False when it cannot."""
    scalars = {name: getattr(box, name) for name in ("time_step", "y0", "z0", "dy", "dz", "periodic")}
    header = {"key": key, "fields": fields, "scalars": scalars, "metadata": box.metadata}
    return _write(Path(folder) / BOX_FOLDER / f"{key}.npz", {"u": box.u, "v": box.v, "w": box.w}, header)


def read_box_entry(folder: Path, key: str):
    """The box kept under ``key``, or None (missing or unreadable)."""
    from dlcrunner.wind.box import TurbulenceBox

    content = _read(Path(folder) / BOX_FOLDER / f"{key}.npz", key, ("u", "v", "w"))
    if content is None:
        return None
    header, arrays = content
    if not (arrays[0].shape == arrays[1].shape == arrays[2].shape):
        return None
    return TurbulenceBox(*arrays, **header["scalars"], metadata=header["metadata"])


def write_stencil(folder: Path, key: str, stencil) -> bool:
    """Keep a whole Mann stencil under ``key``; False when it cannot."""
    header = {
        "key": key,
        "grid": stencil.grid._asdict(),
        "parameters": stencil.parameters._asdict(),
        "high_frequency": stencil.high_frequency,
    }
    arrays = {"matrix": stencil.matrix, "sums": stencil.sums}
    return _write(Path(folder) / STENCIL_FOLDER / f"{key}.npz", arrays, header)


def read_stencil(folder: Path, key: str):
    """The Mann stencil kept under ``key``, or None."""
    from dlcrunner.wind.box import BoxGrid
    from dlcrunner.wind.mann import MannParameters, MannStencil

    content = _read(Path(folder) / STENCIL_FOLDER / f"{key}.npz", key, ("matrix", "sums"), {"sums": np.float64})
    if content is None:
        return None
    header, (matrix, sums) = content
    try:
        grid = BoxGrid(**header["grid"])
        parameters = MannParameters(**header["parameters"])
        high_frequency = bool(header["high_frequency"])
    except (KeyError, TypeError):
        return None
    if matrix.shape != (3, 3, grid.nx // 2 + 1, grid.ny, grid.nz) or sums.shape != (3, 3):
        return None
    return MannStencil(matrix, grid, parameters, high_frequency, sums)
