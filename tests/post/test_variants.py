"""What a variant is, the same in every campaign table: template keys, ti variants, missing baselines."""

import numpy as np
import pandas as pd
import pytest
from post_test_data import make_dels, make_jobs, make_stats, row

from dlcrunner.post.comparison import comparison_table
from dlcrunner.post.extremes import characteristic_extremes
from dlcrunner.post.lifetime_table import lifetime_table


def with_template_key_variant():
    """Jobs 5-8 again as jobs 13-16 with the template key control.inertial.H_wt = 6 (NaN elsewhere),
    same seeds, 10 % higher maxima and DELs."""
    jobs, stats, dels = make_jobs(), make_stats(), make_dels()
    jobs["control.inertial.H_wt"] = np.nan
    extra = jobs[jobs["job_id"].between(5, 8)].assign(**{"control.inertial.H_wt": 6.0})
    extra["job_id"] += 8
    extra["name"] = [f"j{job}" for job in extra["job_id"]]
    extra_stats = stats[stats["job_id"].between(5, 8)].assign(job_id=lambda frame: frame["job_id"] + 8)
    extra_stats["max"] *= 1.1
    extra_dels = dels[dels["job_id"].between(5, 8)].assign(job_id=lambda frame: frame["job_id"] + 8)
    extra_dels["del"] *= 1.1
    return pd.concat([jobs, extra]), pd.concat([stats, extra_stats]), pd.concat([dels, extra_dels])


def test_a_template_key_makes_its_own_variant_everywhere():
    jobs, stats, dels = with_template_key_variant()
    extremes = characteristic_extremes(jobs, stats)
    key = "control.inertial.H_wt"
    larger_inertia = extremes[(extremes["controller"] == "inertial") & (extremes[key] == 6.0)]
    assert len(larger_inertia) == 2 and set(larger_inertia["n_seeds"]) == {2}  # not pooled with jobs 5-8
    at_10 = row(larger_inertia, wind_speed=10.0)
    assert at_10["characteristic_max"] == pytest.approx(1.1 * (210.0 + 198.0) / 2.0)

    table = comparison_table(jobs, stats, dels)
    # the baseline does not set H_wt, so both inertial variants pair with jobs 1-4
    for h_wt, factor in ((np.nan, 1.0), (6.0, 1.1)):
        selected = table[(table["dlc"] == "1.2") & (table["metric"] == "largest_max") & (table["wind_speed"] == 10.0)]
        selected = selected[selected[key].isna()] if np.isnan(h_wt) else selected[selected[key] == h_wt]
        assert len(selected) == 1
        assert selected.iloc[0]["baseline"] == 200.0 and selected.iloc[0]["value"] == pytest.approx(210.0 * factor)

    lifetime = lifetime_table(jobs, dels, "II")
    inertial = lifetime[(lifetime["controller"] == "inertial") & (lifetime["event_size"] == 0.0)]
    assert len(inertial) == 2
    ratio = (
        inertial[inertial[key] == 6.0]["lifetime_del"].iloc[0] / inertial[inertial[key].isna()]["lifetime_del"].iloc[0]
    )
    assert ratio == pytest.approx(1.1, rel=1e-12)  # DEL scales with the common factor


def test_ti_variants_are_separate_extremes_but_share_the_lifetime_time():
    jobs, stats, dels = make_jobs(), make_stats(), make_dels()
    twin = jobs[jobs["job_id"] <= 4].assign(ti=0.15)
    twin["job_id"] += 20
    twin["name"] = [f"j{job}" for job in twin["job_id"]]
    jobs = pd.concat([jobs, twin])
    stats = pd.concat([stats, stats[stats["job_id"] <= 4].assign(job_id=lambda frame: frame["job_id"] + 20)])
    dels = pd.concat([dels, dels[dels["job_id"] <= 4].assign(job_id=lambda frame: frame["job_id"] + 20)])
    extremes = characteristic_extremes(jobs, stats)
    assert len(extremes[(extremes["dlc"] == "1.2") & (extremes["controller"] == "baseline")]) == 4
    # identical DELs for both ti, each case's time shared by 4 jobs instead of 2: the same lifetime DEL
    reference = row(lifetime_table(make_jobs(), make_dels(), "II"), controller="baseline", event_size=0.0)
    combined = row(lifetime_table(jobs, dels, "II"), controller="baseline", event_size=0.0)
    assert combined["lifetime_del"] == pytest.approx(reference["lifetime_del"], rel=1e-12) and combined["n_jobs"] == 8


def test_only_ultimate_jobs_give_an_empty_lifetime_and_no_baseline_an_empty_comparison():
    jobs = make_jobs().assign(analysis="ultimate")
    assert lifetime_table(jobs, make_dels(), "II").empty
    only_variants = make_jobs().query("controller != 'baseline'")
    table = comparison_table(only_variants, make_stats(), make_dels())
    assert table.empty and "relative_change" in table.columns
