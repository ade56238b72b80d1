"""`python benchmarks/run.py scale` (`make bench-scale`): what the `dlc` process itself costs per job.

Issue 21's figures for campaigns of many short jobs: the peak memory (resident set) of the `dlc`
process alone (not its workers), its own CPU time per job (user + system of that process, start-up and
aggregation included), the aggregation time (from the last job's progress line to the end of the
command: what is left of the aggregation then, its pass made alongside the jobs since 2026-12-25), the
bytes per job left in OUTDIR outside the wind cache, and the CPU per job and peak until the last job's
progress line (the run: what feeding the workers costs, start-up included, and the aggregation's pass
made alongside). Jobs: the table rotor (`rotor.model = table`) of the WindPACT 1.5 MW, 10 s each, half
with a 5 % generation loss (event reductions, a representative window for the first seed), half
fatigue; two loky workers.

Sizes: ``DLC_BENCH_SCALE_JOBS`` (comma-separated, default ``10000,100000``). A 100 000-job run takes
hours on two cores: run it once, not in every ``make bench`` (it is not in the default sections).
``DLC_BENCH_SCALE_SYNTHETIC=100000`` (``make bench-scale SYNTHETIC=100000``) measures the aggregation
alone of that many synthetic parts instead (``benchmarks/aggregate_scale.py``: minutes, 3 GB of parts).
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

SIZES = (10_000, 100_000)
"""Default job counts of the rows [-]."""

POLL = 0.05
"""Interval at which the `dlc` process's memory and CPU are read from /proc [s]."""

HEADER = "dlc,wind_speed,seeds,duration,transient,event_time,event_size,controller,gearbox,analysis,probability\n"


def scale_table(n_jobs: int) -> str:
    """A table of ``n_jobs`` short jobs (a multiple of 8): 2 wind speeds × 2 controllers × seeds, twice."""
    seeds = max(1, n_jobs // 8)
    return (
        HEADER
        + f"1.2-FS,8;12,{seeds},10,1,5,0.05,baseline;inertial,2dof,ultimate,1/year\n"
        + f"1.2,8;12,{seeds},10,1,5,0,baseline;inertial,2dof,fatigue,1.0\n"
    )


def own_usage(pid: int) -> tuple[int, float]:
    """Resident set [B] and own CPU time (user + system, children excluded) [s] of a live process."""
    rss = 0
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            rss = int(line.split()[1]) * 1024
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    ticks = os.sysconf("SC_CLK_TCK")
    return rss, (int(fields[11]) + int(fields[12])) / ticks


def folder_bytes(folder: Path, skip: str) -> int:
    """Bytes of the files under ``folder`` outside its sub-folder ``skip``."""
    return sum(
        path.stat().st_size
        for path in folder.rglob("*")
        if path.is_file() and skip not in path.relative_to(folder).parts
    )


def measure(n_jobs: int, folder: Path) -> dict[str, float]:
    """Run one campaign of ``n_jobs`` and measure the `dlc` process (see the module)."""
    table = folder / f"scale-{n_jobs}.csv"
    table.write_text(scale_table(n_jobs))
    out = folder / f"out-{n_jobs}"
    command = [sys.executable, "-m", "dlcrunner.cli", "run", str(table), "-o", str(out), "-j", "2"]
    command += ["--set", "rotor.model=table", "--max-jobs", str(max(n_jobs, 100_000))]
    start = time.perf_counter()
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    last_job = [float("nan")]

    def read_progress():
        for line in process.stderr:
            if f"{n_jobs}/{n_jobs} jobs" in line:
                last_job[0] = time.perf_counter()

    reader = threading.Thread(target=read_progress, daemon=True)
    reader.start()
    peak, cpu, run_cpu, run_peak = 0, 0.0, float("nan"), 0
    while process.poll() is None:
        try:
            rss, cpu = own_usage(process.pid)
        except (OSError, IndexError, ValueError):  # the process ended between poll and read
            break
        peak = max(peak, rss)
        if run_cpu != run_cpu and last_job[0] == last_job[0]:  # the last job has just finished
            run_cpu, run_peak = cpu, peak
        time.sleep(POLL)
    code = process.wait()
    end = time.perf_counter()
    reader.join(timeout=5)
    if code not in (0, 1):
        raise SystemExit(f"benchmarks/scale.py: dlc run exited {code}")
    return {
        "jobs": n_jobs,
        "wall": end - start,
        "peak": peak,
        "cpu_per_job": cpu / n_jobs,
        "run_cpu_per_job": run_cpu / n_jobs,  # until the last job's progress line: feeding the workers
        "run_peak": run_peak,
        "aggregation": end - last_job[0],
        "bytes_per_job": folder_bytes(out, "wind_cache") / n_jobs,
    }


def sizes_of(variable: str) -> list[int]:
    """The comma-separated job counts of the environment variable ``variable`` (none when unset) [-]."""
    return [int(text) for text in os.environ.get(variable, "").split(",") if text.strip()]


def campaign_scale() -> None:
    """Print one row per size of ``DLC_BENCH_SCALE_JOBS``; with ``DLC_BENCH_SCALE_SYNTHETIC``, first the
    aggregation alone of that many synthetic parts (:mod:`aggregate_scale`), and the campaigns only
    when ``DLC_BENCH_SCALE_JOBS`` is set as well."""
    synthetic = sizes_of("DLC_BENCH_SCALE_SYNTHETIC")
    for n_jobs in synthetic:
        print(f"\naggregation alone of synthetic parts (copies of a 16-job campaign's), {n_jobs} jobs:", flush=True)
        subprocess.run([sys.executable, str(Path(__file__).with_name("aggregate_scale.py")), str(n_jobs)], check=True)
    sizes = sizes_of("DLC_BENCH_SCALE_JOBS") or ([] if synthetic else SIZES)
    if not sizes:
        return
    print()
    print("campaign scale: table rotor, 10 s jobs (half with an event), loky 2 workers; the dlc process alone")
    print(
        f"{'jobs':>8}{'wall [s]':>10}{'peak RSS [MB]':>15}{'CPU/job [ms]':>14}{'aggregation [s]':>17}{'kB/job':>8}"
        f"{'run CPU/job [ms]':>18}{'run peak [MB]':>15}"
    )
    folder = Path(tempfile.mkdtemp(prefix="dlc-bench-scale-"))
    try:
        for n_jobs in sizes:
            row = measure(n_jobs, folder)
            print(
                f"{row['jobs']:>8}{row['wall']:>10.0f}{row['peak'] / 1e6:>15.0f}{1e3 * row['cpu_per_job']:>14.2f}"
                f"{row['aggregation']:>17.1f}{row['bytes_per_job'] / 1e3:>8.1f}"
                f"{1e3 * row['run_cpu_per_job']:>18.2f}{row['run_peak'] / 1e6:>15.0f}"
            )
            shutil.rmtree(folder / f"out-{n_jobs}", ignore_errors=True)
    finally:
        shutil.rmtree(folder, ignore_errors=True)
