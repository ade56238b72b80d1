"""Run a job matrix (in-process, loky or Dask: :mod:`.executors`), keeping each finished job on disk at once.

The worker that runs a job writes its series and its reductions (the part file
``OUTDIR/parts/<job_id>.arrow.zst``, :mod:`dlcrunner.io.job_parts`) itself and hands back a small status
record (status, part name, the part's SHA-256), which the ``dlc`` process writes atomically to
``OUTDIR/jobs/<job_id>.json`` as soon as it arrives; so a campaign killed at any moment keeps
everything it finished, rerunning the same command skips those jobs (``resume``), and the
aggregated Parquet is the same as an uninterrupted run's, because aggregation reads the parts in
job-matrix order, never in completion order.
A job that raises or diverges is recorded as failed with its reason; the others go on.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from dlcrunner.campaign.records import RESULT_VERSION, WARNINGS_KEY, WRITTEN_KEY
from dlcrunner.campaign.worker import execute_job
from dlcrunner.errors import InputError

if TYPE_CHECKING:  # annotations only: ``dlc sim``'s wind-speed check needs no table machinery
    from dlcrunner.campaign.tables import Job


@dataclass(frozen=True)
class CampaignOptions:
    """What every job of a campaign shares."""

    turbine: str  # bundled template name or path
    overrides: tuple[tuple[str, Any], ...] = ()  # --set overrides, applied before each job's own
    keep_timeseries: bool = False  # write every job's full series under OUTDIR/timeseries/
    wind_cache: str | None = None  # folder of the turbulence boxes (--wind-cache); None: OUTDIR/wind_cache
    wind_cache_size: int | None = None  # [B] largest size of the kept boxes (LRU); 0 keeps none; None: no limit


@dataclass(frozen=True)
class Progress:
    """Counts reported after each finished job."""

    done: int
    failed: int
    skipped: int
    total: int
    elapsed: float  # [s]

    @property
    def finished(self) -> int:
        """Jobs accounted for (done, failed or skipped)."""
        return self.done + self.failed + self.skipped


def job_fingerprint(job: Job, options: CampaignOptions, template_digest: str, trace: Any = None) -> str:
    """Hash of everything that defines a job's results beyond its table row.

    ``job_id`` comes from the table alone; the same row run on another template or with other
    ``--set`` overrides is another simulation, so a finished record is reused only when its
    fingerprint (template file content, every override, the case, the result format, and the
    points of an imposed frequency trace, which the overrides name only by their file) matches.
    """
    import hashlib
    import json

    from dlcrunner import __version__

    content = {
        "template": template_digest,
        "overrides": [list(item) for item in (*options.overrides, *job.overrides)],
        "case": dict(job.case),
        "transient": job.transient,
        "result_version": RESULT_VERSION,
        "dlcrunner_version": __version__,
    }
    if trace:
        content["trace"] = trace
    return hashlib.sha256(json.dumps(content, sort_keys=True, default=str).encode()).hexdigest()[:16]


def job_payload(
    job: Job,
    options: CampaignOptions,
    fingerprint: str,
    turbine: ResolvedTurbine,
    wind_cache: str | None = None,
    outdir: Path | None = None,
) -> dict[str, Any]:
    """The plain, serialisable description a worker receives and rebuilds everything from.

    It carries the validated turbine itself (its plain data, every override applied), not a
    template path, so a worker needs no access to the client's template files; ``outdir`` is the
    campaign folder the worker writes the job's part file and series into (on a cluster, a folder
    every worker sees: a shared file system), None to write nothing and return the reductions.
    ``wind_cache`` is the folder of the turbulence boxes the variants of a case share; a worker that
    cannot use it regenerates the identical box from its key.
    """
    return {
        "fingerprint": fingerprint,
        "job_id": job.job_id,
        "name": job.name,
        "source": job.source,
        "case": dict(job.case),
        "transient": job.transient,
        "turbine": turbine.data,
        "turbine_key": turbine.key,
        "wind_cache": wind_cache,
        "wind_cache_size": options.wind_cache_size,
        # absolute: a Dask worker on another machine or in another folder writes to the same shared folder
        "outdir": None if outdir is None else str(Path(outdir).absolute()),
        "series_paths": {} if outdir is None else {
            name: str(path.absolute()) for name, path in series_paths(outdir, job, options).items()
        },  # fmt: skip
    }


@dataclass(frozen=True)
class ResolvedTurbine:
    """A validated turbine as plain data (``Turbine.to_dict``) and a digest of that data."""

    data: dict[str, Any]
    key: str


def is_representative(job: Job) -> bool:
    """Whether ``job`` keeps a short series around its event: the first seed of each event variant."""
    return job.seed_index == 1 and job.case.get("event_size", 0.0) != 0.0


def representative_path(outdir: Path, job_id: str) -> Path:
    """Where the representative series of ``job_id`` lives."""
    return Path(outdir) / "representative" / f"{job_id}.parquet"


def overrides_key(job: Job) -> str:
    """A job's template-key overrides as text (list values are not hashable)."""
    import json

    return json.dumps(job.overrides, sort_keys=True, default=str)


