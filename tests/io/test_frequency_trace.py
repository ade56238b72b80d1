"""The CSV of an imposed frequency trace: read exactly, and every defect one line naming file, line and column."""

import subprocess
import sys

import pytest

from dlcrunner.errors import InputError
from dlcrunner.io.frequency_trace import read_frequency_trace
from dlcrunner.io.templates import load_turbine


def write(tmp_path, text):
    path = tmp_path / "trace.csv"
    path.write_text(text)
    return path


def test_reads_the_points_in_any_column_order_with_comments(tmp_path):
    path = write(tmp_path, "# recorded event\nfrequency, time ,note\n50.0,0,a\n49.5,2.5,b\n\n49.8,10,c\n")
    assert read_frequency_trace(path) == ((0.0, 2.5, 10.0), (50.0, 49.5, 49.8))


@pytest.mark.parametrize(
    ("text", "where", "column", "words"),
    [
        ("time,f\n0,50\n", ":1", "", "missing column frequency"),
        ("time,frequency\n0,50\n1,abc\n", ":3", "frequency", "'abc' is not a number"),
        ("time,frequency\n0,50\n1,\n", ":3", "frequency", "empty cell"),
        ("time,frequency\n0,50\n0,49.9\n", ":3", "time", "not after the previous"),
        ("time,frequency\n-1,50\n", ":2", "time", "before the event"),
        ("time,frequency\n0,50\n1,-3\n", ":3", "frequency", "must be > 0"),
        ("time,frequency\n0,nan\n", ":2", "frequency", "not a finite number"),
        ("time,frequency\n", "", "event.trace", "no points"),
    ],
)
def test_each_defect_names_file_line_and_column(tmp_path, text, where, column, words):
    path = write(tmp_path, text)
    with pytest.raises(InputError) as caught:
        read_frequency_trace(path)
    assert caught.value.source == f"{path}{where}"
    assert caught.value.key == column
    assert words in caught.value.message


def test_a_missing_file_is_bad_input(tmp_path):
    with pytest.raises(InputError, match="cannot read the frequency trace"):
        read_frequency_trace(tmp_path / "none.csv")


def test_the_turbine_carries_the_points_read_through_set(tmp_path):
    path = write(tmp_path, "time,frequency\n0,50\n4,49.2\n")
    turbine = load_turbine("windpact_1.5mw", [("event.kind", "frequency_trace"), ("event.trace", str(path))])
    assert turbine.event.trace_time == (0.0, 4.0)
    assert turbine.event.trace_frequency == (50.0, 49.2)


def test_a_trace_kind_without_a_file_is_refused():
    with pytest.raises(InputError, match="needs event.trace"):
        load_turbine("windpact_1.5mw", [("event.kind", "frequency_trace")])


def test_dlc_sim_with_a_bad_trace_exits_2_in_one_line(tmp_path):
    path = write(tmp_path, "time,frequency\n0,50\n1,4x\n")
    command = [sys.executable, "-m", "dlcrunner.cli", "sim", "--wind-speed", "7.5", "--duration", "5",
               "--event-size", "0.01", "--set", "event.kind=frequency_trace", "--set", f"event.trace={path}",
               "-o", str(tmp_path / "out.parquet")]  # fmt: skip
    result = subprocess.run(command, capture_output=True, text=True, check=False)
    assert result.returncode == 2
    assert result.stderr.strip() == f"error: --set: event.trace: {path}:3: frequency: '4x' is not a number"
    assert not (tmp_path / "out.parquet").exists()


def test_a_table_column_sets_the_trace_and_a_bad_one_names_the_row_and_the_file(tmp_path):
    from dlcrunner.campaign.runner import CampaignOptions, validate_jobs
    from dlcrunner.campaign.tables import read_table

    good, bad = write(tmp_path, "time,frequency\n0,50\n2,49.5\n"), tmp_path / "bad.csv"
    bad.write_text("time,frequency\n0,50\n2,x\n")
    table = tmp_path / "events.csv"
    table.write_text(
        "dlc,wind_speed,seeds,duration,analysis,event_time,event_size,controller,event.kind,event.trace\n"
        "ramp,7.5,1,30,ultimate,10,0.01,inertial,frequency_ramp,\n"
        f"trace,7.5,1,30,ultimate,10,0.01,inertial,frequency_trace,{good}\n"
    )
    jobs = read_table(table)
    turbines = validate_jobs(jobs, CampaignOptions("windpact_1.5mw"))
    events = sorted((t.data["event"]["kind"], tuple(t.data["event"].get("trace_time", ()))) for t in turbines.values())
    assert events == [("frequency_ramp", ()), ("frequency_trace", (0.0, 2.0))]
    table.write_text(table.read_text().replace(str(good), str(bad)))
    with pytest.raises(InputError) as caught:
        validate_jobs(read_table(table), CampaignOptions("windpact_1.5mw"))
    assert str(caught.value) == f"{table}:3:event.trace: {bad}:3: frequency: 'x' is not a number"


def test_a_trace_that_is_not_utf8_text_is_one_line_naming_the_byte(tmp_path):
    from dlcrunner.errors import InputError
    from dlcrunner.io.frequency_trace import read_frequency_trace

    path = tmp_path / "trace.csv"
    path.write_bytes(b"time,frequency\n0,50\n\xff\xfe,49\n")
    with pytest.raises(InputError, match="not UTF-8 text .byte 0xff"):
        read_frequency_trace(path)
