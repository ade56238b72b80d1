"""What a kill leaves behind: temporary files removed and deleted series rebuilt on resume, no orphan workers."""

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from click.testing import CliRunner

from dlcrunner.cli import main

TABLE = """dlc,wind_speed,seeds,duration,transient,event_time,event_size,controller,gearbox,analysis,probability
1.2-FS,8,1,30,5,10,0.08,baseline;inertial,2dof,ultimate,1/year
1.2,9,1,30,5,10,0,baseline,2dof,fatigue,1.0
"""


def dlc(*args):
    result = CliRunner().invoke(main, [str(a) for a in args])
    return result.exit_code, result.output


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    folder = tmp_path_factory.mktemp("house")
    (folder / "t.csv").write_text(TABLE)
    code, output = dlc("run", folder / "t.csv", "-o", folder / "out", "-j", 1)
    assert code == 0, output
    return folder / "t.csv", folder / "out"


def test_temporary_files_a_kill_left_are_removed_on_resume(finished, tmp_path):
    table, original = finished
    out = tmp_path / "out"
    shutil.copytree(original, out)
    left = [
        out / ".stats.parquet.k2j4.tmp",
        out / "jobs" / ".0123456789ab.json.x7q1.tmp",
        out / "representative" / ".0123456789ab.parquet.p0p0.tmp",
        out / ".dlcrunner-write-check.zz9",
        out / "wind_cache" / "boxes" / ".1e860cb0c6d006f163cec9da.npz.piqzu3ls.tmp",  # a worker stopped mid-write
    ]
    for path in left:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(b"cut short")
    kept = out / "notes.tmp"  # not ours: no leading dot
    kept.write_text("mine")
    code, output = dlc("run", table, "-o", out, "-j", 1)
    assert code == 0, output
    assert not any(path.exists() for path in left)
    assert kept.exists()


def test_a_deleted_representative_folder_is_rebuilt_bit_for_bit(finished, tmp_path):
    table, original = finished
    out = tmp_path / "out"
    shutil.copytree(original, out)
    shutil.rmtree(out / "representative")
    code, output = dlc("run", table, "-o", out, "-j", 1)
    assert code == 0, output
    assert "2 done, 0 failed, 1 skipped" in output  # the two event jobs ran again, the fatigue job did not
    names = sorted(p.name for p in (original / "representative").iterdir())
    assert names and sorted(p.name for p in (out / "representative").iterdir()) == names
    for name in names:
        assert (out / "representative" / name).read_bytes() == (original / "representative" / name).read_bytes()


def children_of(pid: int) -> list[int]:
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid:
                found.append(int(entry.name))
    return found


