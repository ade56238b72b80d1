"""OpenFAST .outb: files packed here field by field (struct, from the documented layout), real OpenFAST
files, and the writer read back by this reader and, when installed, by openfast_io and weio."""

import struct
import tracemalloc
from pathlib import Path

import numpy as np
import pytest

from dlcrunner.errors import InputError
from dlcrunner.io.formats.openfast_binary import read_outb, write_outb

DATA = Path(__file__).resolve().parents[1] / "data" / "openfast"


def pack(file_id, names, units, packed_rows, *, time=None, start=0.0, step=0.1, scl=None, off=None, length=10):
    """One .outb file from its fields, in the order NWTC Library's WrBinFAST writes them."""
    n, nt = len(names) - 1, len(packed_rows)
    out = struct.pack("<h", file_id)
    if file_id == 4:
        out += struct.pack("<h", length)
    out += struct.pack("<ii", n, nt)
    out += struct.pack("<dd", *(time[:2] if file_id == 1 else (start, step)))
    if file_id != 3:
        out += struct.pack(f"<{n}f", *scl) + struct.pack(f"<{n}f", *off)
    description = b"hand-packed test file"
    out += struct.pack("<i", len(description)) + description
    out += b"".join(name.ljust(length).encode() for name in names)
    out += b"".join(f"({unit})".ljust(length).encode() for unit in units)
    if file_id == 1:
        out += struct.pack(f"<{nt}i", *time[2])
    kind = "d" if file_id == 3 else "h"
    for row in packed_rows:
        out += struct.pack(f"<{n}{kind}", *row)
    return out


@pytest.mark.parametrize("file_id", [2, 4])
def test_int16_channels_are_unpacked_with_slope_and_offset(tmp_path, file_id):
    # value = (packed - ColOff) / ColScl: slope 2 and offset 10 for GenTq, slope 0.5 and offset 0 for RotSpeed
    rows = [(30, 24), (50, 20), (-10, 0)]
    path = tmp_path / "a.outb"
    path.write_bytes(
        pack(
            file_id,
            ["Time", "GenTq", "RotSpeed"],
            ["s", "kN-m", "rpm"],
            rows,
            start=5.0,
            step=0.25,
            scl=(2, 0.5),
            off=(10, 0),
        )
    )
    series = read_outb(path)
    assert list(series.channels) == ["Time", "GenTq", "RotSpeed"]
    assert series.units == {"Time": "s", "GenTq": "kN-m", "RotSpeed": "rpm"}
    assert series.channels["Time"].tolist() == [5.0, 5.25, 5.5]
    assert series.channels["GenTq"].tolist() == [10.0, 20.0, -10.0]
    assert series.channels["RotSpeed"].tolist() == [48.0, 40.0, 0.0]
    assert series.description == "hand-packed test file"


def test_packed_time_of_file_format_1(tmp_path):
    # time = (packed - TimeOff) / TimeScl with TimeScl 100, TimeOff 0: 0, 0.01, 0.02
    path = tmp_path / "t.outb"
    path.write_bytes(
        pack(1, ["Time", "GenPwr"], ["s", "kW"], [(1,), (2,), (3,)], time=(100.0, 0.0, [0, 1, 2]), scl=(1,), off=(0,))
    )
    series = read_outb(path)
    assert np.allclose(series.channels["Time"], [0.0, 0.01, 0.02], rtol=0, atol=1e-15)
    assert series.channels["GenPwr"].tolist() == [1.0, 2.0, 3.0]


def test_float64_channels_of_file_format_3(tmp_path):
    path = tmp_path / "f.outb"
    path.write_bytes(pack(3, ["Time", "RtAeroFxh"], ["s", "N"], [(0.1,), (np.pi,)], start=0.0, step=0.5))
    series = read_outb(path)
    assert series.channels["RtAeroFxh"].tolist() == [0.1, np.pi]
    assert series.channels["Time"].tolist() == [0.0, 0.5]


def test_real_openfast_file_format_2():
    series = read_outb(DATA / "FASTOutBin.outb")
    assert list(series.channels)[:2] == ["Time", "Wind1VelX"] and len(series.channels) == 11
    assert series.units["GenPwr"] == "kW" and series.units["RotSpeed"] == "rpm"
    assert len(series.channels["Time"]) == 201
    assert np.allclose(np.diff(series.channels["Time"]), 0.005)
    # the value weio's own test asserts for this OpenFAST file
    assert series.channels["GenPwr"][-1] == pytest.approx(40.57663190807828, rel=1e-13)
    assert "OpenFAST" in series.description


