"""Wind classes, Weibull bins, occurrences and lifetime DELs against hand computations."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import trapezoid

from dlcrunner.post.fatigue import damage_equivalent_load
from dlcrunner.post.lifetime import (
    SECONDS_PER_YEAR,
    lifetime_damage_equivalent_load,
    occurrences,
    pooled_damage_equivalent_load,
    weibull_bin_probabilities,
    weibull_cumulative_probability,
    wind_bin_edges,
    wind_class_mean_speed,
)


@pytest.mark.parametrize(
    ("turbine_class", "mean_speed"),
    [("I", 10.0), ("II", 8.5), ("III", 7.5), ("iiia", 7.5), ("IA+", 10.0), ("IIB", 8.5), (9.2, 9.2), ("7", None)],
)
def test_wind_class_mean_speed_is_a_fifth_of_v_ref(turbine_class, mean_speed):
    if mean_speed is None:
        with pytest.raises(ValueError, match="unknown wind turbine class"):
            wind_class_mean_speed(turbine_class)
    else:
        assert wind_class_mean_speed(turbine_class) == pytest.approx(mean_speed, rel=1e-15)


def rayleigh(speed, mean_speed):
    """IEC 61400-1 Eq. (3)."""
    return 1.0 - math.exp(-math.pi * (speed / (2.0 * mean_speed)) ** 2)


def test_three_rayleigh_bins_by_hand():
    # centres 4, 6, 8 m/s: edges 3, 5, 7, 9 m/s; class II, V_ave = 8.5 m/s
    probabilities = weibull_bin_probabilities([4.0, 6.0, 8.0], 8.5)
    by_hand = [
        rayleigh(5, 8.5) - rayleigh(3, 8.5),
        rayleigh(7, 8.5) - rayleigh(5, 8.5),
        rayleigh(9, 8.5) - rayleigh(7, 8.5),
    ]
    # P(3, 5, 7, 9) = 0.0932015, 0.2379660, 0.4129572, 0.5854309: bins 0.1447644, 0.1749912, 0.1724737
    np.testing.assert_allclose(probabilities, by_hand, rtol=1e-13)
    np.testing.assert_allclose(probabilities, [0.1447644, 0.1749912, 0.1724737], atol=1e-7)
    assert probabilities.sum() == pytest.approx(rayleigh(9, 8.5) - rayleigh(3, 8.5), rel=1e-13)


def test_bin_probabilities_are_not_pdf_times_width():
    centres, mean_speed = np.arange(3.0, 26.0, 2.0), 10.0
    probabilities = weibull_bin_probabilities(centres, mean_speed)
    pdf = math.pi * centres / (2.0 * mean_speed**2) * np.exp(-math.pi * (centres / (2.0 * mean_speed)) ** 2)
    assert np.max(np.abs(probabilities / (pdf * 2.0) - 1.0)) > 1e-2  # curvature of the PDF over a 2 m/s bin
    edges = wind_bin_edges(centres)
    assert edges[0] == 2.0 and edges[-1] == 26.0
    assert probabilities.sum() == pytest.approx(rayleigh(26.0, mean_speed) - rayleigh(2.0, mean_speed), rel=1e-13)


def test_general_weibull_takes_its_scale_from_the_mean():
    # k = 1: c = V_ave / Γ(2) = V_ave, P = 1 − exp(−V/V_ave); k = 2 is the Rayleigh distribution
    centres = [5.0, 10.0, 15.0]  # edges 2.5, 7.5, 12.5, 17.5
    expected = [math.exp(-a / 8.0) - math.exp(-b / 8.0) for a, b in [(2.5, 7.5), (7.5, 12.5), (12.5, 17.5)]]
    np.testing.assert_allclose(weibull_bin_probabilities(centres, 8.0, shape=1.0), expected, rtol=1e-13)
    np.testing.assert_allclose(
        weibull_bin_probabilities(centres, 8.0, shape=2.0), weibull_bin_probabilities(centres, 8.0), rtol=0
    )
    # mean of the distribution is V_ave for any shape: ∫ (1 − P) dV
    speed = np.linspace(0.0, 200.0, 400001)
    for shape in (1.5, 2.0, 3.0):
        survival = 1.0 - weibull_cumulative_probability(speed, 8.0, shape)
        assert trapezoid(survival, speed) == pytest.approx(8.0, rel=1e-6)


def test_bins_in_any_order_and_a_first_edge_below_zero():
    np.testing.assert_allclose(
        weibull_bin_probabilities([8.0, 4.0, 6.0], 8.5), weibull_bin_probabilities([4.0, 6.0, 8.0], 8.5)[[2, 0, 1]]
    )
    # centres 0, 2: edges −1, 1, 3; the CDF is 0 below 0 m/s
    np.testing.assert_allclose(
        weibull_bin_probabilities([0.0, 2.0], 8.5), [rayleigh(1, 8.5), rayleigh(3, 8.5) - rayleigh(1, 8.5)]
    )
    with pytest.raises(ValueError, match="at least two"):
        weibull_bin_probabilities([8.0], 8.5)
    with pytest.raises(ValueError, match="strictly increasing"):
        weibull_bin_probabilities([8.0, 8.0, 9.0], 8.5)


def test_occurrences_of_normal_production_and_of_events():
    # normal: 0.1 · 20 · 31 536 000 s / (600 s · 6 seeds) = 17 520; event: 2/year · 20 years / 3 seeds
    result = occurrences([0.1, 2.0], [600.0, 50.0], [6, 3], [False, True], lifetime_years=20.0)
    np.testing.assert_allclose(result, [17520.0, 40.0 / 3.0], rtol=1e-14)
    assert 20.0 * SECONDS_PER_YEAR == 6.3072e8


def test_lifetime_del_of_three_jobs_by_hand():
    dels, n_eq, counts, m = [10.0, 20.0, 5.0], [600.0, 600.0, 100.0], [1000.0, 10.0, 50000.0], 4.0
    # Σ occ · n_eq · DEL^4 = 1000·600·10^4 + 10·600·20^4 + 50000·100·5^4
    #                      = 6.0e9 + 9.6e8 + 3.125e9 = 1.0085e10;  / N_eq = 1e7 → 1008.5;  ^(1/4)
    expected = 1008.5**0.25  # 5.635...
    assert lifetime_damage_equivalent_load(dels, n_eq, counts, m, 1e7) == pytest.approx(expected, rel=1e-14)
    assert expected == pytest.approx(5.63537, rel=1e-5)


def test_a_job_occurring_n_eq_over_its_cycles_times_returns_its_own_del():
    assert lifetime_damage_equivalent_load([7.3], [600.0], [1e7 / 600.0], 4.0, 1e7) == pytest.approx(7.3, rel=1e-14)


@settings(max_examples=50, deadline=None)
@given(
    dels=st.lists(st.floats(0.1, 1e4), min_size=1, max_size=5),
    m=st.floats(1.0, 12.0),
    n_eq=st.floats(10.0, 1e4),
    count=st.floats(1.0, 1e6),
)
def test_miner_splitting_a_job_into_two_identical_halves_keeps_the_lifetime_del(dels, m, n_eq, count):
    whole = lifetime_damage_equivalent_load(dels, n_eq, count, m)
    halves = lifetime_damage_equivalent_load(dels + dels, n_eq / 2.0, count, m)
    same_record_twice_as_often = lifetime_damage_equivalent_load(dels + dels, n_eq, count / 2.0, m)
    assert halves == pytest.approx(whole, rel=1e-12) and same_record_twice_as_often == pytest.approx(whole, rel=1e-12)


def test_miner_consistency_with_rainflow_counted_halves():
    # 20 periods of a cosine from a peak, or its two 10-period halves: the same damage
    samples = 2.5 * np.cos(2.0 * np.pi * np.arange(20 * 32 + 1) / 32)
    first, second = samples[: 10 * 32 + 1], samples[10 * 32 :]
    whole = lifetime_damage_equivalent_load([damage_equivalent_load(samples, 4.0, 20.0)], 20.0, 1000.0, 4.0)
    halves = lifetime_damage_equivalent_load(
        [damage_equivalent_load(first, 4.0, 10.0), damage_equivalent_load(second, 4.0, 10.0)], 10.0, 1000.0, 4.0
    )
    assert halves == pytest.approx(whole, rel=1e-12)
    assert whole == pytest.approx(5.0 * (20.0 * 1000.0 / 1e7) ** 0.25, rel=1e-12)


def test_no_damage_and_bad_input():
    assert lifetime_damage_equivalent_load([0.0, 0.0], 600.0, 10.0, 4.0) == 0.0
    with pytest.raises(ValueError):
        lifetime_damage_equivalent_load([1.0], 600.0, -1.0, 4.0)
    with pytest.raises(ValueError):
        occurrences([0.1], [600.0], [0], [False])


def test_pooled_del_is_the_del_of_the_records_at_their_summed_cycles():
    # (600 · 10^4 + 200 · 20^4) / 800 = 47 500 → DEL 14.763; one record alone gives its own DEL
    assert pooled_damage_equivalent_load([10.0, 20.0], [600.0, 200.0], 4.0) == pytest.approx(47500.0**0.25, rel=1e-12)
    assert pooled_damage_equivalent_load([7.0], [30.0], 10.0) == pytest.approx(7.0, rel=1e-12)
    assert math.isnan(pooled_damage_equivalent_load([], [], 4.0))
