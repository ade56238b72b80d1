"""Prandtl's tip and hub loss of the per-blade rotor against its closed form (the table's interpolant, the cut-off)."""

import math

import numpy as np
from numba import njit

from dlcrunner.aero.unsteady_bem import prandtl_coefficients, prandtl_loss, prandtl_loss_of


def closed_form(radius, hub_radius, tip_radius, n_blades, sin_inflow, cutoff=np.inf):
    """(2/π) acos(e^{−f_tip}) (2/π) acos(e^{−f_hub}), Hansen 2015 §6, with numpy; a factor is 1 beyond ``cutoff``."""
    s = np.maximum(np.abs(sin_inflow), 1e-6)
    factors = []
    f_tip = 0.5 * n_blades * (tip_radius - radius) / (radius * s)
    f_hub = 0.5 * n_blades * (radius - hub_radius) / (hub_radius * s)
    for f in (f_tip, f_hub):
        factors.append(np.where(f > cutoff, 1.0, 2.0 / math.pi * np.arccos(np.exp(-f))))
    return factors[0] * factors[1]


@njit
def _losses(radius, hub_radius, tip_radius, n_blades, sin_inflow, tip, hub):
    out = np.empty((2, sin_inflow.size))
    for i in range(sin_inflow.size):
        out[0, i] = prandtl_loss(radius, hub_radius, tip_radius, n_blades, sin_inflow[i])
        out[1, i] = prandtl_loss_of(tip, hub, sin_inflow[i])
    return out


def test_prandtl_factor_is_the_closed_form_to_the_tables_accuracy():
    # NREL 5 MW-like rotor: the tip exponent f_tip = B (R − r)/(2 r sin φ) sweeps 0.02 … 2000,
    # across the table in sqrt(f) (cubic Hermite, 512 intervals) and the cut-off at f = 20
    hub_radius, tip_radius, n_blades = 1.5, 63.0, 3
    sin_inflow = np.geomspace(1e-3, 1.0, 4001)
    for radius in (2.0, 10.0, 40.0, 55.0, 62.0):
        tip, hub = prandtl_coefficients(np.array([radius]), hub_radius, tip_radius, n_blades)
        direct, precomputed = _losses(radius, hub_radius, tip_radius, n_blades, sin_inflow, tip[0], hub[0])
        # beyond f = 20 a factor is taken as 1 (it is within 2e-9 of it); below, the closed form within
        # the interpolant's 3e-11 (relative 4e-11 where F is small, near the tip)
        np.testing.assert_allclose(direct, closed_form(radius, hub_radius, tip_radius, n_blades, sin_inflow),
                                   rtol=0.0, atol=3e-9)  # fmt: skip
        truncated = closed_form(radius, hub_radius, tip_radius, n_blades, sin_inflow, cutoff=20.0)
        np.testing.assert_allclose(direct, truncated, rtol=5e-11, atol=4e-11)
        assert np.abs(direct - truncated).max() > 0.0  # the table, not the closed form
        np.testing.assert_allclose(precomputed, direct, rtol=1e-14, atol=0.0)


def test_prandtl_factor_vanishes_at_the_hub_and_beyond_the_tip():
    values = _losses(1.5, 1.5, 63.0, 3, np.array([0.1, 0.5]), 1.0, 0.0)[0]
    assert np.all(values == 0.0)
    values = _losses(63.0, 1.5, 63.0, 3, np.array([0.1, 0.5]), 0.0, 1.0)[0]
    assert np.all(values == 0.0)
