"""Input edge cases of tables and the command line: one line naming the place, the value and what is allowed."""

import numpy as np
import pytest
from click.testing import CliRunner

from dlcrunner.campaign import read_table
from dlcrunner.campaign.tables import unterminated_quote
from dlcrunner.cli import main
from dlcrunner.errors import InputError

HEADER = "dlc,wind_speed,seeds,duration,event_time,analysis,grid.M"
ROW = "1.2,8,1,30,10,fatigue,"


def dlc(*args):
    result = CliRunner().invoke(main, [str(a) for a in args])
    return result.exit_code, result.output


def error_of(path) -> str:
    with pytest.raises(InputError) as error:
        read_table(path)
    return str(error.value)


def test_an_unterminated_quote_is_named_with_its_line_and_column(tmp_path):
    path = tmp_path / "t.csv"
    path.write_text(f'{HEADER}\n{ROW}\n1.2,"8;9,1,30,10,fatigue,\n')
    assert error_of(path).startswith(f"{path}:3:wind_speed: unterminated quote")


@pytest.mark.parametrize(
    ("line", "cell"),
    [('a,"b', 1), ('"a', 0), ('a, "b,c', 1), ('a,"b""', 1), ('a,"b",c', None), ('a,"b""c",d', None), ('a,b"c', None)],
)
def test_unterminated_quote_reads_quotes_as_csv_does(line, cell):
    assert unterminated_quote(line) == cell


def test_a_table_that_is_not_utf8_is_named_with_its_line(tmp_path):
    path = tmp_path / "t.csv"
    path.write_bytes(f"{HEADER}\n{ROW}\n# caf".encode() + b"\xe9 (Latin-1)\n" + ROW.encode() + b"\n")
    message = error_of(path)
    assert message.startswith(f"{path}:3: not UTF-8 text: byte 0xe9 at character 6")


def test_a_tab_separated_table_gets_a_hint(tmp_path):
    path = tmp_path / "t.csv"
    path.write_text(HEADER.replace(",", "\t") + "\n" + ROW.replace(",", "\t") + "\n")
    assert error_of(path) == (
        f"{path}:1: the header is one cell with tabs in it (dlc, wind_speed, seeds, …): the table is "
        "tab-separated, but it must be comma-separated (save it as CSV)"
    )


@pytest.mark.parametrize("wind_speed", ["2.9", "25.5", "8;30"])
def test_a_wind_speed_outside_cut_in_to_cut_out_is_bad_input_before_any_job(tmp_path, wind_speed):
    path = tmp_path / "t.csv"
    path.write_text(f"{HEADER}\n{ROW.replace(',8,', f',{wind_speed},')}\n")
    code, output = dlc("run", path, "-o", tmp_path / "out")
    assert code == 2, output
    assert output.startswith(f"error: {path}:2:wind_speed: ") and "operating range 3..25 m/s" in output
    assert not (tmp_path / "out" / "jobs").exists()


def test_sim_refuses_a_wind_speed_above_cut_out(tmp_path):
    code, output = dlc("sim", "--wind-speed", 26, "--duration", 10, "-o", tmp_path / "x.parquet")
    assert code == 2 and "--wind-speed: 26.0 m/s is outside the turbine's operating range 3..25 m/s" in output


def test_sim_of_20_s_without_an_event_time_runs_without_an_event(tmp_path):
    code, output = dlc("sim", "--wind-speed", 8, "--duration", 20, "-o", tmp_path / "x.parquet")
    assert code == 0, output  # the default event time (60 s) is past the end, and no event needs none
    assert "nadir" not in output and (tmp_path / "x.parquet").is_file()


@pytest.mark.parametrize(("event_time", "event_size"), [(20, 0.05), (25, 0.05), (25, 0.0)])
def test_sim_refuses_an_event_at_or_after_the_end_of_the_run(tmp_path, event_time, event_size):
    # issue 23: an --event-time given past the end without --event-size ran without a word
    args = ("--wind-speed", 8, "--duration", 20, "--event-size", event_size, "--event-time", event_time)
    code, output = dlc("sim", *args, "-o", tmp_path / "x.parquet")
    assert code == 2, output
    assert "--event-time" in output and "must be < --duration" in output
    assert not (tmp_path / "x.parquet").exists()


