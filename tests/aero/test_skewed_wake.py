"""``aero.skewed_wake``: Pitt & Peters' azimuthal redistribution of the axial induction.

The NREL 5 MW rotor, rigid, static polars, no shear, no tower shadow, no precone, in a uniform
wind, its shaft tilted nose-up by 15° (the template range's end; a "yawed" rotor whose skew lies
in the vertical plane):
the induced velocity each element sees must be the induction state times
``1 + K (r/R) tan(χ/2) cos ψ`` with χ₀ = the tilt, ``χ = (1 + 0.6 a) χ₀``, K = 15π/32 and ψ the
blade's azimuth from up, as the inflow's in-plane component points up the tilted disk (its
downwind side is the top: Burton et al. 2011 §4.4; AeroDyn's skew azimuth). An axisymmetric inflow
must give the same bits as ``none``.
"""

import math

import numpy as np
import pytest

from dlcrunner.aero.blade_rotor import (
    ELEMENT_BASE,
    ELEMENT_STATE_SIZE,
    MEAN_INDUCTION,
    S_NORMAL,
    S_VN,
    WA,
)
from dlcrunner.aero.room import aero_scratch_shape, step_aero
from dlcrunner.aero.skewed_wake import PITT_PETERS_FACTOR, inflow_skew, skew_gain
from dlcrunner.config import SimulationCase
from dlcrunner.io.templates import load_turbine
from dlcrunner.simulation.setup import kernel_inputs

WIND_SPEED = 10.0  # [m/s]
SETTLE = 300  # [-] steps of the quasi-steady induction to its fixed point


def test_gain_of_a_30_degree_skew_by_hand():
    # χ = 1.18 × 30° = 35.4°; 15π/32 tan(17.7°) = 1.472622 × 0.319141 = 0.469974
    assert skew_gain(math.radians(30.0), 0.3) == pytest.approx(0.469974, rel=1e-5)
    assert PITT_PETERS_FACTOR == pytest.approx(1.472622, rel=1e-6)


def test_gain_is_held_beyond_a_90_degree_wake_skew():
    assert skew_gain(math.radians(80.0), 0.5) == PITT_PETERS_FACTOR  # χ = 104°


def test_skew_of_a_tilted_and_of_a_yawed_disk():
    tilt = math.radians(5.0)
    chi0, e_y, e_z = inflow_skew(8.0 * math.cos(tilt), 0.0, 8.0 * math.sin(tilt))
    assert (chi0, e_y, e_z) == (pytest.approx(tilt, rel=1e-12), 0.0, 1.0)
    chi0, e_y, e_z = inflow_skew(8.0 * math.cos(0.3), -8.0 * math.sin(0.3), 0.0)
    assert (chi0, e_y, e_z) == (pytest.approx(0.3, rel=1e-12), -1.0, 0.0)
    assert inflow_skew(8.0, 0.0, 0.0) == (0.0, 0.0, 0.0)


def _rotor(skewed_wake, shaft_tilt):
    overrides = [("aero.skewed_wake", skewed_wake), ("aero.dynamic_inflow", "none"), ("aero.tower_shadow", False),
                 ("aero.dynamic_stall", "none"), ("blade.flexible", False), ("wind.shear_exponent", 0.0),
                 ("rotor.shaft_tilt", shaft_tilt), ("rotor.precone", 0.0)]  # fmt: skip
    turbine = load_turbine("nrel_5mw", overrides)
    inputs = kernel_inputs(turbine, SimulationCase(wind_speed=WIND_SPEED, ti=0.0, duration=1.0))
    return turbine, inputs


def _run(turbine, inputs, n_steps, record=None):
    """Step the rotor at fixed speed and pitch; loads per step, and the state and scratch of the last."""
    rotor, wind, point = inputs.models.rotor, inputs.models.wind, inputs.operating_point
    state = inputs.initial_state.rotor[0].copy()
    dt = turbine.solver.time_step
    loads = np.zeros(rotor.n_loads)
    scratch = np.zeros(aero_scratch_shape(rotor))
    rates = np.zeros((turbine.rotor.n_blades, 3))
    history = np.empty((n_steps, rotor.n_loads))
    before = state.copy()
    for n in range(n_steps):
        before = state.copy()
        step_aero(rotor, state, wind, 0, 0, point.rotor_speed, point.pitch, (0.0, 0.0, 0.0, 0.0, 0.0), rates,
                  rates[:, :2], loads, dt, scratch)  # fmt: skip
        state[0] = (state[0] + point.rotor_speed * dt) % (2.0 * math.pi)
        history[n] = loads
    return history, before, scratch


def test_elements_see_the_induction_redistributed_over_the_azimuth():
    turbine, inputs = _rotor("pitt_peters", -15.0)  # ElastoDyn's sign: 15° nose-up
    _, before, scratch = _run(turbine, inputs, SETTLE)
    blades = inputs.models.rotor.blades
    n = blades.radius.size
    chi = (1.0 + 0.6 * before[MEAN_INDUCTION]) * math.radians(15.0)
    gain = 15.0 * math.pi / 32.0 * math.tan(0.5 * chi)
    tip = turbine.rotor.tip_radius
    checked = 0
    for b in range(blades.n_blades):
        psi = before[0] + 2.0 * math.pi * b / blades.n_blades
        for i in range(n):
            state_induction = before[ELEMENT_BASE + (b * n + i) * ELEMENT_STATE_SIZE + WA]
            if blades.active[i] == 0.0 or state_induction < 0.05:
                continue
            seen = scratch[S_NORMAL, b * n + i] - scratch[S_VN, b * n + i]
            expected = state_induction * (1.0 + gain * blades.radius[i] / tip * math.cos(psi))
            assert seen == pytest.approx(expected, rel=1e-9), (b, i)
            checked += 1
    assert checked > 2 * n  # most elements carry induction
    assert 0.20 < gain < 0.24  # 15π/32 tan(½ (1 + 0.6 a) 15°) for a of 0.1 … 0.35


def test_the_skew_moves_the_load_to_the_lower_half_of_the_tilted_rotor():
    # more induction at the top, less at the bottom: the normal force's moment about the hub's
    # horizontal axis (LOAD_TILT, positive with more load above) falls
    from dlcrunner.aero.blade_rotor import LOAD_THRUST, LOAD_TILT

    skewed, _, _ = _run(*_rotor("pitt_peters", -15.0), SETTLE)
    plain, _, _ = _run(*_rotor("none", -15.0), SETTLE)
    assert np.mean(skewed[-100:, LOAD_TILT]) < np.mean(plain[-100:, LOAD_TILT]) - 0.02 * np.mean(
        np.abs(plain[-100:, LOAD_THRUST])
    ) * turbine_radius()
    assert np.mean(skewed[-100:, LOAD_THRUST]) == pytest.approx(np.mean(plain[-100:, LOAD_THRUST]), rel=0.02)


def turbine_radius():
    return load_turbine("nrel_5mw").rotor.tip_radius


def test_axisymmetric_inflow_gives_the_bits_of_no_skew_model():
    skewed, _, _ = _run(*_rotor("pitt_peters", 0.0), 50)
    plain, _, _ = _run(*_rotor("none", 0.0), 50)
    assert np.array_equal(skewed, plain)