def alive(pid: int) -> bool:
    try:
        state = (Path("/proc") / str(pid) / "stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


@pytest.mark.slow
@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs /proc")
def test_killing_only_the_parent_leaves_no_loky_worker_or_resource_tracker(tmp_path):
    rows = "".join(f"1.2,{v},1,200,5,10,0,baseline,2dof,fatigue,1.0\n" for v in range(4, 24))
    (tmp_path / "t.csv").write_text(TABLE.splitlines()[0] + "\n" + rows)
    command = [sys.executable, "-m", "dlcrunner.cli", "run", str(tmp_path / "t.csv"), "-o", str(tmp_path / "out")]
    parent = subprocess.Popen([*command, "-j", "2"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 180.0
    workers: set[int] = set()
    while time.monotonic() < deadline and not list((tmp_path / "out" / "jobs").glob("*.json")):
        workers |= set(children_of(parent.pid))
        time.sleep(0.05)
    workers |= set(children_of(parent.pid))
    assert len(list((tmp_path / "out" / "jobs").glob("*.json"))) < 20, "the kill must land mid-campaign"
    assert len(workers) >= 2, workers  # the loky workers (and its resource tracker)
    os.kill(parent.pid, signal.SIGKILL)  # the parent only, not its process group
    parent.wait()
    deadline = time.monotonic() + 60.0
    while time.monotonic() < deadline and any(alive(pid) for pid in workers):
        time.sleep(0.1)
    left = [pid for pid in workers if alive(pid)]
    for pid in left:  # do not leave them to the next test either
        os.kill(pid, signal.SIGKILL)
    assert not left, f"processes left running: {left}"


def campaign_processes(parent: subprocess.Popen, until) -> set[int]:
    """Every descendant of ``parent`` (workers, their trackers, a cluster's nannies) seen until ``until()``."""
    seen: set[int] = set()
    deadline = time.monotonic() + 180.0
    while time.monotonic() < deadline and not until():
        for pid in [parent.pid, *seen]:
            seen |= set(children_of(pid))
        time.sleep(0.05)
    return seen


@pytest.mark.slow
@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs /proc")
@pytest.mark.parametrize("stop", [signal.SIGTERM, signal.SIGHUP])
def test_a_stop_signal_to_dlc_run_stops_its_workers_and_leaves_a_resumable_folder(tmp_path, stop):
    rows = "".join(f"1.2,{v},1,60,5,10,0,baseline,2dof,fatigue,1.0\n" for v in range(5, 13))
    (tmp_path / "t.csv").write_text(TABLE.splitlines()[0] + "\n" + rows)
    out = tmp_path / "out"
    command = [sys.executable, "-m", "dlcrunner.cli", "run", str(tmp_path / "t.csv"), "-o", str(out), "-j", "2"]
    parent = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    processes = campaign_processes(parent, lambda: any((out / "jobs").glob("*.json")))
    assert len(processes) >= 2, processes  # the loky workers and their resource tracker
    os.kill(parent.pid, stop)
    code = parent.wait(timeout=60)
    message = parent.stderr.read()
    finished = sorted((out / "jobs").glob("*.json"))
    assert 0 < len(finished) < 8, "the signal must land mid-campaign"
    assert code == 128 + stop, message
    assert f"stopped by {stop.name}" in message and "resume" in message and "Traceback" not in message
    deadline = time.monotonic() + 10.0  # stopped by the dlc process itself, not left to notice
    while time.monotonic() < deadline and any(alive(pid) for pid in processes):
        time.sleep(0.1)
    left = [pid for pid in processes if alive(pid)]
    for pid in left:
        os.kill(pid, signal.SIGKILL)
    assert not left, f"processes left running: {left}"
    assert not list(out.rglob("*.tmp"))
    resumed = subprocess.run(command, capture_output=True, text=True, timeout=600)
    assert resumed.returncode == 0, resumed.stderr
    assert f"{8 - len(finished)} done, 0 failed, {len(finished)} skipped" in resumed.stdout


def command_line(pid: int) -> str:
    try:
        return (Path("/proc") / str(pid) / "cmdline").read_bytes().replace(b"\0", b" ").decode()
    except OSError:
        return ""


def descendants(pids: set[int]) -> set[int]:
    """``pids`` and every process below them (seen now)."""
    found = set(pids)
    while True:
        more = {child for pid in found for child in children_of(pid)} - found
        if not more:
            return found
        found |= more


@pytest.mark.slow
@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs /proc")
@pytest.mark.parametrize("delay", [0.0, 0.3, 0.8, 1.5])
def test_killing_dlc_while_its_workers_start_leaves_no_process_behind(tmp_path, delay):
    # the case: kill -9 of dlc in its first seconds, as its workers start (before their first job)
    rows = "".join(f"1.2,{v},1,200,5,10,0,baseline,2dof,fatigue,1.0\n" for v in range(4, 24))
    (tmp_path / "t.csv").write_text(TABLE.splitlines()[0] + "\n" + rows)
    command = [sys.executable, "-m", "dlcrunner.cli", "run", str(tmp_path / "t.csv"), "-o", str(tmp_path / "out")]
    parent = subprocess.Popen([*command, "-j", "2"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    seen: set[int] = set()
    deadline = time.monotonic() + 180.0
    while time.monotonic() < deadline and not any("loky" in command_line(pid) for pid in seen):
        seen = descendants({parent.pid}) - {parent.pid}
        time.sleep(0.02)
    assert any("loky" in command_line(pid) for pid in seen), "no loky worker started"
    end = time.monotonic() + delay
    while time.monotonic() < end:
        seen |= descendants({parent.pid} | seen) - {parent.pid}
        time.sleep(0.02)
    os.kill(parent.pid, signal.SIGKILL)  # the parent only, not its process group
    parent.wait()
    end = time.monotonic() + 1.0  # a resource tracker a worker was starting as its parent died
    while time.monotonic() < end:
        seen |= descendants(seen)
        time.sleep(0.02)
    deadline = time.monotonic() + 30.0
    while time.monotonic() < deadline and any(alive(pid) for pid in seen):
        time.sleep(0.1)
    left = {pid: command_line(pid)[:80] for pid in seen if alive(pid)}
    for pid in left:
        os.kill(pid, signal.SIGKILL)
    assert not left, f"processes left running: {left}"
