"""Whether this machine's numba cache already holds the compiled simulation kernel.

Lives beside the kernel (not in :mod:`dlcrunner._kernel_cache`, which the rooms import for their array
caches) so that asking the question does not make the cache module depend on the kernel that depends
on it.
"""

from __future__ import annotations

from dlcrunner.simulation.kernel import simulate_loop

__all__ = ["kernel_compiled"]


def kernel_compiled() -> bool | None:
    """Whether numba's cache holds the compiled time loop for this kernel source.

    Reads the cache index of :func:`dlcrunner.simulation.kernel.simulate_loop` (numba's own
    ``.nbi`` file, in :func:`dlcrunner._kernel_cache.cache_folder`): ``False`` when it has no
    compiled overload, so the next simulation compiles the kernel (about a minute on one core).
    ``None`` when numba's cache cannot be read this way (another numba version's internals): then
    nothing is said in advance and :class:`dlcrunner._kernel_cache.CompileWatch` still reports a
    compile when it starts.
    """
    try:
        return bool(simulate_loop._cache._cache_file._load_index())
    except Exception:  # noqa: BLE001 (numba internals; a wrong guess only loses the early notice)
        return None
