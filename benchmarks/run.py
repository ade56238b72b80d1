"""`make bench`: kernel real-time factor per gearbox model, and campaign throughput.

Real-time factor = simulated seconds per wall-clock second, for a 600 s case at 7.5 m/s, 10 %
turbulence, an 8 % generation loss at 60 s and the inertial controller, on one core, for each
generator model (``torque_lag`` and ``dfig``, the DFIG at its 1 ms electrical step) beside each
gearbox model. Two figures:
the kernel alone (the compiled loop) and the whole `simulate()` call (set-up, wind synthesis,
kernel, channel conversion), each the best of `REPEATS` runs after a warm-up run.

Model levels (NREL 5 MW, 600 s, 4dof, Mann box): the kernel's real-time factor of each fidelity
level, by wall clock and by CPU time, then the per-room cost of the full model in ns per call
(``benchmarks/rooms.py``).

Campaign throughput: `dlc run` of `dlc_tables/smoke.csv` and of a 216-job table from scratch
(fresh output folder, numba cache warm) with `-j 1` (in-process), loky with 2 workers and, when
`distributed` is installed, `--backend dask --workers 2` (a LocalCluster started by the command):
jobs per minute and simulated seconds per wall second, so the ratios show the parallel speed-up.
Worker start-up (process spawn, loading the numba cache, the BEM tables) is included: it is what a
user waits for. Start-up: the wall time of `dlc sim --duration 10` in a fresh process (warm caches).
The machine may be shared: compare ratios of rows measured back to back, not absolute figures.
"""

from __future__ import annotations

import os
import platform
import shutil
import statistics
import tempfile
import time
from itertools import product
from pathlib import Path

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

from dlcrunner.config import SimulationCase  # noqa: E402
from dlcrunner.io.templates import load_turbine  # noqa: E402
from dlcrunner.simulation.run import run_kernel, simulate  # noqa: E402
from dlcrunner.simulation.setup import kernel_inputs  # noqa: E402

DURATION = 600.0
GENERATORS = ("torque_lag", "dfig")
REPEATS = 5


def best_of(function, repeats=REPEATS):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return min(times)


def main():
    print(
        f"dlcrunner kernel benchmark on {platform.processor() or platform.machine()}, "
        f"python {platform.python_version()}"
    )
    print(f"case: {DURATION:.0f} s, 7.5 m/s, TI 0.10, event 0.08 pu at 60 s, controller inertial, one core")
    print(
        f"{'turbine':<16}{'generator':<12}{'gearbox':<8}{'kernel RTF':>12}{'simulate RTF':>14}{'kernel wall [ms]':>18}"
    )
    for turbine_name, generator, gearbox in product(
        ("windpact_1.5mw", "nrel_5mw"), GENERATORS, ("rigid", "2dof", "4dof")
    ):
        turbine = load_turbine(turbine_name, [("generator.model", generator)])
        case = SimulationCase.from_dict(
            {
                "wind_speed": 7.5,
                "ti": 0.1,
                "seed": 1,
                "duration": DURATION,
                "event_time": 60.0,
                "event_size": 0.08,
                "controller": "inertial",
                "gearbox": gearbox,
            }
        )
        simulate(turbine, case)  # warm-up: compile or load the numba cache, build the tables
        inputs = kernel_inputs(turbine, case)
        kernel_wall = best_of(lambda inputs=inputs: run_kernel(inputs))
        total_wall = best_of(lambda case=case, turbine=turbine: simulate(turbine, case))
        print(
            f"{turbine_name:<16}{generator:<12}{gearbox:<8}{DURATION / kernel_wall:>12.0f}"
            f"{DURATION / total_wall:>14.0f}{1e3 * kernel_wall:>18.1f}"
        )


FULL_MODEL = [("rotor.model", "bem"), ("aero.dynamic_stall", "oye"), ("blade.flexible", True)]
MODEL_LEVELS = (
    ("table rotor", [("rotor.model", "table")]),
    ("per-blade BEM", [("rotor.model", "bem"), ("aero.dynamic_stall", "none"), ("blade.flexible", False)]),
    ("+ dynamic stall", [("rotor.model", "bem"), ("aero.dynamic_stall", "oye"), ("blade.flexible", False)]),
    ("+ flexible blades", FULL_MODEL),
    ("+ DFIG (1 ms)", [*FULL_MODEL, ("generator.model", "dfig")]),
    ("full, plant disconnected", [*FULL_MODEL, ("plant.n_turbines", 0)]),
)
"""Rotor and structure fidelity levels of the model-level benchmark (``--set`` overrides on the
template, whose wind is the Mann box): ``+ flexible blades`` is the full model with the plant
connected (two turbine instances), the last row the same with one instance."""


