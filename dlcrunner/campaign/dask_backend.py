"""Run a campaign's jobs on a Dask ``distributed`` cluster (``dlc run --backend dask``).

``distributed`` is an optional extra (``pip install 'dlcrunner[distributed]'``). The jobs go to
the scheduler at ``--scheduler ADDRESS`` (``tcp://host:8786``, ``tls://…`` with the TLS settings
of the Dask configuration), or to a :class:`distributed.LocalCluster` started for the campaign:
process workers with one thread each, scheduler, workers, nannies and dashboard bound to
127.0.0.1 only.

Why ``distributed`` futures and not joblib's Dask backend: each job is one future, so a job whose
worker died more often than the scheduler allows (``distributed.scheduler.allowed-failures``)
comes back as that job's failed record with the reason, while the others go on (joblib raises
the first error and abandons the rest); the validated turbine is sent once per override set (as a
task, recomputed if the worker holding it dies) instead of travelling with every job; and
submission is windowed (:data:`IN_FLIGHT_PER_WORKER`), so neither the client nor the scheduler
holds a 100 000-job campaign at once.

A job's payload carries the resolved turbine and case; the worker writes the job's part, series and
record into ``OUTDIR``, so ``OUTDIR`` must be a folder every worker sees (a shared file system), and
returns only the small status record (``docs/campaigns-at-scale.md``).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from contextlib import ExitStack
from typing import Any

from dlcrunner.campaign.records import failed_record
from dlcrunner.errors import InputError

MISSING = "needs the optional package 'distributed': pip install 'dlcrunner[distributed]'"
"""Message when ``--backend dask`` is asked for without ``distributed`` installed."""

LOOPBACK = "127.0.0.1"
"""Interface of the local cluster's scheduler, workers and dashboard."""

ALLOWED_FAILURES = 2
"""Workers that may die running one job of a local cluster before the job is recorded as failed [-]
(the scheduler then reports ``KilledWorker``); a remote scheduler keeps its own setting."""

IN_FLIGHT_PER_WORKER = 4
"""Jobs submitted ahead per worker: enough to keep every worker busy, few enough to bound memory [-]."""

WAIT_FOR_WORKERS = 120.0
"""How long ``--workers N`` with ``--scheduler`` waits for that many workers [s]."""

HANDSHAKE_TIMEOUT = 20.0
"""How long the check of ``--scheduler`` waits to connect and for the scheduler's first message [s]."""

HANDSHAKE_MAX_BYTES = 1 << 20
"""Largest first message accepted from a scheduler [B]; a Dask handshake is a few hundred bytes, and a
length read from another protocol's reply (``HTTP/1.1`` as a length is 3.5 EiB) is far larger."""

TLS_SETTINGS = (
    "distributed.comm.tls.ca-file, distributed.comm.tls.client.cert and distributed.comm.tls.client.key "
    "(a ~/.config/dask/*.yaml file or DASK_DISTRIBUTED__COMM__TLS__CA_FILE, ..._CLIENT__CERT, ..._CLIENT__KEY)"
)
"""The Dask configuration a ``tls://`` scheduler needs, named in the error when it is missing."""


def require_distributed():
    """Import ``distributed``, or fail with one line saying how to install it."""
    try:
        import distributed
    except ImportError:
        raise InputError("--backend", "dask", MISSING) from None
    return distributed


def local_cluster(n_workers: int, *, allowed_failures: int = ALLOWED_FAILURES):
    """A ``LocalCluster`` of ``n_workers`` process workers, one thread each, on the loopback only.

    The dashboard is started (on 127.0.0.1, a free port) only when bokeh is installed.
    """
    distributed = require_distributed()
    import importlib.util

    import dask

    dashboard = f"{LOOPBACK}:0" if importlib.util.find_spec("bokeh") else None
    with dask.config.set({"distributed.scheduler.allowed-failures": allowed_failures}):
        return distributed.LocalCluster(
            n_workers=n_workers,
            threads_per_worker=1,
            processes=True,
            host=LOOPBACK,
            scheduler_port=0,
            dashboard_address=dashboard,
            worker_dashboard_address=None,
            silence_logs=40,  # errors only: the progress line is the campaign's output
        )


def is_loopback(address: str) -> bool:
    """Whether a scheduler address is on this machine's loopback interface."""
    host = address.split("://", 1)[-1].rsplit(":", 1)[0].strip("[]")
    return host in ("localhost", "::1") or host.startswith("127.")


