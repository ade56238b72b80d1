"""``dlc tune``: a small study finishes, survives a SIGKILL without losing or changing a trial, is
deterministic for its seed, and its ``pareto.parquet`` holds exactly the non-dominated feasible trials."""

import os
import signal
import sqlite3
import subprocess
import sys
import time

import pandas as pd
import pyarrow.parquet as pq
import pytest

from dlcrunner.results import TUNE_BENEFITS, TUNE_COSTS

CASE = ["--controller", "inertial", "--wind-speed", "7.5", "--seeds", "1", "--duration", "30", "--event-time",
        "10", "--trials", "4", "--batch", "1", "-j", "1"]  # fmt: skip


def tune(folder, *extra, check=True):
    command = [sys.executable, "-m", "dlcrunner.cli", "tune", *CASE, "-o", str(folder), *extra]
    result = subprocess.run(command, capture_output=True, text=True, check=False)
    if check:
        assert result.returncode == 0, result.stderr
    return result


def states(folder) -> dict[str, int]:
    try:
        with sqlite3.connect(folder / "study.db", timeout=1) as db:
            return dict(db.execute("select state, count(*) from trials group by state").fetchall())
    except sqlite3.Error:  # not created yet, or locked for a write
        return {}


@pytest.fixture(scope="module")
def uninterrupted(tmp_path_factory):
    folder = tmp_path_factory.mktemp("tune")
    result = tune(folder)
    return folder, result


def test_a_small_study_finishes_with_units(uninterrupted):
    folder, result = uninterrupted
    trials = pd.read_parquet(folder / "trials.parquet")
    assert list(trials["trial"]) == [0, 1, 2, 3]
    assert (trials["state"] == "complete").all()
    assert (trials["benefit.nadir_lift"] > 0).all()  # inertial support lifts the nadir on every trial
    schema = pq.read_schema(folder / "trials.parquet")
    assert schema.field("params.control.inertial.T_filter").metadata[b"unit"] == b"s"
    assert schema.field("benefit.rocof_500ms").metadata[b"unit"] == b"Hz/s"
    assert schema.field("cost.lss_torque_max").metadata[b"unit"] == b"kNm"
    assert "on the Pareto front" in result.stdout


def dominates(a, b) -> bool:
    """Independent check: benefits larger-or-equal, costs smaller-or-equal, one strictly."""
    better_or_equal = all(a[f"benefit.{n}"] >= b[f"benefit.{n}"] for n in TUNE_BENEFITS) and all(
        a[f"cost.{n}"] <= b[f"cost.{n}"] for n in TUNE_COSTS
    )
    strictly = any(a[f"benefit.{n}"] > b[f"benefit.{n}"] for n in TUNE_BENEFITS) or any(
        a[f"cost.{n}"] < b[f"cost.{n}"] for n in TUNE_COSTS
    )
    return better_or_equal and strictly


def test_the_pareto_file_holds_exactly_the_non_dominated_trials(uninterrupted):
    folder, _ = uninterrupted
    trials = pd.read_parquet(folder / "trials.parquet").to_dict("records")
    pareto = pd.read_parquet(folder / "pareto.parquet")
    expected = [t["trial"] for t in trials if not any(dominates(other, t) for other in trials)]
    assert list(pareto["trial"]) == expected
    assert len(expected) >= 1


@pytest.mark.slow
def test_a_killed_study_resumes_without_losing_or_changing_a_trial(uninterrupted, tmp_path):
    reference, _ = uninterrupted
    folder = tmp_path / "killed"
    command = [sys.executable, "-m", "dlcrunner.cli", "tune", *CASE, "-o", str(folder)]
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline and process.poll() is None:
        counts = states(folder)
        if counts.get("COMPLETE", 0) >= 1 and counts.get("RUNNING", 0) >= 1:
            break
        time.sleep(0.05)
    assert process.poll() is None, "the study ended before it could be killed"
    os.kill(process.pid, signal.SIGKILL)
    process.wait()
    before = states(folder)
    assert before.get("RUNNING", 0) == 1 and 1 <= before.get("COMPLETE", 0) < 4
    tune(folder)
    after = states(folder)  # a kill inside ``ask`` leaves one trial told failed as interrupted, out of the tables
    assert after.get("COMPLETE") == 4 and after.get("FAIL", 0) <= 1 and "RUNNING" not in after
    pd.testing.assert_frame_equal(
        pd.read_parquet(folder / "trials.parquet"), pd.read_parquet(reference / "trials.parquet"), check_exact=True
    )


