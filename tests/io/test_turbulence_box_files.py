"""HAWC2 Mann .bin sets and TurbSim .bts files: written, read back, the same field."""

import json

import numpy as np
import pytest

from dlcrunner.errors import InputError
from dlcrunner.io.formats.hawc2_box import read_hawc2_box, write_hawc2_box
from dlcrunner.io.formats.turbsim_box import read_bts, tower_heights, write_bts
from dlcrunner.io.wind_boxes import read_box, write_hawc2_set, write_turbsim
from dlcrunner.wind.box import TurbulenceBox


def small_box(nt=32, ny=6, nz=5, seed=3):
    generator = np.random.default_rng(seed)
    u, v, w = (generator.standard_normal((nt, ny, nz)).astype(np.float32) for _ in range(3))
    u -= u.mean(axis=0)  # fluctuations: zero time mean at every point
    v -= v.mean(axis=0)
    w -= w.mean(axis=0)
    return TurbulenceBox(u, v, w, 0.25, -12.5, -10.0, 5.0, 5.0, True, {"model": "test", "mean_wind_speed": 8.0})


def test_hawc2_set_round_trip_is_exact(tmp_path):
    box = small_box()
    write_hawc2_set(tmp_path, box)
    again = read_box(tmp_path, 90.0, 8.0)
    for name in ("u", "v", "w"):
        np.testing.assert_array_equal(getattr(again, name), getattr(box, name))
    assert again.time_step == pytest.approx(0.25)  # Δx = 2 m convected at 8 m/s
    assert (again.y0, again.z0, again.dy, again.dz) == (-12.5, -10.0, 5.0, 5.0)


def test_hawc2_binary_layout_is_z_fastest_with_x_and_y_reversed(tmp_path):
    nt, ny, nz = 4, 3, 2
    u = np.arange(nt * ny * nz, dtype=np.float32).reshape(nt, ny, nz)  # time-ordered, y index to +y
    write_hawc2_box(tmp_path, {"u": u, "v": u, "w": u}, {"dx": 1.0, "dy": 1.0, "dz": 1.0})
    raw = np.fromfile(tmp_path / "u.bin", dtype="<f4")
    assert raw.size == nt * ny * nz
    # the file's first value: the last plane to reach the rotor, the +y edge, the lowest row
    assert raw[0] == u[nt - 1, ny - 1, 0]
    assert raw[1] == u[nt - 1, ny - 1, 1]  # z fastest
    assert raw[nz] == u[nt - 1, ny - 2, 0]  # then y, downwards
    sidecar = json.loads((tmp_path / "box.json").read_text())
    assert (sidecar["nx"], sidecar["ny"], sidecar["nz"]) == (nt, ny, nz)
    components, _ = read_hawc2_box(tmp_path / "box.json")
    np.testing.assert_array_equal(components["u"], u)


def test_bts_round_trip_within_the_int16_quantisation(tmp_path):
    box = small_box()
    profile = 8.0 * np.linspace(0.9, 1.1, 5)  # at the rows' heights 80, 85, ..., 100 m

    def mean_speed(heights):
        return np.interp(heights, [80.0, 100.0], [7.2, 8.8])

    path = write_turbsim(tmp_path / "box.bts", box, 90.0, mean_speed)
    content = read_bts(path)
    assert content["velocities"].shape == (3, 32, 6, 5)
    assert content["periodic"] and content["dt"] == pytest.approx(0.25)
    assert content["z_bottom"] == pytest.approx(80.0)
    for k, component in enumerate((box.u + profile, box.v, box.w)):
        step = (component.max() - component.min()) / 65535
        np.testing.assert_allclose(content["velocities"][k], component, atol=0.51 * step + 1e-6)
    again = read_box(path, 90.0, 8.0)  # the point means (the profile) removed again
    for name in ("u", "v", "w"):
        np.testing.assert_allclose(getattr(again, name), getattr(box, name), atol=2e-4)
    assert (again.y0, again.z0) == (pytest.approx(-12.5), pytest.approx(-10.0))


