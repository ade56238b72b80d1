"""With a cold kernel cache, a campaign on worker processes compiles the kernel once in the ``dlc`` process
(a short warm-up of its first job) before the workers start, instead of every worker compiling it at once;
with a warm cache, or in-process, there is no warm-up."""

import pytest

import dlcrunner.simulation.compiled
from dlcrunner.campaign import executors, runner

PAYLOADS = [{"job_id": f"j{k}", "case": {"duration": 600.0, "wind_speed": 8.0}} for k in range(4)]


@pytest.fixture
def recorded(monkeypatch):
    calls = {"warm_up": [], "executor": []}
    monkeypatch.setattr(runner, "warm_up", lambda payload: calls["warm_up"].append(payload["job_id"]))
    monkeypatch.setattr(executors, "dispatch_order", list)
    monkeypatch.setattr(executors, "loky_records", lambda *args: calls["executor"].append("loky") or [])
    monkeypatch.setattr(executors, "in_process_records", lambda *args: calls["executor"].append("in-process") or [])
    return calls


@pytest.mark.parametrize(
    "compiled, n_workers, expected",
    [(False, 2, ["j0"]), (True, 2, []), (None, 2, []), (False, 1, [])],
    ids=["cold-loky", "warm-loky", "unknown-loky", "cold-in-process"],
)
def test_warm_up_only_before_workers_on_a_cold_cache(monkeypatch, recorded, compiled, n_workers, expected):
    monkeypatch.setattr(dlcrunner.simulation.compiled, "kernel_compiled", lambda: compiled)
    runner._records(PAYLOADS, "loky", n_workers, None, None)
    assert recorded["warm_up"] == expected
    assert recorded["executor"] == ["loky" if n_workers > 1 else "in-process"]


def test_the_warm_up_is_a_short_copy_of_the_job_that_writes_nothing(monkeypatch):
    seen = []
    monkeypatch.setattr(runner, "execute_job", seen.append)
    payload = {"job_id": "j0", "case": {"duration": 600.0, "event_time": 60.0}, "outdir": "/somewhere/out",
               "series_paths": {"representative": "/somewhere/out/representative/j0.parquet"},
               "wind_cache": "/somewhere/wind_cache"}  # fmt: skip
    runner.warm_up(payload)
    (short,) = seen
    assert short["case"] == {"duration": runner.WARM_UP_DURATION, "event_time": 60.0}
    assert (short["outdir"], short["series_paths"], short["wind_cache"]) == (None, {}, None)
    assert payload["case"]["duration"] == 600.0  # the job itself is untouched
