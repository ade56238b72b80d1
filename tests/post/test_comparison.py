"""Comparisons with the baseline on hand-made frames whose answers are computed by hand."""

import numpy as np
import pandas as pd
import pytest
from post_test_data import make_dels, make_jobs, make_stats, row

from dlcrunner.post.comparison import comparison_table
from dlcrunner.post.extremes import characteristic_extremes


def pooled(values, m=4.0):
    return float(np.mean(np.asarray(values) ** m) ** (1.0 / m))


def test_comparison_table_pairs_identical_wind():
    table = comparison_table(make_jobs(), make_stats(), make_dels())
    assert set(table["controller"]) == {"inertial"}
    assert list(table.columns[:9]) == [
        "channel", "dlc", "gearbox", "event_size", "controller", "metric", "baseline", "value", "relative_change",
    ]  # fmt: skip

    def figure(dlc, metric):
        return row(table, dlc=dlc, metric=metric)

    largest = figure("1.2", "max")  # 210 (job 7) against 200 (job 3)
    assert (largest["baseline"], largest["value"], largest["n_pairs"]) == (200.0, 210.0, 4)
    assert largest["relative_change"] == pytest.approx(0.05)
    # governing design maximum at 10 m/s: baseline (200 + 190)/2 · 1.25 = 243.75, inertial (210 + 198)/2 · 1.25 = 255
    extreme = figure("1.2", "extreme")
    assert (extreme["baseline"], extreme["value"]) == (243.75, 255.0)
    # pooled DEL, equal n_eq: (mean DEL^4)^(1/4)
    fatigue = figure("1.2", "del_m4")
    assert fatigue["baseline"] == pytest.approx(pooled([10, 12, 20, 22]))
    assert fatigue["value"] == pytest.approx(pooled([11, 13, 21, 24]))
    assert fatigue["relative_change"] == pytest.approx(pooled([11, 13, 21, 24]) / pooled([10, 12, 20, 22]) - 1.0)
    # event: job 12 failed, so only seed 201 is paired (job 11 with job 9)
    event_max = figure("E1", "max")
    assert (event_max["baseline"], event_max["value"], event_max["n_pairs"]) == (150.0, 180.0, 1)
    event_extreme = figure("E1", "extreme")
    assert event_extreme["baseline"] == pytest.approx(150.0 * 1.35) and event_extreme["value"] == pytest.approx(243.0)
    event_min = figure("E1", "extreme_min")
    assert event_min["baseline"] == pytest.approx(-5.0 * 1.35) and event_min["relative_change"] == pytest.approx(3.0)
    assert figure("E1", "del_m4")["baseline"] == pytest.approx(30.0)


def test_comparison_with_given_extremes_pools_all_done_seeds():
    jobs, stats = make_jobs(), make_stats()
    table = comparison_table(jobs, stats, make_dels(), extremes=characteristic_extremes(jobs, stats))
    event_extreme = row(table, dlc="E1", metric="extreme")
    # the baseline's characteristic is over both its seeds: 170 · 1.35
    assert event_extreme["baseline"] == pytest.approx(170.0 * 1.35) and event_extreme["value"] == pytest.approx(243.0)
    normal = row(table, dlc="1.2", metric="extreme")
    assert (normal["baseline"], normal["value"]) == (243.75, 255.0)


def test_a_duplicated_baseline_job_is_rejected():
    jobs = make_jobs()
    duplicate = jobs[jobs["job_id"] == 1].assign(job_id=99, name="j99")
    with pytest.raises(ValueError, match="several baseline jobs"):
        comparison_table(pd.concat([jobs, duplicate]), make_stats(), make_dels())