def best_wall_and_cpu(function, repeats=REPEATS):
    """Shortest wall-clock and shortest CPU time of this thread over ``repeats`` calls [s]."""
    walls, cpus = [], []
    for _ in range(repeats):
        wall, cpu = time.perf_counter(), time.thread_time()
        function()
        cpus.append(time.thread_time() - cpu)
        walls.append(time.perf_counter() - wall)
    return min(walls), min(cpus)


def model_levels():
    """Kernel real-time factor of each fidelity level: NREL 5 MW, 4-DOF gearbox, 600 s (settling included).

    Two figures: by wall clock and by the thread's CPU time, which other processes sharing the
    machine do not stretch (they still share its caches and memory bandwidth).
    """
    print()
    print("model levels: nrel_5mw, 4dof, Mann box, 3 blades x 19 elements, dynamic inflow; the per-blade rotor's")
    print("30 s settling before t = 0 is inside the time (RTF = 600 s / time)")
    print(f"{'level':<26}{'RTF (wall)':>12}{'RTF (CPU)':>12}{'kernel wall [ms]':>18}")
    case = SimulationCase.from_dict(
        {"wind_speed": 11.0, "ti": 0.12, "seed": 1, "duration": DURATION, "event_time": 60.0, "event_size": 0.08,
         "controller": "inertial", "gearbox": "4dof"}
    )  # fmt: skip
    for name, overrides in MODEL_LEVELS:
        turbine = load_turbine("nrel_5mw", overrides)
        simulate(turbine, case)  # warm-up
        inputs = kernel_inputs(turbine, case)
        wall, cpu = best_wall_and_cpu(lambda inputs=inputs: run_kernel(inputs), repeats=3)
        print(f"{name:<26}{DURATION / wall:>12.0f}{DURATION / cpu:>12.0f}{1e3 * wall:>18.1f}")


BENCH_TABLE = (
    "dlc,description,wind_speed,seeds,duration,transient,event_time,event_size,controller,gearbox,analysis,"
    "probability\n"
    "1.2-FS,benchmark: 216 jobs of 200 s,7.5;15,6,200,20,60,0.08,"
    "baseline;inertial;inertial_comp;droop;power_setpoint;deloaded,rigid;2dof;4dof,ultimate,1/year\n"
)


def timed(command) -> float:
    """Wall time of a command [s] (its output discarded; a failure stops the benchmark)."""
    return timed_cpu(command)[0]


def timed_cpu(command) -> tuple[float, float]:
    """Wall time and CPU time (user + system, the command and its children) of a command [s].

    The CPU time is what the other sessions sharing the machine do not inflate (much); the wall time
    is what a user waits for.
    """
    import resource
    import subprocess

    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def load_average() -> str:
    """The 1-minute load average of the machine (other sessions' work shows here)."""
    return f"{os.getloadavg()[0]:.2f}"


STARTUP_PHASES = (
    ("imports", "imports (numpy, numba, scipy.linalg, pyarrow, click, the kernel rooms)"),
    ("template", "template and case"),
    ("numba_target_init", "numba target initialisation (its registries, once per process)"),
    ("numba_cache_load", "loading the cached compiled functions"),
    ("setup_python", "set-up: cached pitch design and steady point, wind box, records"),
    ("loop_settling", "time loop: 30 s settling before t = 0 (simulated work)"),
    ("loop_simulated", "time loop: the 10 s asked for"),
    ("write_parquet", "channels to Parquet"),
)


