"""OpenFAST .out and delimited text: real and hand-written files, checked against numpy.loadtxt."""

from pathlib import Path

import numpy as np
import pytest

from dlcrunner.errors import InputError
from dlcrunner.io.formats.delimited import read_delimited, write_delimited
from dlcrunner.io.formats.openfast_text import read_out, write_out

DATA = Path(__file__).resolve().parents[1] / "data" / "openfast"


def test_real_openfast_text_file_equals_loadtxt():
    series = read_out(DATA / "FASTOut.out")
    assert list(series.channels) == ["Time", "GenSpeed"]
    assert series.units == {"Time": "s", "GenSpeed": "rpm"}
    direct = np.loadtxt(DATA / "FASTOut.out", skiprows=8)
    assert np.array_equal(np.column_stack(list(series.channels.values())), direct)
    assert series.channels["GenSpeed"][-1] == 1036  # weio's test of this file
    assert "SNL SWiFT" in series.description


def test_openfast_text_with_spaces_and_other_header_lines(tmp_path):
    path = tmp_path / "a.out"
    path.write_text(
        "my own header\n\n Time   RotSpeed  GenTq\n  (s)   (rpm)    (kN-m)\n 0.0  12.0  3.5\n 0.1  12.5  -4.25\n"
    )
    series = read_out(path)
    assert series.units == {"Time": "s", "RotSpeed": "rpm", "GenTq": "kN-m"}
    assert series.channels["GenTq"].tolist() == [3.5, -4.25]
    assert series.description == "my own header"


def test_openfast_text_writer_round_trip_is_exact(tmp_path):
    rng = np.random.default_rng(1)
    channels = {"Time": np.arange(100) * 0.0125, "RtAeroMxh": rng.normal(size=100) * 1e6, "RtTSR": rng.random(100)}
    path = write_out(tmp_path / "w.out", channels, {"Time": "s", "RtAeroMxh": "N-m", "RtTSR": "-"}, "case B", "me")
    series = read_out(path)
    for name, values in channels.items():
        assert np.array_equal(series.channels[name], values)
    assert series.units["RtAeroMxh"] == "N-m"
    lines = path.read_text().splitlines()
    assert lines[4] == "Description from the FAST input file: case B"  # where OpenFAST writes it
    assert lines[6].split() == ["Time", "RtAeroMxh", "RtTSR"] and lines[7].split() == ["(s)", "(N-m)", "(-)"]


def test_openfast_text_errors_name_the_file_and_line(tmp_path):
    path = tmp_path / "bad.out"
    path.write_text("Time\tGenPwr\n(s)\t(kW)\n0.0\t1.0\n0.1\tfoo\n")
    with pytest.raises(InputError, match=r"bad\.out.*line 4"):
        read_out(path)
    path.write_text("no channel rows here\n1 2 3\n")
    with pytest.raises(InputError, match="not an OpenFAST .out file"):
        read_out(path)


@pytest.mark.parametrize(
    "header",
    [
        "Time_[s],GenPwr_[kW],RootMyc1_[kN-m]",
        "Time [s],GenPwr [kW],RootMyc1 [kN-m]",
        "Time (s),GenPwr (kW),RootMyc1 (kN-m)",
        "Time_(s);GenPwr_(kW);RootMyc1_(kN-m)",
    ],
)
def test_csv_units_in_the_header(tmp_path, header):
    separator = ";" if ";" in header else ","
    path = tmp_path / "h.csv"
    path.write_text(header + "\n" + "\n".join(separator.join(map(str, (t, 10 * t, -t))) for t in (0, 0.5, 1)) + "\n")
    series = read_delimited(path)
    assert series.units == {"Time": "s", "GenPwr": "kW", "RootMyc1": "kN-m"}
    assert series.channels["GenPwr"].tolist() == [0.0, 5.0, 10.0]


def test_csv_with_a_units_row_comments_and_a_text_column(tmp_path):
    path = tmp_path / "u.txt"
    path.write_text("# exported by a spreadsheet\nTime\tlabel\tYawBrMxp\n(s)\t-\tkN-m\n0\ta\t1.5\n0.1\tb\t2.5\n")
    series = read_delimited(path)
    assert list(series.channels) == ["Time", "YawBrMxp"]  # the text column is left out
    assert series.units == {"Time": "s", "YawBrMxp": "kN-m"}
    assert series.channels["YawBrMxp"].tolist() == [1.5, 2.5]


def test_csv_writer_round_trip_is_exact_with_units_in_the_header(tmp_path):
    rng = np.random.default_rng(2)
    channels = {"time": np.arange(50) * 0.01, "lss_torque": rng.normal(size=50) * 700}
    path = write_delimited(tmp_path / "w.csv", channels, {"time": "s", "lss_torque": "kNm"})
    assert path.read_text().splitlines()[0] == "time [s],lss_torque [kNm]"
    series = read_delimited(path)
    assert series.units == {"time": "s", "lss_torque": "kNm"}
    assert all(np.array_equal(series.channels[n], v) for n, v in channels.items())


def test_empty_csv_is_bad_input(tmp_path):
    path = tmp_path / "e.csv"
    path.write_text("# nothing\n")
    with pytest.raises(InputError, match="empty file"):
        read_delimited(path)


def test_a_channel_name_an_out_file_cannot_hold_is_refused_not_written_as_a_question_mark(tmp_path):
    channels = {"Time": np.arange(3) * 0.1, "Kraft_ø": np.arange(3.0)}
    with pytest.raises(InputError) as caught:
        write_out(tmp_path / "x.out", channels, {"Time": "s", "Kraft_ø": "N"})
    assert caught.value.key == "Kraft_ø" and not (tmp_path / "x.out").exists()
