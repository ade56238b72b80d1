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
    assert list(table.columns[:12]) == [
        "channel", "dlc", "wind_speed", "gearbox", "event_size", "controller", "window", "metric", "m", "baseline",
        "value", "relative_change",
    ]  # fmt: skip
    assert set(table["metric"]) == {"largest_max", "smallest_min", "extreme_max", "extreme_min", "del"}
    is_del = table["metric"] == "del"
    assert set(table.loc[is_del, "m"]) == {4.0} and table.loc[~is_del, "m"].isna().all()
    assert set(table["window"]) == {"run"}

    def figure(dlc, metric, wind_speed):
        if metric == "del_m4":
            return row(table, dlc=dlc, metric="del", m=4.0, wind_speed=wind_speed)
        return row(table, dlc=dlc, metric=metric, wind_speed=wind_speed)

    # one row per wind speed: 6 m/s pairs jobs 5, 6 with 1, 2; 10 m/s pairs 7, 8 with 3, 4
    assert set(table.loc[table["dlc"] == "1.2", "wind_speed"]) == {6.0, 10.0}
    largest = figure("1.2", "largest_max", 10.0)  # 210 (job 7) against 200 (job 3)
    assert (largest["baseline"], largest["value"], largest["n_pairs"]) == (200.0, 210.0, 2)
    assert largest["relative_change"] == pytest.approx(0.05)
    low = figure("1.2", "largest_max", 6.0)  # 116 (job 6) against 110 (job 2)
    assert (low["baseline"], low["value"], low["n_pairs"]) == (110.0, 116.0, 2)
    # design maximum at 10 m/s: baseline (200 + 190)/2 · 1.25 = 243.75, inertial (210 + 198)/2 · 1.25 = 255
    extreme = figure("1.2", "extreme_max", 10.0)
    assert (extreme["baseline"], extreme["value"]) == (243.75, 255.0)
    # at 6 m/s: (100 + 110)/2 · 1.25 = 131.25 against (104 + 116)/2 · 1.25 = 137.5
    at_6 = figure("1.2", "extreme_max", 6.0)
    assert (at_6["baseline"], at_6["value"]) == (131.25, 137.5)
    # pooled DEL of each wind speed, equal n_eq: (mean DEL^4)^(1/4)
    fatigue = figure("1.2", "del_m4", 10.0)
    assert fatigue["baseline"] == pytest.approx(pooled([20, 22]))
    assert fatigue["value"] == pytest.approx(pooled([21, 24]))
    assert figure("1.2", "del_m4", 6.0)["relative_change"] == pytest.approx(pooled([11, 13]) / pooled([10, 12]) - 1)
    # event: job 12 failed, so only seed 201 is paired (job 11 with job 9)
    event_max = figure("E1", "largest_max", 6.0)
    assert (event_max["baseline"], event_max["value"], event_max["n_pairs"]) == (150.0, 180.0, 1)
    event_extreme = figure("E1", "extreme_max", 6.0)
    assert event_extreme["baseline"] == pytest.approx(150.0 * 1.35) and event_extreme["value"] == pytest.approx(243.0)
    event_min = figure("E1", "extreme_min", 6.0)
    assert event_min["baseline"] == pytest.approx(-5.0 * 1.35)
    # −6.75 kNm is below 5 % of the channel's largest extreme (243 kNm): no +300 %, the change in kNm instead
    assert np.isnan(event_min["relative_change"]) and event_min["absolute_change"] == pytest.approx(-27.0 + 6.75)
    assert figure("E1", "del_m4", 6.0)["baseline"] == pytest.approx(30.0)


def opposite_sign_campaign():
    """Baseline and inertial at 7.5 and 15 m/s, one seed: inertial raises the LSS-torque maximum and DEL by 10 %
    at 7.5 m/s and lowers them by 5 % at 15 m/s, where the baseline's figures are the larger."""
    jobs = make_jobs()
    jobs = jobs[jobs["dlc"] == "E1"].iloc[[0, 0, 2, 2]].reset_index(drop=True)
    jobs["job_id"] = [1, 2, 3, 4]
    jobs["name"] = ["b7", "b15", "i7", "i15"]
    jobs["wind_speed"] = [7.5, 15.0, 7.5, 15.0]
    jobs["seed"] = [7, 15, 7, 15]
    jobs["status"] = "done"
    maxima = {1: 100.0, 2: 200.0, 3: 110.0, 4: 190.0}
    stats = pd.DataFrame(
        [(job, "lss_torque", "kNm", 0.5 * high, high, 0.7 * high, 1.0) for job, high in maxima.items()],
        columns=["job_id", "channel", "unit", "min", "max", "mean", "std"],
    )
    dels = pd.DataFrame(
        [(job, "lss_torque", 4.0, 100.0, 0.2 * high) for job, high in maxima.items()],
        columns=["job_id", "channel", "m", "n_eq", "del"],
    )
    return jobs, stats, dels


def test_wind_speeds_with_opposite_changes_are_never_pooled():
    # pooled over wind speeds, the maximum would be the 15 m/s value (200 → 190, −5 %) and hide the +10 % below rated
    jobs, stats, dels = opposite_sign_campaign()
    table = comparison_table(jobs, stats, dels)
    for metric in ("largest_max", "extreme_max", "smallest_min", "del"):
        rows = table[table["metric"] == metric].set_index("wind_speed")
        assert sorted(rows.index) == [7.5, 15.0], metric
        assert (rows["n_pairs"] == 1).all()
        assert rows.loc[7.5, "relative_change"] == pytest.approx(0.10), metric
        assert rows.loc[15.0, "relative_change"] == pytest.approx(-0.05), metric
    assert row(table, metric="largest_max", wind_speed=7.5)["baseline"] == 100.0
    assert row(table, metric="extreme_max", wind_speed=15.0)["value"] == pytest.approx(190.0 * 1.35)


def test_comparison_with_given_extremes_pools_all_done_seeds():
    jobs, stats = make_jobs(), make_stats()
    table = comparison_table(jobs, stats, make_dels(), extremes=characteristic_extremes(jobs, stats))
    event_extreme = row(table, dlc="E1", metric="extreme_max", wind_speed=6.0)
    # the baseline's characteristic is over both its seeds: 170 · 1.35
    assert event_extreme["baseline"] == pytest.approx(170.0 * 1.35) and event_extreme["value"] == pytest.approx(243.0)
    normal = row(table, dlc="1.2", metric="extreme_max", wind_speed=10.0)
    assert (normal["baseline"], normal["value"]) == (243.75, 255.0)


def test_a_duplicated_baseline_job_is_rejected():
    jobs = make_jobs()
    duplicate = jobs[jobs["job_id"] == 1].assign(job_id=99, name="j99")
    with pytest.raises(ValueError, match="several baseline jobs"):
        comparison_table(pd.concat([jobs, duplicate]), make_stats(), make_dels())
