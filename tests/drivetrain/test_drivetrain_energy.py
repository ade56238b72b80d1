"""Energy bookkeeping: energy matrices, dissipation matrix and input power agree."""

import numpy as np
import pytest

from dlcrunner.drivetrain import build_drivetrain
from dlcrunner.numerics import zero_order_hold


def _trapezoid(values: np.ndarray, step: float) -> float:
    return float(step * (values.sum() - 0.5 * (values[0] + values[-1])))


@pytest.mark.parametrize("name", ["2dof", "4dof"])
def test_damped_free_response_loses_exactly_the_dissipated_energy(name, damped_five_megawatt_gearbox):
    model = build_drivetrain(name, damped_five_megawatt_gearbox)
    step, duration = 2e-6, 0.5  # [s]; 2 us resolves the 768 Hz mode (~650 samples a period)
    transition, _ = zero_order_hold(model.state_matrix, model.input_matrix, step)
    rng = np.random.default_rng(1)
    state = vibrating_start(model, rng)
    start_energy = model.total_energy(state)
    dissipation = [float(state @ model.dissipation_matrix @ state)]
    for _ in range(int(round(duration / step))):
        state = transition @ state
        dissipation.append(float(state @ model.dissipation_matrix @ state))
    end_energy = model.total_energy(state)
    dissipated = _trapezoid(np.array(dissipation), step)
    lost = start_energy - end_energy
    assert lost > 0.3 * start_energy  # most of the vibration energy is gone
    assert lost == pytest.approx(dissipated, rel=1e-6)


def vibrating_start(model, rng) -> np.ndarray:
    """Random speeds and twists (LSS torques of order 1 MN m) with zero angular momentum.

    The rigid-body part is removed in the kinetic-energy metric, so all the energy is
    vibration energy that the dampers can take out.
    """
    state = np.zeros(len(model.state_names))
    for inertia in model.inertias:
        state[inertia.speed_index] = 0.01 * inertia.speed_ratio * rng.standard_normal()
    for spring in model.springs:
        shaft_speed_ratio = spring.upstream_factor * model.inertias[spring.upstream_inertia].speed_ratio
        state[spring.twist_index] = 1e6 * rng.standard_normal() / shaft_speed_ratio / spring.stiffness
    rigid = np.array(model.rigid_body_mode)
    kinetic = model.kinetic_energy_matrix
    state -= (rigid @ kinetic @ state) / (rigid @ kinetic @ rigid) * rigid
    return state


@pytest.mark.parametrize("name", ["2dof", "4dof"])
def test_energy_rate_is_input_power_minus_dissipation_for_any_state(name, damped_five_megawatt_gearbox):
    """d/dt(0.5 x'(K+P)x) = T_aero w_rot - T_gen w_gen - x'Dx, checked at random x and u."""
    model = build_drivetrain(name, damped_five_megawatt_gearbox)
    energy_matrix = model.kinetic_energy_matrix + model.potential_energy_matrix
    rng = np.random.default_rng(7)
    for _ in range(5):
        state = rng.standard_normal(len(model.state_names))
        torques = np.array([4e6, 4e4]) * rng.standard_normal(2)
        derivative = model.state_matrix @ state + model.input_matrix @ torques
        energy_rate = state @ energy_matrix @ derivative
        input_power = torques[0] * state[model.rotor_speed_index] - torques[1] * state[model.generator_speed_index]
        loss = state @ model.dissipation_matrix @ state
        scale = abs(input_power) + loss + np.abs(state) @ np.abs(energy_matrix) @ np.abs(derivative)
        assert energy_rate == pytest.approx(input_power - loss, abs=1e-12 * scale)


def test_rigid_model_energy_rate_is_the_input_power(damped_five_megawatt_gearbox):
    model = build_drivetrain("rigid", damped_five_megawatt_gearbox)
    state = np.array([1.2, 97.0 * 1.2])
    torques = np.array([4.1e6, 3.9e4])
    derivative = model.state_matrix @ state + model.input_matrix @ torques
    energy_rate = state @ model.kinetic_energy_matrix @ derivative
    input_power = torques[0] * state[0] - torques[1] * state[1]
    assert energy_rate == pytest.approx(input_power, rel=1e-12)
