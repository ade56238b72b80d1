"""What `dlc sim -o` writes opens in the peers' readers, openfast_io (OpenFAST's Python reader) and weio
(pyDatView's), with the same unique names and values as dlcrunner's own reader (skipped when not installed).

A .outb holds names of 10 characters unless it is FileFmtID 4, and openfast_io 5.0.0 cuts every name
there; under the OpenFAST naming (the default for .outb and .out) each of the glossary's channels has a
unique name of at most 10 characters (its OpenFAST OutList name, or its ``short`` one), so every
reader sees the same 42 names. The int16 file (FileFmtID 4, OpenFAST's own default) opens on weio's
default path; weio 2.0.0 reads the float64 one (FileFmtID 3) only with ``use_buffer=True``.
"""

import numpy as np
import pytest
from click.testing import CliRunner

from dlcrunner.channels import CHANNELS, SHORT_NAME_LENGTH
from dlcrunner.cli import main
from dlcrunner.io.formats import read_series, write_series
from dlcrunner.io.formats.names import renamed

openfast_io = pytest.importorskip("openfast_io.FAST_output_reader", reason="openfast_io is optional (a peer reader)")
weio = pytest.importorskip("weio.fast_output_file", reason="weio is optional (a peer reader)")


def glossary_series(n=400):
    """Every glossary channel, each a different smooth signal, in the glossary's units, OpenFAST-named."""
    time = np.arange(n) * 0.05
    channels = {"time": time}
    for k, channel in enumerate(CHANNELS[1:], start=1):
        channels[channel.name] = 100.0 * k + 10.0 * np.sin(0.3 * k * time + k)
    return renamed(channels, {c.name: c.unit for c in CHANNELS}, "openfast", "test")


def quantum(values):
    """Half an int16 count of a channel's range: what FileFmtID 4 may move a value by."""
    return 0.5 * np.ptp(values) / 65535 * 1.01 + 1e-9


def test_openfast_naming_gives_every_channel_a_unique_name_of_at_most_ten_characters():
    names = list(glossary_series(4)[0])
    assert len(names) == len(CHANNELS) and len(set(names)) == len(names)
    assert max(len(name) for name in names) <= SHORT_NAME_LENGTH
    assert names[-2:] == ["GridFreq", "PlantPwr"]


@pytest.mark.parametrize("compressed", [True, False], ids=["int16", "float64"])
def test_openfast_io_reads_the_same_unique_names_and_values_from_an_outb(tmp_path, compressed):
    channels, units = glossary_series()
    path = write_series(tmp_path / "a.outb", channels, units, compressed=compressed)
    ours = read_series(path)
    peer = openfast_io.FASTOutputFile(str(path))
    assert peer.info["attribute_names"] == list(channels) == list(ours.channels)
    assert peer.info["attribute_units"] == [units[name] for name in channels]
    for column, name in enumerate(channels):
        np.testing.assert_allclose(peer.data[:, column], ours.channels[name], rtol=1e-6, atol=1e-9, err_msg=name)
        tolerance = quantum(channels[name]) if compressed else 1e-12
        np.testing.assert_allclose(peer.data[:, column], channels[name], rtol=0, atol=tolerance, err_msg=name)


def test_weio_opens_the_int16_outb_on_its_default_path_with_the_same_names_and_values(tmp_path):
    channels, units = glossary_series()
    path = write_series(tmp_path / "a.outb", channels, units, compressed=True)
    ours = read_series(path)
    peer = weio.FASTOutputFile(str(path))  # what pyDatView does
    frame = peer.toDataFrame()
    assert list(frame.columns) == [f"{name}_[{units[name]}]" for name in channels]
    for name in channels:
        np.testing.assert_allclose(frame[f"{name}_[{units[name]}]"], ours.channels[name], rtol=1e-6, atol=1e-9)


def test_weio_reads_the_float64_outb_with_its_buffered_reader(tmp_path):
    channels, units = glossary_series()
    path = write_series(tmp_path / "a.outb", channels, units, compressed=False)
    data, info = weio.load_binary_output(str(path), use_buffer=True)
    assert info["attribute_names"] == list(channels)
    np.testing.assert_array_equal(data, np.column_stack(list(channels.values())))


def test_both_peers_read_the_same_unique_names_and_exact_values_from_an_out(tmp_path):
    channels, units = glossary_series()
    path = write_series(tmp_path / "a.out", channels, units, description="case A", program="dlcrunner")
    expected = np.column_stack(list(channels.values()))
    of = openfast_io.FASTOutputFile(str(path))
    assert of.info["attribute_names"] == list(channels)
    assert of.info["attribute_units"] == [units[name] for name in channels]
    np.testing.assert_array_equal(of.data, expected)
    frame = weio.FASTOutputFile(str(path)).toDataFrame()
    assert list(frame.columns) == [f"{name}_[{units[name]}]" for name in channels]
    np.testing.assert_array_equal(frame.to_numpy(), expected)


def test_dlc_sim_outb_by_default_opens_in_both_peers_with_the_glossarys_openfast_names(tmp_path):
    path = tmp_path / "sim.outb"
    result = CliRunner().invoke(main, ["sim", "--wind-speed", "9", "--duration", "3", "-o", str(path)])
    assert result.exit_code == 0, result.output
    assert path.read_bytes()[:2] == b"\x04\x00"  # FileFmtID 4, as OpenFAST writes it
    expected = [c.openfast or c.short for c in CHANNELS]
    ours = read_series(path)
    of = openfast_io.FASTOutputFile(str(path))
    frame = weio.FASTOutputFile(str(path)).toDataFrame()
    assert of.info["attribute_names"] == expected == list(ours.channels)
    assert [column.split("_[")[0] for column in frame.columns] == expected
    for column, name in enumerate(expected):
        np.testing.assert_allclose(of.data[:, column], ours.channels[name], rtol=1e-6, atol=1e-9, err_msg=name)
        np.testing.assert_allclose(frame.iloc[:, column], ours.channels[name], rtol=1e-6, atol=1e-9, err_msg=name)


def test_a_turbsim_box_opens_in_both_peers_with_its_tower_points_down_to_the_ground(tmp_path):
    from dlcrunner.io.formats.turbsim_box import read_bts, tower_heights
    from dlcrunner.io.wind_boxes import write_turbsim
    from dlcrunner.wind.box import TurbulenceBox

    generator = np.random.default_rng(5)
    u, v, w = (generator.standard_normal((64, 7, 6)).astype(np.float32) for _ in range(3))
    box = TurbulenceBox(u, v, w, 0.1, -15.0, -12.5, 5.0, 5.0, True, {"model": "test", "mean_wind_speed": 10.0})
    path = write_turbsim(tmp_path / "box.bts", box, 33.2)  # grid bottom at 20.7 m, as the box
    ours = read_bts(path)
    turbsim_file = pytest.importorskip("openfast_io.turbsim_file")
    weio_turbsim = pytest.importorskip("weio.turbsim_file")
    for peer in (turbsim_file.TurbSimFile(str(path)), weio_turbsim.TurbSimFile(str(path))):
        np.testing.assert_allclose(peer["zTwr"], tower_heights(20.7, 5.0), atol=1e-5)  # 20.7, 15.7, …, 0.7 m
        assert peer["uTwr"].shape == (3, 64, 5)
        np.testing.assert_allclose(peer["uTwr"], ours["tower"], rtol=0, atol=1e-5)
        np.testing.assert_allclose(peer["u"], ours["velocities"], rtol=0, atol=1e-5)
        np.testing.assert_allclose(peer["z"], 20.7 + 5.0 * np.arange(6), atol=1e-5)
