"""The part's codecs give back the reductions' bits: load-duration times as sample counts and one step."""

import numpy as np
import pytest

from dlcrunner.io.codecs import sample_counts, times_of
from dlcrunner.post.ldd import load_duration


@pytest.mark.parametrize("time_step", [0.05, 0.1, 1.0 / 3.0, 0.0125, 0.02])
def test_the_times_of_load_duration_come_back_bit_for_bit_from_counts_and_a_step(time_step):
    rng = np.random.default_rng(7)
    for values in (rng.normal(size=4001), np.round(rng.normal(size=2000), 1), np.sin(np.arange(1200.0))):
        _, times = load_duration(values, time_step)
        counts, step = sample_counts(times)
        assert counts.dtype == np.int64 and counts[0] == values.size
        assert np.array_equal(times_of(counts, step).view(np.int64), times.view(np.int64))


def test_times_that_are_not_counts_of_one_step_are_kept_as_they_are():
    _, times = load_duration(np.random.default_rng(3).normal(size=1000), 0.05)
    off = times.copy()
    off[7] = np.nextafter(off[7], np.inf)  # one ulp off a multiple
    assert sample_counts(off) is None
    assert sample_counts(np.array([0.3, np.nan, 0.1])) is None
    assert sample_counts(np.array([0.0, 0.0])) is None  # no step to find
    assert sample_counts(np.array([])) is None
