"""The campaign runner: reproducible across worker counts, resumable after kill -9, failures isolated."""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow.parquet as pq
import pytest
from click.testing import CliRunner

from dlcrunner.cli import main
from dlcrunner.results import RESULT_KINDS

RESULT_FILES = tuple(kind for kind in RESULT_KINDS if kind != "jobs")

TABLE = """dlc,wind_speed,seeds,duration,transient,event_time,event_size,controller,gearbox,analysis,probability
1.2-FS,7.5;12,2,30,5,10,0.08,baseline;inertial,2dof,ultimate,1/year
1.2,8;10,1,30,5,10,0,baseline,rigid,fatigue,1.0
"""


def write_table(folder: Path, text: str = TABLE) -> Path:
    path = folder / "table.csv"
    path.write_text(text)
    return path


def dlc(*args):
    result = CliRunner().invoke(main, [str(a) for a in args])
    return result.exit_code, result.output


def assert_same_results(first: Path, second: Path):
    for kind in RESULT_FILES:
        assert (first / f"{kind}.parquet").read_bytes() == (second / f"{kind}.parquet").read_bytes(), kind
    jobs_a = pd.read_parquet(first / "jobs.parquet").drop(columns="wall_time")
    jobs_b = pd.read_parquet(second / "jobs.parquet").drop(columns="wall_time")
    pd.testing.assert_frame_equal(jobs_a, jobs_b)


@pytest.fixture(scope="module")
def shared_table(tmp_path_factory):
    """One table file for every run (its path is part of the results' metadata)."""
    return write_table(tmp_path_factory.mktemp("table"))


@pytest.fixture(scope="module")
def serial_run(tmp_path_factory, shared_table):
    folder = tmp_path_factory.mktemp("serial")
    code, output = dlc("run", shared_table, "-o", folder / "out", "-j", 1)
    assert code == 0, output
    return folder / "out"


def test_results_are_bit_identical_for_any_worker_count(serial_run, shared_table, tmp_path):
    code, output = dlc("run", shared_table, "-o", tmp_path / "out", "-j", 2)
    assert code == 0, output
    assert_same_results(serial_run, tmp_path / "out")


def test_every_job_is_recorded(serial_run):
    jobs = pd.read_parquet(serial_run / "jobs.parquet")
    assert len(jobs) == 2 * 2 * 2 + 2
    assert set(jobs["status"]) == {"done"}
    kpi = pd.read_parquet(serial_run / "kpi.parquet")
    assert set(kpi["job_id"]) == set(jobs.loc[jobs["event_size"] != 0, "job_id"])


def test_rerun_skips_finished_jobs(serial_run, shared_table):
    before = {p.name: p.stat().st_mtime_ns for p in (serial_run / "jobs").iterdir()}
    code, output = dlc("run", shared_table, "-o", serial_run, "-j", 1)
    assert code == 0, output
    after = {p.name: p.stat().st_mtime_ns for p in (serial_run / "jobs").iterdir()}
    assert before == after


def test_resume_after_kill_gives_the_uninterrupted_result(serial_run, shared_table, tmp_path):
    table = shared_table
    out = tmp_path / "out"
    command = [sys.executable, "-m", "dlcrunner.cli", "run", str(table), "-o", str(out), "-j", "1"]
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    deadline = time.monotonic() + 120.0
    while time.monotonic() < deadline:
        if (out / "jobs").is_dir() and len([p for p in (out / "jobs").glob("*.json")]) >= 2:
            break
        time.sleep(0.05)
    os.killpg(process.pid, signal.SIGKILL)
    process.wait()
    finished = len(list((out / "jobs").glob("*.json")))
    assert 2 <= finished < 10, "the kill must land mid-campaign"
    assert not (out / "stats.parquet").exists()
    code, output = dlc("run", table, "-o", out, "-j", 1)
    assert code == 0, output
    assert f"skipped {finished}" in output
    assert_same_results(serial_run, out)


