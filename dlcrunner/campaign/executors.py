"""Where a campaign's jobs run: in the ``dlc`` process, on loky worker processes, or on Dask.

Every executor takes the same plain job payloads (:func:`dlcrunner.campaign.runner.job_payload`)
and yields the same records (:func:`dlcrunner.campaign.worker.execute_job`) in completion order.
The worker writes its job's files, the job record last; the runner writes only the records no
worker wrote (a lost job's, one whose write failed), so the files do not depend on where a job ran.

* ``in-process`` (``-j 1``, and campaigns too small to pay for worker start-up): the jobs run one
  after the other in the calling process;
* ``loky`` (the process pool vendored in joblib, used directly for its initializer and its broken-pool
  errors): ``-j N`` worker processes, started once per campaign and again after a worker died;
* ``dask`` (:mod:`dlcrunner.campaign.dask_backend`): a ``distributed`` scheduler by address, or a
  local cluster on the loopback interface.

A loky worker whose parent (the ``dlc`` process) died, killed alone by ``kill -9``, notices that
its parent changed within :data:`PARENT_POLL` and exits, from the moment it started (not its first
job), so no worker or resource tracker is left behind computing for nobody. A job whose worker dies
under it runs once more, alone, then is recorded failed (:func:`loky_records`).
"""

from __future__ import annotations

import math
import os
import queue
import threading
import time
from collections.abc import Callable, Iterable, Iterator, Sequence
from typing import Any

BACKENDS = ("loky", "dask")
"""Values of ``dlc run --backend``."""

WORKER_START_UP = 2.0
"""Expected start-up of one worker process (spawn, imports, numba cache, BEM tables) [s]."""

JOB_OVERHEAD = 0.05
"""Expected fixed cost of a job beyond its simulated time: set-up, wind synthesis, reductions [s]."""

SIMULATED_PER_SECOND = 500.0
"""Expected simulated seconds per wall second of one job on one core, reductions included [-]
(``make bench``'s 216 jobs of 200 s with the templates' full model, the per-blade rotor's settling
included: 97 s of CPU in-process, 0.45 s per job)."""

PARENT_POLL = 0.5
"""Interval at which a loky worker checks that the ``dlc`` process still lives [s]."""

KILL_WAIT = 10.0
"""Longest wait, after an early stop killed the workers, for their processes to be gone [s]."""

_watching = threading.Event()


def expected_job_time(duration: float) -> float:
    """Expected wall time of one job of ``duration`` simulated seconds on one core [s]."""
    return JOB_OVERHEAD + duration / SIMULATED_PER_SECOND


def usable_cores() -> int:
    """Cores this process may run on (its CPU affinity where the system tells it) [-]."""
    if hasattr(os, "sched_getaffinity"):
        return len(os.sched_getaffinity(0))
    return os.cpu_count() or 1


def choose_workers(durations: Sequence[float], requested: int | None, cores: int | None = None) -> int:
    """Worker count for a campaign; 1 means "in the calling process".

    Parameters
    ----------
    durations : sequence of float
        Simulated time of each pending job [s].
    requested : int or None
        ``-j``: a count, -1 for every core, None to choose [-].
    cores : int, optional
        Usable cores (default: this process's CPU affinity) [-].

    Returns
    -------
    int
        ``requested`` when given (every core for -1), never more than the jobs; otherwise the
        count ``n`` that minimises the expected campaign time ``S + W / n`` (``S`` the worker
        start-up :data:`WORKER_START_UP`, ``W`` the summed :func:`expected_job_time`) against the
        in-process time ``W``, so a campaign of a few seconds runs in-process [-].

    Notes
    -----
    Workers start in parallel, so ``n`` of them cost one start-up ``S`` of wall time before the
    first job; with ``W`` of work the campaign takes about ``S + W / n`` on ``n`` cores, and ``W``
    in-process (the calling process has imported everything already). More workers than cores
    only share the cores, so ``n <= cores``.
    """
    cores = cores or usable_cores()
    jobs = len(durations)
    if jobs == 0:
        return 1
    if requested is not None:
        return max(1, min(jobs, cores if requested == -1 else requested))
    work = math.fsum(expected_job_time(d) for d in durations)
    workers = max(1, min(jobs, cores))
    return workers if workers > 1 and WORKER_START_UP + work / workers < work else 1