def test_real_openfast_file_format_4_with_repeated_names():
    series = read_outb(DATA / "FASTOutBin_ID4.outb")
    assert len(series.channels) == 236  # 235 channels and the time
    assert len(series.channels["Time"]) == 11
    # RootFxc1 appears twice in the file: the second copy is named by its column
    assert "RootFxc1" in series.channels and any(name.startswith("RootFxc1#") for name in series.channels)
    assert series.units["RootMyc1"] == "kN-m" and series.units["TwrBsMxt"] == "kN-m"


def test_writer_is_exact_and_keeps_names_longer_than_10_characters(tmp_path):
    rng = np.random.default_rng(3)
    time = np.arange(500) * 0.01
    channels = {"time": time, "generator_speed": 1800 + rng.normal(size=500), "GenTq": rng.normal(size=500)}
    path = write_outb(tmp_path / "w.outb", channels, {"time": "s", "generator_speed": "rpm", "GenTq": "kN-m"}, "case A")
    series = read_outb(path)
    assert list(series.channels) == list(channels)
    for name in channels:
        assert np.array_equal(series.channels[name], channels[name]), name
    assert series.units["GenTq"] == "kN-m" and series.description == "case A"
    raw = path.read_bytes()
    assert struct.unpack_from("<h", raw)[0] == 3  # FileFmtID_NoCompressWithoutTime
    assert b"generator_" in raw  # the 10-character name other tools show


@pytest.mark.parametrize("mean", [0.0, 500.0, 1500.0])
def test_compressed_writer_packs_int16_within_half_a_count(tmp_path, mean):
    # a large mean over a small range is the hard case: ColOff, stored as float32, is then large
    time = np.arange(2000) * 0.05
    signal = mean + np.sin(time)
    channels = {"Time": time, "GenPwr": signal, "Constant": np.full(2000, 0.25)}
    path = write_outb(tmp_path / "c.outb", channels, {"Time": "s", "GenPwr": "kW"}, compressed=True)
    raw = path.read_bytes()
    assert struct.unpack_from("<h", raw)[0] == 4
    series = read_outb(path)
    resolution = (signal.max() - signal.min()) / 65535
    assert np.max(np.abs(series.channels["GenPwr"] - signal)) <= 0.5 * resolution * 1.01
    assert np.array_equal(series.channels["Constant"], channels["Constant"])
    assert np.array_equal(series.channels["Time"], time)


def test_truncated_and_foreign_files_are_bad_input(tmp_path):
    good = pack(2, ["Time", "GenPwr"], ["s", "kW"], [(1,), (2,)], scl=(1,), off=(0,))
    short = tmp_path / "short.outb"
    short.write_bytes(good[:-1])
    with pytest.raises(InputError, match="truncated"):
        read_outb(short)
    foreign = tmp_path / "foreign.outb"
    foreign.write_bytes(struct.pack("<h", 7) + good[2:])
    with pytest.raises(InputError, match="FileFmtID"):
        read_outb(foreign)


@pytest.mark.parametrize("file_id", [1, 2, 3, 4])
def test_a_header_claiming_more_steps_than_the_file_holds_is_refused_before_allocating(tmp_path, file_id):
    # issue 23: 2**31 - 1 steps claimed allocated 16 GiB (the time) before the size check; here 10**7
    # steps (80 MB of time) are claimed by a file of ~100 bytes, refused with at most 1 MB allocated
    rows, time = [(1,), (2,)], (1.0, 0.0, (0, 1))
    good = pack(file_id, ["Time", "GenPwr"], ["s", "kW"], rows, time=time, scl=(1,), off=(0,))
    claimed = bytearray(good)
    struct.pack_into("<i", claimed, 2 + 2 * (file_id == 4) + 4, 10**7)
    path = tmp_path / "claims.outb"
    path.write_bytes(bytes(claimed))
    tracemalloc.start()
    try:
        with pytest.raises(InputError, match="10000000 steps need at least"):
            read_outb(path)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 1_000_000, peak


