"""zero_order_hold against analytic solutions."""

import math

import numpy as np
import pytest

from dlcrunner.numerics import zero_order_hold


def test_one_state_system_matches_the_analytic_step():
    rate, gain, step = -3.7, 2.5, 0.01  # [1/s], [-], [s]
    transition, input_transition = zero_order_hold(np.array([[rate]]), np.array([[gain]]), step)
    assert transition[0, 0] == pytest.approx(math.exp(rate * step), rel=1e-14)
    assert input_transition[0, 0] == pytest.approx((math.exp(rate * step) - 1.0) / rate * gain, rel=1e-12)


def test_pure_integrator_gives_dt_times_b():
    transition, input_transition = zero_order_hold(np.zeros((1, 1)), np.array([[4.0]]), 0.25)
    assert transition[0, 0] == 1.0
    assert input_transition[0, 0] == pytest.approx(1.0, rel=1e-15)


@pytest.mark.parametrize("step", [0.0, -0.01, float("nan")])
def test_nonpositive_or_nan_step_is_rejected(step):
    with pytest.raises(ValueError, match="time_step"):
        zero_order_hold(np.zeros((1, 1)), np.zeros((1, 1)), step)


def test_mismatched_input_matrix_is_rejected():
    with pytest.raises(ValueError, match="input_matrix"):
        zero_order_hold(np.zeros((2, 2)), np.zeros((3, 1)), 0.01)
