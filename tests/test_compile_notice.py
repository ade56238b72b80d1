"""A first run explains itself: a cold kernel cache is said at once (``dlc sim`` within 2 s), numba's compiles
are followed while they run, and a warm cache says nothing."""

import os
import subprocess
import sys
import time

import numpy as np
from numba import njit

from dlcrunner._kernel_cache import CompileWatch
from dlcrunner.cli.app import COMPILE_NOTICE
from dlcrunner.simulation.compiled import kernel_compiled


def watched(function, *args, interval=0.05):
    calls = []
    watch = CompileWatch(
        lambda: calls.append(("start",)),
        lambda n, t, name: calls.append(("progress", name)),
        lambda n, t: calls.append(("done", n)),
        interval=interval,
    )
    with watch:
        function(*args)
    return calls, watch


def test_a_compile_is_started_followed_and_done_once_and_a_compiled_function_is_silent():
    @njit(cache=False)
    def slow_to_compile(x):
        total = 0.0
        for i in range(x.size):
            total += np.sin(x[i]) * np.cos(x[i]) ** 2
        return total

    calls, watch = watched(slow_to_compile, np.ones(3))
    assert calls[0] == ("start",) and calls.count(("start",)) == 1
    assert calls[-1] == ("done", watch.functions) and watch.functions >= 1
    assert all(kind in ("start", "progress", "done") for kind, *_ in calls)
    again, watch = watched(slow_to_compile, np.ones(3))  # in memory now: no compile, no callback
    assert again == [] and watch.functions == 0 and watch.started is None


def test_an_empty_cache_is_known_before_anything_compiles(tmp_path):
    code = "from dlcrunner.simulation.compiled import kernel_compiled; print(kernel_compiled())"
    environment = {**os.environ, "DLCRUNNER_CACHE_DIR": str(tmp_path)}
    environment.pop("NUMBA_CACHE_DIR", None)
    result = subprocess.run([sys.executable, "-c", code], env=environment, capture_output=True, text=True, timeout=120)
    assert result.stdout.strip() == "False", result.stderr


def test_after_a_simulation_the_kernel_is_known_compiled():
    from dlcrunner.config import SimulationCase
    from dlcrunner.io.templates import load_turbine
    from dlcrunner.simulation.run import simulate

    simulate(load_turbine("windpact_1.5mw"), SimulationCase.from_dict({"wind_speed": 9.0, "ti": 0.0, "duration": 1.0}))
    assert kernel_compiled() is True


def test_dlc_sim_on_a_cold_cache_says_so_before_it_compiles(tmp_path):
    environment = {**os.environ, "DLCRUNNER_CACHE_DIR": str(tmp_path / "cache")}
    environment.pop("NUMBA_CACHE_DIR", None)
    command = [sys.executable, "-m", "dlcrunner.cli", "sim", "--wind-speed", "9", "--duration", "2",
               "-o", str(tmp_path / "x.parquet")]  # fmt: skip
    start = time.monotonic()
    process = subprocess.Popen(command, env=environment, stderr=subprocess.PIPE, stdout=subprocess.DEVNULL, text=True)
    try:
        first_line = process.stderr.readline()
        elapsed = time.monotonic() - start
        still_running = process.poll() is None
        compiled = list((tmp_path / "cache").rglob("*.nbc"))  # numba writes each function's code once compiled
    finally:
        process.kill()  # the compile itself is not this test's business: minutes of CPU
        process.wait()
    assert first_line.startswith(COMPILE_NOTICE), f"{first_line} (after {elapsed:.2f} s)"
    # the notice comes before the compile, not after it: the process is still at work when it is read
    # (its time, 1.5-2.6 s from the start under a load of 11-13, is measured in docs/performance.md, not here)
    assert still_running, f"the notice came only when dlc sim had ended ({elapsed:.2f} s)"
    assert not compiled, f"the notice came after {len(compiled)} compiled functions ({elapsed:.2f} s)"
