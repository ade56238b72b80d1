"""A campaign stopped early (the caller closes the record stream: Ctrl-C, a full disk): the pool dies quietly."""

import os
import sys
import threading
import time
from pathlib import Path

import cloudpickle
import pytest

from dlcrunner.campaign.executors import loky_records

cloudpickle.register_pickle_by_value(sys.modules[__name__])  # the workers cannot import the tests


def _slow_job(payload):
    """A toy job that notes its worker's pid and takes a while, so jobs are queued when the stream closes."""
    # through a rename: a worker killed inside a plain write_text leaves an empty file (the test's own
    # flake, seen twice: "invalid literal for int() with base 10: ''")
    note = Path(payload["folder"]) / payload["job_id"]
    temporary = note.with_name(f".{note.name}.{os.getpid()}.tmp")
    temporary.write_text(str(os.getpid()))
    os.replace(temporary, note)
    time.sleep(0.05)
    return {"job_id": payload["job_id"], "status": "done", "error": None}


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs /proc")
def test_closing_the_record_stream_kills_the_workers_without_a_traceback_from_the_pool(tmp_path, monkeypatch):
    # loky's kill-on-shutdown drops its pending items and then looks up the queued ids: a KeyError
    # traceback from its manager thread on the user's terminal, 10 of 10 early stops before the fix
    exceptions = []
    monkeypatch.setattr(threading, "excepthook", lambda args: exceptions.append(repr(args.exc_value)))
    for attempt in range(3):
        folder = tmp_path / str(attempt)
        folder.mkdir()
        stream = loky_records(_slow_job, [{"job_id": f"j{k}", "folder": str(folder)} for k in range(20)], 2)
        next(stream)
        stream.close()
    time.sleep(1.0)  # the manager threads run on after the close
    assert exceptions == []
    pids = {int(path.read_text()) for path in tmp_path.rglob("j*")}
    deadline = time.monotonic() + 10.0
    while time.monotonic() < deadline and any(Path(f"/proc/{pid}").exists() for pid in pids):
        time.sleep(0.1)
    assert not [pid for pid in pids if Path(f"/proc/{pid}").exists()]


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs /proc")
def test_closing_the_record_stream_returns_only_when_the_workers_are_gone(tmp_path):
    # the runner sweeps the folders for a stopped worker's .tmp right after the close: a worker still
    # alive then (the kill is a signal) could write a wind box's temporary file after the sweep
    stream = loky_records(_slow_job, [{"job_id": f"j{k}", "folder": str(tmp_path)} for k in range(20)], 2)
    next(stream)
    stream.close()
    pids = {int(path.read_text()) for path in tmp_path.glob("j*")}
    assert pids and not [pid for pid in pids if Path(f"/proc/{pid}").exists()]
