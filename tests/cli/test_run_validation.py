"""dlc run refuses an uncontrollable turbine before any job, takes list-valued template columns, names a full disk."""

import errno
import os
import sys
import warnings
from pathlib import Path

import cloudpickle
import pandas as pd
import pytest
from click.testing import CliRunner

from dlcrunner.cli import main

cloudpickle.register_pickle_by_value(sys.modules[__name__])  # the loky workers run _job_on_a_full_disk by value

SMOKE_ROW = "dlc,wind_speed,seeds,ti,duration,event_time,event_size,controller,gearbox,analysis{extra_header}\n"


def invoke(*args):
    result = CliRunner().invoke(main, [str(a) for a in args])
    return result.exit_code, result.output + (result.stderr if result.stderr_bytes is not None else "")


def test_an_uncontrollable_turbine_is_bad_input_before_any_job(tmp_path):
    table = tmp_path / "t.csv"
    table.write_text(SMOKE_ROW.format(extra_header="") + "1.2,8,1,0.1,30,10,0,baseline,2dof,fatigue\n")
    out = tmp_path / "out"
    code, text = invoke("run", table, "-o", out, "--set", "control.region2_gain=1000")
    assert code == 2, text
    assert "Traceback" not in text
    assert "cannot be controlled" in text and "region-3" in text
    assert not (out / "jobs").exists() or not any((out / "jobs").iterdir())


def test_a_list_valued_template_column_sets_its_values_per_row(tmp_path):
    table = tmp_path / "t.csv"
    table.write_text(
        SMOKE_ROW.format(extra_header=",fatigue.wohler_exponents.lss_torque")
        + '1.2,8,1,0.1,30,10,0,baseline,2dof,fatigue,"[3.0, 5.0]"\n'
    )
    out = tmp_path / "out"
    code, text = invoke("run", table, "-o", out, "-j", 1)
    assert code == 0, text
    dels = pd.read_parquet(out / "del.parquet").query("channel == 'lss_torque'")
    assert sorted(dels["m"]) == [3.0, 5.0]
    jobs = pd.read_parquet(out / "jobs.parquet")
    assert jobs["fatigue.wohler_exponents.lss_torque"].tolist() == ["[3.0, 5.0]"]


@pytest.mark.parametrize("where", ["--set", "column"])
def test_min_pitch_above_max_pitch_is_bad_input_before_any_job(tmp_path, where):
    table = tmp_path / "t.csv"
    extra, cells, options = "", "", ["--set", "control.min_pitch=10", "--set", "control.max_pitch=5"]
    if where == "column":
        extra, cells, options = ",control.min_pitch,control.max_pitch", ",10,5", []
    table.write_text(SMOKE_ROW.format(extra_header=extra) + f"1.2,8,1,0.1,30,10,0,baseline,2dof,fatigue{cells}\n")
    out = tmp_path / "out"
    code, text = invoke("run", table, "-o", out, *options)
    assert code == 2, text
    assert "Traceback" not in text and "control.max_pitch" in text and "min_pitch" in text
    assert not (out / "jobs").exists() or not any((out / "jobs").iterdir())


def fill_the_disk_of_job_records(monkeypatch) -> None:
    """Make every job record's write (:func:`dlcrunner.io.atomic.write_atomically`) in this process find a full disk."""
    full = set()  # descriptors of the job records' temporary files, whose first write finds the disk full
    opened, written = os.open, os.write

    def open_tracked(path, flags, mode=0o777, *args, **kwargs):
        handle = opened(path, flags, mode, *args, **kwargs)
        if Path(path).parent.name == "jobs" and str(path).endswith(".tmp"):
            full.add(handle)
        return handle

    def write_full(handle, data):
        if handle in full:
            full.discard(handle)  # its number is free for another file once closed
            raise OSError(errno.ENOSPC, "No space left on device")  # as a write to a full disk: no file name
        return written(handle, data)

    monkeypatch.setattr(os, "open", open_tracked)
    monkeypatch.setattr(os, "write", write_full)


def _job_on_a_full_disk(payload):
    """A loky worker's job whose record finds the disk full (sent by value: the patch is made in the worker)."""
    from dlcrunner.campaign.worker import execute_job

    with pytest.MonkeyPatch.context() as monkeypatch:
        fill_the_disk_of_job_records(monkeypatch)
        return execute_job(payload)


