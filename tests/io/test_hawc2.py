"""HAWC2 .sel/.dat: the real ASCII and binary results of one HAWC2 run, and the writers read back."""

import shutil
from pathlib import Path

import numpy as np
import pytest

from dlcrunner.errors import InputError
from dlcrunner.io.formats.hawc2 import read_hawc2, write_hawc2

DATA = Path(__file__).resolve().parents[1] / "data" / "hawc2"


def test_real_ascii_result_equals_loadtxt_and_keeps_units():
    series = read_hawc2(DATA / "HAWC2_out_ascii.sel")
    direct = np.loadtxt(DATA / "HAWC2_out_ascii.dat")
    assert direct.shape == (800, 28)
    assert np.array_equal(np.column_stack(list(series.channels.values())), direct)
    names = list(series.channels)
    assert names[0] == "Time" and names[1] == "WSP gl. coo.,Vy" and names[2] == "WSP gl. coo.,Vy#3"
    assert series.units["Time"] == "s" and series.units["WSP gl. coo.,Vy#3"] == "m/s"
    # weio's test of the same file: last row, channels 2 and 28
    assert series.channels[names[1]][-1] == -1725.72 and series.channels[names[-1]][-1] == 3633.49
    assert "-1.00, -47.50" in series.description  # the channel descriptions (output points) are kept


def test_real_binary_result_matches_the_ascii_one_of_the_same_run():
    binary = read_hawc2(DATA / "HAWC2_out_bin.dat")  # either file of the pair names it
    ascii_ = read_hawc2(DATA / "HAWC2_out_ascii.sel")
    assert list(binary.channels) == list(ascii_.channels) and binary.units == ascii_.units
    scales = [float(line) for line in (DATA / "HAWC2_out_bin.sel").read_text().splitlines()[-28:]]
    for (name, b), a, scale in zip(binary.channels.items(), ascii_.channels.values(), scales, strict=True):
        # int16 × factor rounds to half a factor; the ASCII file rounds to 6 significant digits
        assert np.max(np.abs(b - a)) <= 0.5 * scale + 5e-6 * np.max(np.abs(a)), name
    # the quantised time channel (factor 6.25e-4 s) is rebuilt in equal steps of duration/scans
    assert np.allclose(np.diff(binary.channels["Time"]), 20.0 / 800, rtol=1e-12)
    assert np.allclose(binary.channels["Time"], ascii_.channels["Time"], rtol=0, atol=1e-12)


def test_binary_writer_scales_as_hawc2_and_lays_the_sel_out_by_line_and_column(tmp_path):
    time = np.arange(1, 401) * 0.05
    signal = 1200 + 800 * np.sin(time)
    sel, dat = write_hawc2(
        tmp_path / "r.sel", {"Time": time, "Mx coo: tower": signal}, {"Time": "s", "Mx coo: tower": "kNm"}
    )
    lines = sel.read_text().splitlines()
    # where other tools (wetb) read it: line 9 scans/channels/time/format, channel i on line 12+i
    assert lines[8].split() == ["400", "2", "20", "BINARY"]
    assert lines[13][12:43].strip() == "Mx coo: tower" and lines[13][43:54].strip() == "kNm"
    factors = [float(v) for v in lines[lines.index("Scale factors:") + 1 :]]
    assert factors[1] == pytest.approx(2000 / 32000, rel=1e-5)  # max|x| / 32000
    raw = np.frombuffer(dat.read_bytes(), dtype="<i2").reshape(2, 400)  # channel after channel
    assert np.allclose(raw[1] * factors[1], signal, rtol=0, atol=0.5 * factors[1])
    series = read_hawc2(dat)
    assert np.max(np.abs(series.channels["Mx coo: tower"] - signal)) <= 0.5 * factors[1]
    assert np.allclose(series.channels["Time"], time, rtol=1e-12)


def test_ascii_writer_round_trip_is_exact(tmp_path):
    rng = np.random.default_rng(4)
    channels = {"Time": np.arange(200) * 0.02, "Omega": rng.normal(size=200)}
    write_hawc2(tmp_path / "a.dat", channels, {"Time": "s", "Omega": "rad/s"}, binary=False)
    series = read_hawc2(tmp_path / "a.sel")
    assert all(np.array_equal(series.channels[n], v) for n, v in channels.items())
    assert series.units["Omega"] == "rad/s"


def test_a_dat_without_its_sel_or_of_the_wrong_size_is_bad_input(tmp_path):
    shutil.copy(DATA / "HAWC2_out_bin.dat", tmp_path / "alone.dat")
    with pytest.raises(InputError, match=r"alone\.sel.*beside it"):
        read_hawc2(tmp_path / "alone.dat")
    shutil.copy(DATA / "HAWC2_out_bin.sel", tmp_path / "alone.sel")
    (tmp_path / "alone.dat").write_bytes((DATA / "HAWC2_out_bin.dat").read_bytes()[:-2])
    with pytest.raises(InputError, match="800 scans"):
        read_hawc2(tmp_path / "alone.sel")


def test_wetb_style_reader_weio_reads_the_written_pair(tmp_path):
    module = pytest.importorskip("weio.hawc2_dat_file", reason="weio is optional (independent check)")
    time = np.arange(1, 101) * 0.1
    channels = {"Time": time, "Omega": 1.2 + 0.1 * np.cos(time)}
    write_hawc2(tmp_path / "w.sel", channels, {"Time": "s", "Omega": "rad/s"})
    frame = module.HAWC2DatFile(str(tmp_path / "w.sel")).toDataFrame()
    assert list(frame.columns) == ["Time_[s]", "Omega_[rad/s]"]
    assert np.allclose(frame["Omega_[rad/s]"], channels["Omega"], rtol=0, atol=1.3 / 32000)