def test_a_failing_job_is_isolated_and_named(tmp_path):
    # the second row's grid is unstable (a governor integral far too fast for the reheat lag):
    # its run diverges, the other finishes
    table = write_table(
        tmp_path,
        "dlc,wind_speed,seeds,duration,transient,event_time,event_size,controller,gearbox,analysis,grid.Ki\n"
        "1.2,8,1,40,5,10,0.05,baseline,2dof,ultimate,\n"
        "1.2,8,1,120,5,10,0.05,baseline,2dof,ultimate,100\n",
    )
    result = CliRunner().invoke(main, ["run", str(table), "-o", str(tmp_path / "out"), "-j", "1"])
    assert result.exit_code == 1
    assert "1 done, 1 failed" in result.output
    assert "grid.Ki=100" in result.output and "table.csv:3" in result.output
    jobs = pd.read_parquet(tmp_path / "out" / "jobs.parquet")
    failed = jobs[jobs["status"] == "failed"]
    assert len(failed) == 1 and "grid frequency" in failed["error"].iloc[0]
    assert (pd.read_parquet(tmp_path / "out" / "stats.parquet")["job_id"] == jobs["job_id"].iloc[0]).all()


def test_bad_table_stops_before_any_job_with_its_location(tmp_path):
    table = write_table(tmp_path, TABLE.replace("baseline;inertial", "baseline;inertia"))
    code, output = dlc("run", table, "-o", tmp_path / "out")
    assert code == 2
    assert "table.csv:2:controller" in output and "inertia" in output
    assert not (tmp_path / "out").exists()


def test_bad_template_value_in_a_table_column_stops_before_any_job(tmp_path):
    table = write_table(
        tmp_path,
        TABLE.replace("probability\n", "probability,grid.M\n", 1)
        .replace(",1/year\n", ",1/year,-3\n")
        .replace(",1.0\n", ",1.0,\n"),  # every row has a cell per column (issue 23)
    )
    code, output = dlc("run", table, "-o", tmp_path / "out")
    assert code == 2, output
    assert "table.csv:2" in output and "grid.M" in output and "-3" in output
    assert not (tmp_path / "out" / "jobs").exists()


def test_resume_reruns_jobs_of_other_overrides(serial_run, shared_table, tmp_path):
    import shutil

    out = tmp_path / "out"
    shutil.copytree(serial_run, out)
    code, output = dlc("run", shared_table, "-o", out, "-j", 1, "--set", "control.inertial.T_filter=0.1")
    assert code == 0, output
    assert "skipped 0" in output  # same table rows, other turbine parameters: nothing reused
    before = pd.read_parquet(serial_run / "stats.parquet")
    after = pd.read_parquet(out / "stats.parquet")
    jobs = pd.read_parquet(out / "jobs.parquet")
    inertial = jobs.loc[jobs["controller"] == "inertial", "job_id"]

    def lss_max(stats):
        rows = stats[(stats["channel"] == "lss_torque") & stats["job_id"].isin(inertial)]
        return rows.sort_values("job_id")["max"].to_numpy()

    assert not np.allclose(lss_max(before), lss_max(after))


