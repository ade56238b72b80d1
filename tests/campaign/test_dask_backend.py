"""``dlc run --backend dask``: the same result files as loky, on a real cluster of process workers, and no job lost."""

import os
import sys
import threading
import time
from pathlib import Path

import pandas as pd
import pytest
from click.testing import CliRunner

from dlcrunner.cli import main
from dlcrunner.results import RESULT_KINDS

distributed = pytest.importorskip("distributed")

SMOKE = Path(__file__).resolve().parents[2] / "dlc_tables" / "smoke.csv"
SERIES_FOLDERS = ("representative",)


def dlc(*args):
    result = CliRunner().invoke(main, [str(a) for a in args])
    return result.exit_code, result.output


def result_bytes(outdir: Path) -> dict[str, bytes]:
    """Every result file's bytes but jobs.parquet (its wall_time differs between any two runs)."""
    files = {f"{kind}.parquet": (outdir / f"{kind}.parquet").read_bytes() for kind in RESULT_KINDS if kind != "jobs"}
    for folder in SERIES_FOLDERS:
        files.update({f"{folder}/{p.name}": p.read_bytes() for p in sorted((outdir / folder).iterdir())})
    return files


def assert_same_results(first: Path, second: Path):
    assert result_bytes(first) == result_bytes(second)
    jobs = [pd.read_parquet(folder / "jobs.parquet").drop(columns="wall_time") for folder in (first, second)]
    pd.testing.assert_frame_equal(*jobs)


@pytest.fixture(scope="module")
def cluster():
    from dlcrunner.campaign.dask_backend import local_cluster

    with local_cluster(2) as cluster, distributed.Client(cluster) as client:
        client.wait_for_workers(2)
        yield cluster, client


@pytest.fixture(scope="module")
def loky_runs(tmp_path_factory):
    folder = tmp_path_factory.mktemp("loky")
    for workers in (1, 2):
        code, output = dlc("run", SMOKE, "-o", folder / f"j{workers}", "-j", workers)
        assert code == 0, output
    return folder / "j1", folder / "j2"


def test_the_local_cluster_listens_on_the_loopback_only(cluster):
    _, client = cluster
    info = client.scheduler_info()
    assert info["address"].startswith("tcp://127.0.0.1:")
    assert len(info["workers"]) == 2
    for address, worker in info["workers"].items():
        assert address.startswith("tcp://127.0.0.1:")
        assert worker["nthreads"] == 1
        assert worker["nanny"].startswith("tcp://127.0.0.1:")  # a process worker, restarted by its nanny

    def dashboard_hosts(dask_scheduler):  # the dashboard, when bokeh is installed
        servers = dask_scheduler.services.values()
        return [
            str(s.getsockname()[0])
            for server in servers
            for s in getattr(server, "http_server", server)._sockets.values()
        ]

    assert set(client.run_on_scheduler(dashboard_hosts)) <= {"127.0.0.1"}


@pytest.mark.slow
def test_dask_gives_the_loky_result_files_byte_for_byte(cluster, loky_runs, tmp_path):
    serial, parallel = loky_runs
    assert_same_results(serial, parallel)
    code, output = dlc(
        "run", SMOKE, "-o", tmp_path / "dask", "--backend", "dask", "--scheduler", cluster[0].scheduler_address
    )
    assert code == 0, output
    assert "7 done, 0 failed" in output and "dask, scheduler tcp://127.0.0.1:" in output
    assert_same_results(serial, tmp_path / "dask")
    code, output = dlc(
        "run", SMOKE, "-o", tmp_path / "dask", "--backend", "dask", "--scheduler", cluster[0].scheduler_address
    )
    assert code == 0 and "0 done, 0 failed, 7 skipped" in output, output  # the same resume semantics


@pytest.mark.slow
def test_a_worker_killed_mid_job_loses_no_job(cluster, loky_runs, tmp_path):
    _, client = cluster
    killed = []

    def kill_a_busy_worker():
        deadline = time.monotonic() + 120.0
        while time.monotonic() < deadline and not killed:
            busy = [worker for worker, tasks in client.processing().items() if tasks]
            if busy:
                pids = client.run(os.getpid, workers=busy[:1])
                os.kill(pids[busy[0]], 9)
                killed.append(busy[0])
            time.sleep(0.02)

    killer = threading.Thread(target=kill_a_busy_worker)
    killer.start()
    code, output = dlc(
        "run", SMOKE, "-o", tmp_path / "dask", "--backend", "dask", "--scheduler", client.scheduler.address
    )
    killer.join()
    assert killed, "no worker was killed"
    assert code == 0 and "7 done, 0 failed" in output, output
    assert_same_results(loky_runs[0], tmp_path / "dask")
    client.wait_for_workers(2)  # the nanny restarted it


def _exit_in_worker(payload):
    os._exit(1)  # a worker that dies running this job, every time