def dispatch_order(payloads: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """The order in which job payloads go to parallel workers: the first users of each wind box spread out.

    Parameters
    ----------
    payloads : sequence of dict
        Job payloads (:func:`dlcrunner.campaign.runner.job_payload`), in job-matrix order [-].

    Returns
    -------
    list of dict
        The same payloads. Those that share a turbulence box (same wind speed, seed, turbulence,
        duration and turbine; the controller, gearbox and event variants of a case) form a group,
        and the groups of one Mann stencil (same wind speed, duration and turbine) a family. The
        groups are taken first one of each family, then the rest family by family, and the jobs
        dealt round-robin over them: the workers' first jobs make different stencils and boxes
        side by side, the later boxes of a family follow one another (its stencil stays in a
        worker's memory), and a box's other users come when it is on disk.

    Notes
    -----
    In job-matrix order the variants of a case are adjacent, so two workers start the first two
    jobs of a case together: one makes its box (and stencil: 0.8–1.1 s for the 216-job bench
    table's 200 s boxes) while the other waits for it (:func:`dlcrunner.io.wind_cache.claim_entry`).
    In-process jobs keep the job-matrix order (one process waits for nobody). The results do not
    depend on the order: records are written and aggregated by job, in job-matrix order.
    """
    families: dict[tuple, dict[tuple, list[dict[str, Any]]]] = {}
    for payload in payloads:
        case = payload["case"]
        family = (case["wind_speed"], case["duration"], payload.get("turbine_key"))
        families.setdefault(family, {}).setdefault((case["seed"], case.get("ti")), []).append(payload)
    groups = [list(boxes.values()) for boxes in families.values()]
    ordered = [boxes[0] for boxes in groups] + [group for boxes in groups for group in boxes[1:]]
    return [group[k] for k in range(max(map(len, ordered), default=0)) for group in ordered if k < len(group)]


def in_process_records(execute: Callable[[dict], dict], payloads: Iterable[dict[str, Any]]) -> Iterator[dict[str, Any]]:
    """Run each payload in this process, in order."""
    for payload in payloads:
        yield execute(payload)


WORKER_THREAD_VARIABLES = (
    "OMP_NUM_THREADS",
    "OPENBLAS_NUM_THREADS",
    "MKL_NUM_THREADS",
    "BLIS_NUM_THREADS",
    "VECLIB_MAXIMUM_THREADS",
    "NUMBA_NUM_THREADS",
    "NUMEXPR_NUM_THREADS",
)
"""Thread-pool sizes set in each loky worker (as joblib's loky backend sets them): ``cores // workers``
unless this process's environment sets them, so the workers do not oversubscribe the cores."""

KILLED_WORKER_ATTEMPTS = 2
"""Runs of a job whose worker process died under it (the out-of-memory killer, a crash) before the job
is recorded as failed; the first death only reschedules it [-]."""


def worker_environment(n_workers: int) -> dict[str, str]:
    """The environment variables of :data:`WORKER_THREAD_VARIABLES` for ``n_workers`` workers."""
    threads = str(max(usable_cores() // max(n_workers, 1), 1))
    return {name: os.environ.get(name, threads) for name in WORKER_THREAD_VARIABLES}


BATCH_TIME = 1.0
"""Expected work of one loky task, a batch of short jobs sent to a worker together [s]: each task costs the
``dlc`` process its messages (the pickled payloads out, the records back, the pool's threads woken), so
a campaign of jobs of a few tens of milliseconds sends them a second's worth at a time (at most 20 jobs,
a job's expected fixed cost :data:`JOB_OVERHEAD` being 0.05 s)."""


def batch_size(durations: Sequence[float], n_workers: int) -> int:
    """Jobs per loky task: about :data:`BATCH_TIME` of expected work.

    Parameters
    ----------
    durations : sequence of float
        Simulated time of each pending job [s].
    n_workers : int
        Worker processes [-].

    Returns
    -------
    int
        ``floor(BATCH_TIME / t)`` for the mean :func:`expected_job_time` ``t``, and never more than a
        quarter of each worker's share of the jobs, so the last batches still spread over the workers;
        1 for jobs of a second or more (or few of them) [-].
    """
    if not durations:
        return 1
    mean = math.fsum(expected_job_time(d) for d in durations) / len(durations)
    share = len(durations) // (4 * max(n_workers, 1))
    return max(1, min(int(BATCH_TIME / mean), share))


def execute_batch(execute: Callable[[dict], dict], payloads: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """In a worker: ``execute`` each payload in order; their records, in the same order."""
    return [execute(payload) for payload in payloads]


def loky_records(
    execute: Callable[[dict], dict], payloads: Sequence[dict[str, Any]], n_workers: int, batch: int = 1
) -> Iterator[dict[str, Any]]:
    """Run the payloads on ``n_workers`` loky processes; records in completion order, one per payload.

    The payloads go ``batch`` at a time to a worker (:func:`execute_batch`, :func:`batch_size`), whose
    records come back together. A worker process that dies under its job (``kill -9``, the
    out-of-memory killer, a crash in compiled code) breaks the whole pool: every batch then in flight
    is lost with it, and the pool is started again. Each job of a lost batch is a suspect: it runs
    again *alone* (nothing else in flight), so a second death is its own; a job lost
    :data:`KILLED_WORKER_ATTEMPTS` times comes back as a failed record
    (:func:`dlcrunner.campaign.records.failed_record`) with the workers' exit codes, and the campaign
    goes on. Only as many batches as workers are in flight, so a death never takes a job that was not
    in a batch already on a worker.

    Each worker watches the ``dlc`` process from its start (:func:`watch_parent`, the pool's
    initializer), not from its first job: a ``dlc`` killed while its workers still start leaves
    none behind. Stopped early (the caller closes the generator: Ctrl-C, a stop signal, a full
    disk), the workers are killed at once.
    """
    from concurrent.futures import FIRST_COMPLETED, wait

    from joblib.externals.loky import ProcessPoolExecutor
    from joblib.externals.loky.process_executor import BrokenProcessPool

    from dlcrunner.campaign.records import failed_record

    def start():
        return ProcessPoolExecutor(
            max_workers=n_workers, initializer=_start_worker, initargs=(os.getpid(),), env=worker_environment(n_workers)
        )

    executor = start()
    waiting, suspects = list(reversed(payloads)), []
    in_flight: dict[Any, list[dict[str, Any]]] = {}
    deaths: dict[str, int] = {}

    def submit(jobs: list[dict[str, Any]]) -> None:
        in_flight[executor.submit(execute_batch, execute, jobs)] = jobs

    def fill():  # as many batches in flight as workers; a suspect alone
        if suspects:
            if not in_flight:
                submit([suspects.pop()])
            return
        while waiting and len(in_flight) < n_workers:
            submit([waiting.pop() for _ in range(min(batch, len(waiting)))])

    try:
        fill()
        while in_flight:
            finished, _ = wait(in_flight, return_when=FIRST_COMPLETED)
            records, broken = [], None
            for future in finished:
                error = future.exception()
                if isinstance(error, BrokenProcessPool):
                    broken = error
                    continue
                jobs = in_flight.pop(future)
                records += future.result() if error is None else [failed_record(job, f"{error!r}") for job in jobs]
            if broken is None:
                fill()  # before handing the records over: the workers need not wait for their writing
                yield from records
                continue
            executor.shutdown(wait=True, kill_workers=True)
            for future, jobs in in_flight.items():
                if future.done() and future.exception() is None:  # finished before the pool broke
                    records += future.result()
                    continue
                for payload in jobs:
                    deaths[payload["job_id"]] = deaths.get(payload["job_id"], 0) + 1
                    if deaths[payload["job_id"]] < KILLED_WORKER_ATTEMPTS:
                        suspects.insert(0, payload)
                    else:
                        records.append(failed_record(payload, killed_reason(broken, deaths[payload["job_id"]])))
            in_flight.clear()
            executor = start()
            fill()
            yield from records
    except BaseException:
        _kill(executor)
        raise
    executor.shutdown(wait=True)


def _kill(executor) -> None:
    """Shut a loky pool down at once, its workers killed.

    loky's shutdown with ``kill_workers`` drops the pending work items and then moves the queued
    work ids on to the workers, which finds them gone: a ``KeyError`` traceback from its manager
    thread on the terminal at every early stop (Ctrl-C, a full disk). Emptying the queue of work
    ids first (a private attribute, hence the guard) leaves it nothing to move.

    The kill is a signal, so it returns before the workers are gone; a worker still running would
    go on writing (a wind box's ``.tmp`` beside the cache entry) after the runner swept the folders
    for what a stopped worker leaves. So this waits, up to :data:`KILL_WAIT`, until every worker
    process has ended and been reaped.
    """
    work_ids = getattr(executor, "_work_ids", None)
    while work_ids is not None:
        try:
            work_ids.get(block=False)
        except queue.Empty:
            break
    workers = list((getattr(executor, "_processes", None) or {}).values())
    executor.shutdown(wait=False, kill_workers=True)
    deadline = time.monotonic() + KILL_WAIT
    for worker in workers:
        worker.join(max(deadline - time.monotonic(), 0.0))


def killed_reason(error: BaseException, deaths: int) -> str:
    """Why a job whose worker died ``deaths`` times has no results, with the exit codes loky reports."""
    marker = "exit codes of the workers are"
    text = str(error)
    how = f"exit codes {text.split(marker, 1)[1].strip(' .')}" if marker in text else type(error).__name__
    return f"its worker process died {deaths} times running it ({how}): killed (out of memory, kill -9) or crashed"


def _start_worker(parent: int) -> None:
    """A loky worker's initializer: leave at once if the ``dlc`` process died while it started, else watch it."""
    if os.getppid() != parent:
        os._exit(3)
    watch_parent(parent)


def watch_parent(parent: int, poll: float = PARENT_POLL) -> bool:
    """In a worker process, exit when the process ``parent`` is no longer this one's parent.

    Starts (once per process) a daemon thread that checks ``os.getppid()`` every ``poll`` seconds:
    when the ``dlc`` process is killed, its workers are re-parented and leave at once instead of
    finishing their queue for nobody. Nothing happens in the parent process itself or in a
    process that is not ``parent``'s child (a Dask worker's parent is its nanny).

    Returns
    -------
    bool
        Whether this call started the watch [-].
    """
    if os.getpid() == parent or os.getppid() != parent or _watching.is_set():
        return False
    _watching.set()

    def watch():
        while os.getppid() == parent:
            threading.Event().wait(poll)
        os._exit(3)  # the parent is gone: nobody will read what this worker computes

    threading.Thread(target=watch, name="dlcrunner-parent-watch", daemon=True).start()
    return True