def test_openfast_io_reads_what_dlcrunner_writes(tmp_path):
    reader = pytest.importorskip("openfast_io.FAST_output_reader", reason="openfast_io is optional (independent check)")
    time = np.arange(300) * 0.02
    channels = {"Time": time, "GenPwr": 1500 + np.cos(time), "RotSpeed": 12 + 0.1 * np.sin(time)}
    path = write_outb(tmp_path / "o.outb", channels, {"Time": "s", "GenPwr": "kW", "RotSpeed": "rpm"})
    read = reader.FASTOutputFile(str(path))
    assert read.info["attribute_names"] == ["Time", "GenPwr", "RotSpeed"]
    assert read.info["attribute_units"] == ["s", "kW", "rpm"]
    assert np.allclose(read.data, np.column_stack(list(channels.values())), rtol=0, atol=1e-12)


@pytest.mark.parametrize("compressed", [False, True])
def test_weio_reads_what_dlcrunner_writes(tmp_path, compressed):
    module = pytest.importorskip("weio.fast_output_file", reason="weio is optional (independent check)")
    time = np.arange(300) * 0.02
    channels = {"Time": time, "GenPwr": 1500 + np.cos(time)}
    path = write_outb(tmp_path / "w.outb", channels, {"Time": "s", "GenPwr": "kW"}, compressed=compressed)
    # weio 2.0's default (unbuffered) path fails on any FileFmtID 3 file; its buffered one reads it
    data, info = module.load_binary_output(str(path), use_buffer=True)
    assert info["attribute_names"] == ["Time", "GenPwr"]
    tolerance = 0.5 * 2 / 65535 * 1.01 if compressed else 1e-12  # half a count of the range 2 kW
    assert np.allclose(data[:, 1], channels["GenPwr"], rtol=0, atol=tolerance)


@pytest.mark.parametrize(
    ("values", "shown"),
    [
        ([1e308, -1e308, 0.0, 1.0], "1e+308 at t = 0 s"),  # on main: every value decoded as -inf
        ([0.0, np.nan, 1.0, 2.0], "nan at t = 0.1 s"),  # on main: one NaN made the whole channel NaN
        ([0.0, np.inf, 1.0, 2.0], "inf at t = 0.1 s"),
        ([1e39] * 4, "1e+39 at t = 0 s"),  # constant beyond float32: on main decoded as inf
    ],
    ids=["pm1e308", "nan", "inf", "constant 1e39"],
)
def test_int16_refuses_a_channel_it_cannot_hold_naming_it(tmp_path, values, shown):
    channels = {"Time": np.arange(4) * 0.1, "RotSpeed": np.array(values)}
    with pytest.raises(InputError) as caught:
        write_outb(tmp_path / "x.outb", channels, {"Time": "s", "RotSpeed": "rpm"}, compressed=True)
    assert caught.value.key == "RotSpeed" and caught.value.message.startswith(f"{shown} cannot be packed in int16")
    assert "--outb-format float64" in caught.value.message and not (tmp_path / "x.outb").exists()
    write_outb(tmp_path / "exact.outb", channels, {"Time": "s", "RotSpeed": "rpm"})  # float64 keeps them exactly
    np.testing.assert_array_equal(read_outb(tmp_path / "exact.outb").channels["RotSpeed"], values)


def test_int16_keeps_a_huge_range_to_one_count(tmp_path):
    """1e39 and 0: the float32 scale still holds it; every value within one count, span/65535, as OpenFAST."""
    channels = {"Time": np.arange(4) * 0.1, "X": np.array([1e39, 0.0, 5e38, 0.0])}
    back = read_outb(write_outb(tmp_path / "x.outb", channels, {"Time": "s", "X": "N"}, compressed=True))
    np.testing.assert_allclose(back.channels["X"], channels["X"], rtol=0, atol=1e39 / 65535)


@pytest.mark.parametrize("compressed", [False, True])
@pytest.mark.parametrize("where", ["name", "unit"])
def test_a_non_ascii_channel_name_or_unit_is_refused_not_written_as_question_marks(tmp_path, compressed, where):
    """Before: 'Vindhastighed_ø' was written as 'Vindhastighed_?' (and 'm/s²' as 'm/s?'), silently."""
    name, unit = ("Vindhastighed_ø", "m/s") if where == "name" else ("Accel", "m/s²")
    channels = {"Time": np.arange(4) * 0.1, name: np.arange(4.0)}
    with pytest.raises(InputError) as caught:
        write_outb(tmp_path / "x.outb", channels, {"Time": "s", name: unit}, compressed=compressed)
    shown = name if where == "name" else unit
    assert caught.value.key == name and f"channel {where} {shown!r}" in caught.value.message
    assert not (tmp_path / "x.outb").exists()
