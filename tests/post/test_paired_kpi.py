"""Paired support figures: a support job against its same-seed baseline, on series built by hand."""

import numpy as np
import pandas as pd
import pytest

from dlcrunner.post.paired_kpi import compact_series, decode_series, paired_kpi_table, series_figures
from dlcrunner.results import KPI_SERIES_CHANNELS, PAIRED_KPI_UNITS

EVENT = 20.0


def runs(step=0.05):
    """A baseline and a support run, 0…60 s, with the same turbulent ripple in every channel.

    The support adds to the plant power a triangle of +6 MW from 20 to 26 s (top at 23 s), to the turbine
    power −100 kW at 20.5 s, +200 kW at 22 s (its peak), −50 kW at 30 s, and to the rotor speed −0.6 rpm at
    30 s (all piecewise linear, zero at the ends)."""
    time = np.arange(0.0, 60.0 + step / 2, step)
    ripple = np.sin(1.3 * time) + 0.5 * np.sin(4.1 * time)
    baseline = {
        "time": time,
        "plant_power": 250.0 + 20.0 * ripple,
        "power_electric": 1000.0 + 80.0 * ripple,
        "rotor_speed": 15.0 + 0.2 * ripple,
    }
    support = dict(baseline)
    support["plant_power"] = baseline["plant_power"] + np.interp(time, [20, 23, 26], [0.0, 6.0, 0.0])
    support["power_electric"] = baseline["power_electric"] + np.interp(
        time, [20, 20.5, 21, 22, 24, 30, 40], [0, -100, 0, 200, 0, -50, 0]
    )
    support["rotor_speed"] = baseline["rotor_speed"] + np.interp(time, [20, 30, 40], [0.0, -0.6, 0.0])
    return support, baseline


def test_the_compact_series_is_the_window_at_10_hz_in_float32():
    support, _ = runs()
    series = compact_series(support, (10.0, 50.0))
    assert (series["start"], series["step"], series["length"]) == (10.0, pytest.approx(0.1), 401)
    assert sorted(series["channels"]) == sorted(KPI_SERIES_CHANNELS)
    time, channels = decode_series(series)
    assert time[-1] == pytest.approx(50.0)
    expected = np.interp(time, support["time"], support["plant_power"])
    np.testing.assert_allclose(channels["plant_power"], expected, rtol=1e-7)  # float32: 6e-8 relative
    # 401 float32 samples = 1604 bytes per channel, base64: 4 characters per 3 bytes, rounded up
    assert [len(text) for text in series["channels"].values()] == [4 * -(-1604 // 3)] * 3


def test_paired_figures_cancel_the_turbulence():
    support, baseline = runs()
    window = (10.0, 50.0)
    figures = series_figures(
        decode_series(compact_series(support, window)), decode_series(compact_series(baseline, window)), EVENT, 3.0
    )
    # until the nadir 3 s after the event: the rising half of the triangle, 3 s × 6 MW / 2 = 9 MW s = 2.5 kWh
    assert figures["extra_energy"] == pytest.approx(9.0 / 3.6, rel=1e-6)
    assert figures["net_extra_energy"] == pytest.approx(18.0 / 3.6, rel=1e-6)  # the whole triangle
    assert figures["rotor_speed_dip"] == pytest.approx(-0.6, abs=1e-5)
    # the −100 kW dip at 20.5 s comes before the support's peak at 22 s; the recovery dip is −50 kW at 30 s
    assert figures["recovery_dip"] == pytest.approx(-50.0, abs=1e-3)
    assert figures["recovery_dip_time"] == pytest.approx(10.0, abs=1e-9)


def test_paired_kpi_table_pairs_each_support_job_with_its_seed():
    support, baseline = runs()
    window = (10.0, 50.0)
    jobs = pd.DataFrame(
        {
            "job_id": ["b1", "s1", "b2", "s2", "s3"],
            "name": ["b1", "s1", "b2", "s2", "s3"],
            "dlc": "E",
            "wind_speed": [7.5, 7.5, 15.0, 15.0, 15.0],
            "seed": [1, 1, 2, 2, 9],
            "controller": ["baseline", "inertial", "baseline", "inertial", "inertial"],
            "gearbox": "2dof",
            "event_size": 0.08,
            "event_time": EVENT,
            "status": "done",
        }
    )
    kpi = pd.DataFrame(
        {
            "job_id": ["b1", "s1", "b2", "s2", "s3"],
            "frequency_nadir": [49.70, 49.72, 49.60, 49.65, 49.0],
            "nadir_time": [3.0, 3.0, 2.0, 2.0, 2.0],
            "max_rocof": [-0.40, -0.40, -0.41, -0.41, -0.5],
            "rocof_500ms": [-0.30, -0.28, -0.33, -0.30, -0.4],
        }
    )
    series = {job: compact_series(run, window) for job, run in (("b1", baseline), ("s1", support))}
    series |= {"b2": series["b1"], "s2": series["s1"], "s3": series["s1"]}
    table = paired_kpi_table(jobs, kpi, series)
    assert list(table.columns) == ["job_id", "baseline_job_id", *PAIRED_KPI_UNITS]
    assert list(table["job_id"]) == ["s1", "s2"]  # s3 has no baseline of its seed
    assert list(table["baseline_job_id"]) == ["b1", "b2"]
    np.testing.assert_allclose(table["delta_nadir"], [0.02, 0.05], atol=1e-12)
    np.testing.assert_allclose(table["delta_rocof_500ms"], [0.02, 0.03], atol=1e-12)
    np.testing.assert_allclose(table["delta_max_rocof"], [0.0, 0.0], atol=1e-12)
    # the nadir time of each support job bounds its extra energy: 3 s (9 MW s) and 2 s (2 s × 4 MW / 2 = 4 MW s)
    assert table.loc[0, "extra_energy"] == pytest.approx(2.5, rel=1e-6)
    assert table.loc[1, "extra_energy"] == pytest.approx(0.5 * 2.0 * 4.0 / 3.6, rel=1e-6)
