"""A generator-torque step on the tower: the top side moment rises by N ΔT_gen, the base rings at its modes.

The step: the power set-point law with a very high gain saturates at its P_max within one step of
a frequency event (rate limit lifted), so the generator torque rises by about 0.1 pu through the
generator's own lag, much faster than the tower's first side-to-side period. The table rotor in
steady wind keeps every other input of the tower constant.
"""

import numpy as np
import pytest
import scipy.linalg

from dlcrunner.drivetrain import build_drivetrain
from dlcrunner.drivetrain.models import DEFAULT_MODEL
from dlcrunner.drivetrain.room import drivetrain_parameters
from dlcrunner.io.templates import load_turbine
from dlcrunner.structure.tower import SIDE_SIDE, tower_model

EVENT_TIME = 20.0  # [s]
STEP_OVERRIDES = [
    ("rotor.model", "table"),
    ("solver.output_step", 0.01),
    ("control.power_setpoint.K_pf", 1.0e5),
    ("control.power_setpoint.rate_max", 1.0e3),
    ("control.support.max_power", 2.0),
]


@pytest.fixture(scope="module")
def torque_step(runner):
    result = runner(overrides=STEP_OVERRIDES, wind_speed=8.0, ti=0.0, duration=60.0, event_time=EVENT_TIME,
                    event_size=0.05, controller="power_setpoint")  # fmt: skip
    turbine = load_turbine("windpact_1.5mw", STEP_OVERRIDES)
    c = result.channels
    return turbine, c, int(np.searchsorted(c["time"], EVENT_TIME))


def test_the_tower_top_side_moment_rises_by_gear_ratio_times_the_generator_torque_step(torque_step):
    turbine, c, i = torque_step
    step = c["gen_torque"][i + 5] - c["gen_torque"][i - 1]  # [kNm] over 0.06 s
    assert step > 0.15 * c["gen_torque"][i - 1]  # a real step: > 15 % of the pre-event torque
    reaction = turbine.drivetrain.gear_ratio * step * np.cos(np.radians(turbine.rotor.shaft_tilt))
    t, top = c["time"], c["tower_top_side_moment"]
    # at once the rotor-nacelle assembly's roll inertia takes part of the reaction: the top rises by less
    assert 0.0 < top[i + 5] - top[i - 1] < reaction
    # then the moment swings about the new reaction, over whole periods of the 1st side-to-side mode: the
    # angular-momentum balance of the geared drivetrain, ḣ = T_aero − N T_em with h = Σ J_i n_i ω_r and
    # J_eq = Σ J_i n_i², gives R = T_aero − ḣ = (1 − k) T_aero + k N T_em, k = Σ J_i n_i / Σ J_i n_i²: while
    # the rotor slows down, the geared generator inertia keeps part of the torque step from the nacelle
    model = build_drivetrain(DEFAULT_MODEL, drivetrain_parameters(turbine))
    inertias = model.inertias
    k = sum(j.inertia * j.speed_ratio for j in inertias) / sum(j.inertia * j.speed_ratio**2 for j in inertias)
    assert k < 0.95  # the reduction is real for this turbine
    reaction = (1.0 - k) * c["aero_torque"] + k * turbine.drivetrain.gear_ratio * c["gen_torque"]
    first = rigid_rna_frequencies(turbine)[0]
    window = (t > EVENT_TIME + 0.5) & (t < EVENT_TIME + 0.5 + 3.0 / first)
    cos_tilt = np.cos(np.radians(turbine.rotor.shaft_tilt))
    expected = cos_tilt * (reaction[window].mean() - reaction[i - 1])
    assert top[window].mean() - top[i - 1] == pytest.approx(expected, rel=0.02)
    torque_step = c["gen_torque"][window].mean() - c["gen_torque"][i - 1]
    assert expected < 0.95 * cos_tilt * turbine.drivetrain.gear_ratio * torque_step