@pytest.mark.slow
def test_a_job_whose_worker_dies_every_time_is_a_failed_record_with_the_reason():
    import cloudpickle

    from dlcrunner.campaign.dask_backend import dask_records, local_cluster

    cloudpickle.register_pickle_by_value(sys.modules[__name__])  # the workers cannot import the tests
    payloads = [{"job_id": "abc", "fingerprint": "f", "turbine": {}, "turbine_key": "k"}]
    with local_cluster(1, allowed_failures=1) as cluster:
        records = list(dask_records(_exit_in_worker, payloads, scheduler=cluster.scheduler_address, n_workers=1))
    assert [r["job_id"] for r in records] == ["abc"]
    assert records[0]["status"] == "failed" and "KilledWorker" in records[0]["error"]


def test_a_missing_distributed_is_one_line_naming_the_extra(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "distributed", None)  # import distributed raises ImportError
    code, output = dlc("run", SMOKE, "-o", tmp_path / "out", "--backend", "dask")
    assert code == 2
    assert output.strip().splitlines() == [
        "error: --backend: dask: needs the optional package 'distributed': pip install 'dlcrunner[distributed]'"
    ]
    assert not (tmp_path / "out").exists()


def test_scheduler_without_the_dask_backend_is_bad_input(tmp_path):
    code, output = dlc("run", SMOKE, "-o", tmp_path / "out", "--scheduler", "tcp://127.0.0.1:1")
    assert code == 2 and "needs --backend dask" in output


def test_an_unreachable_scheduler_is_named(tmp_path):
    code, output = dlc("run", SMOKE, "-o", tmp_path / "out", "--backend", "dask", "--scheduler", "tcp://127.0.0.1:9")
    assert code == 2 and "tcp://127.0.0.1:9" in output and "cannot reach the Dask scheduler" in output


def test_workers_that_never_join_are_named(cluster, tmp_path, monkeypatch):
    from dlcrunner.campaign import dask_backend

    monkeypatch.setattr(dask_backend, "WAIT_FOR_WORKERS", 1.0)
    address = cluster[0].scheduler_address
    code, output = dlc(
        "run", SMOKE, "-o", tmp_path / "out", "--backend", "dask", "--scheduler", address, "--workers", 5
    )
    assert code == 2, output
    assert f"--workers: 5: only 2 workers joined {address} within 1 s" in output


@pytest.fixture
def not_dask():
    """A TCP service on the loopback that is not Dask: ``answer`` is sent on connecting (None: nothing)."""
    import socket

    servers = []

    def serve(answer: bytes | None) -> str:
        listener = socket.create_server(("127.0.0.1", 0))
        servers.append(listener)

        def accept():
            while True:
                try:
                    connection, _ = listener.accept()
                except OSError:
                    return
                if answer is not None:
                    connection.sendall(answer)
                servers.append(connection)

        threading.Thread(target=accept, daemon=True).start()
        return f"tcp://127.0.0.1:{listener.getsockname()[1]}"

    yield serve
    for server in servers:
        server.close()


def assert_one_line(code, output, *words):
    lines = [line for line in output.strip().splitlines() if not line.startswith("[")]  # the progress bar
    assert code == 2 and len(lines) == 1 and "Traceback" not in output, output
    assert all(word in lines[0] for word in words), output


def test_an_http_service_on_the_scheduler_port_is_named_not_allocated(not_dask, tmp_path):
    # issue 23: Dask read "HTTP/1." as a frame length and tried to allocate 3 EiB (a traceback)
    address = not_dask(b"HTTP/1.1 400 Bad Request\r\nContent-Length: 0\r\n\r\n")
    code, output = dlc("run", SMOKE, "-o", tmp_path / "out", "--backend", "dask", "--scheduler", address)
    assert_one_line(code, output, address, "not a Dask scheduler", "announces")


def test_a_silent_service_on_the_scheduler_port_is_named_not_waited_for(not_dask, tmp_path, monkeypatch):
    # issue 23: Dask waits for the handshake without a timeout (for ever)
    from dlcrunner.campaign import dask_backend

    monkeypatch.setattr(dask_backend, "HANDSHAKE_TIMEOUT", 0.5)
    address = not_dask(None)
    code, output = dlc("run", SMOKE, "-o", tmp_path / "out", "--backend", "dask", "--scheduler", address)
    assert_one_line(code, output, address, "no Dask handshake within 0.5 s")


def test_tls_without_the_tls_settings_names_them(tmp_path, monkeypatch):
    # issue 23: a TypeError traceback from distributed's TLS connector
    import dask

    monkeypatch.setattr(dask.config, "config", dask.config.config.copy())
    dask.config.set({"distributed.comm.tls.ca-file": None, "distributed.comm.tls.client.cert": None})
    code, output = dlc("run", SMOKE, "-o", tmp_path / "out", "--backend", "dask", "--scheduler", "tls://127.0.0.1:9")
    assert_one_line(
        code, output, "tls://127.0.0.1:9", "distributed.comm.tls.ca-file", "distributed.comm.tls.client.cert"
    )


def test_the_check_of_the_scheduler_passes_a_real_scheduler(cluster):
    from dlcrunner.campaign.dask_backend import check_scheduler

    check_scheduler(cluster[0].scheduler_address)  # a Dask handshake: no error