def test_the_campaign_folder_follows_the_results_schema(serial_run):
    from dlcrunner.campaign.runner import representative_path
    from dlcrunner.results import (
        COMPARISON_FIGURE_COLUMNS,
        EXTREME_FIGURE_COLUMNS,
        JOBS_FOLDER,
        LIFETIME_FIGURE_COLUMNS,
        PARTS_FOLDER,
        REDUCTION_COLUMNS,
        REPRESENTATIVE_FOLDER,
        RESULT_KINDS,
        WIND_CACHE_FOLDER,
        job_record_path,
        result_file_name,
    )
    from dlcrunner.results import representative_path as schema_representative_path

    names = {path.name for path in serial_run.iterdir()}
    # the templates' Mann wind shares its boxes between a case's variants in wind_cache/
    assert names == {*map(result_file_name, RESULT_KINDS), JOBS_FOLDER, PARTS_FOLDER, REPRESENTATIVE_FOLDER,
                     WIND_CACHE_FOLDER}  # fmt: skip
    jobs = pd.read_parquet(serial_run / result_file_name("jobs"))
    assert all(job_record_path(serial_run, job_id).is_file() for job_id in jobs["job_id"])
    for job_id in jobs.loc[jobs["representative"], "job_id"]:
        assert representative_path(serial_run, job_id) == schema_representative_path(serial_run, job_id)
        assert schema_representative_path(serial_run, job_id).is_file()
    for kind, columns in REDUCTION_COLUMNS.items():
        assert tuple(pd.read_parquet(serial_run / result_file_name(kind)).columns) == columns, kind
    figures = {"extremes": EXTREME_FIGURE_COLUMNS, "lifetime": LIFETIME_FIGURE_COLUMNS}
    for kind in RESULT_KINDS:  # every column's unit in its field's metadata, channel-unit figures marked
        schema = pq.read_schema(serial_run / result_file_name(kind))
        unitless = [field.name for field in schema if b"unit" not in (field.metadata or {})]
        assert not unitless, (kind, unitless)
        for field in schema:
            assert (field.metadata.get(b"unit_key") == b"channel") == (field.metadata[b"unit"] == b"channel unit")
    assert pq.read_schema(serial_run / "ldd.parquet").field("time_at_or_above").metadata[b"unit"] == b"s"
    figures["comparison"] = COMPARISON_FIGURE_COLUMNS
    for kind, columns in figures.items():
        assert tuple(pd.read_parquet(serial_run / result_file_name(kind)).columns[-len(columns) :]) == columns, kind


def test_resume_reruns_records_that_are_not_finished_job_records(serial_run, shared_table, tmp_path):
    import json
    import shutil

    out = tmp_path / "out"
    shutil.copytree(serial_run, out)
    records = sorted((out / "jobs").glob("*.json"))
    records[0].write_text("[]")
    records[1].write_text("5")
    without_part = json.loads(records[2].read_text())
    del without_part["part"]
    records[2].write_text(json.dumps(without_part))
    cut = out / "parts" / json.loads(records[3].read_text())["part"]  # a part cut short: its checksum tells
    cut.write_bytes(cut.read_bytes()[:-100])
    result = CliRunner().invoke(main, ["run", str(shared_table), "-o", str(out), "-j", "1"])
    assert result.exit_code == 0, result.output
    warnings = [line for line in result.output.splitlines() if line.startswith("warning:")]
    assert len(warnings) == 4
    problems = ("JSON array", "JSON number", "'part'", f"its part file {cut} does not match the record's checksum")
    for path, problem in zip(records[:4], problems, strict=True):
        assert any(str(path) in line and problem in line and "runs again" in line for line in warnings)
    assert f"skipped {len(records) - 4}" in result.output
    assert_same_results(serial_run, out)


def test_a_folder_of_an_older_version_gets_one_warning_line_not_one_per_job(serial_run, shared_table, tmp_path):
    import json
    import shutil

    from dlcrunner.io.job_parts import read_part

    out = tmp_path / "out"
    shutil.copytree(serial_run, out)
    records = sorted((out / "jobs").glob("*.json"))
    for path in records:  # as dlcrunner 5 wrote them: the reductions in the record, no part file
        record = json.loads(path.read_text())
        content, problem = read_part(out / "parts" / record.pop("part"), record.pop("part_sha256"))
        assert problem is None
        path.write_text(json.dumps({**record, **content, "version": 5}))
    shutil.rmtree(out / "parts")
    result = CliRunner().invoke(main, ["run", str(shared_table), "-o", str(out), "-j", "1"])
    assert result.exit_code == 0, result.output
    warnings = [line for line in result.output.splitlines() if line.startswith("warning:")]
    assert warnings == [
        f"warning: {out / 'jobs'}: {len(records)} records from an older dlcrunner version (an older result format): "
        "rerun, their jobs run again"
    ]
    assert "skipped 0" in result.output
    assert_same_results(serial_run, out)


