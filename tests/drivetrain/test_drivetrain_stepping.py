"""The drivetrain models stepped exactly (zero-order hold) at the mechanical step: no numerical damping or gain."""

import math

import numpy as np

from dlcrunner.drivetrain import DrivetrainParameters, build_drivetrain
from dlcrunner.numerics import zero_order_hold


def test_300_hz_free_oscillation_is_exact_at_the_samples_with_a_10_ms_step():
    """An undamped 2dof drivetrain tuned to 300 Hz, 1000 steps of 0.01 s: no numerical damping."""
    rotor_inertia, generator_inertia, gear_ratio = 3.8677e7, 534.116, 97.0
    frequency = 300.0  # [Hz]
    circular = 2.0 * math.pi * frequency
    referred_generator = gear_ratio**2 * generator_inertia
    equivalent_inertia = rotor_inertia * referred_generator / (rotor_inertia + referred_generator)
    parameters = DrivetrainParameters(
        rotor_inertia=rotor_inertia, generator_inertia=generator_inertia, gear_ratio=gear_ratio,
        lss_stiffness=circular**2 * equivalent_inertia, lss_damping=0.0,
        stage_ratios=(gear_ratio, 1.0, 1.0), stage_inertias=(1e-30, 1e-30, 1e-30),
        stage_shaft_stiffness=(1e30, 1e30, 1e30), stage_shaft_damping=(0.0, 0.0, 0.0),
    )  # fmt: skip
    model = build_drivetrain("2dof", parameters)
    transition, _ = zero_order_hold(model.state_matrix, model.input_matrix, 0.01)

    twist0, twist_rate0, rotor_speed0 = 1e-3, 0.5, 1.5  # [rad], [rad/s], [rad/s]
    state = np.array([rotor_speed0, gear_ratio * (rotor_speed0 - twist_rate0), twist0])
    momentum = rotor_inertia * state[0] + gear_ratio * generator_inertia * state[1]
    worst = 0.0
    for step in range(1, 1001):
        state = transition @ state
        phase = circular * 0.01 * step  # [rad]
        twist = twist0 * math.cos(phase) + twist_rate0 / circular * math.sin(phase)
        twist_rate = -twist0 * circular * math.sin(phase) + twist_rate0 * math.cos(phase)
        total_inertia = rotor_inertia + referred_generator
        rotor_speed = (momentum + referred_generator * twist_rate) / total_inertia
        generator_speed = gear_ratio * (rotor_speed - twist_rate)
        analytic = np.array([rotor_speed, generator_speed, twist])
        scale = np.array([twist_rate0, gear_ratio * twist_rate0, twist0])
        worst = max(worst, float(np.max(np.abs(state - analytic) / scale)))
    assert worst < 1e-9


def test_5mw_4dof_stepped_at_10_ms_never_gains_energy(damped_five_megawatt_gearbox):
    """Gearbox modes at 150-770 Hz, dt = 0.01 s: the damped free response decays monotonically."""
    model = build_drivetrain("4dof", damped_five_megawatt_gearbox)
    transition, _ = zero_order_hold(model.state_matrix, model.input_matrix, 0.01)
    state = np.zeros(len(model.state_names))
    state[list(model.twist_indices)] = [1e-3, 1e-4, 1e-5, 1e-3]  # [rad]
    energies = [model.total_energy(state)]
    for _ in range(1000):  # 10 s, about 11 e-foldings of the first mode's energy
        state = transition @ state
        energies.append(model.total_energy(state))
    assert np.all(np.diff(energies) <= 1e-12 * energies[0])
    assert energies[-1] < 1e-3 * energies[0]
