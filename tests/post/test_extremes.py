"""Characteristic, design and governing extremes on hand-made frames whose answers are computed by hand."""

import numpy as np
import pytest
from post_test_data import make_jobs, make_stats, row

from dlcrunner.post.extremes import characteristic_extremes, design_extreme, governing_extremes


def test_characteristic_extremes_mean_of_seeds_for_normal_production_max_for_events():
    extremes = characteristic_extremes(make_jobs(), make_stats())
    assert len(extremes) == 6  # (1.2 × 2 wind speeds + E1) × 2 controllers
    normal = row(extremes, dlc="1.2", wind_speed=6.0, controller="baseline")
    # mean of the seed maxima (100 + 110)/2 = 105, × psf 1.25 = 131.25; driving job 2 (max 110)
    assert normal["rule"] == "mean_of_seed_extremes" and normal["n_seeds"] == 2
    assert normal["characteristic_max"] == 105.0 and normal["design_max"] == 131.25
    assert (normal["max_job_id"], normal["max_name"], normal["largest_max"]) == (2, "j2", 110.0)
    # minima: (10 + 20)/2 = 15 kNm, above zero: no load in the negative direction, so no PSF (not 18.75)
    assert normal["characteristic_min"] == 15.0 and normal["design_min"] == 15.0 and normal["min_job_id"] == 1
    event = row(extremes, dlc="E1", controller="baseline")
    # largest maximum over the seeds: 170 (job 10), × 1.35 = 229.5; smallest minimum −9 → −12.15
    assert event["rule"] == "max_over_seeds" and event["characteristic_max"] == 170.0
    assert event["design_max"] == pytest.approx(229.5) and event["max_job_id"] == 10
    assert event["characteristic_min"] == -9.0 and event["design_min"] == pytest.approx(-12.15)
    failed_excluded = row(extremes, dlc="E1", controller="inertial")
    assert failed_excluded["n_seeds"] == 1 and failed_excluded["characteristic_max"] == 180.0
    assert normal["unit"] == "kNm" and normal["analysis"] == "fatigue"


def test_governing_extremes_take_the_worst_wind_speed():
    governing = governing_extremes(characteristic_extremes(make_jobs(), make_stats()))
    baseline = row(governing, dlc="1.2", controller="baseline")
    # 10 m/s: (200 + 190)/2 · 1.25 = 243.75 > 131.25 at 6 m/s; minimum at 6 m/s: 15 < 35 (positive: no PSF)
    assert baseline["design_max"] == 243.75 and baseline["max_wind_speed"] == 10.0 and baseline["max_job_id"] == 3
    assert baseline["design_min"] == 15.0 and baseline["min_wind_speed"] == 6.0 and baseline["min_job_id"] == 1


def test_the_psf_factors_only_a_load_in_the_direction_of_its_extreme():
    psf = np.array([1.35, 1.35, 1.35, 1.35])
    # a maximum above zero and a minimum below zero are factored; a positive minimum or a negative maximum is not
    np.testing.assert_allclose(design_extreme([100.0, -20.0, 0.0, 5.0], psf, +1), [135.0, -20.0, 0.0, 6.75])
    np.testing.assert_allclose(design_extreme([300.0, -10.0, 0.0, -0.069], psf, -1), [300.0, -13.5, 0.0, -0.09315])
    # a factored minimum is never above its characteristic value, a factored maximum never below
    for characteristic in (-3.0, 0.5, 7.0):
        assert design_extreme([characteristic], [1.5], -1)[0] <= characteristic
        assert design_extreme([characteristic], [1.5], +1)[0] >= characteristic


def test_seeds_of_one_variant_must_share_their_safety_factor():
    jobs = make_jobs()
    jobs.loc[jobs["job_id"] == 2, "psf"] = 1.35
    with pytest.raises(ValueError, match="psf differs"):
        characteristic_extremes(jobs, make_stats())