def rewrite_part(out: Path, record_path: Path, change) -> dict:
    """Change a finished job's part with ``change`` (content → None) and give its record the new checksum: a
    part that passes its checksum but holds what the tables cannot use."""
    import json

    from dlcrunner.io.job_parts import read_part, write_part

    record = json.loads(record_path.read_text())
    content, problem = read_part(out / "parts" / record["part"], record["part_sha256"])
    assert problem is None
    change(content)
    record["part_sha256"] = write_part(out / "parts" / record["part"], content)
    record_path.write_text(json.dumps(record))
    return content


def test_resume_reruns_parts_with_nan_or_wrongly_typed_values_and_no_nan_reaches_the_tables(
    serial_run, shared_table, tmp_path
):
    import shutil

    from dlcrunner.io.job_parts import read_part

    out = tmp_path / "out"
    shutil.copytree(serial_run, out)
    paths = sorted((out / "jobs").glob("*.json"))

    def has_event(path):
        import json

        record = json.loads(path.read_text())
        return bool(read_part(out / "parts" / record["part"], record["part_sha256"])[0].get("event_stats"))

    events = [p for p in paths if has_event(p)][:2]

    def nan_maxima(content):
        for row in content["stats"] + content["event_stats"]:
            row["max"] = float("nan")

    def text_minima(content):
        for row in content["event_stats"]:
            row["min"] = "-1.5"

    nan_content = rewrite_part(out, events[0], nan_maxima)
    text_content = rewrite_part(out, events[1], text_minima)
    result = CliRunner().invoke(main, ["run", str(shared_table), "-o", str(out), "-j", "1"])
    assert result.exit_code == 0, result.output
    warnings = [line for line in result.output.splitlines() if line.startswith("warning:")]
    channel = text_content["event_stats"][0]["channel"]
    assert sorted(warnings) == sorted(
        [
            f"warning: {events[0]}: a finished job record the tables cannot use: stats[0] (channel "
            f"{nan_content['stats'][0]['channel']!r}) max: nan, expected a finite number; the job runs again",
            f"warning: {events[1]}: a finished job record the tables cannot use: event_stats[0] "
            f"(channel {channel!r}) min: '-1.5' is a JSON string, expected a number; the job runs again",
        ]
    )
    assert f"skipped {len(paths) - 2}" in result.output
    for kind in ("stats", "event_stats"):
        assert not pd.read_parquet(out / f"{kind}.parquet")[["min", "max"]].isna().any().any(), kind
    assert_same_results(serial_run, out)


def test_a_job_whose_reductions_hold_nan_fails_with_the_reason_and_its_nan_reaches_no_table(tmp_path, monkeypatch):
    from dlcrunner.campaign import reduce

    original = reduce.reduce_simulation

    def nan_maxima(result, *args, **kwargs):
        reduced = original(result, *args, **kwargs)
        if result.case["wind_speed"] == 8.0:
            reduced["stats"][2]["max"] = float("nan")
        return reduced

    monkeypatch.setattr(reduce, "reduce_simulation", nan_maxima)
    table = write_table(
        tmp_path,
        "dlc,wind_speed,seeds,duration,transient,event_time,event_size,controller,gearbox,analysis,probability\n"
        "1.2,8;9,1,10,2,5,0,baseline,2dof,fatigue,1.0\n",
    )
    result = CliRunner().invoke(main, ["run", str(table), "-o", str(tmp_path / "out"), "-j", "1"])
    assert result.exit_code == 1, result.output
    assert "1 done, 1 failed" in result.output
    jobs = pd.read_parquet(tmp_path / "out" / "jobs.parquet")
    (error,) = jobs.loc[jobs["status"] == "failed", "error"]
    assert error.startswith("the reductions hold a value the result tables cannot use: stats[2] (channel ")
    assert error.endswith("max: nan, expected a finite number")
    assert not pd.read_parquet(tmp_path / "out" / "stats.parquet")[["min", "max"]].isna().any().any()