def validate_jobs(jobs: Sequence[Job], options: CampaignOptions) -> dict[str, ResolvedTurbine]:
    """Build the turbine of every distinct override set before any job runs.

    Returns
    -------
    dict of ResolvedTurbine
        The validated turbine of each distinct override set (:func:`overrides_key`), as plain data [-].

    Raises
    ------
    InputError
        A template-key column or ``--set`` value the turbine rejects, naming the table row.
    """
    import hashlib
    import json

    from dlcrunner.config import SimulationCase
    from dlcrunner.io.templates import load_turbine

    check_turbine(load_turbine(options.turbine, list(options.overrides)), "--set")
    resolved: dict[str, ResolvedTurbine] = {}
    ranges: dict[str, tuple[float, float]] = {}
    turbines: dict[str, Any] = {}
    for job in jobs:
        SimulationCase.from_dict(dict(job.case), source=job.source)
        key = overrides_key(job)
        if key in resolved:
            check_wind_speed(ranges[key], job.case["wind_speed"], f"{job.source}:wind_speed")
            check_sampling(job, turbines[key])
            continue
        try:
            turbine = load_turbine(options.turbine, [*options.overrides, *job.overrides])
            check_turbine(turbine, job.source)
        except InputError as error:
            raise row_error(job, error) from error
        ranges[key] = (turbine.control.cut_in_wind_speed, turbine.control.cut_out_wind_speed)
        check_wind_speed(ranges[key], job.case["wind_speed"], f"{job.source}:wind_speed")
        turbines[key] = turbine
        check_sampling(job, turbine)
        data = turbine.to_dict()
        digest = hashlib.sha256(json.dumps(data, sort_keys=True, default=str).encode()).hexdigest()[:16]
        resolved[key] = ResolvedTurbine(data, digest)
    return resolved


def _trace_points(turbine: ResolvedTurbine):
    """The points of the turbine's imposed frequency trace, or None (they enter the job's fingerprint)."""
    event = turbine.data.get("event", {})
    return [event.get("trace_time"), event.get("trace_frequency")] if event.get("trace_time") else None


