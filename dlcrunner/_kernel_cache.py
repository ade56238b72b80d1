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
    from dlcrunner.io.atomic import replacing

    arrays = compute()
    try:  # whole or not at all, for a concurrent worker reading it; no temporary left when it fails
        with replacing(path) as temporary, open(temporary, "wb") as stream:
            np.savez(stream, **arrays)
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


KERNEL_ENTRY_POINTS = ("simulate_loop", "simulate_loop_recording")
"""The time loops (``simulation/kernel.py``): compiled last, with everything they call inlined."""


class CompileWatch:
    """Counts numba compiles (cache misses) while installed, and calls back as they go.

    ``on_start()`` is called once, at the first compile; then, from a helper thread every
    ``interval`` seconds while a compile runs, ``on_progress(functions, elapsed, name)`` with the
    functions compiled so far [-], the time since the first compile started [s] and the name of
    the function being compiled (numba compiles a caller's callees first, the caller last: the
    time loop ``simulate_loop`` takes the longest, as it is optimised with everything inlined);
    and ``on_done(functions, elapsed)`` once the time loop (:data:`KERNEL_ENTRY_POINTS`) is compiled,
    or numba has been idle for :attr:`IDLE` seconds after other compiles, or when the watch ends.
    Cache loads are not compiles: with a warm cache no callback is called. Used as a context
    manager around a command's simulations.

    Parameters
    ----------
    on_start : callable
        Called at the first compile [-].
    on_progress : callable
        Called with (functions compiled [-], elapsed [s], function being compiled) [-].
    on_done : callable
        Called with (functions compiled [-], elapsed [s]) after each burst of compiles [-].
    interval : float
        Time between progress calls [s].
    """

    IDLE = 10.0
    """Time without a compile after which a burst of compiles that is not the time loop counts as done [s]."""

    def __init__(
        self,
        on_start: Callable[[], None],
        on_progress: Callable[[int, float, str], None],
        on_done: Callable[[int, float], None],
        interval: float = 5.0,
    ):
        import threading

        self.on_start, self.on_progress, self.on_done, self.interval = on_start, on_progress, on_done, interval
        self.functions = 0  # compiles finished [-]
        self.started: float | None = None  # time.monotonic() of the first compile [s]
        self._compiling: list[str] = []  # the functions being compiled, outermost first
        self._last_event = 0.0  # time.monotonic() of the last start or end of a compile [s]
        self._last_outer = ""  # the last function compiled at the outermost level
        self._reported = 0  # self.functions at the last on_done [-]
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._listener = None

    @property
    def elapsed(self) -> float:
        """Time since the first compile started [s]; 0 when nothing was compiled."""
        import time

        return 0.0 if self.started is None else time.monotonic() - self.started

    def _begin(self, name: str) -> None:
        import threading
        import time

        with self._lock:
            self._last_event = time.monotonic()
            self._compiling.append(name)
            first = self.started is None
            if first:
                self.started = self._last_event
        if first:
            self.on_start()
            self._thread = threading.Thread(target=self._tick, name="dlcrunner-compile-progress", daemon=True)
            self._thread.start()

    def _finish(self) -> None:
        import time

        with self._lock:
            self._last_event = time.monotonic()
            if self._compiling:
                name = self._compiling.pop()
                if not self._compiling:
                    self._last_outer = name
            self.functions += 1

    def _report_done(self) -> None:
        with self._lock:
            due = self.functions > self._reported and not self._compiling
            self._reported = self.functions if due else self._reported
        if due:
            self.on_done(self.functions, self.elapsed)

    def _tick(self) -> None:
        import time

        last_progress = time.monotonic()
        while not self._stop.wait(min(0.25, self.interval)):
            now = time.monotonic()
            with self._lock:
                compiling = self._compiling[-1] if self._compiling else None
                idle = now - self._last_event
                kernel_done = self._last_outer in KERNEL_ENTRY_POINTS
            if compiling is not None and now - last_progress >= self.interval:
                last_progress = now
                self.on_progress(self.functions, self.elapsed, compiling)
            elif compiling is None and (kernel_done or idle >= self.IDLE):
                self._report_done()

    def __enter__(self) -> CompileWatch:
        from numba.core import event

        watch = self

        class _Listener(event.Listener):
            def on_start(self, event_):
                function = getattr(event_.data.get("dispatcher"), "py_func", None)
                watch._begin(getattr(function, "__name__", "?"))

            def on_end(self, _event):
                watch._finish()

        self._listener = _Listener()
        event.register("numba:compile", self._listener)
        return self

    def __exit__(self, *exc) -> None:
        from numba.core import event

        event.unregister("numba:compile", self._listener)
        self._stop.set()
        if self._thread is not None:
            self._thread.join()
        self._report_done()
