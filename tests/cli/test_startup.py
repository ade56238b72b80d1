"""Start-up of a fresh ``dlc`` process: it loads what its command needs, compiles nothing and solves nothing twice.

Not timed (speed is ``make bench``'s): the start-up's known costs are checked by what a fresh process
does. With the caches warm, ``dlc sim`` must load every compiled function from numba's cache (no
compilation), read the pitch design and the steady point from their disk cache (no solve, so no
scipy root finder), and import neither pandas nor the campaign, post-processing or report code.
"""

import importlib
import json
import os
import subprocess
import sys

import click
import pytest

from dlcrunner.cli.app import COMMAND_MODULES, main

SIM = ["sim", "--wind-speed", "8", "--duration", "2", "-o"]

PROBE = """
import json, sys
from dlcrunner.control import operating_curve, schedule

solved = []
design, point = schedule._pitch_design, operating_curve.solve_steady_point
schedule._pitch_design = lambda *a: solved.append("pitch design") or design(*a)
operating_curve.solve_steady_point = lambda *a: solved.append("steady point") or point(*a)
from dlcrunner.cli import main
try:
    main(sys.argv[1:])
except SystemExit as exit:
    code = exit.code
from numba.core.dispatcher import Dispatcher

dispatchers = {id(v): v for name, m in list(sys.modules.items()) if name.startswith("dlcrunner")
               for v in vars(m).values() if isinstance(v, Dispatcher)}.values()
print(json.dumps({
    "code": code,
    "solved": solved,
    "compiled": sorted(d.py_func.__qualname__ for d in dispatchers if sum(d._cache_misses.values())),
    "loaded": sum(sum(d._cache_hits.values()) for d in dispatchers),
    "modules": sorted(sys.modules),
}))
"""


def fresh_process(*args: str) -> dict:
    output = subprocess.run([sys.executable, "-c", PROBE, *args], capture_output=True, text=True, check=True).stdout
    return json.loads(output.strip().splitlines()[-1])


def test_a_warm_dlc_sim_compiles_nothing_solves_nothing_and_imports_only_what_it_needs(tmp_path):
    first = fresh_process(*SIM, str(tmp_path / "first.parquet"))  # warms every cache (compiles when cold)
    assert first["code"] == 0
    second = fresh_process(*SIM, str(tmp_path / "second.parquet"))
    assert second["code"] == 0
    assert second["compiled"] == []  # every function from numba's cache
    assert second["loaded"] > 0
    assert second["solved"] == []  # the pitch design and the steady point from their disk cache
    modules = set(second["modules"])
    for unused in ("pandas", "scipy.optimize", "matplotlib", "joblib", "dlcrunner.post", "dlcrunner.report",
                   "dlcrunner.campaign.tables", "dlcrunner.cli.post", "dlcrunner.cli.campaign"):  # fmt: skip
        assert unused not in modules, unused
    assert (tmp_path / "first.parquet").read_bytes() == (tmp_path / "second.parquet").read_bytes()


def test_every_command_is_registered_by_the_module_the_lazy_group_names():
    for module in set(COMMAND_MODULES.values()):
        importlib.import_module(f"dlcrunner.cli.{module}")
    assert set(main.commands) == set(COMMAND_MODULES)
    for name, module in COMMAND_MODULES.items():
        assert main.commands[name].callback.__module__ == f"dlcrunner.cli.{module}", name


def test_help_lists_every_command_from_a_fresh_process():
    output = subprocess.run(
        [sys.executable, "-m", "dlcrunner.cli", "--help"], capture_output=True, text=True, check=True
    ).stdout
    listed = [line.split()[0] for line in output.split("Commands:")[1].splitlines() if line.strip()]
    assert listed == sorted(COMMAND_MODULES)
    assert isinstance(main, click.Group)


BLAS_PROBE = """
import os, sys
import dlcrunner
before = "numpy" in sys.modules
import dlcrunner.cli
import numpy
matrix = numpy.ones((400, 400))
matrix @ matrix  # a BLAS call large enough to start a multithreaded BLAS's threads
print(before, len(os.listdir("/proc/self/task")))
"""


@pytest.mark.skipif(not sys.platform.startswith("linux") or (os.cpu_count() or 1) < 2, reason="counts Linux threads")
def test_dlc_computes_with_one_blas_thread_when_the_user_sets_none():
    # OpenBLAS's idle threads spin: a `dlc run -j 1` used 35 % of a second core for nothing while
    # numpy was loaded (by the package's own import) before the CLI could set the thread count
    env = {
        k: v for k, v in os.environ.items() if k not in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")
    }
    plain = subprocess.run([sys.executable, "-c", "import os, numpy; m = numpy.ones((400, 400)); m @ m; "
                            "print(len(os.listdir('/proc/self/task')))"], capture_output=True, text=True, env=env,
                           check=True).stdout.split()  # fmt: skip
    before, threads = subprocess.run(
        [sys.executable, "-c", BLAS_PROBE], capture_output=True, text=True, env=env, check=True
    ).stdout.split()
    assert before == "False"  # importing the package does not load numpy
    assert int(plain[0]) > 1  # the check can fail: without the setting, the BLAS starts threads here
    assert int(threads) == 1