def test_an_outdir_whose_jobs_folder_is_a_file_stops_before_any_job(tmp_path):
    table = write_table(tmp_path)
    out = tmp_path / "out"
    out.mkdir()
    (out / "jobs").write_text("not a folder")
    result = CliRunner().invoke(main, ["run", str(table), "-o", str(out), "-j", "1"])
    assert result.exit_code == 2, result.output
    lines = result.output.strip().splitlines()
    assert len(lines) == 1 and str(out / "jobs") in lines[0] and "not a folder" in lines[0]
    assert "jobs:" not in lines[0].split(str(out / "jobs"))[0]  # no progress line: no job ran
    assert sorted(p.name for p in out.iterdir()) == ["jobs"]


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into read-only folders")
def test_a_read_only_outdir_is_named_before_any_job(tmp_path):
    table = write_table(tmp_path)
    out = tmp_path / "out"
    out.mkdir()
    out.chmod(0o555)
    try:
        result = CliRunner().invoke(main, ["run", str(table), "-o", str(out), "-j", "1"])
    finally:
        out.chmod(0o755)
    assert result.exit_code == 2, result.output
    lines = result.output.strip().splitlines()
    assert len(lines) == 1 and str(out) in lines[0] and ".tmp" not in lines[0]
    assert list(out.iterdir()) == []


def test_a_folder_that_cannot_be_written_is_named_not_its_probe_file(tmp_path, monkeypatch):
    # root writes into read-only folders, so the refusal of the file system is simulated
    import tempfile

    from dlcrunner.errors import InputError
    from dlcrunner.io.campaign import check_writable_folders

    def refuse(*args, dir=None, **kwargs):
        raise PermissionError(13, "Permission denied", str(Path(dir) / ".probe.tmp"))

    monkeypatch.setattr(tempfile, "mkstemp", refuse)
    with pytest.raises(InputError) as error:
        check_writable_folders([tmp_path / "out"])
    assert str(error.value) == f"{tmp_path / 'out'}: cannot write into the folder: Permission denied"


def test_jobs_record_the_turbulence_intensity_their_wind_had(serial_run):
    # no ti column: the NTM of the template's class A, I_ref 0.16: σ = 0.16 (0.75 V + 5.6) (IEC 61400-1 Eq. 11)
    jobs = pd.read_parquet(serial_run / "jobs.parquet")
    assert jobs["ti"].isna().all()
    expected = 0.16 * (0.75 * jobs["wind_speed"] + 5.6) / jobs["wind_speed"]
    assert jobs["simulated_ti"].to_numpy() == pytest.approx(expected.to_numpy(), rel=1e-12)


