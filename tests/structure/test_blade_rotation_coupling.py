"""The twisted flap modes' in-plane inertia against the rotor's rotation (issue 19, the structural twist).

A twisted blade's flap mode moves in the rotor plane (``a_y``), so its collective motion carries the
moment participation ``T_j = ∫ μ r a_y,j dx`` about the rotor axis, as the edge mode does. A free
rotor (no air, no weight, no generator torque, the tower held) with the three blades' flap 1 mode
released from a deflection: the rotor must turn against the flap modes so that the generalised
angular momentum ``p = J Ω + B S_e q̇_c + Σ_b Σ_j T_j q̇_bj`` (``J`` the drivetrain's inertia on the
rotor speed, ``S_e`` the collective edge's participation in the drivetrain) stays what it was, step
by step to rounding: the rooms exchange equal and opposite impulses
(:func:`dlcrunner.structure.blade_tower.solve_interface`). Without the coupling (``T_j`` left out of
the exchange, as before it) ``p`` swings by ``Σ T_j q̇`` (3e-3 of it here) while the rotor speed stays.
"""

import numpy as np
import pytest

from dlcrunner.aero.blade_rotor import rotor_load_size
from dlcrunner.config import SimulationCase
from dlcrunner.drivetrain.room import drivetrain_model, rotor_speed_response, step_drivetrain
from dlcrunner.io.templates import load_turbine
from dlcrunner.structure.blade_tower import blade_tower_coupling, solve_interface
from dlcrunner.structure.blades import blade_model, collective_edge, step_blades
from dlcrunner.structure.tower import tower_model

DT = 0.01
ROTOR_SPEED = 12.1 * np.pi / 30.0  # [rad/s]


def free_rotor(coupled=True, seconds=6.0):
    """Rotor speed [rad/s] and ``p`` [N m s] per step of the free rotor with the flap 1 modes released from 1 m."""
    turbine = load_turbine("nrel_5mw", [("plant.n_turbines", 0)])
    blades, _ = blade_model(turbine)
    blades = blades._replace(gravity_factor=0.0, shaft_gravity=0.0, damping=np.zeros(3))
    moment = blades.rotation_participation  # T_j [kg m]
    if not coupled:  # the exchange as it was: the flap modes' in-plane inertia not against the rotation
        blades = blades._replace(rotation_participation=np.zeros(3))
    edge = collective_edge(blades, ROTOR_SPEED)
    drive, linear = drivetrain_model(turbine, SimulationCase(wind_speed=8.0, gearbox="rigid"), DT, edge)
    tower = tower_model(turbine, None, DT)
    coupling = blade_tower_coupling(tower)
    held = coupling._replace(interface_gain=np.zeros_like(coupling.interface_gain),
                             mobility=np.zeros_like(coupling.mobility))  # fmt: skip
    x = np.zeros(drive.state_matrix.shape[0])
    x[drive.rotor_speed_index] = ROTOR_SPEED
    x[linear.generator_speed_index] = ROTOR_SPEED * turbine.drivetrain.gear_ratio
    state = np.zeros(blades.n_blades * 9)
    stiffness = blades.stiffness + ROTOR_SPEED**2 * blades.centrifugal
    for b in range(blades.n_blades):
        state[b * 9] = 1.0  # flap 1 displacement [m]
        state[b * 9 + 2] = -stiffness[0] / blades.modal_mass[0]  # its own acceleration R/m
    loads = np.zeros(rotor_load_size(blades.n_blades))
    u, scratch, forces = np.zeros(4), np.zeros_like(x), np.zeros(tower.modal_mass.shape[0])
    inertia = 1.0 / linear.input_matrix[linear.rotor_speed_index, 0]
    participation = edge.n_blades * edge.participation
    tower_state = np.zeros(2 * tower.modal_mass.shape[0])
    azimuth, speeds, momenta = 0.0, [], []
    for _ in range(int(seconds / DT)):
        speed = x[drive.rotor_speed_index]
        rates = state.reshape(blades.n_blades, 3, 3)[:, :, 1]
        momenta.append(inertia * speed + participation * x[drive.edge_index + 1]
                       + np.sum(moment * rates))  # fmt: skip
        speeds.append(speed)
        u[:] = 0.0
        result = solve_interface(tower_state, state, (0.0, 0.0, 0.0, 0.0), loads, azimuth, speed,
                                 (tower, blades, held), forces, DT, rotor_speed_response(x, u, drive))  # fmt: skip
        u[0] = result[3]
        step_drivetrain(x, u, drive, scratch)
        step_blades(state, loads, azimuth, speed, result[4:], blades, DT)
        azimuth += speed * DT
    return np.array(speeds), np.array(momenta), moment


def test_the_twisted_flap_modes_turn_the_free_rotor_and_keep_its_angular_momentum():
    speeds, momenta, moment = free_rotor()
    # the flap 1 mode has an in-plane moment participation (12.4 t m for the NREL 5 MW's twist)
    assert moment[0] > 1e4
    np.testing.assert_allclose(momenta, momenta[0], rtol=1e-12, atol=0.0)
    # the rotor speed swings against the flap motion: 2 Σ T |q̇| / J ≈ 8e-3 rad/s peak to peak, more
    # (0.012) as the collective edge, in the drivetrain with the rotor, follows
    assert 5e-3 < np.ptp(speeds) < 2e-2


def test_without_the_coupling_the_flap_modes_angular_momentum_is_lost():
    speeds, momenta, _ = free_rotor(coupled=False)
    assert np.ptp(speeds) < 1e-12  # the rotor does not feel them
    assert np.ptp(momenta) / momenta[0] == pytest.approx(6e-3, rel=0.5)  # p swings by 2 Σ T |q̇|