def check_sampling(job: Job, turbine) -> None:
    """Refuse a job whose written samples cannot carry its reductions, before any job runs.

    The analysed run (the samples at or after the transient, at ``solver.output_step``) needs 3
    samples; an event needs a sample in the 5 s before it and 3 at or after it
    (:func:`dlcrunner.post.kpi.event_samples`) and 3 in its window
    (:func:`dlcrunner.post.event_window.event_window_bounds`): the checks the job's reduction makes.

    Raises
    ------
    InputError
        Naming the row's ``event_time`` (or the row, without an event), the sampling and what is allowed.
    """
    from dlcrunner.post.event_window import event_window_bounds
    from dlcrunner.post.kpi import MIN_SAMPLES_AFTER_EVENT, PRE_EVENT_WINDOW, event_samples
    from dlcrunner.simulation.setup import output_times

    duration, event_time = job.case["duration"], job.case["event_time"]
    times = output_times(turbine, duration)
    kept = times[times >= job.transient - 1e-9]
    sampling = (
        f"solver.output_step {turbine.solver.output_step:g} s, duration {duration:g} s, transient {job.transient:g} s"
    )
    if kept.size < 3:
        raise InputError(job.source, "", f"{kept.size} samples are analysed ({sampling}); at least 3 are needed")
    if job.case["event_size"] == 0:
        return
    try:
        event_samples(kept, event_time)
        event_window_bounds(kept, event_time, turbine.analysis.event_window_start, turbine.analysis.event_window_end)
    except ValueError as error:
        latest = kept[-MIN_SAMPLES_AFTER_EVENT]
        if turbine.solver.output_step > PRE_EVENT_WINDOW or latest <= kept[0]:
            allowed = f"no event_time fits: use a solver.output_step <= {PRE_EVENT_WINDOW:g} s or a longer duration"
        else:
            allowed = f"allowed: {kept[0]:g} s < event_time <= {latest:g} s"
        raise InputError(f"{job.source}:event_time", "", f"{event_time!r} s: {error} ({sampling}); {allowed}") from None


def row_error(job: Job, error: InputError) -> InputError:
    """A turbine's refusal of a row's template-key cells, as ``file:line:column`` when one column is to blame."""
    columns = [key for key, _ in job.overrides]
    if error.key in columns:
        return InputError(f"{job.source}:{error.key}", "", error.message)
    named = f" (the row sets {', '.join(columns)})" if columns else ""
    return InputError(job.source, error.key, error.message + named)


def check_wind_speed(turbine_or_range, wind_speed: float, source: str) -> None:
    """Refuse a mean wind speed outside the turbine's cut-in…cut-out range, as bad input naming ``source``.

    The kernel models power production only: below cut-in or above cut-out a real turbine idles
    or is parked (IEC 61400-1 DLC 6.x), which the controller here does not do, so such a case
    would produce power at an extreme pitch instead of telling what a parked turbine sees.

    Parameters
    ----------
    turbine_or_range : Turbine or (float, float)
        The turbine, or its (cut-in, cut-out) wind speeds [m/s].
    wind_speed : float
        Hub-height mean wind speed [m/s].
    source : str
        Where the wind speed came from (``file:line:wind_speed``, ``--wind-speed``) [-].
    """
    if isinstance(turbine_or_range, tuple):
        cut_in, cut_out = turbine_or_range
    else:
        cut_in = turbine_or_range.control.cut_in_wind_speed
        cut_out = turbine_or_range.control.cut_out_wind_speed
    if not cut_in <= wind_speed <= cut_out:
        raise InputError(
            source,
            "",
            f"{wind_speed!r} m/s is outside the turbine's operating range {cut_in:g}..{cut_out:g} m/s "
            "(control.cut_in_wind_speed, control.cut_out_wind_speed): idling and parked turbines are not modelled",
        )


def override_conflicts(jobs: Sequence[Job], options: CampaignOptions) -> list[str]:
    """One line per ``--set`` key that a table column sets too: the table column wins where its cell is set."""
    given = {key for key, _ in options.overrides}
    lines, seen = [], set()
    for job in jobs:
        for key, _ in job.overrides:
            if key in given and key not in seen:
                seen.add(key)
                lines.append(
                    f"--set {key} and the table column {key} ({job.source}) set the same key: "
                    "the table column wins where its cell is not empty"
                )
    return lines


