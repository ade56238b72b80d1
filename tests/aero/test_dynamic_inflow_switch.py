"""``aero.dynamic_inflow``: Øye's filter or the quasi-steady induction, the same steady answer.

A collective pitch step of the NREL 5 MW rotor at fixed speed in a uniform 13 m/s (rigid blades,
static polars, no shear, no tower shadow, no tilt or precone: an axisymmetric, steady flow): with
Øye's dynamic inflow the thrust overshoots its new level and relaxes with
τ₁ = 1.1/(1 − 1.3 a) R/V₀ ≈ 7.6 s (Snel & Schepers 1995; Hansen 2015, §10.2); with ``none`` the
induction follows its quasi-steady value within a few steps (the relaxed fixed point,
``QUASI_STEADY_RELAXATION``), as a quasi-steady BEM (OpenFAST's DBEMT_Mod = 0) does. Both settle
on the same loads: the filter's fixed point is the quasi-steady induction.
"""

import math

import numpy as np
import pytest

from dlcrunner.aero.blade_rotor import LOAD_THRUST, LOAD_TORQUE
from dlcrunner.aero.room import aero_scratch_shape, step_aero
from dlcrunner.config import SimulationCase
from dlcrunner.io.templates import load_turbine
from dlcrunner.simulation.setup import kernel_inputs

WIND_SPEED = 13.0  # [m/s]
PITCH_STEP = math.radians(2.0)  # [rad]
HOLD = 90.0  # [s] before and after the step (τ₁ ≈ 7.6 s: Øye's start-up transient decays to 1e-5)
SETTLED = 0.1  # [s] after the step: the quasi-steady induction's numerical relaxation is over


def pitch_step(dynamic_inflow: str):
    """Thrust and torque [N, N m] per step, the pitch stepped at ``HOLD``; and the step's index."""
    overrides = [("aero.dynamic_inflow", dynamic_inflow), ("aero.tower_shadow", False),
                 ("aero.dynamic_stall", "none"), ("blade.flexible", False), ("wind.shear_exponent", 0.0),
                 ("rotor.shaft_tilt", 0.0), ("rotor.precone", 0.0)]  # fmt: skip
    turbine = load_turbine("nrel_5mw", overrides)
    inputs = kernel_inputs(turbine, SimulationCase(wind_speed=WIND_SPEED, ti=0.0, duration=1.0))
    rotor, wind = inputs.models.rotor, inputs.models.wind
    point = inputs.operating_point
    state = inputs.initial_state.rotor[0].copy()
    dt = turbine.solver.time_step
    loads = np.zeros(rotor.n_loads)
    scratch = np.zeros(aero_scratch_shape(rotor))
    rates = np.zeros((turbine.rotor.n_blades, 3))
    n_hold = int(round(HOLD / dt))
    history = np.empty((2 * n_hold, 2))
    for n in range(2 * n_hold):
        pitch = point.pitch + (PITCH_STEP if n >= n_hold else 0.0)
        step_aero(rotor, state, wind, 0, 0, point.rotor_speed, pitch, (0.0,) * 5, rates, rates[:, :2], loads, dt,
                  scratch)  # fmt: skip
        state[0] = (state[0] + point.rotor_speed * dt) % (2.0 * math.pi)
        history[n] = loads[LOAD_THRUST], loads[LOAD_TORQUE]
    return history, n_hold


@pytest.fixture(scope="module")
def runs():
    return {name: pitch_step(name) for name in ("oye", "none")}


def test_both_settle_on_the_same_loads_before_and_after_the_step(runs):
    (oye, n), (none, _) = runs["oye"], runs["none"]
    for index in (n - 1, 2 * n - 1):  # the end of each hold
        np.testing.assert_allclose(none[index], oye[index], rtol=1e-5)


def test_oye_overshoots_and_quasi_steady_does_not(runs):
    for name, (history, n) in runs.items():
        thrust = history[:, 0]
        change = thrust[-1] - thrust[n - 1]  # < 0: pitching to feather unloads the rotor
        later = thrust[n + int(round(SETTLED / 0.01)) :]
        overshoot = (later.min() - thrust[n - 1]) / change - 1.0
        if name == "oye":
            assert overshoot > 0.2, overshoot  # the frozen wake's larger response first (seen: 0.34)
        else:
            assert abs(overshoot) < 0.01, overshoot
            assert np.all(np.abs(later - thrust[-1]) <= 0.01 * abs(change))
