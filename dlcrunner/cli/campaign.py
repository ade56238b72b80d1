"""``dlc expand`` and ``dlc run``: load-case tables into jobs, and campaigns."""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path

import click

from dlcrunner.cli.app import (
    EXIT_FAILED,
    FolderOrFile,
    explaining_compiles,
    main,
    reports_errors,
    stopping_on_signals,
    turbine_options,
)
from dlcrunner.config import parse_override
from dlcrunner.errors import InputError


def _expand(tables, max_jobs):
    from dlcrunner.campaign.tables import expand_tables

    if max_jobs < 1:
        raise InputError("command line", "--max-jobs", f"{max_jobs!r}: use a count >= 1")
    return expand_tables([Path(t) for t in tables], max_jobs=max_jobs)


def max_jobs_option(command):
    from dlcrunner.campaign.jobs import MAX_JOBS

    return click.option(
        "--max-jobs",
        type=int,
        default=MAX_JOBS,
        show_default=True,
        help="Refuse tables that expand to more jobs than this (counted before any job is built).",
    )(command)


@main.command()
@click.argument("tables", nargs=-1, required=True, type=click.Path(dir_okay=False))
@click.option(
    "--format",
    "output_format",
    type=click.Choice(["table", "csv", "parquet"]),
    default="table",
    show_default=True,
    help="Output format.",
)
@click.option(
    "-o",
    "--output",
    type=FolderOrFile(dir_okay=False, path_type=Path),
    default=None,
    help="File to write (default: print; parquet needs -o).",
)
@max_jobs_option
@reports_errors
def expand(tables, output_format, output, max_jobs):
    """Expand load-case tables into the job matrix (one row per simulation)."""
    from dlcrunner.campaign.tables import jobs_frame

    frame = jobs_frame(_expand(tables, max_jobs))
    if output_format == "parquet":
        if output is None:
            raise InputError("command line", "--output", "--format parquet needs -o FILE")
        from dlcrunner.io.campaign import write_frame

        write_frame(frame, output, {"tables": list(tables)})
        click.echo(f"wrote {output} ({len(frame)} jobs)")
        return
    text = frame.to_csv(index=False) if output_format == "csv" else frame.to_string(index=False) + "\n"
    if output is None:
        click.echo(text, nl=False)
    else:
        output.write_text(text)
        click.echo(f"wrote {output} ({len(frame)} jobs)")


SIZE_UNITS = {"": 1, "B": 1, "KB": 10**3, "MB": 10**6, "GB": 10**9, "TB": 10**12, "KIB": 2**10, "MIB": 2**20}
SIZE_UNITS |= {"GIB": 2**30, "TIB": 2**40}
"""Units of a size on the command line (SI: 1 GB = 10⁹ B; binary: 1 GiB = 2³⁰ B)."""


MIN_SIZE = 1000
"""Smallest non-zero size [B]: 1 kB, less than any box; a smaller count is a slip (``1.5`` meant as GB)."""


def parse_size(text: str, option: str) -> int:
    """A size such as ``2GB``, ``500 MB``, ``1.5GiB`` or ``1000000`` in bytes [B]; InputError naming ``option``.

    Without a unit the size is a whole number of bytes; 0, or at least :data:`MIN_SIZE`.
    """
    import re

    match = re.fullmatch(r"\s*([0-9]+(?:\.[0-9]*)?)\s*([A-Za-z]*)\s*", text)
    unit = match.group(2).upper() if match else None
    if unit not in SIZE_UNITS:
        raise InputError(
            "command line", option, f"{text!r}: use a size such as 2GB, 500MB, 1.5GiB, or 0 (keep no boxes)"
        )
    if not unit and "." in match.group(1):
        raise InputError("command line", option, f"{text!r}: a size without a unit is a whole number of bytes; "
                         "give the unit (1.5GB, 1.5GiB)")  # fmt: skip
    size = int(round(float(match.group(1)) * SIZE_UNITS[unit]))
    if 0 < size < MIN_SIZE:
        raise InputError("command line", option, f"{text!r} is {size} B, smaller than any box: give 0 (keep no "
                         f"boxes) or at least {MIN_SIZE} B, e.g. 500MB")  # fmt: skip
    return size