def start_up(dlc, folder):
    """`dlc sim` of 10 s in a fresh process (best of three after a warm-up run) and where its time goes."""
    import json
    import subprocess
    import sys

    command = [*dlc, "sim", "--wind-speed", "8", "--duration", "10", "-o", str(folder / "startup.parquet")]
    timed(command)
    runs = [timed_cpu(command) for _ in range(3)]
    wall, cpu = min(runs)
    floor = min(timed_cpu([sys.executable, "-c", FLOOR_IMPORTS]) for _ in range(3))
    script = Path(__file__).resolve().parent / "startup.py"
    phases = min(
        (json.loads(subprocess.run([sys.executable, str(script)], check=True, capture_output=True, text=True)
                    .stdout.strip().splitlines()[-1]) for _ in range(3)),
        key=lambda row: sum(row[key] for key, _ in STARTUP_PHASES),
    )  # fmt: skip
    print()
    print(
        f"start-up: `dlc sim --wind-speed 8 --duration 10` in a fresh process (warm caches, best of 3, load "
        f"{load_average()}): {wall:.2f} s wall, {cpu:.2f} s CPU"
    )
    print(
        f"  floor: python importing numpy, numba, scipy.linalg/fft/special, pyarrow and click and initialising "
        f"numba's target: {floor[0]:.2f} s wall, {floor[1]:.2f} s CPU"
    )
    print(f"  where it goes (one fresh process, {phases['functions_loaded']} functions loaded from numba's cache, "
          f"{phases['compiled']} compiled):")  # fmt: skip
    for key, label in STARTUP_PHASES:
        print(f"    {label:<72}{phases[key]:>7.3f} s")
    total = sum(phases[key] for key, _ in STARTUP_PHASES)
    print(f"    {'sum (the interpreter start and click are the rest of the wall time)':<72}{total:>7.3f} s")


FLOOR_IMPORTS = (
    "import numpy, numba, scipy.linalg, scipy.fft, scipy.special, pyarrow.parquet, click\n"
    "from numba.core.registry import cpu_target\n"
    "cpu_target.target_context.refresh(); cpu_target.typing_context.refresh()"
)
"""What any ``dlc sim`` must do before dlcrunner's own work: the third-party imports and numba's set-up."""


def start_up_section():
    """The start-up of `dlc sim` in a fresh process (:func:`start_up`), in a folder of its own."""
    import sys

    folder = Path(tempfile.mkdtemp(prefix="dlc-bench-"))
    try:
        start_up([sys.executable, "-m", "dlcrunner.cli"], folder)
    finally:
        shutil.rmtree(folder, ignore_errors=True)


CAMPAIGN_REPEATS = 3
"""Interleaved runs of each setup on the 216-job table; the speed-up is the ratio of the medians."""