def test_bts_header_fields_are_where_turbsim_puts_them(tmp_path):
    velocities = np.zeros((3, 2, 3, 4))
    velocities[0] = 10.0
    velocities[0, 1, 2, 3] = 12.0
    path = write_bts(tmp_path / "a.bts", velocities, 0.05, 2.0, 3.0, 10.0, 90.0, 85.5, periodic=False)
    raw = path.read_bytes()
    assert int.from_bytes(raw[:2], "little") == 7
    assert np.frombuffer(raw[2:18], dtype="<i4").tolist() == [4, 3, 0, 2]  # nz, ny, nTwr (none given), nt
    np.testing.assert_allclose(np.frombuffer(raw[18:42], dtype="<f4"), [3.0, 2.0, 0.05, 10.0, 90.0, 85.5])
    content = read_bts(path)
    assert content["velocities"][0, 1, 2, 3] == pytest.approx(12.0, abs=1e-4)
    assert not content["periodic"]


def test_bad_box_files_are_one_clear_error(tmp_path):
    with pytest.raises(InputError, match="needs its JSON sidecar"):
        read_box(tmp_path, 90.0, 8.0)
    write_hawc2_set(tmp_path, small_box())
    (tmp_path / "v.bin").write_bytes(b"\0" * 12)
    with pytest.raises(InputError, match="v.bin: 3 float32 values"):
        read_box(tmp_path, 90.0, 8.0)
    (tmp_path / "x.bts").write_bytes(b"\1\0" + b"\0" * 80)
    with pytest.raises(InputError, match="not a TurbSim full-field file"):
        read_box(tmp_path / "x.bts", 90.0, 8.0)
    with pytest.raises(InputError, match="not a box"):
        read_box(tmp_path / "box.txt", 90.0, 8.0)


def test_tower_heights_are_turbsims_lollipop_stick():
    # TurbSim CreateGrid: NTwrPts = INT((Zbottom - 1e-4)/dz), NTwrIndx = NTwrPts + 1, top first
    np.testing.assert_allclose(tower_heights(20.7, 5.0), [20.7, 15.7, 10.7, 5.7, 0.7])
    np.testing.assert_allclose(tower_heights(20.0, 5.0), [20.0, 15.0, 10.0, 5.0])  # not on the ground itself
    assert tower_heights(4.0, 5.0).size == 0  # no point fits below: no tower, as TurbSim


def test_bts_has_tower_points_down_to_the_ground_with_the_mean_wind_and_bottom_centre_turbulence(tmp_path):
    box = small_box(ny=6)  # rows at 80 ... 100 m: tower points at 80, 75, ..., 5 m (16 of them)

    def mean_speed(heights):
        return 8.0 * (np.asarray(heights) / 90.0) ** 0.2

    path = write_turbsim(tmp_path / "box.bts", box, 90.0, mean_speed)
    raw = path.read_bytes()
    assert np.frombuffer(raw[2:18], dtype="<i4").tolist() == [5, 6, 16, 32]  # nz, ny, nTwr, nt
    content = read_bts(path)
    tower = content["tower"]
    assert tower.shape == (3, 32, 16)
    heights = tower_heights(80.0, 5.0)
    step = [(np.ptp(c) + 2 * 8.0) / 65535 for c in (box.u, box.v, box.w)]  # generous: the range grows by the mean
    centre = [c[:, 2:4, 0].mean(axis=1) for c in (box.u, box.v, box.w)]  # ny = 6: mean of columns 2 and 3
    np.testing.assert_allclose(tower[0], centre[0][:, None] + mean_speed(heights)[None, :], atol=step[0])
    np.testing.assert_allclose(tower[1], np.repeat(centre[1][:, None], 16, axis=1), atol=step[1])
    np.testing.assert_allclose(tower[2], np.repeat(centre[2][:, None], 16, axis=1), atol=step[2])
    # the first tower point is the grid's bottom centre itself (as TurbSim puts it)
    bottom = content["velocities"][0][:, 2:4, 0].mean(axis=1)
    np.testing.assert_allclose(tower[0][:, 0], bottom, atol=2 * step[0])


def test_bts_tower_of_an_odd_grid_is_its_middle_column(tmp_path):
    box = small_box(ny=5)
    content = read_bts(write_turbsim(tmp_path / "box.bts", box, 90.0))
    step = (np.ptp(box.w)) / 65535
    np.testing.assert_allclose(content["tower"][2][:, 0], box.w[:, 2, 0], atol=step)