def test_extreme_events_carry_the_time_series_at_the_extreme(shared_table, tmp_path):
    # with --timeseries every job's full series is kept: each row of extreme_events is its job's samples
    # at the row's time, and the channel's own value is the extreme of its DLC's analysed runs
    from dlcrunner.io.timeseries import read_timeseries

    code, output = dlc("run", shared_table, "-o", tmp_path / "out", "-j", 1, "--timeseries")
    assert code == 0, output
    events = pd.read_parquet(tmp_path / "out" / "extreme_events.parquet")
    jobs = pd.read_parquet(tmp_path / "out" / "jobs.parquet").set_index("job_id")
    series = {
        job_id: read_timeseries(tmp_path / "out" / "timeseries" / f"{jobs.loc[job_id, 'name']}_{job_id}.parquet")[0]
        for job_id in jobs.index
    }
    assert set(events["channel"]) == set(series[jobs.index[0]].columns) - {"time"}
    for row in events.to_dict("records"):
        frame = series[row["job_id"]]
        sample = frame[frame["time"] == row["time"]].iloc[0]
        assert row["name"] == jobs.loc[row["job_id"], "name"]
        for channel in frame.columns.drop("time"):  # format 9: the concurrent values as float32, the own exact
            expected = sample[channel] if channel == row["channel"] else float(np.float32(sample[channel]))
            assert row[channel] == expected, (row["channel"], channel)
        own = row["channel"]
        analysed = [
            series[job][own][series[job]["time"] >= jobs.loc[job, "transient"] - 1e-9]
            for job in jobs.index[jobs["dlc"] == row["dlc"]]
        ]
        extreme = max(s.max() for s in analysed) if row["extreme"] == "max" else min(s.min() for s in analysed)
        assert row[own] == extreme


def test_the_running_banner_comes_before_the_progress_bar(tmp_path):
    # issue 23: "running N jobs" was printed after the first bar, and on a terminal glued to it
    table = write_table(tmp_path, "dlc,wind_speed,seeds,duration,analysis\n1.2,8,1,5,fatigue\n")
    code, output = dlc("run", table, "-o", tmp_path / "out", "-j", 1)
    assert code == 0, output
    lines = output.splitlines()
    banner = next(i for i, line in enumerate(lines) if line.startswith("running 1 jobs: in-process"))
    bar = next(i for i, line in enumerate(lines) if line.startswith("["))
    assert banner < bar, output


DYING_AGGREGATION = """
import os, signal, sys
from dlcrunner.campaign import aggregate
from dlcrunner.io import campaign as campaign_io

aggregate.BATCH_JOBS = 2  # the streamed tables in several batches: kills land between them too
where, at = sys.argv[1], int(sys.argv[2])
count = [0]

def die_at_the_nth(real):
    def dying(*args, **kwargs):
        count[0] += 1
        if count[0] == at:
            os.kill(os.getpid(), signal.SIGKILL)
        return real(*args, **kwargs)
    return dying

if where == "staging":  # the nth table (or batch of a streamed one) made for the staging folder
    campaign_io.frame_table = die_at_the_nth(campaign_io.frame_table)
else:  # the nth file moved into OUTDIR once the set is committed
    real_replace = os.replace
    def replace(source, target, die=die_at_the_nth(real_replace)):
        return die(source, target) if ".staging" in str(source) else real_replace(source, target)
    campaign_io.os.replace = replace
from dlcrunner.cli import main
main(sys.argv[3:])
"""


@pytest.mark.parametrize(("where", "at"), [("staging", 1), ("staging", 4), ("staging", 20), ("moving", 3)])
def test_a_kill_during_the_aggregation_then_resume_gives_the_uninterrupted_bytes(
    serial_run, shared_table, tmp_path, where, at
):
    import shutil

    from dlcrunner.errors import InputError
    from dlcrunner.io.campaign import read_result_tables

    out = tmp_path / "out"
    shutil.copytree(serial_run, out)
    for kind in RESULT_KINDS:  # every job finished, no result set yet: the aggregation is all that is left
        (out / f"{kind}.parquet").unlink()
    command = [sys.executable, "-c", DYING_AGGREGATION, where, str(at), "run", str(shared_table), "-o", str(out)]
    killed = subprocess.run([*command, "-j", "1"], capture_output=True, text=True)
    assert killed.returncode == -signal.SIGKILL, killed.stderr
    with pytest.raises(InputError):  # what it left is never taken for a result set
        read_result_tables(out, RESULT_KINDS)
    code, output = dlc("run", shared_table, "-o", out, "-j", 1)
    assert code == 0, output
    assert "skipped 10" in output
    assert_same_results(serial_run, out)