def check_scheduler(address: str, timeout: float | None = None) -> None:
    """Refuse a ``tcp://`` or ``tls://`` address that is not a Dask scheduler, before Dask connects.

    A Dask scheduler sends its handshake first: an 8-byte little-endian length, then that many
    bytes. ``distributed`` reads the length without a bound or a timeout, so another service on the
    port either makes it allocate whatever length its reply spells, or waits for ever; here the
    first message is read with ``timeout`` and a length over :data:`HANDSHAKE_MAX_BYTES` is refused.
    A ``tls://`` address without Dask's TLS settings is refused naming them. Other schemes are left
    to Dask.

    Parameters
    ----------
    address : str
        The ``--scheduler`` address [-].
    timeout : float, optional
        For the connection and for each read; default :data:`HANDSHAKE_TIMEOUT` [s].

    Raises
    ------
    InputError
        No TLS configuration, nothing listening, no handshake within ``timeout``, or a first
        message that is not a Dask handshake.
    """
    import socket
    import struct

    from distributed.comm.addressing import parse_address, parse_host_port
    from distributed.security import Security

    timeout = HANDSHAKE_TIMEOUT if timeout is None else timeout
    scheme, location = parse_address(address)
    if scheme not in ("tcp", "tls"):
        return
    context = None
    if scheme == "tls":
        context = Security().get_connection_args("client").get("ssl_context")
        if context is None:
            raise InputError("--scheduler", address, f"tls:// needs Dask's TLS settings: set {TLS_SETTINGS}")
    try:
        host, port = parse_host_port(location)
    except ValueError as error:
        raise InputError("--scheduler", address, f"not host:port ({error}); use tcp://host:8786") from None

    def fail(what: str):
        return InputError(
            "--scheduler", address, f"not a Dask scheduler: {what} (use the scheduler's address, port 8786 by default)"
        )

    try:
        with socket.create_connection((host, port), timeout=timeout) as plain:
            stream = context.wrap_socket(plain, server_hostname=host) if context else plain
            with stream:
                length = struct.unpack("<Q", _receive(stream, 8))[0]
                if not 0 < length <= HANDSHAKE_MAX_BYTES:
                    raise fail(f"its first message announces {length} bytes, a Dask handshake is under 1 MiB")
                _receive(stream, length)
    except TimeoutError:
        raise fail(f"no Dask handshake within {timeout:g} s") from None
    except EOFError:
        raise fail("it closed the connection before a Dask handshake") from None
    except OSError as error:
        raise InputError("--scheduler", address, f"cannot reach the Dask scheduler: {error}") from None


def _receive(stream, size: int) -> bytes:
    """Exactly ``size`` bytes from a socket (EOFError if it closes first)."""
    chunks, left = [], size
    while left:
        chunk = stream.recv(min(left, 1 << 16))
        if not chunk:
            raise EOFError
        chunks.append(chunk)
        left -= len(chunk)
    return b"".join(chunks)


def dask_records(
    execute: Callable[[dict], dict],
    payloads: Sequence[dict[str, Any]],
    *,
    scheduler: str | None,
    n_workers: int,
    on_cluster: Callable[[str], None] | None = None,
) -> Iterator[dict[str, Any]]:
    """Run the payloads on Dask; records in completion order, one per payload, none lost.

    Parameters
    ----------
    execute : callable
        The job function (a payload → its record; never raises) [-].
    payloads : sequence of dict
        Job payloads, each with its resolved turbine under ``"turbine"`` [-].
    scheduler : str or None
        Scheduler address; None starts a local cluster of ``n_workers`` [-].
    n_workers : int
        Workers of the local cluster; with ``scheduler``, how many to wait for (0: none) [-].
    on_cluster : callable, optional
        Called once with the scheduler's address [-].
    """
    distributed = require_distributed()
    with ExitStack() as stack:
        if scheduler is None:
            cluster = stack.enter_context(local_cluster(n_workers))
            client = stack.enter_context(distributed.Client(cluster))
        else:
            check_scheduler(scheduler)
            try:
                client = stack.enter_context(distributed.Client(scheduler, timeout="20s"))
            except (OSError, TimeoutError, ValueError) as error:
                raise InputError("--scheduler", scheduler, f"cannot reach the Dask scheduler: {error}") from None
            if n_workers > 0:
                try:
                    client.wait_for_workers(n_workers, timeout=WAIT_FOR_WORKERS)
                except TimeoutError:
                    joined = len(client.scheduler_info().get("workers", {}))
                    raise InputError(
                        "--workers",
                        str(n_workers),
                        f"only {joined} workers joined {scheduler} within {WAIT_FOR_WORKERS:g} s",
                    ) from None
        if on_cluster:
            on_cluster(client.scheduler.address)
        yield from _run(distributed, client, execute, payloads, n_workers)


def _run(distributed, client, execute, payloads, n_workers) -> Iterator[dict[str, Any]]:
    turbines: dict[str, Any] = {}  # turbine key → the future of its data, sent once
    window = IN_FLIGHT_PER_WORKER * max(1, n_workers, len(client.scheduler_info().get("workers", {})))
    queue = iter(payloads)
    submitted: dict[Any, dict[str, Any]] = {}

    def submit_next(completed):
        payload = next(queue, None)
        if payload is None:
            return
        key = payload["turbine_key"]
        if key not in turbines:
            # a task that returns the data, not scattered data: a worker that dies holding it takes
            # scattered data with it for good, while a task's result is computed again
            turbines[key] = client.submit(_turbine_data, payload["turbine"], key=f"dlc-turbine-{key}", pure=False)
        light = {k: v for k, v in payload.items() if k != "turbine"}
        future = client.submit(
            _execute_with_turbine, execute, light, turbines[key], key=f"dlc-job-{payload['job_id']}", pure=False
        )
        submitted[future] = payload
        completed.add(future)

    completed = distributed.as_completed()
    for _ in range(window):
        submit_next(completed)
    for future in completed:
        payload = submitted.pop(future)
        try:
            record = future.result()
        except Exception as error:  # the worker died (KilledWorker) or the scheduler lost it
            record = failed_record(payload, f"lost on the Dask cluster: {type(error).__name__}: {error}")
        future.release()
        submit_next(completed)
        yield record


def _turbine_data(data: dict[str, Any]) -> dict[str, Any]:
    return data


def _execute_with_turbine(execute, payload: dict[str, Any], turbine: dict[str, Any]) -> dict[str, Any]:
    return execute({**payload, "turbine": turbine})
