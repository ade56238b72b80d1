"""Load-duration distribution against analytic exceedance times."""

import numpy as np
import pytest

from dlcrunner.post.ldd import level_at_share, load_duration, summed_load_duration


def test_sine_exceedance_time_is_t_arccos_over_pi_per_period():
    amplitude, period, samples_per_period, periods = 2.0, 10.0, 1000, 5
    time_step = period / samples_per_period
    time = np.arange(samples_per_period * periods) * time_step  # whole periods, N·dt = 50 s
    values = amplitude * np.sin(2.0 * np.pi * time / period)
    levels, duration = load_duration(values, time_step, n_levels=41)
    analytic = periods * period * np.arccos(np.clip(levels / amplitude, -1.0, 1.0)) / np.pi
    # sample counting errs by at most one time step per level crossing: two crossings per period
    assert np.max(np.abs(duration - analytic)) <= (2 * periods + 1) * time_step
    assert duration[0] == pytest.approx(periods * period, rel=1e-12)  # at the minimum: whole record


def test_ramp_exceedance_time_is_linear_and_the_end_points_are_exact():
    n_samples, time_step = 1001, 0.1
    values = np.linspace(-3.0, 7.0, n_samples)
    levels, duration = load_duration(values, time_step, n_levels=50)
    record = n_samples * time_step  # 100.1 s: each sample stands for one time step
    assert levels[0] == -3.0 and levels[-1] == 7.0 and len(levels) == 50
    np.testing.assert_allclose(duration, record * (7.0 - levels) / 10.0, atol=time_step + 1e-9)
    assert duration[0] == pytest.approx(record, rel=1e-12)
    assert duration[-1] == pytest.approx(time_step, rel=1e-12)  # the unique maximum: one sample
    assert np.all(np.diff(duration) <= 0.0)


def test_the_distribution_ignores_the_order_of_the_samples():
    values = np.random.default_rng(3).normal(size=500)
    reference = load_duration(values, 0.05, 20)
    shuffled = load_duration(np.random.default_rng(4).permutation(values), 0.05, 20)
    np.testing.assert_array_equal(reference[0], shuffled[0])
    np.testing.assert_array_equal(reference[1], shuffled[1])


def test_a_constant_signal_spends_the_whole_record_at_every_level():
    levels, duration = load_duration(np.full(10, 4.0), 0.5, 5)
    np.testing.assert_array_equal(levels, 4.0)
    np.testing.assert_array_equal(duration, 5.0)


@pytest.mark.parametrize(("values", "time_step", "n_levels"), [([], 0.1, 5), ([1.0], 0.0, 5), ([1.0], 0.1, 1)])
def test_bad_input_is_rejected(values, time_step, n_levels):
    with pytest.raises(ValueError):
        load_duration(values, time_step, n_levels)


def test_summed_load_duration_adds_the_seeds_at_common_levels():
    levels = np.linspace(0.0, 10.0, 11)
    duration = np.linspace(50.0, 1.0, 11)
    common, total = summed_load_duration([(levels, duration), (levels, duration)], n_levels=21)
    assert common[0] == 0.0 and common[-1] == 10.0
    np.testing.assert_allclose(total, 2.0 * np.interp(common, levels, duration))


def test_summed_load_duration_counts_nothing_above_a_seeds_maximum():
    low = (np.array([0.0, 1.0]), np.array([10.0, 1.0]))
    high = (np.array([0.0, 2.0]), np.array([10.0, 1.0]))
    common, total = summed_load_duration([low, high], n_levels=3)
    assert total[-1] == pytest.approx(1.0)  # only the seed reaching 2.0 is at the top level


def test_level_at_share_reads_the_distribution_backwards():
    levels = np.array([0.0, 1.0, 2.0])
    duration = np.array([100.0, 50.0, 0.0])
    assert level_at_share(levels, duration, 0.25) == pytest.approx(1.5)


def test_job_distributions_are_the_same_from_the_list_layout_and_the_long_layout_before():
    import pandas as pd

    from dlcrunner.post.ldd import job_distributions

    rng = np.random.default_rng(3)
    rows = [
        (job, channel, np.sort(rng.normal(size=50)), np.sort(rng.uniform(0, 600, 50))[::-1])
        for job in ("a", "b", "c")
        for channel in ("lss_torque", "pitch")
    ]
    lists = pd.DataFrame(rows, columns=["job_id", "channel", "level", "time_at_or_above"])
    long = lists.explode(["level", "time_at_or_above"], ignore_index=True).astype(
        {"level": float, "time_at_or_above": float}
    )
    from_lists, from_long = job_distributions(lists), job_distributions(long)
    assert list(from_lists) == list(from_long) == [(job, channel) for job, channel, _, _ in rows]
    for (*_, levels, times), key in zip(rows, from_lists, strict=True):
        for got in (from_lists[key], from_long[key]):
            assert got[0].dtype == got[1].dtype == np.float64
            assert np.array_equal(got[0], levels) and np.array_equal(got[1], times)
