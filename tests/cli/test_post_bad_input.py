"""Bad input to `dlc stats`, `dlc envelope` and `dlc report`: one line naming the file, the column and
what is wrong, exit 2, never a traceback (issue 12's adversarial pass)."""

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq
import pytest
from click.testing import CliRunner

from dlcrunner.cli import main

TABLE = """dlc,wind_speed,seeds,duration,transient,event_time,event_size,analysis,probability,control.inertial.H_wt
1.2,8;12,1,25,5,10,0,fatigue,1.0,
1.2,10,1,25,5,10,0,fatigue,1.0,6
"""


def dlc(*args):
    result = CliRunner().invoke(main, [str(a) for a in args])
    return result.exit_code, result.output  # click >= 8.2: stdout and stderr together


def assert_one_line_error(code, output, *words):
    assert code == 2, output
    lines = output.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ") and "Traceback" not in output, output
    for word in words:
        assert word in lines[0], output


def sine_table(**columns):
    time = np.arange(50) * 0.1
    return {"time": time, "a": np.sin(time), **columns}


@pytest.mark.parametrize(
    ("name", "frame", "words"),
    [
        ("nan", pd.DataFrame(sine_table(a=np.r_[1.0, np.nan, np.ones(48)])), ("a", "nan", "finite")),
        ("inf", pd.DataFrame(sine_table(a=np.r_[1.0, np.inf, np.ones(48)])), ("a", "inf", "finite")),
        ("all_nan", pd.DataFrame(sine_table(a=np.full(50, np.nan))), ("a", "finite")),
        ("nullable", pd.DataFrame(sine_table(a=pd.array([1, None, *range(48)], dtype="Int64"))), ("a", "finite")),
        ("words", pd.DataFrame(sine_table(time=["noon"] * 50)), ("time", "text")),
        ("text_channel", pd.DataFrame(sine_table(a=["x"] * 50)), ("no numeric channel", "a")),
        # issue 23: +-1e308 printed std inf and DEL NaN with exit 0; its ranges overflow float64
        (
            "overflowing_range",
            pd.DataFrame(sine_table(a=np.tile([1e308, -1e308], 25))),
            ("a", "1e+308", "rescale"),
        ),
    ],
)
def test_stats_of_unusable_columns(tmp_path, name, frame, words):
    path = tmp_path / f"{name}.parquet"
    frame.to_parquet(path)
    assert_one_line_error(*dlc("stats", path), str(path), *words)


def test_stats_reads_a_full_nullable_integer_column(tmp_path):
    path = tmp_path / "counts.parquet"
    pd.DataFrame(sine_table(a=pd.array(range(50), dtype="Int64"))).to_parquet(path)
    code, output = dlc("stats", path, "--m", "4")
    assert code == 0 and "49" in output, output  # the max of 0..49


@pytest.mark.parametrize(
    ("metadata", "words"),
    [(b"not json{", ("dlcrunner", "not JSON")), (b"[1, 2]", ("dlcrunner", "JSON list"))],
)
def test_stats_of_a_foreign_dlcrunner_metadata_key(tmp_path, metadata, words):
    path = tmp_path / "foreign.parquet"
    pq.write_table(pa.table(sine_table()).replace_schema_metadata({b"dlcrunner": metadata}), path)
    assert_one_line_error(*dlc("stats", path), str(path), *words)


def test_stats_of_a_unit_that_is_not_utf8(tmp_path):
    path = tmp_path / "latin.parquet"
    schema = pa.schema([pa.field("time", pa.float64()), pa.field("a", pa.float64(), metadata={b"unit": b"\xb0C"})])
    values = sine_table()
    pq.write_table(pa.Table.from_arrays([pa.array(values["time"]), pa.array(values["a"])], schema=schema), path)
    assert_one_line_error(*dlc("stats", path), str(path), "a", "UTF-8")


@pytest.mark.parametrize("exponents", ["nan", "inf", "-1", "3,3"])
def test_stats_refuses_wohler_exponents_that_are_not_finite_positive_and_unique(tmp_path, exponents):
    path = tmp_path / "ok.parquet"
    pd.DataFrame(sine_table()).to_parquet(path)
    assert_one_line_error(*dlc("stats", path, "--m", exponents), "--m", exponents)


@pytest.fixture(scope="module")
def campaign(tmp_path_factory):
    folder = tmp_path_factory.mktemp("campaign")
    (folder / "table.csv").write_text(TABLE)
    code, output = dlc("run", folder / "table.csv", "-o", folder / "out", "-j", 1)
    assert code == 0, output
    return folder / "out"


def broken_copy(campaign, tmp_path, kind, change):
    import shutil

    copy = tmp_path / "broken"
    shutil.copytree(campaign, copy)
    table = pq.read_table(copy / f"{kind}.parquet")
    frame = change(table.to_pandas())
    pq.write_table(pa.Table.from_pandas(frame, preserve_index=False).replace_schema_metadata(table.schema.metadata),
                   copy / f"{kind}.parquet")  # fmt: skip
    return copy


@pytest.mark.parametrize(
    ("kind", "column"), [("extremes", "design_max"), ("lifetime", "lifetime_del"), ("jobs", "controller")]
)
def test_envelope_and_report_name_a_missing_column(campaign, tmp_path, kind, column):
    broken = broken_copy(campaign, tmp_path, kind, lambda frame: frame.drop(columns=[column]))
    if kind != "jobs":
        assert_one_line_error(*dlc("envelope", broken, "-o", tmp_path / "e.parquet"), f"{kind}.parquet", column)
    assert_one_line_error(*dlc("report", broken), f"{kind}.parquet", column)


def test_zero_row_extremes_leave_the_lifetime_dels_in_the_envelope(campaign, tmp_path):
    broken = broken_copy(campaign, tmp_path, "extremes", lambda frame: frame.iloc[:0])
    code, output = dlc("envelope", broken, "-o", tmp_path / "e.parquet")
    assert code == 0 and "(0 extremes," in output, output
    code, output = dlc("report", broken)
    assert code == 0, output


def test_an_envelope_of_nothing_and_a_report_without_jobs_are_refused(campaign, tmp_path):
    broken = broken_copy(campaign, tmp_path, "extremes", lambda frame: frame.iloc[:0])
    table = pq.read_table(broken / "lifetime.parquet")
    pq.write_table(table.slice(0, 0), broken / "lifetime.parquet")
    assert_one_line_error(*dlc("envelope", broken, "-o", tmp_path / "e.parquet"), "no design extreme")
    table = pq.read_table(broken / "jobs.parquet")
    pq.write_table(table.slice(0, 0), broken / "jobs.parquet")
    assert_one_line_error(*dlc("report", broken), "jobs.parquet", "no job")


def test_stats_of_a_directory_and_of_a_symlink_loop_say_what_they_are(tmp_path):
    # issue 23: both said "no such file"
    folder = tmp_path / "x.csv"
    folder.mkdir()
    assert_one_line_error(*dlc("stats", folder), str(folder), "a directory, not a file")
    (tmp_path / "a.csv").symlink_to(tmp_path / "b.csv")
    (tmp_path / "b.csv").symlink_to(tmp_path / "a.csv")
    assert_one_line_error(*dlc("stats", tmp_path / "a.csv"), "a.csv", "symbolic links")