@pytest.mark.slow
def test_a_trial_caught_half_asked_is_left_out_and_its_place_asked_again(uninterrupted, tmp_path):
    import optuna

    reference, _ = uninterrupted
    tune(tmp_path, "--trials", "2")
    study = optuna.load_study(study_name="dlc-tune", storage=f"sqlite:///{tmp_path / 'study.db'}")
    study.ask()  # what a kill inside ``ask`` leaves: a running trial without its parameters
    tune(tmp_path)  # the same study, extended to the 4 trials of the reference
    pd.testing.assert_frame_equal(
        pd.read_parquet(tmp_path / "trials.parquet"), pd.read_parquet(reference / "trials.parquet"), check_exact=True
    )
    interrupted = [t.number for t in study.get_trials() if t.user_attrs.get("interrupted")]
    assert interrupted == [2] and len(study.get_trials()) == 5


def test_another_seed_searches_other_parameters(uninterrupted, tmp_path):
    reference, _ = uninterrupted
    tune(tmp_path, "--seed", "2", "--trials", "1")
    first = pd.read_parquet(tmp_path / "trials.parquet")["params.control.inertial.H_wt"].iloc[0]
    assert first != pd.read_parquet(reference / "trials.parquet")["params.control.inertial.H_wt"].iloc[0]


def test_a_folder_of_other_settings_is_refused(uninterrupted):
    folder, _ = uninterrupted
    result = tune(folder, "--seeds", "2", check=False)
    assert result.returncode == 2
    assert result.stderr.strip().startswith(f"error: --output: {folder}: holds a tune study of other settings")
    assert "seeds" in result.stderr


@pytest.mark.parametrize(
    ("param", "words"),
    [
        ("control.inertial.nope=1:2", "error: --param: control.inertial.nope: not a numeric template key"),
        ("control.inertial.H_wt=-1:2", "error: --param: control.inertial.H_wt: bound -1.0: -1.0 is out of range"),
        ("control.inertial.T_filter=0:1", "error: --param: control.inertial.T_filter: '0:1': this key is searched"),
        ("control.inertial.H_wt=3:2", "error: --param: control.inertial.H_wt: '3:2': give LOW:HIGH with LOW < HIGH"),
    ],
)
def test_bad_bounds_are_one_line_exit_2(tmp_path, param, words):
    result = tune(tmp_path, "--param", param, check=False)
    assert result.returncode == 2
    assert result.stderr.startswith(words), result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "study.db").exists()


def test_the_report_shows_the_front(uninterrupted):
    folder, _ = uninterrupted
    page = (folder / "report.html").read_text()
    pareto = pd.read_parquet(folder / "pareto.parquet")
    assert "Pareto front" in page and "data:image/png;base64," in page
    assert "nadir lift [Hz]" in page and "Δ max LSS torque [kNm]" in page  # every label with its unit
    assert f"{len(pareto)} on the Pareto front" in page


def test_a_violated_constraint_keeps_the_trial_off_the_front(tmp_path):
    result = tune(tmp_path, "--trials", "2", "--constraint", "max_load_increase=-100", "--constraint",
                  "min_rotor_speed=0")  # fmt: skip
    assert "0 feasible" in result.stdout
    trials = pd.read_parquet(tmp_path / "trials.parquet")
    assert (trials["constraint.max_load_increase"] > 0).all()  # any change is above -100 %
    assert (trials["constraint.min_rotor_speed"] < 0).all()  # the rotor never stops
    assert not trials["feasible"].any()
    assert pd.read_parquet(tmp_path / "pareto.parquet").empty
    unit = pq.read_schema(tmp_path / "trials.parquet").field("constraint.max_load_increase").metadata[b"unit"]
    assert unit == b"%"


@pytest.mark.parametrize(
    ("option", "value", "words"),
    [
        ("--wind-speed", "30", "error: --wind-speed: 30.0 m/s is outside the turbine's operating range"),
        ("--ti", "2", "error: dlc tune: ti: 2.0 is out of range; must be <= 1"),
        ("--event-time", "100", "error: --event-time: 100.0: must lie inside the run"),
        ("--event-size", "0", "error: --event-size: 0: gives no event"),
    ],
)
def test_a_bad_case_is_refused_before_the_study_exists(tmp_path, option, value, words):
    """Refused after the study was created, the corrected command would meet 'a study of other settings'."""
    result = tune(tmp_path, option, value, check=False)
    assert result.returncode == 2
    assert result.stderr.startswith(words), result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "study.db").exists()
