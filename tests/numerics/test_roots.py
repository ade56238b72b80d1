"""Brent's method in reverse communication against known roots and scipy's brentq."""

import math

import numpy as np
import pytest
from scipy import optimize

from dlcrunner.numerics import BRENT_F_CURRENT, BRENT_STATE_SIZE, BRENT_X_CURRENT, brent_advance, brent_start


def solve(function, lower, upper, tolerance=1e-12, max_iterations=100):
    state = np.empty(BRENT_STATE_SIZE)
    brent_start(lower, upper, function(lower), function(upper), state)
    evaluations = 2
    for _ in range(max_iterations):
        done, x = brent_advance(state, tolerance)
        if done:
            break
        state[BRENT_F_CURRENT] = function(x)
        evaluations += 1
    return state[BRENT_X_CURRENT], evaluations


@pytest.mark.parametrize(
    ("function", "lower", "upper", "root"),
    [
        (lambda x: x**3 - 2.0, 0.0, 3.0, 2.0 ** (1.0 / 3.0)),
        (lambda x: math.cos(x) - x, 0.0, 1.0, optimize.brentq(lambda x: math.cos(x) - x, 0.0, 1.0, xtol=1e-14)),
        (lambda x: math.exp(x) - 10.0, -5.0, 5.0, math.log(10.0)),
        (lambda x: math.atan(x - 0.3), -40.0, 40.0, 0.3),  # flat far from the root: bisection fallback
    ],
)
def test_root_within_tolerance_in_few_evaluations(function, lower, upper, root):
    x, evaluations = solve(function, lower, upper)
    assert x == pytest.approx(root, abs=1e-11)
    assert evaluations < math.log2((upper - lower) / 1e-12)  # faster than bisection


@pytest.mark.parametrize(("lower", "upper", "expected"), [(2.0, 5.0, 2.0), (-1.0, 2.0, 2.0)])
def test_a_root_at_a_bracket_end_is_returned_at_once(lower, upper, expected):
    x, evaluations = solve(lambda x: x - 2.0, lower, upper)
    assert x == expected
    assert evaluations == 2