def _clock(seconds: float) -> str:
    if math.isnan(seconds):
        return "--:--"
    seconds = int(round(seconds))
    hours, rest = divmod(seconds, 3600)
    return (f"{hours}:" if hours else "") + f"{rest // 60:02d}:{rest % 60:02d}"


def _progress_printer(total_width: int = 30):
    from dlcrunner.campaign.progress import RateEstimator

    interactive = sys.stderr.isatty()
    state = {"last": -1}
    estimator = RateEstimator()

    def show(progress):
        finished = progress.finished
        estimator.update(progress.done + progress.failed, progress.elapsed)
        if (
            not interactive
            and finished not in (0, progress.total)
            and finished - state["last"] < max(1, progress.total // 10)
        ):
            return
        state["last"] = finished
        eta = estimator.eta(progress.total - finished)
        rate = estimator.rate * 60.0
        filled = int(total_width * finished / max(progress.total, 1))
        bar = "#" * filled + "-" * (total_width - filled)
        rate_text = "--" if math.isnan(rate) else f"{rate:.3g}"
        line = (
            f"[{bar}] {finished}/{progress.total} jobs: done {progress.done}, failed {progress.failed}, "
            f"skipped {progress.skipped}, {rate_text} jobs/min, elapsed {_clock(progress.elapsed)}, "
            f"ETA {_clock(eta)}"
        )
        click.echo(("\r" + line) if interactive else line, err=True, nl=not interactive)
        if interactive and finished == progress.total:
            click.echo("", err=True)

    return show


@main.command()
@click.argument("tables", nargs=-1, required=True, type=click.Path(dir_okay=False))
@click.option(
    "-o",
    "--outdir",
    type=FolderOrFile(file_okay=False, path_type=Path),
    required=True,
    help="Campaign folder for the results.",
)
@click.option(
    "-j",
    "--jobs",
    "n_workers",
    type=int,
    default=None,
    help="Parallel workers (-1: all cores; 1: in the dlc process). Default: chosen from the job count and "
    "the expected job time (a campaign of a few seconds runs in-process).",
)
@click.option(
    "--backend",
    type=click.Choice(["loky", "dask"]),
    default="loky",
    show_default=True,
    help="loky: worker processes on this machine; dask: a Dask cluster (pip install 'dlcrunner[distributed]').",
)
@click.option(
    "--scheduler",
    metavar="ADDRESS",
    default=None,
    help="With --backend dask: the scheduler (tcp://host:8786, tls://host:8786 with Dask's TLS config); "
    "default: a local cluster on 127.0.0.1.",
)
@click.option(
    "--workers",
    "dask_workers",
    type=int,
    default=None,
    help="With --backend dask: workers of the local cluster (default: all cores), or how many to wait for "
    "on --scheduler.",
)
@turbine_options
@click.option("--timeseries", is_flag=True, help="Also keep every job's full time series under OUTDIR/timeseries/.")
@click.option("--resume/--no-resume", default=True, show_default=True, help="Skip jobs already finished in OUTDIR.")
@click.option(
    "--wind-cache",
    "wind_cache",
    type=FolderOrFile(file_okay=False, path_type=Path),
    default=None,
    help="Folder of the turbulence boxes, shared by campaigns (boxes are keyed by their content). "
    "Default: OUTDIR/wind_cache.",
)
@click.option(
    "--wind-cache-size",
    "wind_cache_size",
    metavar="SIZE",
    default=None,
    help="Largest size of the kept turbulence boxes (2GB, 500MB, 1.5GiB; without a unit a whole number of bytes, "
    "at least 1000); the least recently used go first. 0 keeps no boxes (each variant makes its own). "
    "Default: no limit.",
)
@click.option(
    "--wait",
    is_flag=True,
    help="When another dlc run is using OUTDIR, wait for it to end instead of refusing (exit 2).",
)
@max_jobs_option
@reports_errors
def run(
    tables,
    outdir,
    n_workers,
    backend,
    scheduler,
    dask_workers,
    turbine,
    overrides,
    timeseries,
    resume,
    wind_cache,
    wind_cache_size,
    wait,
    max_jobs,
):
    """Run load-case tables as a campaign and write the aggregated Parquet results to OUTDIR."""
    from dlcrunner.campaign.runner import CampaignOptions, check_campaign
    from dlcrunner.campaign.streamed_run import run_and_aggregate
    from dlcrunner.io.outdir_lock import outdir_lock

    jobs = _expand(tables, max_jobs)
    from dlcrunner.io.templates import load_turbine

    parsed = tuple(parse_override(text) for text in overrides)
    base = load_turbine(turbine, parsed)
    options = CampaignOptions(
        turbine=turbine,
        overrides=parsed,
        keep_timeseries=timeseries,
        wind_cache=str(wind_cache) if wind_cache is not None else None,
        wind_cache_size=None if wind_cache_size is None else parse_size(wind_cache_size, "--wind-cache-size"),
    )
    if n_workers is not None and (n_workers == 0 or n_workers < -1):
        raise InputError("command line", "--jobs", f"{n_workers!r}: use a positive count or -1 for all cores")
    if dask_workers is not None and dask_workers < 1:
        raise InputError("command line", "--workers", f"{dask_workers!r}: use a positive count")
    if backend != "dask" and (scheduler is not None or dask_workers is not None):
        raise InputError("command line", "--scheduler" if scheduler else "--workers", "needs --backend dask")
    if scheduler is not None:
        from dlcrunner.campaign.dask_backend import is_loopback

        if scheduler.startswith("tcp://") and not is_loopback(scheduler):
            click.echo(
                f"warning: {scheduler} is plain TCP (neither encrypted nor authenticated): "
                "use tls:// with Dask's TLS settings across a network",
                err=True,
            )
    turbines = check_campaign(jobs, options, backend)  # bad input is refused before OUTDIR is touched
    start = time.perf_counter()

    def waiting(holder):
        click.echo(f"waiting for the other `dlc run` on {outdir} ({holder})", err=True)

    # SIGTERM, SIGHUP: stop the workers, keep what finished (resumable); one dlc run per OUTDIR, to the last
    # file; a first compile is announced
    with (
        stopping_on_signals(),
        outdir_lock(outdir, wait=wait, on_wait=waiting),
        explaining_compiles(announce_early=backend == "loky"),
    ):
        from dlcrunner.io.paths import path_text

        context = {"tables": [path_text(t) for t in tables], "turbine": path_text(turbine)}
        context["overrides"] = [list(o) for o in parsed]
        # the aggregation's pass reads each part as its job ends (in job order, a thread of this process); the
        # largest tables written batch by batch as it reaches them; at the last job the reductions over all jobs
        records = run_and_aggregate(
            jobs,
            outdir,
            options,
            base,
            context,
            turbines=turbines,
            n_workers=dask_workers if dask_workers is not None else n_workers,
            backend=backend,
            scheduler=scheduler,
            resume=resume,
            on_progress=_progress_printer(),
            on_warning=lambda line: click.echo(f"warning: {line}", err=True),
            on_start=lambda where: click.echo(f"running {len(jobs)} jobs: {where}", err=True),
        )
    failed = [(job, record) for job, record in zip(jobs, records, strict=True) if record["status"] != "done"]
    skipped = sum(1 for record in records if record.get("skipped"))
    click.echo(
        f"{len(jobs)} jobs: {len(jobs) - len(failed) - skipped} done, {len(failed)} failed, "
        f"{skipped} skipped (finished before) ({time.perf_counter() - start:.1f} s); results in {outdir}/"
    )
    if failed:
        click.echo("failed jobs:", err=True)
        for job, record in failed:
            click.echo(f"  {job.name} ({job.job_id}, {job.source}): {record['error']}", err=True)
        sys.exit(EXIT_FAILED)
