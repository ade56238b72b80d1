"""The allocation-free scalar interpolation is np.interp, bit for bit."""

import numpy as np
import pytest

from dlcrunner.numerics import interpolate_scalar


@pytest.mark.parametrize("n", [1, 2, 5, 40])
def test_equals_numpy_interp_bit_for_bit(n):
    rng = np.random.default_rng(n)
    xp = np.sort(rng.uniform(-1.0, 2.0, n))
    fp = rng.normal(size=n) * 1e6
    points = np.concatenate([rng.uniform(-2.0, 3.0, 500), xp, [xp[0] - 1e-12, xp[-1] + 1e-12, np.nan]])
    for x in points:
        expected = np.interp(x, xp, fp)
        got = interpolate_scalar(float(x), xp, fp)
        assert (np.isnan(expected) and np.isnan(got)) or got == expected, (x, got, expected)


def test_held_at_the_end_values_outside_the_table():
    xp, fp = np.array([0.0, 1.0, 3.0]), np.array([10.0, 20.0, -5.0])
    assert interpolate_scalar(-5.0, xp, fp) == 10.0
    assert interpolate_scalar(7.0, xp, fp) == -5.0
    assert interpolate_scalar(2.0, xp, fp) == 7.5
