"""Where numba caches the compiled kernel: a folder keyed by the kernel's own source.

numba caches each compiled function by its own file only: a cached time loop that inlined a
room's step would survive an edit of that room and run the old code. So the cache folder is keyed
by a digest of every kernel module's source (the rooms, the numerics, the glue, the glossary),
and any edit gives a fresh cache. The folder is ``$DLCRUNNER_CACHE_DIR`` (or
``$NUMBA_CACHE_DIR``, or the user's cache folder ``~/.cache/dlcrunner``) ``/numba-<digest>``;
when it cannot be written, numba's own default (``__pycache__`` beside the sources) is kept.
"""

from __future__ import annotations

import functools
import hashlib
import os
import sys
import tempfile
import zipfile
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # numpy is imported where used: `dlc` sets its BLAS thread count before numpy loads
    import numpy as np

KERNEL_PACKAGES = ("aero", "control", "drivetrain", "generator", "grid", "numerics", "simulation", "structure", "wind")
KERNEL_MODULES = ("channels.py", "status.py")


def kernel_source_digest(root: Path | None = None) -> str:
    """SHA-256 (16 hex digits) of the kernel modules' file names and bytes."""
    root = root or Path(__file__).resolve().parent
    digest = hashlib.sha256()
    files = [root / name for name in KERNEL_MODULES]
    for package in KERNEL_PACKAGES:
        files.extend(sorted((root / package).glob("*.py")))
    for path in files:
        digest.update(path.relative_to(root).as_posix().encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


def cache_folder() -> Path:
    """The numba cache folder of this kernel source."""
    base = os.environ.get("DLCRUNNER_CACHE_DIR") or os.environ.get("NUMBA_CACHE_DIR")
    if base:
        root = Path(base)
    else:
        root = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "dlcrunner"
    return root / f"numba-{kernel_source_digest()}"


def configure_numba_cache() -> Path | None:
    """Point numba's cache at :func:`cache_folder` before any kernel function is compiled.

    Returns the folder, or ``None`` when it cannot be created (numba's default is then kept).
    """
    folder = cache_folder()
    os.environ.setdefault("DLCRUNNER_CACHE_DIR", str(folder.parent))  # worker processes use the same
    try:
        folder.mkdir(parents=True, exist_ok=True)
        probe = folder / f".probe-{os.getpid()}"
        probe.write_bytes(b"")
        probe.unlink()
    except OSError:
        return None
    if "numba" in sys.modules:
        from numba.core import config

        config.CACHE_DIR = str(folder)
    else:
        os.environ["NUMBA_CACHE_DIR"] = str(folder)
    return folder


@functools.lru_cache(maxsize=1)
def _installed_digest() -> str:
    return kernel_source_digest()


def table_cache_folder() -> Path:
    """Folder of the cached tables (the BEM coefficient tables) of this kernel source: beside the numba cache."""
    return cache_folder().parent / f"tables-{_installed_digest()}"


def cached_arrays(key: str, compute: Callable[[], dict[str, np.ndarray]]) -> dict[str, np.ndarray]:
    """Arrays computed once per machine: read from ``table_cache_folder()/<key>.npz`` or computed and stored.

    The caller's ``key`` must digest every input of ``compute``; the folder adds the kernel source,
    so an edit of the code that computes the arrays computes them afresh. A cache that cannot be
    read or written (read-only home, a file cut short) is ignored: the arrays are then computed.

    Parameters
    ----------
    key : str
        Hex digest of the inputs [-].
    compute : callable
        Returns the arrays by name [-].
    """
    import numpy as np

    path = table_cache_folder() / f"{key}.npz"
    try:
        with np.load(path, allow_pickle=False) as stored:
            return {name: stored[name] for name in stored.files}
    except (OSError, ValueError, EOFError, zipfile.BadZipFile):
        pass
    arrays = compute()
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        handle, temporary = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
        with os.fdopen(handle, "wb") as stream:
            np.savez(stream, **arrays)
        os.replace(temporary, path)  # whole or not at all, for a concurrent worker reading it
    except OSError:
        pass
    return arrays


def digest_of(*parts) -> str:
    """SHA-256 (32 hex digits) of arrays (dtype, shape, bytes) and plain values (their repr)."""
    import numpy as np

    digest = hashlib.sha256()
    for part in parts:
        if isinstance(part, np.ndarray):
            digest.update(f"{part.dtype.str}{part.shape}".encode())
            digest.update(np.ascontiguousarray(part).tobytes())
        else:
            digest.update(repr(part).encode())
        digest.update(b"|")
    return digest.hexdigest()[:32]
