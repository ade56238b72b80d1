"""Turbulence-box generation speed and peak memory, one fresh process per grid (``make bench`` calls it).

``python benchmarks/wind_box.py MODEL NX NY NZ`` prints one JSON line: the stencil build (cold),
its reload from the disk cache, the best of 3 box generations with the stencil cached in memory,
and the process's peak resident memory (``resource.getrusage``) and the peak of numpy's traced
allocations (``tracemalloc``), for a 600 s box of the NREL 5 MW rotor at 10 m/s, TI 10 %, on
one core.
"""

from __future__ import annotations

import json
import os
import sys

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import resource  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
import tracemalloc  # noqa: E402
from pathlib import Path  # noqa: E402

SPEED, SIGMA, DURATION, RADIUS, HUB = 10.0, 1.0, 600.0, 63.0, 90.0


def measure(model: str, nx: int, ny: int, nz: int) -> dict:
    from dlcrunner.wind import generate
    from dlcrunner.wind.box import box_grid, generation_bytes
    from dlcrunner.wind.mann import STORED_STENCIL_BYTES, mann_parameters, stencil_bytes

    grid = box_grid(RADIUS, DURATION, SPEED, nx=nx, ny=ny, nz=nz)
    stored = model == "mann" and stencil_bytes(grid) <= STORED_STENCIL_BYTES  # else built per block, not kept
    result = {"model": model, "grid": [grid.nx, grid.ny, grid.nz], "estimate_bytes": generation_bytes(grid, stored)}
    tracemalloc.start()
    with tempfile.TemporaryDirectory() as folder:
        if model == "mann":
            start = time.perf_counter()
            generate.cached_stencil(mann_parameters(HUB), grid, Path(folder))
            result["stencil_s"] = time.perf_counter() - start
            generate._STENCILS.clear()
            start = time.perf_counter()
            generate.cached_stencil(mann_parameters(HUB), grid, Path(folder))
            result["stencil_from_disk_s"] = time.perf_counter() - start
        times = []
        for seed in range(1, 4 if model == "mann" else 2):
            start = time.perf_counter()
            generate.generate_box(model, grid, SPEED, SIGMA, seed, HUB, Path(folder))
            times.append(time.perf_counter() - start)
        result["box_s"] = min(times)
    result["traced_peak_bytes"] = tracemalloc.get_traced_memory()[1]
    result["peak_rss_bytes"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
    return result


if __name__ == "__main__":
    model, *counts = sys.argv[1:]
    print(json.dumps(measure(model, *(int(c) for c in counts))))
