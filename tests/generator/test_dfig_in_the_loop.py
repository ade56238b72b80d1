"""The DFIG inside the time loop: its channels are consistent and the turbine's energy balance closes."""

import numpy as np
import pytest

from dlcrunner.config import SimulationCase
from dlcrunner.drivetrain import build_drivetrain
from dlcrunner.drivetrain.room import drivetrain_parameters
from dlcrunner.io.templates import load_turbine
from dlcrunner.simulation.run import simulate


@pytest.fixture(scope="module")
def run():
    turbine = load_turbine("windpact_1.5mw", [("generator.model", "dfig"), ("solver.output_step", 0.01)])
    case = SimulationCase.from_dict(
        {
            "wind_speed": 9.0,
            "ti": 0.15,
            "seed": 4,
            "duration": 120.0,
            "event_time": 30.0,
            "event_size": 0.08,
            "controller": "inertial",
            "gearbox": "2dof",
        }
    )
    return turbine, simulate(turbine, case)


def other_losses(turbine, c):
    """The losses besides copper [kW]: (1 − η) T ω_g − P_cu, not below zero (generator.room.other_losses)."""
    mechanical = c["gen_torque"] * c["generator_speed"] * np.pi / 30.0  # [kW]
    return np.maximum((1.0 - turbine.generator.efficiency) * mechanical - c["copper_loss"], 0.0)


def test_power_to_the_grid_is_stator_plus_rotor_power_less_the_other_losses(run):
    turbine, result = run
    c = result.channels
    expected = c["stator_power"] + c["rotor_power"] - other_losses(turbine, c)
    np.testing.assert_allclose(c["power_electric"], expected, rtol=1e-12)
    # the rotor delivers about −s P_s: it takes power below synchronous speed, gives it above
    slip = c["slip"]
    assert slip.min() < 0 < slip.max()  # 9 m/s in turbulence crosses synchronous speed
    np.testing.assert_allclose(c["rotor_power"], -slip * c["stator_power"], atol=c["copper_loss"].max())
    np.testing.assert_allclose(c["reactive_power"], 0.0, atol=1e-3 * c["stator_power"].max())


def test_slip_follows_generator_speed_and_grid_frequency(run):
    turbine, result = run
    c = result.channels
    synchronous = 60.0 * c["grid_frequency"] / turbine.generator.pole_pairs  # [rpm]
    np.testing.assert_allclose(c["slip"], 1.0 - c["generator_speed"] / synchronous, rtol=1e-9, atol=1e-12)


def test_energy_balance_closes_with_the_copper_and_other_losses(run):
    """Aero work = electrical energy + copper and other losses + shaft damping + Δ(kinetic + strain) energy."""
    turbine, result = run
    c = result.channels
    model = build_drivetrain("2dof", drivetrain_parameters(turbine))
    x = result.drivetrain_states
    t = c["time"]
    aero_work = np.trapezoid(c["aero_power"] * 1e3, t)
    electrical = np.trapezoid(c["power_electric"] * 1e3, t)
    copper = np.trapezoid(c["copper_loss"] * 1e3, t)
    other = np.trapezoid(other_losses(turbine, c) * 1e3, t)
    dissipation = np.trapezoid(np.einsum("ni,ij,nj->n", x, model.dissipation_matrix, x), t)
    stored = model.total_energy(x[-1]) - model.total_energy(x[0])
    residual = aero_work - (electrical + copper + other + dissipation + stored)
    assert copper > 5e-3 * aero_work and other > 5e-3 * aero_work  # the losses are really in the balance
    # the nacelle's roll work on the drivetrain (its exchange with the tower, about 1e-4 of the aero work
    # here) is not in this drivetrain-only balance; the whole turbine's closes in test_structural_energy_balance
    assert abs(residual) < 4e-4 * aero_work, residual / aero_work


def test_torque_lag_writes_its_power_as_stator_power_and_no_machine():
    turbine = load_turbine("windpact_1.5mw")
    c = simulate(turbine, SimulationCase.from_dict({"wind_speed": 9.0, "ti": 0.15, "duration": 30.0})).channels
    np.testing.assert_array_equal(c["stator_power"], c["power_electric"])
    for name in ("rotor_power", "reactive_power", "rotor_current_d", "rotor_current_q", "copper_loss"):
        np.testing.assert_array_equal(c[name], 0.0)
    synchronous = 60.0 * c["grid_frequency"] / turbine.generator.pole_pairs
    np.testing.assert_allclose(c["slip"], 1.0 - c["generator_speed"] / synchronous, rtol=1e-9, atol=1e-12)
