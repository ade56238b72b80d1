"""The wind room's point sampler on a box: exact on fields it interpolates exactly, and the rotor average."""

import math

import numpy as np
import pytest
from numba import njit

from dlcrunner.config import SimulationCase
from dlcrunner.io.templates import load_turbine
from dlcrunner.wind.box import TurbulenceBox, disk_weights
from dlcrunner.wind.inflow import box_wind_model, wind_speed_at, wind_velocity_at

SPEED = 10.0


@njit
def sample(wind, step, instance, y, z):
    return wind_velocity_at(wind, step, instance, y, z)


def linear_box(nt=40, ny=9, nz=11, periodic=True):
    """u = a t + b y + c z (+ products), v = 2u, w = -u on the grid: trilinear interpolation is exact."""
    time_step, dy, dz, y0, z0 = 0.5, 20.0, 16.0, -80.0, -80.0
    t = np.arange(nt)[:, None, None] * time_step
    y = y0 + np.arange(ny)[None, :, None] * dy
    z = z0 + np.arange(nz)[None, None, :] * dz
    u = (0.05 * t + 0.01 * y - 0.02 * z + 1e-4 * y * z + 1e-3 * t * y).astype(np.float32)
    return TurbulenceBox(u, 2 * u, -u, time_step, y0, z0, dy, dz, periodic, {"mean_wind_speed": SPEED})


def expected_u(t, y, z):
    return 0.05 * t + 0.01 * y - 0.02 * z + 1e-4 * y * z + 1e-3 * t * y


@pytest.fixture(scope="module")
def turbine():
    return load_turbine("nrel_5mw", [("wind.shear_exponent", 0.2)])


def model(turbine, box, duration=15.0, time_step=0.1):
    case = SimulationCase.from_dict({"wind_speed": SPEED, "ti": 0.1, "duration": duration})
    return box_wind_model(turbine, case, time_step, box)


def test_sampler_is_exact_for_a_trilinear_field_plus_the_sheared_mean(turbine):
    wind = model(turbine, linear_box())
    for step, y, z in [(0, 0.0, 0.0), (13, 31.7, -52.3), (57, -63.0, 12.5), (149, 5.0, 63.0)]:
        u, v, w = sample(wind, step, 0, y, z)
        fluctuation = expected_u(step * 0.1, y, z)
        mean = SPEED * ((90.0 + z) / 90.0) ** 0.2
        assert u == pytest.approx(mean + fluctuation, abs=2e-5)
        assert v == pytest.approx(2 * fluctuation, abs=4e-5)
        assert w == pytest.approx(-fluctuation, abs=2e-5)


def test_mean_wind_companion_sees_the_sheared_mean_only(turbine):
    wind = model(turbine, linear_box())
    u, v, w = sample(wind, 57, 1, -20.0, 30.0)
    assert u == pytest.approx(SPEED * (120.0 / 90.0) ** 0.2, rel=1e-12)
    assert (v, w) == (0.0, 0.0)
    assert wind_speed_at(wind, 57, 1) == SPEED


def test_periodic_box_wraps_and_points_beyond_the_grid_take_its_edge(turbine):
    box = linear_box(nt=40)  # period 20 s
    wind = model(turbine, box, duration=30.0)
    at_25 = sample(wind, 250, 0, 10.0, 0.0)[1]
    at_5 = sample(wind, 50, 0, 10.0, 0.0)[1]
    assert at_25 == pytest.approx(at_5, abs=1e-6)
    beyond = sample(wind, 50, 0, 500.0, 0.0)[1]  # y = 500 m: the last column, y = 80 m
    assert beyond == pytest.approx(2 * expected_u(5.0, 80.0, 0.0), abs=4e-5)


def test_periodic_box_interpolates_from_its_last_plane_back_to_its_first(turbine):
    # issue 23: the last interval holding the last plane instead of wrapping towards plane 0 survived
    box = linear_box(nt=40)  # planes every 0.5 s, period 20 s
    wind = model(turbine, box, duration=30.0, time_step=0.05)
    j, k = 4, 5  # the grid node y = 0, z = 0
    step = 395  # t = (n_t - 1/2) Δt_box = 19.75 s: half-way between plane 39 and plane 0
    expected = 0.5 * (float(box.v[39, j, k]) + float(box.v[0, j, k]))
    assert sample(wind, step, 0, 0.0, 0.0)[1] == pytest.approx(expected, abs=1e-6)
    assert abs(float(box.v[39, j, k]) - float(box.v[0, j, k])) > 1.0  # the two planes differ


def test_rotor_effective_speed_is_the_disk_average_of_the_box(turbine):
    wind = model(turbine, linear_box())
    # the disk average of a field linear in y, z and y z is its value at the centre
    for step in (0, 33, 140):
        assert wind_speed_at(wind, step, 0) == pytest.approx(SPEED + 0.05 * step * 0.1, abs=1e-4)


@njit(_nrt=False)
def sample_without_allocation(wind, out, radius):
    for step in range(out.shape[0]):
        u, v, w = wind_velocity_at(wind, step, 0, radius * math.sin(0.1 * step), radius * math.cos(0.1 * step))
        out[step, 0] = u
        out[step, 1] = v
        out[step, 2] = w


def test_sampler_compiles_without_the_runtime_as_the_kernel_loop_does(turbine):
    # the time loop is compiled with _nrt=False: a sampler that allocated would not compile
    wind = model(turbine, linear_box())
    out = np.empty((150, 3))
    sample_without_allocation(wind, out, 40.0)
    u, v, w = sample(wind, 77, 0, 40.0 * math.sin(7.7), 40.0 * math.cos(7.7))
    assert tuple(out[77]) == (u, v, w)


def test_disk_weights_average_over_the_disk_only():
    box = linear_box(ny=41, nz=41)._replace(dy=4.0, dz=4.0, y0=-80.0, z0=-80.0)
    weights = disk_weights(box, 63.0)
    y = -80.0 + 4.0 * np.arange(41)
    radius = np.hypot(y[:, None], y[None, :])
    assert weights.sum() == pytest.approx(1.0)
    assert weights[radius > 63.0 + 4.0 * math.sqrt(2)].sum() == 0.0
    # second moment of the disk: E[y²] = R²/4
    assert np.sum(weights * y[:, None] ** 2) == pytest.approx(63.0**2 / 4, rel=0.02)


def test_a_box_smaller_than_the_rotor_is_refused(turbine):
    box = linear_box()._replace(dy=5.0, y0=-20.0)
    with pytest.raises(ValueError, match="the rotor needs ±63.0 m"):
        model(turbine, box)


def test_a_short_non_periodic_box_is_refused(turbine):
    with pytest.raises(ValueError, match="the case needs 30.0 s"):
        model(turbine, linear_box(nt=40, periodic=False), duration=30.0)