def rigid_rna_frequencies(turbine):
    """Side-to-side frequencies [Hz] of the tower room's modes (rotor-nacelle assembly as a rigid body)."""
    tower = tower_model(turbine, None, turbine.solver.time_step)
    block = np.ix_(tower.direction == SIDE_SIDE, tower.direction == SIDE_SIDE)
    return np.sqrt(scipy.linalg.eigh(tower.stiffness_matrix[block], tower.mass_matrix[block], eigvals_only=True)) / (
        2.0 * np.pi
    )


def coupled_roll_frequencies(turbine):
    """Frequencies [Hz] of the side-to-side tower modes coupled with the 2-DOF drivetrain through the nacelle's roll.

    An independent linear model: Lagrange's equations of the tower's two modes (the room's M and K) and
    the rotor and generator angles relative to the nacelle, whose bodies turn in space at their own speed
    plus the roll rate ``cos τ Σ φ_j' q̇_j``; the generator free (the torque law is slow beside these modes).
    """
    tower = tower_model(turbine, None, turbine.solver.time_step)
    chosen = tower.direction == SIDE_SIDE
    block = np.ix_(chosen, chosen)
    model = build_drivetrain("2dof", drivetrain_parameters(turbine))
    rotor, generator = model.inertias
    (shaft,) = model.springs
    slope = tower.top_slope[chosen] * np.cos(np.radians(turbine.rotor.shaft_tilt))
    spin = np.array([rotor.inertia, generator.inertia])
    mass = np.zeros((4, 4))
    mass[:2, :2] = tower.mass_matrix[block] + spin.sum() * np.outer(slope, slope)
    mass[:2, 2:] = np.outer(slope, spin)
    mass[2:, :2] = mass[:2, 2:].T
    mass[2:, 2:] = np.diag(spin)
    stiffness = np.zeros((4, 4))
    stiffness[:2, :2] = tower.stiffness_matrix[block]
    twist = np.array([shaft.upstream_factor, -shaft.downstream_factor])  # twist = a θ_r − b θ_g
    stiffness[2:, 2:] = shaft.stiffness * np.outer(twist, twist)
    values = scipy.linalg.eigh(stiffness, mass, eigvals_only=True)
    return np.sqrt(np.clip(values, 0.0, None))[1:] / (2.0 * np.pi)  # the free rotation left out


def test_the_tower_base_rings_at_the_side_to_side_modes_about_the_new_mean(torque_step):
    turbine, c, i = torque_step
    first, second = rigid_rna_frequencies(turbine)
    coupled = coupled_roll_frequencies(turbine)
    assert coupled[0] == pytest.approx(first, rel=2e-3)  # the 1st mode hardly rolls the nacelle
    t, base, top = c["time"], c["tower_base_ss_moment"], c["tower_top_side_moment"]
    after = t > EVENT_TIME + 0.5
    ringing = (base - top)[after]  # the base moment less the quasi-static top moment
    ringing = ringing - np.polyval(np.polyfit(t[after], ringing, 2), t[after])  # the slow speed change out
    n = 16 * ringing.size
    spectrum = np.abs(np.fft.rfft(ringing * np.hanning(ringing.size), n=n))
    frequency = np.fft.rfftfreq(n, t[1] - t[0])
    # the 1st mode, the drivetrain's torsion rolling the nacelle, and the 2nd mode (stiffened by the shaft)
    for mode, (low, high) in ((coupled[0], (0.5, 1.5)), (coupled[1], (0.9, 1.1)), (coupled[2], (0.9, 1.1))):
        band = (frequency > low * mode) & (frequency < high * mode)
        assert frequency[band][np.argmax(spectrum[band])] == pytest.approx(mode, rel=0.01)
    assert coupled[2] > 1.02 * second  # without the roll feedback the 2nd mode rang at the uncoupled frequency
    window = (t > EVENT_TIME + 2.5) & (t < EVENT_TIME + 2.5 + 2.0 / first)  # two 1st-mode periods
    shift_base = base[window].mean() - base[i - 1]
    shift_top = top[window].mean() - top[i - 1]
    assert shift_top > 0.0
    assert shift_base == pytest.approx(shift_top, rel=0.1)