def check_turbine(turbine, source: str) -> None:
    """Refuse a turbine no controller can be designed for (:func:`dlcrunner.simulation.setup.check_turbine`)."""
    from dlcrunner.simulation.setup import check_turbine as check

    check(turbine, source)


def check_campaign(jobs: Sequence[Job], options: CampaignOptions, backend: str = "loky") -> dict[str, ResolvedTurbine]:
    """Everything about a campaign that can be refused before its folder is touched.

    Returns
    -------
    dict of ResolvedTurbine
        :func:`validate_jobs`'s turbines, for :func:`run_campaign` [-].

    Raises
    ------
    InputError
        An unknown backend, ``dask`` without ``distributed``, or a job :func:`validate_jobs` refuses.
    """
    from dlcrunner.campaign import executors

    if backend not in executors.BACKENDS:
        raise InputError("--backend", backend, f"unknown backend; use one of {', '.join(executors.BACKENDS)}")
    if backend == "dask":
        from dlcrunner.campaign.dask_backend import require_distributed

        require_distributed()
    return validate_jobs(jobs, options)


def run_campaign(
    jobs: Sequence[Job],
    outdir: Path,
    options: CampaignOptions,
    *,
    turbines: dict[str, ResolvedTurbine] | None = None,
    n_workers: int | None = None,
    backend: str = "loky",
    scheduler: str | None = None,
    resume: bool = True,
    on_progress: Callable[[Progress], None] | None = None,
    on_warning: Callable[[str], None] | None = None,
    on_start: Callable[[str], None] | None = None,
    on_record: Callable[[dict[str, Any]], None] | None = None,
) -> list[dict[str, Any]]:
    """Run every job not already finished and return all records in job-matrix order.

    Parameters
    ----------
    jobs : sequence of Job
        The expanded job matrix [-].
    outdir : Path
        Campaign folder; job records go to ``outdir/jobs/`` [-].
    options : CampaignOptions
        Turbine and shared overrides [-].
    turbines : dict of ResolvedTurbine, optional
        :func:`check_campaign`'s result when the caller checked the campaign already [-].
    n_workers : int or None
        Worker count: -1 for all cores, None to choose from the jobs (:func:`executors.choose_workers`);
        with ``loky`` a count of 1 runs the jobs in this process [-].
    backend : str
        ``"loky"`` (local processes) or ``"dask"`` (:mod:`dlcrunner.campaign.dask_backend`) [-].
    scheduler : str or None
        Dask scheduler address; None starts a local cluster [-].
    resume : bool
        Skip jobs whose record says ``done`` and whose fingerprint (template, overrides, case)
        matches, and whose series files are in place [-]; failed jobs, jobs of another template
        or other overrides and jobs whose representative series was deleted run again.
    on_progress : callable, optional
        Called with a :class:`Progress` after each job [-].
    on_warning : callable, optional
        Called with one line per job record that cannot be used (not a JSON object, a finished
        record without its reductions, …); that job runs again and its record is rewritten [-].
    on_start : callable, optional
        Called once with where the jobs run (``"in-process"``, ``"loky, 2 workers"``, a scheduler),
        before the first ``on_progress`` when jobs run [-].
    on_record : callable, optional
        Called with each job's record as it is known, the one this function returns: the reused ones in
        job order before any job runs, then each as its job ends (after its file is written) [-].

    Returns
    -------
    list of dict
        One record per job, in job-matrix order; the records of this run carry ``"skipped": False``,
        reused ones ``"skipped": True`` (not written to disk) [-].
    """
    from dlcrunner.io.campaign import (
        check_writable_folders,
        job_record_path,
        read_job_record,
        recover_result_set,
        remove_stale_temporaries,
        write_job_record,
    )
    from dlcrunner.io.job_parts import part_problem
    from dlcrunner.io.job_records import OLDER_VERSION
    from dlcrunner.io.templates import template_digest
    from dlcrunner.io.wind_cache import BOX_FOLDER, CLAIM_WAIT, STENCIL_FOLDER
    from dlcrunner.results import JOBS_FOLDER, PARTS_FOLDER, REPRESENTATIVE_FOLDER, TIMESERIES_FOLDER

    outdir = Path(outdir)
    if turbines is None:
        turbines = check_campaign(jobs, options, backend)
    for line in override_conflicts(jobs, options) if on_warning else ():
        on_warning(line)
    folders = [outdir, outdir / JOBS_FOLDER, outdir / PARTS_FOLDER]
    if any(is_representative(job) for job in jobs):
        folders.append(outdir / REPRESENTATIVE_FOLDER)
    if options.keep_timeseries:
        folders.append(outdir / TIMESERIES_FOLDER)
    check_writable_folders(folders)
    wind_cache = campaign_wind_cache(outdir, options)
    wind_folders = [wind_cache / BOX_FOLDER, wind_cache / STENCIL_FOLDER] if wind_cache else []
    shared = options.wind_cache is not None  # other campaigns may be writing there now: only old leftovers go
    if shared and wind_cache:
        check_writable_folders([wind_cache])
    remove_stale_temporaries(folders + ([] if shared else wind_folders))
    remove_stale_temporaries(wind_folders if shared else [], min_age=CLAIM_WAIT)
    recovered = recover_result_set(outdir)
    if recovered and on_warning:
        verb = "moved in" if recovered == "completed" else "discarded"
        on_warning(f"{outdir}: a killed run had begun writing its result set; that set was {verb}")
    digest = template_digest(options.turbine)
    fingerprints = {
        job.job_id: job_fingerprint(job, options, digest, _trace_points(turbines[overrides_key(job)])) for job in jobs
    }
    records: dict[str, dict[str, Any]] = {}
    pending = []
    older = 0  # finished records of an older result format
    for job in jobs:
        existing, problem = read_job_record(job_record_path(outdir, job.job_id)) if resume else (None, None)
        reusable = (
            existing is not None
            and existing.get("status") == "done"
            and existing.get("fingerprint") == fingerprints[job.job_id]
            and all(path.is_file() for path in series_paths(outdir, job, options).values())
        )
        if reusable:  # the part it names must be the one written with it, and hold what the tables can use
            problem = part_problem(outdir, existing)
            reusable = problem is None
        if problem == OLDER_VERSION:  # one line for the folder, below
            older += 1
        elif problem is not None and on_warning:
            on_warning(f"{job_record_path(outdir, job.job_id)}: {problem}; the job runs again")
        if reusable:
            records[job.job_id] = {**existing, "skipped": True}
            if on_record:
                on_record(records[job.job_id])
        else:
            pending.append(job)
    if older and on_warning:
        folder = job_record_path(outdir, jobs[0].job_id).parent
        old = f"{older} records from an older dlcrunner version (an older result format)"
        on_warning(f"{folder}: {old}: rerun, their jobs run again")
    start = time.perf_counter()
    done = failed = 0
    skipped = len(jobs) - len(pending)

    def started(where: str) -> None:  # the banner first, then the bar: on a terminal the bar is rewritten in place
        if on_start:
            on_start(where)
        if on_progress:
            on_progress(Progress(done, failed, skipped, len(jobs), 0.0))

    if on_progress and not pending:
        on_progress(Progress(done, failed, skipped, len(jobs), 0.0))
    if pending:
        folder = str(wind_cache) if wind_cache else None  # turbulence boxes shared by the variants of a case
        payloads = [
            job_payload(job, options, fingerprints[job.job_id], turbines[overrides_key(job)], folder, outdir)
            for job in pending
        ]
        arriving = _records(payloads, backend, n_workers, scheduler, started)
        try:
            for record in arriving:
                for line in record.pop(WARNINGS_KEY, None) or ():
                    if on_warning:
                        on_warning(f"job {record['job_id']}: {line}")
                if not record.pop(WRITTEN_KEY, False):  # a failed record of a lost job, or a worker's write failed
                    write_job_record(job_record_path(outdir, record["job_id"]), record)
                records[record["job_id"]] = {**record, "skipped": False}
                if on_record:
                    on_record(records[record["job_id"]])
                if record["status"] == "done":
                    done += 1
                else:
                    failed += 1
                if on_progress:
                    on_progress(Progress(done, failed, skipped, len(jobs), time.perf_counter() - start))
        finally:  # interrupted (Ctrl-C, a stop signal) or failed: stop the executor now, not when collected
            close = getattr(arriving, "close", None)
            if close is not None:
                close()
            # a worker stopped mid-write leaves its .tmp
            remove_stale_temporaries(folders + ([] if shared else wind_folders))
    return [records[job.job_id] for job in jobs]


