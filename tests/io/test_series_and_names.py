"""Header units, channel choice, transient and time checks, and the OpenFAST naming of the glossary."""

import numpy as np
import pytest

from dlcrunner.channels import CHANNEL_BY_NAME, CHANNELS, SHORT_NAME_LENGTH
from dlcrunner.errors import InputError
from dlcrunner.io.formats import read_series, write_series
from dlcrunner.io.formats.names import renamed
from dlcrunner.io.formats.series import TimeSeries, analysed_series, select_channels, split_unit


@pytest.mark.parametrize(
    "header, expected",
    [
        ("GenPwr_[kW]", ("GenPwr", "kW")),
        ("GenPwr [kW]", ("GenPwr", "kW")),
        ("GenPwr (kW)", ("GenPwr", "kW")),
        ("RootMyc1_(kN-m)", ("RootMyc1", "kN-m")),
        ("GenPwr", ("GenPwr", None)),
        ("[kW]", ("[kW]", None)),
    ],
)
def test_split_unit(header, expected):
    assert split_unit(header) == expected


def test_channel_names_with_commas_are_chosen_whole():
    available = ["WSP gl. coo.,Vy", "Omega", "WSP gl. coo.,Vy#3"]
    assert select_channels(available, "Omega,WSP gl. coo.,Vy#3", "f") == ["Omega", "WSP gl. coo.,Vy#3"]
    with pytest.raises(InputError, match="Omeg"):
        select_channels(available, "Omeg", "f")


def series(time, **channels):
    return TimeSeries(
        {"Time": np.asarray(time, float), **{k: np.asarray(v, float) for k, v in channels.items()}},
        {"Time": "s", "x": "kN"},
    )


def test_transient_trims_by_time_as_dlc_run_does():
    kept = analysed_series(series(np.arange(10.0), x=np.arange(10.0) ** 2), "f", transient=4.0)
    assert kept.channels["time"].tolist() == [4, 5, 6, 7, 8, 9] and kept.channels["x"][0] == 16.0
    assert kept.time_column == "Time" and kept.units == {"time": "s", "x": "kN"}
    with pytest.raises(InputError, match="need >= 3"):
        analysed_series(series(np.arange(10.0), x=np.zeros(10)), "f", transient=8.0)


def test_uneven_time_nan_and_missing_time_are_bad_input():
    with pytest.raises(InputError, match="equal steps"):
        analysed_series(series([0, 1, 3, 4], x=[1, 2, 3, 4]), "f")
    with pytest.raises(InputError, match=r"x: nan at Time = 2 s"):
        analysed_series(series([0, 1, 2, 3], x=[1, 2, np.nan, 4]), "f")
    with pytest.raises(InputError, match="no time column"):
        analysed_series(TimeSeries({"x": np.zeros(4)}, {}), "f")


def test_openfast_names_convert_to_openfast_units_and_back():
    channels = {
        "time": np.array([0.0, 1.0]),
        "aero_torque": np.array([1.5, 2.0]),  # kNm
        "thrust": np.array([300.0, 310.0]),  # kN
        "grid_frequency": np.array([50.0, 49.9]),  # no OpenFAST counterpart: its short name
    }
    units = {c: CHANNEL_BY_NAME[c].unit for c in channels}
    of, of_units = renamed(channels, units, "openfast", "f")
    assert list(of) == ["Time", "RtAeroMxh", "RtAeroFxh", "GridFreq"]
    assert of_units == {"Time": "s", "RtAeroMxh": "N-m", "RtAeroFxh": "N", "GridFreq": "Hz"}
    assert of["RtAeroMxh"].tolist() == [1500.0, 2000.0] and of["RtAeroFxh"].tolist() == [300e3, 310e3]
    back, back_units = renamed(of, of_units, "dlcrunner", "f")
    assert back_units == units and all(np.allclose(back[c], channels[c], rtol=1e-15) for c in channels)
    with pytest.raises(InputError, match="RtAeroMxh.*'kN-m'.*'N-m'"):
        renamed({"RtAeroMxh": np.zeros(2)}, {"RtAeroMxh": "kN-m"}, "dlcrunner", "f")


def test_glossary_openfast_names_are_unique_and_carry_units():
    named = [c for c in CHANNELS if c.openfast]
    assert len({c.openfast for c in named}) == len(named)
    assert all(c.openfast_unit and c.openfast_scale != 0 for c in named)
    # the one convention that differs: dlcrunner's side-to-side displacement is positive towards −y_t
    assert [c.openfast for c in named if c.openfast_scale < 0] == ["IPDefl1", "TTDspSS", "YawBrTAyp"]
    expected = {"lss_torque": "LSShftTq", "gen_torque": "GenTq", "rotor_speed": "RotSpeed", "pitch": "BldPitch1"}
    assert {c: CHANNEL_BY_NAME[c].openfast for c in expected} == expected
    assert {"GenPwr", "RtAeroFxh", "RtAeroMxh", "RtAeroPwr"} <= {c.openfast for c in named}


def test_every_channel_without_an_openfast_name_has_a_unique_short_one_that_clashes_with_none():
    shorts = [c.short for c in CHANNELS if not c.openfast]
    assert all(shorts) and len(set(shorts)) == len(shorts)
    assert all(len(s) <= SHORT_NAME_LENGTH for s in shorts + [c.openfast for c in CHANNELS if c.openfast])
    assert not set(shorts) & {c.openfast for c in CHANNELS} and not any(c.short for c in CHANNELS if c.openfast)


def test_unknown_extensions_are_bad_input(tmp_path, monkeypatch):
    with pytest.raises(InputError, match=r"'\.xyz': allowed \.parquet, \.csv, \.out, \.outb, \.sel, \.dat"):
        write_series(tmp_path / "x.xyz", {"t": np.zeros(3)}, {})
    monkeypatch.setitem(__import__("sys").modules, "weio", None)  # as if weio were not installed
    (tmp_path / "y.xyz").write_text("1 2\n")
    with pytest.raises(InputError, match=r"dlcrunner\[io\]"):
        read_series(tmp_path / "y.xyz")
