"""A loky worker killed under its job (out of memory): the job runs once more, alone, then fails; the rest go on.

With short jobs sent a batch at a time, a death takes its batch: each job of it runs again alone."""

import os
import signal
import sys
import time
from pathlib import Path

import cloudpickle
import pytest

from dlcrunner.campaign.executors import KILLED_WORKER_ATTEMPTS, loky_records

cloudpickle.register_pickle_by_value(sys.modules[__name__])  # the workers cannot import the tests


def _job(payload):
    """A toy job: notes each attempt in its folder; ``kill`` jobs SIGKILL their worker the first ``kill`` times."""
    folder = Path(payload["folder"])
    attempt = len(list(folder.glob(f"{payload['job_id']}.*"))) + 1
    (folder / f"{payload['job_id']}.{attempt}").write_text(str(os.getpid()))
    time.sleep(0.2)  # long enough for the jobs to overlap on the workers
    if attempt <= payload.get("kill", 0):
        os.kill(os.getpid(), signal.SIGKILL)
    return {"job_id": payload["job_id"], "status": "done", "error": None}


def _payloads(folder, kills):
    return [{"job_id": f"j{k}", "fingerprint": "f", "folder": str(folder), "kill": n} for k, n in enumerate(kills)]


def attempts(folder, job_id):
    return len(list(Path(folder).glob(f"{job_id}.*")))


def test_a_job_whose_worker_always_dies_is_failed_after_a_second_run_and_the_others_finish(tmp_path):
    payloads = _payloads(tmp_path, [0, 0, 99, 0, 0, 0])
    records = {record["job_id"]: record for record in loky_records(_job, payloads, 2)}
    assert sorted(records) == [p["job_id"] for p in payloads]  # one record per job, none lost
    assert records["j2"]["status"] == "failed"
    assert "died 2 times" in records["j2"]["error"] and "SIGKILL" in records["j2"]["error"]
    assert attempts(tmp_path, "j2") == KILLED_WORKER_ATTEMPTS == 2
    assert all(records[f"j{k}"]["status"] == "done" for k in (0, 1, 3, 4, 5))


def test_a_job_whose_worker_died_once_is_rescheduled_and_finishes(tmp_path):
    payloads = _payloads(tmp_path, [0, 1, 0, 0])
    records = {record["job_id"]: record for record in loky_records(_job, payloads, 2)}
    assert {job_id: record["status"] for job_id, record in records.items()} == dict.fromkeys(records, "done")
    assert attempts(tmp_path, "j1") == 2


def test_a_job_lost_beside_a_killed_one_is_not_blamed(tmp_path):
    # j0 and j1 run together; j0's worker dies twice (the second time alone), j1 ran again alone and finished
    payloads = _payloads(tmp_path, [99, 0])
    records = {record["job_id"]: record for record in loky_records(_job, payloads, 2)}
    assert records["j0"]["status"] == "failed" and records["j1"]["status"] == "done"


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs /proc")
def test_the_pool_is_gone_when_the_records_are(tmp_path):
    payloads = _payloads(tmp_path, [0, 99, 0])
    list(loky_records(_job, payloads, 2))
    pids = {int(path.read_text()) for path in tmp_path.iterdir()}
    deadline = time.monotonic() + 10.0
    while time.monotonic() < deadline and any(Path(f"/proc/{pid}").exists() for pid in pids):
        time.sleep(0.1)
    assert not [pid for pid in pids if Path(f"/proc/{pid}").exists()]


@pytest.mark.parametrize("batch", [3, 7])
def test_every_job_of_a_batched_campaign_runs_once_and_has_one_record(tmp_path, batch):
    payloads = _payloads(tmp_path, [0] * 14)
    records = list(loky_records(_job, payloads, 2, batch))
    assert sorted(record["job_id"] for record in records) == sorted(p["job_id"] for p in payloads)
    assert all(attempts(tmp_path, p["job_id"]) == 1 for p in payloads)
    assert len({path.read_text() for path in tmp_path.iterdir()}) == 2  # both workers took batches


def test_a_killed_batch_reruns_its_jobs_alone_and_blames_only_the_one_that_dies_again(tmp_path):
    payloads = _payloads(tmp_path, [0, 0, 0, 0, 99, 0, 0, 0, 0, 0])
    records = {record["job_id"]: record for record in loky_records(_job, payloads, 2, 4)}
    assert sorted(records) == sorted(p["job_id"] for p in payloads)
    assert records["j4"]["status"] == "failed" and "died 2 times" in records["j4"]["error"]
    assert all(records[p["job_id"]]["status"] == "done" for p in payloads if p["job_id"] != "j4")
    assert all(attempts(tmp_path, p["job_id"]) <= 2 for p in payloads)