WARM_UP_DURATION = 1.0
"""Simulated time of the warm-up job that compiles the kernel before the workers start [s]."""


def warm_up(payload: dict[str, Any]) -> None:
    """Compile the kernel in this process by running ``payload``'s job for :data:`WARM_UP_DURATION`.

    With a cold numba cache every loky worker would compile the same kernel at once (numba
    compiles one function at a time, so ``n`` workers take ``n`` times the CPU for one result);
    compiled here first, the workers load it from the cache. Its record is discarded and nothing
    is written but the cache; a failure is left for the job itself to report.
    """
    case = {**payload["case"], "duration": min(float(payload["case"]["duration"]), WARM_UP_DURATION)}
    execute_job({**payload, "case": case, "outdir": None, "series_paths": {}, "wind_cache": None})


def _records(payloads, backend, n_workers, scheduler, on_start):
    """The records of ``payloads`` from the chosen executor, in completion order."""
    from dlcrunner.campaign import executors

    if backend == "dask":
        from dlcrunner.campaign.dask_backend import dask_records

        cores = executors.usable_cores()
        workers = cores if n_workers in (None, -1) else n_workers
        return dask_records(
            execute_job,
            executors.dispatch_order(payloads),
            scheduler=scheduler,
            n_workers=workers if scheduler is None else (0 if n_workers in (None, -1) else n_workers),
            on_cluster=(lambda address: on_start(f"dask, scheduler {address}")) if on_start else None,
        )
    durations = [p["case"]["duration"] for p in payloads]
    workers = executors.choose_workers(durations, n_workers)
    if workers > 1:
        from dlcrunner.simulation.compiled import kernel_compiled

        if kernel_compiled() is False:
            warm_up(payloads[0])
    if on_start:
        on_start("in-process" if workers == 1 else f"loky, {workers} workers")
    if workers == 1:
        return executors.in_process_records(execute_job, payloads)
    batch = executors.batch_size(durations, workers)
    return executors.loky_records(execute_job, executors.dispatch_order(payloads), workers, batch)


def campaign_wind_cache(outdir: Path, options: CampaignOptions) -> Path | None:
    """The folder of a campaign's turbulence boxes: ``--wind-cache``, else ``OUTDIR/wind_cache``; None when
    ``--wind-cache-size 0`` keeps none."""
    from dlcrunner.results import WIND_CACHE_FOLDER

    if options.wind_cache_size == 0:
        return None
    return Path(options.wind_cache) if options.wind_cache else Path(outdir) / WIND_CACHE_FOLDER


def series_paths(outdir: Path, job: Job, options: CampaignOptions) -> dict[str, Path]:
    """The series files a done job leaves in ``outdir`` (``representative``, ``timeseries``), written by its worker."""
    from dlcrunner.results import TIMESERIES_FOLDER

    paths = {}
    if is_representative(job):
        paths["representative"] = representative_path(outdir, job.job_id)
    if options.keep_timeseries:
        paths["timeseries"] = Path(outdir) / TIMESERIES_FOLDER / f"{job.name}_{job.job_id}.parquet"
    return paths
