"""The support's load pulse from two series of the same seed, against analytic pulses."""

import numpy as np
import pandas as pd
import pytest

from dlcrunner.post.paired_kpi import compact_series
from dlcrunner.post.paired_loads import load_pulse, paired_load_table


def gusty(time):
    return 300.0 + 40.0 * np.sin(0.9 * time) + 15.0 * np.sin(3.1 * time + 0.4)


def test_the_pulse_is_found_under_the_gusts():
    time = np.arange(10.0, 60.0 + 1e-9, 0.05)
    baseline = gusty(time)
    pulse = 34.5 * np.exp(-(((time - 20.8) / 0.6) ** 2))  # the support's pulse 0.8 s after the event at 20 s
    figures = load_pulse((time, {"lss_torque": baseline + pulse}), (time, {"lss_torque": baseline}), 20.0)
    found = figures["lss_torque"]
    assert found["peak_increment"] == pytest.approx(34.5, rel=1e-12)
    assert found["time_of_peak_increment"] == pytest.approx(0.8)
    assert found["baseline_window_mean"] == pytest.approx(np.mean(baseline))
    assert found["relative_peak_increment"] == pytest.approx(34.5 / np.mean(baseline))


def test_a_mean_near_zero_gives_no_relative_increment():
    time = np.arange(0.0, 40.0, 0.05)
    baseline = 100.0 * np.sin(time)  # swings about zero
    figures = load_pulse((time, {"m": baseline + 5.0}), (time, {"m": baseline}), 10.0)
    assert figures["m"]["peak_increment"] == pytest.approx(5.0)
    assert np.isnan(figures["m"]["relative_peak_increment"])


def test_the_table_pairs_each_support_job_with_its_seed():
    time = np.arange(0.0, 60.0 + 1e-9, 0.05)
    jobs = pd.DataFrame(
        {
            "job_id": ["b1", "b2", "s1", "s2"],
            "name": ["b1", "b2", "s1", "s2"],
            "dlc": "E",
            "wind_speed": 7.5,
            "seed": [1, 2, 1, 2],
            "controller": ["baseline", "baseline", "inertial", "inertial"],
            "gearbox": "rigid",
            "event_size": 0.08,
            "event_time": 20.0,
            "status": "done",
        }
    )
    bumps = {"b1": 0.0, "b2": 0.0, "s1": 10.0, "s2": 20.0}
    shift = {"b1": 0.0, "b2": 1.0, "s1": 0.0, "s2": 1.0}  # each seed its own gusts
    series = {
        job: compact_series(
            {"time": time, "lss_torque": gusty(time + shift[job]) + bump * (np.abs(time - 21.0) < 0.01)},
            (10.0, 60.0),
            step=0.0,
            names=("lss_torque",),
        )
        for job, bump in bumps.items()
    }
    table = paired_load_table(jobs, series)
    assert list(table["job_id"]) == ["s1", "s2"] and list(table["baseline_job_id"]) == ["b1", "b2"]
    assert table["peak_increment"].to_numpy() == pytest.approx([10.0, 20.0], rel=1e-5)  # float32 series
    assert table["time_of_peak_increment"].to_numpy() == pytest.approx([1.0, 1.0])


def test_rows_follow_the_glossary_not_the_records_key_order():
    # a record read back from its JSON file has its keys sorted: the table must not change with it
    time = np.arange(0.0, 20.0, 0.05)
    channels = {"thrust": gusty(time), "lss_torque": gusty(time + 1.0)}
    reverse = dict(sorted(channels.items(), reverse=True))
    first = load_pulse((time, channels), (time, channels), 5.0)
    second = load_pulse((time, reverse), (time, reverse), 5.0)
    assert list(first) == list(second) == ["lss_torque", "thrust"]
