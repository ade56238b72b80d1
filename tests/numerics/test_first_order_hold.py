"""The ramp-invariant discretisation against the analytic ramp response of a first-order lag."""

import numpy as np

from dlcrunner.numerics import first_order_hold, zero_order_hold


def test_first_order_hold_is_exact_for_a_ramp_input():
    time_constant, rate, dt = 0.01, 2.0, 0.01  # the lag equal to the step: the hardest case
    a, b = np.array([[-1.0 / time_constant]]), np.array([[1.0 / time_constant]])
    phi, gamma0, gamma1 = first_order_hold(a, b, dt)
    times = dt * np.arange(200)
    u = rate * times
    x = np.zeros(len(times))
    for k in range(len(times) - 1):
        x[k + 1] = phi[0, 0] * x[k] + gamma0[0, 0] * u[k] + gamma1[0, 0] * (u[k + 1] - u[k])
    analytic = rate * (times - time_constant * (1.0 - np.exp(-times / time_constant)))
    np.testing.assert_allclose(x, analytic, atol=1e-12)


def test_zero_order_part_equals_zero_order_hold():
    a = np.array([[0.0, 1.0], [-4.0, -0.4]])
    b = np.array([[0.0], [1.0]])
    phi, gamma0, _ = first_order_hold(a, b, 0.05)
    phi_zoh, gamma_zoh = zero_order_hold(a, b, 0.05)
    np.testing.assert_allclose(phi, phi_zoh, rtol=1e-14)
    np.testing.assert_allclose(gamma0, gamma_zoh, rtol=1e-14)
