"""Paired statistics of a support setting against its baseline, against hand computations."""

import numpy as np
import pytest
from post_test_data import make_dels, make_jobs, make_stats, row

from dlcrunner.post.comparison import comparison_table
from dlcrunner.post.paired_stats import near_zero_floor, paired_changes, t_interval

T_95_1 = 6.313752  # Student t, 95th percentile, 1 degree of freedom (two-sided 90 %), from the printed tables
T_95_5 = 2.015048  # … 5 degrees of freedom


def test_t_interval_of_six_seeds_is_the_textbook_one():
    # the six paired LSS changes of issue 20 [%]
    changes = np.array([0.06, 6.8, 2.7, 2.8, 6.5, 0.3])
    mean, low, high = t_interval(changes)
    half = T_95_5 * np.std(changes, ddof=1) / np.sqrt(6)
    assert mean == pytest.approx(3.193333, rel=1e-6)
    assert (low, high) == (pytest.approx(mean - half, rel=1e-6), pytest.approx(mean + half, rel=1e-6))


def test_one_pair_has_a_mean_but_no_interval():
    mean, low, high = t_interval([0.4])
    assert mean == 0.4 and np.isnan(low) and np.isnan(high)


def test_paired_changes_relative_absolute_and_share():
    figures = paired_changes([100.0, 200.0, 50.0], [103.0, 220.0, 50.0], floor=1.0, threshold=0.05)
    relative = np.array([0.03, 0.10, 0.0])
    half = 2.919986 * np.std(relative, ddof=1) / np.sqrt(3)  # t(0.95, 2)
    assert figures["paired_mean_change"] == pytest.approx(relative.mean())
    assert figures["paired_ci_high"] - figures["paired_mean_change"] == pytest.approx(half, rel=1e-6)
    assert figures["paired_mean_increment"] == pytest.approx(23.0 / 3)
    assert figures["share_above_threshold"] == pytest.approx(1 / 3)  # only the +10 % seed


def test_a_near_zero_baseline_gives_no_percentage():
    # a rigid drivetrain's DEL of 1e-9 kNm beside DELs of 40 kNm: its change is 2 kNm, not +2e11 %
    floor = near_zero_floor([1e-9, 40.0, 41.0, 2.0])
    assert floor == pytest.approx(0.05 * 41.0)
    figures = paired_changes([1e-9, 1e-9], [2.0, 2.0], floor=floor)
    assert np.isnan(figures["paired_mean_change"]) and figures["paired_mean_increment"] == pytest.approx(2.0)
    # measured against the floor (2.05 kNm), an increment of 2 kNm exceeds 5 % of it
    assert figures["share_above_threshold"] == 1.0


def test_comparison_paired_columns_equal_the_hand_computation():
    table = comparison_table(make_jobs(), make_stats(), make_dels())
    # 1.2 at 10 m/s: seed 101 max 200 → 210 (+5 %), seed 102 max 190 → 198 (+4.21 %)
    largest = row(table, dlc="1.2", metric="largest_max", wind_speed=10.0)
    relative = np.array([210.0 / 200.0 - 1.0, 198.0 / 190.0 - 1.0])
    half = T_95_1 * np.std(relative, ddof=1) / np.sqrt(2)
    assert largest["paired_mean_change"] == pytest.approx(relative.mean())
    assert largest["paired_ci_low"] == pytest.approx(relative.mean() - half, rel=1e-6)
    assert largest["paired_ci_high"] == pytest.approx(relative.mean() + half, rel=1e-6)
    assert largest["paired_mean_increment"] == pytest.approx(9.0)
    assert largest["share_above_threshold"] == 0.0  # neither seed exceeds 5 %
    assert largest["relative_change"] == pytest.approx(0.05)  # the largest maxima, 210 against 200
    # DELs at m = 4, per seed: 20 → 21, 22 → 24
    fatigue = row(table, dlc="1.2", metric="del", m=4.0, wind_speed=10.0)
    assert fatigue["paired_mean_change"] == pytest.approx(np.mean([21 / 20 - 1, 24 / 22 - 1]))
    assert fatigue["share_above_threshold"] == 0.5
    # a design extreme is one figure of all seeds together: no paired columns
    assert np.isnan(row(table, dlc="1.2", metric="extreme_max", wind_speed=10.0)["paired_mean_change"])


def test_t_interval_is_scipy_stats_student_t_bit_for_bit():
    """The quantile from scipy.special (no scipy.stats import in the dlc process) is scipy.stats.t's."""
    from scipy import stats

    rng = np.random.default_rng(7)
    for n in (2, 3, 6, 12, 40, 250):
        values = rng.normal(1e6, 3e4, n)
        for confidence in (0.9, 0.95, 0.99):
            mean, low, high = t_interval(values, confidence)
            half = stats.t.ppf(0.5 + 0.5 * confidence, n - 1) * np.std(values, ddof=1) / np.sqrt(n)
            assert (low, high) == (mean - half, mean + half)
