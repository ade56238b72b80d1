"""One ``dlc run`` per campaign folder: a second is refused naming the holder, or waits; a kill frees the folder."""

import contextlib
import os
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Iterator

import pytest
from click.testing import CliRunner

from dlcrunner.cli import main
from dlcrunner.errors import InputError
from dlcrunner.io.outdir_lock import LOCK_FILE, outdir_lock

TABLE = (
    "dlc,wind_speed,seeds,duration,transient,event_time,event_size,controller,gearbox,analysis,probability\n"
    "1.2,8,1,4,1,2,0,baseline,2dof,fatigue,1.0\n"
)

HOLD = """
import sys, time
from dlcrunner.io.outdir_lock import outdir_lock
with outdir_lock(sys.argv[1]):
    print("held", flush=True)
    time.sleep(float(sys.argv[2]))
"""


@contextlib.contextmanager
def holding(outdir, seconds: float) -> Iterator[subprocess.Popen]:
    """Another process holding ``outdir``'s lock for ``seconds`` once it says so; killed (if still alive) on exit."""
    command = [sys.executable, "-c", HOLD, str(outdir), str(seconds)]
    process = subprocess.Popen(command, stdout=subprocess.PIPE, text=True)
    try:
        assert process.stdout.readline().strip() == "held"
        yield process
    finally:
        process.kill()  # nothing when it has ended
        process.wait()
        process.stdout.close()


def test_a_second_holder_is_refused_with_the_host_and_pid_of_the_first(tmp_path):
    with holding(tmp_path / "out", 60) as holder, pytest.raises(InputError) as raised, outdir_lock(tmp_path / "out"):
        pass
    assert f"host {socket.gethostname()} pid {holder.pid} since " in str(raised.value)
    assert "--wait" in str(raised.value)


def test_a_killed_holder_leaves_no_lock_behind(tmp_path):
    with holding(tmp_path / "out", 60) as holder:
        os.kill(holder.pid, signal.SIGKILL)
        holder.wait()
    assert (tmp_path / "out" / LOCK_FILE).is_file()  # the file stays; the kernel dropped its lock
    with outdir_lock(tmp_path / "out") as path:
        assert f"pid {os.getpid()} " in path.read_text()


def test_a_dlc_run_on_a_folder_in_use_exits_2_naming_the_holder_and_runs_nothing(tmp_path):
    (tmp_path / "t.csv").write_text(TABLE)
    with holding(tmp_path / "out", 60) as holder:
        result = CliRunner().invoke(main, ["run", str(tmp_path / "t.csv"), "-o", str(tmp_path / "out"), "-j", "1"])
    assert result.exit_code == 2, result.output
    holder_line = (tmp_path / "out" / LOCK_FILE).read_text().strip()
    assert result.output.strip().splitlines() == [
        f"error: {tmp_path / 'out'}: another `dlc run` is using this folder ({holder_line}); "
        "wait for it to end, or add --wait to start when it has"
    ]
    assert f"pid {holder.pid}" in result.output
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == [LOCK_FILE]  # no job ran, nothing written


def test_dlc_run_wait_starts_when_the_holder_ends(tmp_path):
    (tmp_path / "t.csv").write_text(TABLE)
    with holding(tmp_path / "out", 2.0) as holder:
        start = time.monotonic()
        result = CliRunner().invoke(
            main, ["run", str(tmp_path / "t.csv"), "-o", str(tmp_path / "out"), "-j", "1", "--wait"]
        )
        holder.wait()
    assert result.exit_code == 0, result.output
    assert f"waiting for the other `dlc run` on {tmp_path / 'out'} (host {socket.gethostname()} pid {holder.pid}" in (
        result.output
    )
    assert time.monotonic() - start >= 1.0  # it did wait for the holder
    assert (tmp_path / "out" / "stats.parquet").is_file()


def test_a_link_planted_at_the_lock_name_is_refused_and_its_target_left_alone(tmp_path):
    """On main the holder truncated and wrote the file the link named (``~/.bashrc`` in a shared folder)."""
    victim = tmp_path / "victim.txt"
    victim.write_text("precious\n")
    outdir = tmp_path / "out"
    outdir.mkdir()
    (outdir / LOCK_FILE).symlink_to(victim)
    with pytest.raises(InputError) as caught, outdir_lock(outdir):
        pass
    assert caught.value.source == str(outdir / LOCK_FILE) and "is a symbolic link" in caught.value.message
    assert victim.read_text() == "precious\n"


def test_a_dlc_tune_on_a_folder_in_use_exits_2_and_touches_no_study(tmp_path):
    """On main a second ``dlc tune`` on one folder ran beside the first and ended in Optuna's
    ``UpdateFinishedTrialError`` traceback (both told the same trials)."""
    arguments = ["tune", "--controller", "inertial", "--wind-speed", "8", "--trials", "1", "-o"]
    with holding(tmp_path / "tune", 60):
        result = CliRunner().invoke(main, [*arguments, str(tmp_path / "tune")])
    assert result.exit_code == 2, result.output
    holder_line = (tmp_path / "tune" / LOCK_FILE).read_text().strip()
    assert result.output.strip().splitlines() == [
        f"error: {tmp_path / 'tune'}: another `dlc tune` is using this folder ({holder_line}); wait for it to end"
    ]
    assert sorted(p.name for p in (tmp_path / "tune").iterdir()) == [LOCK_FILE]  # no study.db, no campaign/


def test_a_lock_won_on_a_file_its_holder_removed_meanwhile_is_taken_again_not_held(tmp_path, monkeypatch):
    """The race the re-check after locking closes: between our open and our lock, the holder ends (it removes
    the file, still locked, then releases it) and a third run creates and locks a new file at the same path.
    Our lock on the removed file succeeds, yet holds nothing: we must see that and be refused by the third."""
    from dlcrunner.io import outdir_lock as module

    out = tmp_path / "out"
    real_try_lock, third = module._try_lock, []

    with contextlib.ExitStack() as processes:

        def ending_holder_then_third_run(descriptor):
            if not third:
                (out / LOCK_FILE).unlink()  # the ending holder removes the file our descriptor names
                third.append(processes.enter_context(holding(out, 60)))  # a new file at the path, locked by another run
            return real_try_lock(descriptor)  # our lock on the removed file: it succeeds

        monkeypatch.setattr(module, "_try_lock", ending_holder_then_third_run)
        with pytest.raises(InputError) as raised, outdir_lock(out):
            pass
    assert f"pid {third[0].pid} since " in str(raised.value)