@pytest.mark.parametrize(("m", "problem"), [("nan", "finite"), ("inf", "finite"), ("0", "> 0"), ("3,4,3", "once")])
def test_stats_wohler_exponents_must_be_finite_positive_and_unique(tmp_path, m, problem):
    from dlcrunner.io.timeseries import write_timeseries

    path = tmp_path / "x.parquet"
    write_timeseries(path, {"time": np.arange(10.0), "a": np.sin(np.arange(10.0))}, {"time": "s", "a": "kN"}, {})
    code, output = dlc("stats", path, "--m", m)
    assert code == 2 and f"--m: {m!r}" in output and problem in output, output


def test_a_template_key_cell_the_turbine_refuses_names_its_column(tmp_path):
    path = tmp_path / "t.csv"
    path.write_text(f"{HEADER}\n{ROW}-1\n")
    code, output = dlc("run", path, "-o", tmp_path / "out")
    assert code == 2
    assert output.startswith(f"error: {path}:2:grid.M: -1.0 is out of range")


@pytest.mark.slow
def test_set_and_a_table_column_of_the_same_key_warn_that_the_column_wins(tmp_path):
    import pandas as pd

    path = tmp_path / "t.csv"
    path.write_text(f"{HEADER}\n{ROW}12\n{ROW.replace(',8,', ',9,')}\n")
    code, output = dlc("run", path, "-o", tmp_path / "out", "-j", 1, "--set", "grid.M=4")
    assert code == 0, output
    warnings = [line for line in output.splitlines() if line.startswith("warning:")]
    assert warnings == [
        f"warning: --set grid.M and the table column grid.M ({path}:2) set the same key: "
        "the table column wins where its cell is not empty"
    ]
    jobs = pd.read_parquet(tmp_path / "out" / "jobs.parquet")
    assert jobs["grid.M"].tolist()[0] == 12


@pytest.mark.slow
def test_a_resumed_campaign_counts_finished_jobs_as_skipped_not_done(tmp_path):
    path = tmp_path / "t.csv"
    path.write_text(f"{HEADER}\n{ROW}\n")
    assert dlc("run", path, "-o", tmp_path / "out", "-j", 1)[0] == 0
    path.write_text(f"{HEADER}\n{ROW}\n{ROW.replace(',8,', ',9,')}\n")
    code, output = dlc("run", path, "-o", tmp_path / "out", "-j", 1)
    assert code == 0
    assert "2 jobs: 1 done, 0 failed, 1 skipped" in output


def test_a_table_larger_than_any_table_is_refused_before_it_is_read(tmp_path):
    # issue 23: a 2 GB sparse file gave no answer in 120 s; one byte over the limit is refused from its size
    from dlcrunner.campaign.tables import MAX_TABLE_BYTES

    path = tmp_path / "sparse.csv"
    with open(path, "wb") as stream:
        stream.truncate(MAX_TABLE_BYTES + 1)  # sparse: no disk used
    message = error_of(path)
    assert f"{MAX_TABLE_BYTES + 1} bytes" in message and "at most" in message


def test_a_nul_byte_in_a_table_names_its_line_and_character(tmp_path):
    path = tmp_path / "t.csv"
    path.write_bytes(f"{HEADER}\n{ROW}\n1.2,8,\x00\x00,30,10,fatigue,\n".encode())
    assert error_of(path) == f"{path}:3: a NUL byte at character 7: a binary file, not a CSV table"


@pytest.mark.parametrize("suffix", [".csv", ".out"])
def test_stats_of_a_binary_file_named_as_text_is_refused_at_once(tmp_path, suffix):
    # issue 23: a sparse CSV was split into lines and its 100 MB of zeros named as a column
    path = tmp_path / f"sparse{suffix}"
    with open(path, "wb") as stream:
        stream.truncate(2**20)
    code, output = dlc("stats", path)
    assert code == 2 and len(output) < 200 and "a NUL byte at byte 0: binary data" in output, output[:300]
