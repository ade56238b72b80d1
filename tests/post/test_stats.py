"""Channel statistics of a hand-computable signal."""

import math

import numpy as np
import pytest

from dlcrunner.post.stats import channel_statistics


def test_statistics_of_a_short_record_use_the_population_deviation():
    statistics = channel_statistics(np.array([1.0, 2.0, 3.0, 4.0]))
    # mean 2.5; deviations ±0.5, ±1.5: Σ d² = 5, / N = 1.25 (ddof = 0, not / (N − 1) = 5/3)
    assert statistics == {"min": 1.0, "max": 4.0, "mean": 2.5, "std": pytest.approx(math.sqrt(1.25), rel=1e-15)}
    assert all(type(value) is float for value in statistics.values())


def test_statistics_reject_an_empty_record():
    with pytest.raises(ValueError, match="at least one sample"):
        channel_statistics([])


@pytest.mark.parametrize(("offset", "exponent"), [(0.0, 700), (1.5, 1022)])
def test_statistics_of_huge_finite_values_are_the_scaled_statistics(offset, exponent):
    # issue 23: ±1e308 gave std inf and mean NaN. Scaling by a power of two is exact, so the statistics
    # of x 2^k are those of x times 2^k: (x - mean)^2 overflows at 2^700, the sum at 2^1022
    x = offset + np.random.default_rng(23).normal(0.0, 0.1, 1000)
    huge = channel_statistics(np.ldexp(x, exponent))
    assert huge["mean"] == pytest.approx(np.ldexp(np.mean(x), exponent), rel=1e-14)
    assert huge["std"] == pytest.approx(np.ldexp(np.std(x), exponent), rel=1e-12)
    assert huge["max"] == np.ldexp(x.max(), exponent)