@pytest.mark.parametrize("workers", [1, 2])
def test_a_disk_that_fills_up_mid_campaign_is_one_line_naming_the_file(tmp_path, monkeypatch, workers):
    table = tmp_path / "t.csv"
    rows = "".join(f"1.2,{v},1,0.1,10,5,0,baseline,2dof,fatigue\n" for v in range(6, 12))
    table.write_text(SMOKE_ROW.format(extra_header="") + rows)
    out = tmp_path / "out"
    # the worker writes its job's record; one it could not write, the dlc process writes, and so stops
    fill_the_disk_of_job_records(monkeypatch)
    if workers > 1:
        from dlcrunner.campaign import runner

        monkeypatch.setattr(runner, "execute_job", _job_on_a_full_disk)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        code, text = invoke("run", table, "-o", out, "-j", workers)
    assert code == 1, text
    (line,) = {line for line in text.splitlines() if line.startswith("error:")}  # once (output and stderr)
    assert str(out / "jobs") in line and line.endswith(".json: No space left on device"), line
    assert "Traceback" not in text and "Warning" not in text
    assert [str(w.message) for w in caught if "cancelled" in str(w.message)] == []  # joblib's, when it stops
    assert not list((out / "jobs").glob(".*.tmp"))


@pytest.mark.parametrize(
    ("extra_header", "cells", "words"),
    [
        # issue 23: an event 0.01 s before the end left one sample after it; the job failed with a ValueError
        ("", "1.2,8,1,0.1,20,19.99,0.05,baseline,2dof,fatigue", ("19.99 s", "1 at or after it", "<= 19.9 s")),
        # issue 23: output_step 10 s left no sample in the 5 s before the event
        (
            ",solver.output_step",
            "1.2,8,1,0.1,20,10,0.05,baseline,2dof,fatigue,10",
            ("output_step 10 s", "no event_time fits"),
        ),
    ],
)
def test_an_event_the_written_samples_cannot_resolve_is_bad_input_before_any_job(tmp_path, extra_header, cells, words):
    table = tmp_path / "t.csv"
    table.write_text(SMOKE_ROW.format(extra_header=extra_header) + cells + "\n")
    out = tmp_path / "out"
    code, text = invoke("run", table, "-o", out, "-j", 1)
    lines = list(dict.fromkeys(text.strip().splitlines()))  # invoke() may give stderr twice
    assert code == 2 and len(lines) == 1 and lines[0].startswith(f"error: {table}:2:event_time"), text
    assert all(word in lines[0] for word in words), text
    assert not (out / "jobs").exists() or not any((out / "jobs").iterdir())


def test_the_latest_event_time_allowed_runs(tmp_path):
    table = tmp_path / "t.csv"
    table.write_text(SMOKE_ROW.format(extra_header="") + "1.2,8,1,0.1,20,19.9,0.05,baseline,2dof,fatigue\n")
    code, text = invoke("run", table, "-o", tmp_path / "out", "-j", 1)
    assert code == 0 and "1 done, 0 failed" in text, text


@pytest.mark.parametrize("where", ["--set", "column"])
def test_an_inertia_constant_beyond_any_machine_is_bad_input(tmp_path, where):
    # issue 23: control.inertial.H_wt=1e300 was accepted (and a job name carried a 301-digit number)
    table = tmp_path / "t.csv"
    extra, cell, options = "", "", ["--set", "control.inertial.H_wt=1e300"]
    if where == "column":
        extra, cell, options = ",control.inertial.H_wt", ",1e300", []
    table.write_text(SMOKE_ROW.format(extra_header=extra) + f"1.2,8,1,0.1,30,10,0,baseline,2dof,fatigue{cell}\n")
    code, text = invoke("run", table, "-o", tmp_path / "out", *options)
    lines = list(dict.fromkeys(text.strip().splitlines()))
    assert code == 2 and len(lines) == 1 and "control.inertial.H_wt" in lines[0], text
    assert "1e+300" in lines[0] and "<= 100 s" in lines[0], text


def test_sim_refuses_an_uncontrollable_turbine_as_bad_input_as_run_does(tmp_path):
    # issue 23: dlc sim exited 1 "simulation failed" where dlc run refuses the same input with exit 2
    output = tmp_path / "x.parquet"
    code, text = invoke("sim", "--wind-speed", 8, "--duration", 2, "--set", "control.region2_gain=1000", "-o", output)
    lines = list(dict.fromkeys(text.strip().splitlines()))
    assert code == 2 and len(lines) == 1 and "Traceback" not in text, text
    assert lines[0].startswith("error: --set: control: the turbine cannot be controlled") and "region-3" in lines[0]
    assert not output.exists()