def campaign_throughput():
    """Time `dlc run` as a user runs it: a fresh process and a fresh output folder each time.

    Each row gives the wall time, the CPU time of the command and its workers, and the load average
    when it started (other sessions' work); ``speed-up`` is the wall-clock ratio to the ``-j 1`` row.
    The ``serial part`` row reruns the finished in-process folder: every job is skipped, so it is what
    the ``dlc`` process does alone (imports, validation, reading the records, aggregation, Parquet).
    """
    import importlib.util
    import sys

    from dlcrunner.campaign.tables import expand_tables

    folder = Path(tempfile.mkdtemp(prefix="dlc-bench-"))
    bench_table = folder / "bench.csv"
    bench_table.write_text(BENCH_TABLE)
    smoke = Path(__file__).resolve().parents[1] / "dlc_tables" / "smoke.csv"
    dlc = [sys.executable, "-m", "dlcrunner.cli"]
    setups = [("-j 1 (in-process)", ["-j", "1"]), ("loky, 2 workers", ["-j", "2"])]
    if importlib.util.find_spec("distributed"):
        setups.append(("dask, 2 workers", ["--backend", "dask", "--workers", "2"]))
    try:
        for table in (smoke, bench_table):
            jobs = expand_tables([table])
            simulated = sum(job.case["duration"] for job in jobs)
            print()
            print(
                f"campaign: {table.name}, {len(jobs)} jobs, {simulated:.0f} s simulated; `dlc run` in a fresh process"
            )
            print(
                f"{'setup':<20}{'load':>6}{'wall [s]':>10}{'CPU [s]':>9}{'jobs/min':>10}{'sim s / wall s':>16}"
                f"{'speed-up':>10}"
            )
            cpus = []
            walls: dict[int, list[float]] = {}
            repeats = CAMPAIGN_REPEATS if table == bench_table else 1
            for repeat in range(repeats):  # interleaved: the VM's speed drifts by ±5 % over minutes
                first = None
                for index, (label, options) in enumerate(setups):
                    out = folder / f"out-{table.stem}-{index}"
                    shutil.rmtree(out, ignore_errors=True)
                    load = load_average()
                    wall, cpu = timed_cpu([*dlc, "run", str(table), "-o", str(out), *options])
                    first = first or wall
                    walls.setdefault(index, []).append(wall)
                    if repeat == 0:
                        cpus.append(cpu)
                    print(
                        f"{label:<20}{load:>6}{wall:>10.2f}{cpu:>9.1f}{60 * len(jobs) / wall:>10.0f}"
                        f"{simulated / wall:>16.0f}{first / wall:>10.2f}"
                    )
            if repeats > 1:
                ratios = ", ".join(
                    f"{label} {statistics.median(walls[0]) / statistics.median(walls[i]):.2f}x"
                    for i, (label, _) in enumerate(setups) if i
                )  # fmt: skip
                print(f"  median of {repeats} interleaved runs each, speed-up against -j 1: {ratios}")
            load = load_average()
            wall, serial = timed_cpu([*dlc, "run", str(table), "-o", str(folder / f"out-{table.stem}-0"), "-j", "1"])
            print(f"{'serial part':<20}{load:>6}{wall:>10.2f}{serial:>9.1f}   (rerun of the -j 1 folder: jobs skipped)")
            bound = cpus[0] / (serial + (cpus[1] - serial) / 2)
            print(
                f"  2 idle cores could give at most {bound:.2f}x (CPU times: -j 1 / (serial + (loky - serial) / 2)); "
                "the speed-up column is the wall clock, which other sessions' load distorts"
            )
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def wind_boxes():
    """Turbulence boxes of the NREL 5 MW rotor (600 s, 10 m/s), each grid in a fresh process, beside a case's time."""
    import json
    import subprocess
    import sys

    script = Path(__file__).resolve().parent / "wind_box.py"
    print()
    print("turbulence boxes: NREL 5 MW rotor, 600 s at 10 m/s, TI 0.10, one core, a fresh process per grid")
    print(
        f"{'model':<8}{'grid':<16}{'stencil [s]':>12}{'from disk [s]':>14}{'box [s]':>9}"
        f"{'peak RSS [GB]':>15}{'estimate [GB]':>15}"
    )
    for model, grid in (("mann", (2048, 32, 32)), ("mann", (8192, 32, 32)), ("kaimal", (2048, 32, 32))):
        output = subprocess.run(
            [sys.executable, str(script), model, *map(str, grid)], check=True, capture_output=True, text=True
        ).stdout
        row = json.loads(output.strip().splitlines()[-1])
        stencil = f"{row['stencil_s']:.2f}" if "stencil_s" in row else "-"
        from_disk = f"{row['stencil_from_disk_s']:.2f}" if "stencil_from_disk_s" in row else "-"
        print(
            f"{model:<8}{'x'.join(map(str, grid)):<16}{stencil:>12}{from_disk:>14}{row['box_s']:>9.2f}"
            f"{row['peak_rss_bytes'] / 1e9:>15.2f}{row['estimate_bytes'] / 1e9:>15.2f}"
        )
    from dlcrunner.wind.generate import box_cache

    case = SimulationCase.from_dict({"wind_speed": 10.0, "ti": 0.1, "seed": 1, "duration": DURATION})
    folder = Path(tempfile.mkdtemp(prefix="dlc-bench-wind-"))
    try:
        for model in ("rotor_effective", "mann"):
            turbine = load_turbine("nrel_5mw", [("wind.turbulence", model)])
            with box_cache(folder):
                simulate(turbine, case)  # warm-up: compile, generate and cache the box
                wall = best_of(lambda turbine=turbine: simulate(turbine, case), repeats=3)
            print(f"simulate() 600 s NREL 5 MW, wind.turbulence={model} (box cached): {wall:.2f} s")
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def room_breakdown():
    """The per-room cost of the full model (``benchmarks/rooms.py``, beside this script)."""
    import rooms

    rooms.main()


def campaign_scale():
    """The `dlc` process's own cost per job for campaigns of many short jobs (``benchmarks/scale.py``)."""
    import scale

    scale.campaign_scale()


SECTIONS = {
    "kernel": main,
    "levels": model_levels,
    "rooms": room_breakdown,
    "wind": wind_boxes,
    "startup": start_up_section,
    "campaign": campaign_throughput,
    "scale": campaign_scale,
}
"""``python benchmarks/run.py [SECTION …]``: the named sections only (default: all but ``scale``, in this order)."""

DEFAULT_SECTIONS = tuple(name for name in SECTIONS if name != "scale")
"""What ``make bench`` runs: ``scale`` (hours for 100 000 jobs) is ``make bench-scale``."""

if __name__ == "__main__":
    import sys

    unknown = [name for name in sys.argv[1:] if name not in SECTIONS]
    if unknown:
        allowed = ", ".join(SECTIONS)
        print(f"error: benchmarks/run.py: unknown section {unknown[0]!r}; sections: {allowed}", file=sys.stderr)
        sys.exit(2)
    for section in sys.argv[1:] or DEFAULT_SECTIONS:
        SECTIONS[section]()
