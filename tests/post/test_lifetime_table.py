"""Lifetime DELs of hand-made frames whose answers are computed by hand."""

import math

import numpy as np
import pandas as pd
import pytest
from post_test_data import make_dels, make_jobs, row

from dlcrunner.post.lifetime import SECONDS_PER_YEAR
from dlcrunner.post.lifetime_table import lifetime_table


def rayleigh(speed, mean_speed=8.5):
    return 1.0 - math.exp(-math.pi * (speed / (2.0 * mean_speed)) ** 2)


def test_lifetime_table_by_hand():
    table = lifetime_table(make_jobs(), make_dels(), "II", lifetime_years=20.0)
    assert len(table) == 4
    lifetime = 20.0 * SECONDS_PER_YEAR
    # normal production: bins 6 and 10 m/s, edges 4, 8, 12 m/s; share = P_bin · 0.9; 2 seeds;
    # occurrences · n_eq = share · T_life / 2, so Σ = T_life · 0.9 / 2 · (P1 (10^4 + 12^4) + P2 (20^4 + 22^4))
    p1, p2 = rayleigh(8.0) - rayleigh(4.0), rayleigh(12.0) - rayleigh(8.0)
    damage = lifetime * 0.9 / 2.0 * (p1 * (10.0**4 + 12.0**4) + p2 * (20.0**4 + 22.0**4))
    normal = row(table, controller="baseline", event_size=0.0)
    assert normal["lifetime_del"] == pytest.approx((damage / 1e7) ** 0.25, rel=1e-12)
    assert normal["binned_wind_probability"] == pytest.approx(rayleigh(12.0) - rayleigh(4.0), rel=1e-12)
    assert (normal["n_jobs"], normal["n_failed_jobs"], normal["unit"], normal["mean_speed"]) == (4, 0, "kNm", 8.5)
    # events: 2/year · 20 years / 2 seeds = 20 occurrences each; Σ = 20 · 100 · (30^4 + 40^4) = 6.74e9
    event = row(table, controller="baseline", event_size=0.08)
    assert event["lifetime_del"] == pytest.approx((6.74e9 / 1e7) ** 0.25, rel=1e-12)
    # inertial events: job 12 failed, job 11 alone: 2 · 20 / 1 = 40 occurrences; Σ = 40 · 100 · 45^4
    failed = row(table, controller="inertial", event_size=0.08)
    assert failed["lifetime_del"] == pytest.approx((40.0 * 100.0 * 45.0**4 / 1e7) ** 0.25, rel=1e-12)
    assert (failed["n_jobs"], failed["n_failed_jobs"]) == (1, 1)


def test_lifetime_table_combined_with_normal_production():
    table = lifetime_table(make_jobs(), make_dels(), 8.5, combine_with_normal_production=True)
    lifetime = 20.0 * SECONDS_PER_YEAR
    p1, p2 = rayleigh(8.0) - rayleigh(4.0), rayleigh(12.0) - rayleigh(8.0)
    damage = lifetime * 0.9 / 2.0 * (p1 * (10.0**4 + 12.0**4) + p2 * (20.0**4 + 22.0**4)) + 6.74e9
    combined = row(table, controller="baseline", event_size=0.08)
    assert combined["lifetime_del"] == pytest.approx((damage / 1e7) ** 0.25, rel=1e-12) and combined["n_jobs"] == 6


def test_a_single_wind_speed_has_no_bins_and_gives_nan_but_events_still_count():
    jobs = make_jobs()
    jobs = jobs[jobs["wind_speed"] == 6.0]
    table = lifetime_table(jobs, make_dels(), "II")
    assert np.isnan(row(table, controller="baseline", event_size=0.0)["lifetime_del"])
    assert row(table, controller="baseline", event_size=0.08)["lifetime_del"] == pytest.approx(674.0**0.25)


def test_campaign_schema_flags_events_per_year_in_the_probability_column():
    # dlcrunner.campaign.tables.jobs_frame: events_per_year is a bool, probability holds the events per year
    jobs = make_jobs()
    is_event = jobs["event_size"] != 0.0
    jobs["probability"] = np.where(is_event, jobs["events_per_year"], jobs["probability"])
    jobs["events_per_year"] = is_event
    expected = lifetime_table(make_jobs(), make_dels(), "II")
    pd.testing.assert_frame_equal(lifetime_table(jobs, make_dels(), "II"), expected)


def test_events_classed_ultimate_enter_the_lifetime_when_asked():
    jobs, dels = make_jobs(), make_dels()
    as_fatigue = lifetime_table(jobs, dels, "II", combine_with_normal_production=True)
    ultimate = jobs.assign(analysis=np.where(jobs["dlc"] == "E1", "ultimate", jobs["analysis"]))
    default = lifetime_table(ultimate, dels, "II", combine_with_normal_production=True)
    assert set(default["event_size"]) == {0.0}  # an ultimate event is left out by default
    counted = lifetime_table(
        ultimate, dels, "II", combine_with_normal_production=True, event_analyses=("fatigue", "ultimate")
    )
    # the same damage as the events classed fatigue: N events a year damage the shaft whatever their analysis
    pd.testing.assert_frame_equal(counted, as_fatigue)


def test_weighted_jobs_made_once_give_the_same_lifetimes_and_refuse_other_assumptions():
    from dlcrunner.post.lifetime_table import weighted_jobs

    jobs, dels = make_jobs(), make_dels()
    options = {"combine_with_normal_production": True, "event_analyses": ("fatigue", "ultimate")}
    weighted = weighted_jobs(jobs, 8.5, 2.0, ("fatigue", "ultimate"))
    expected = lifetime_table(jobs, dels, 8.5, **options)
    got = lifetime_table(jobs, dels, 8.5, weighted=weighted, **options)
    pd.testing.assert_frame_equal(got, expected, check_exact=True)
    assert np.isfinite(got["lifetime_del"]).any()
    with pytest.raises(ValueError, match="another mean wind speed"):
        lifetime_table(jobs, dels, 8.5, shape=3.0, weighted=weighted, **options)
