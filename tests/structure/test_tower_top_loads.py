"""Tower-top loads from the rotor-nacelle assembly's equilibrium, and the base moments consistent with them."""

import math

import numpy as np
import pytest

from dlcrunner.io.templates import load_turbine
from dlcrunner.structure.rna import rotor_nacelle_body
from dlcrunner.structure.tower import (
    BASE_MX,
    BASE_MY,
    FORE_AFT,
    TOP_FX,
    TOP_FY,
    TOP_FZ,
    TOP_MX,
    TOP_MY,
    hub_roll_moment,
    tower_initial_state,
    tower_model,
    tower_top_loads,
)
from dlcrunner.structure.tower_modes import GRAVITY, tower_mode_pair

G = GRAVITY


@pytest.fixture(scope="module")
def five_mw():
    turbine = load_turbine("nrel_5mw")
    return turbine, tower_model(turbine, None, turbine.solver.time_step)


def test_rna_is_the_tower_top_mass_with_its_centre_upwind_as_published():
    turbine = load_turbine("nrel_5mw")
    body = rotor_nacelle_body(turbine)
    assert body.mass == pytest.approx(turbine.tower.top_mass, rel=1e-12)
    # NREL's BModes tower input of the 5 MW: tip mass centre cm_loc = −0.4138 m (tests/data/PROVENANCE.md)
    assert body.centre_of_mass[0] == pytest.approx(-0.4138, abs=0.015)
    # the rotor apex: OverHang −5.0191 m along the shaft tilted 5° (upwind end up), hub height 90 m
    assert body.apex[0] == pytest.approx(-5.0191 * math.cos(math.radians(5.0)), abs=1e-6)
    assert body.apex[1] == pytest.approx(90.0 - turbine.tower.height, abs=1e-9)


def _rest(tower, thrust=0.0, tilt=0.0, lateral=0.0, roll=0.0):
    state = tower_initial_state(tower, thrust, roll, tilt, lateral)
    return state, tower_top_loads(state, thrust, tilt, lateral, roll, tower, np.empty(tower.modal_mass.shape[0]))


def _top(state, tower):
    """Top displacements and rotations (fa, θ_y, ss, θ_x) from the mode shapes [m], [rad]."""
    q = state[0::2]
    fa = tower.direction == FORE_AFT
    return (np.sum(tower.top_shape[fa] * q[fa]), np.sum(tower.top_slope[fa] * q[fa]),
            np.sum(tower.top_shape[~fa] * q[~fa]), np.sum(tower.top_slope[~fa] * q[~fa]))  # fmt: skip


def test_top_loads_at_rest_are_the_hand_calculation_of_the_rna_statics(five_mw):
    turbine, tower = five_mw
    body = rotor_nacelle_body(turbine)
    thrust, tilt, lateral, roll = 700e3, 1.5e6, 40e3, 4.2e6
    state, loads = _rest(tower, thrust, tilt, lateral, roll)
    u_fa, theta_y, u_ss, theta_x = _top(state, tower)
    tau = math.radians(turbine.rotor.shaft_tilt)
    (x_h, z_h), m = body.apex, body.mass
    assert loads[TOP_FX] == pytest.approx(thrust * math.cos(tau) + m * G * theta_y, rel=1e-12)
    assert loads[TOP_FY] == pytest.approx(lateral - m * G * theta_x, rel=1e-12)
    assert loads[TOP_FZ] == pytest.approx(thrust * math.sin(tau) - m * G, rel=1e-12)
    # roll: the drivetrain's reaction about the tilted shaft, the lateral force's arm, the raised weight's P-Δ
    assert loads[TOP_MX] == pytest.approx(roll * math.cos(tau) - z_h * lateral + G * body.first_moment_z * theta_x,
                                          rel=1e-9)  # fmt: skip
    # tilt: the rotor's moment, the thrust's arm about the yaw bearing (apex up and upwind), the weight's offset
    my = (tilt + z_h * thrust * math.cos(tau) - x_h * thrust * math.sin(tau)
          + G * (body.first_moment_x + body.first_moment_z * theta_y))  # fmt: skip
    assert loads[TOP_MY] == pytest.approx(my, rel=1e-9)
    assert G * body.first_moment_x == pytest.approx(-1.39e6, rel=0.02)  # the 5 MW's 349 t, 0.405 m upwind


def test_base_moment_is_the_top_load_carried_down_plus_the_towers_own_weight(five_mw):
    turbine, tower = five_mw
    thrust, tilt, lateral, roll = 700e3, 1.5e6, 40e3, 4.2e6
    state, loads = _rest(tower, thrust, tilt, lateral, roll)
    u_fa, theta_y, u_ss, theta_x = _top(state, tower)
    m, h = tower.rna_mass, turbine.tower.height
    # the tower's own displaced weight, from its mass distribution and the deflected shape (independent sums)
    q = state[0::2]
    weight = {}
    for direction, offset in (("fore_aft", 0), ("side_side", 2)):
        modes = tower_mode_pair(turbine.tower, turbine.tower.top_mass, direction)
        z = modes[0].height
        deflection = sum(q[offset + j] * modes[j].shape for j in range(2))
        mu = np.interp(z, np.asarray(turbine.tower.station_fraction) * h, turbine.tower.mass_density)
        element = 0.5 * (mu[1:] + mu[:-1]) * np.diff(z)
        nodal = np.zeros_like(z)
        nodal[:-1] += 0.5 * element
        nodal[1:] += 0.5 * element
        weight[direction] = G * np.sum(nodal * deflection)
    fx_base, fy_base = loads[TOP_FX] - m * G * theta_y, loads[TOP_FY] + m * G * theta_x
    expected_my = loads[TOP_MY] + h * fx_base - u_fa * loads[TOP_FZ] + weight["fore_aft"]
    expected_mx = loads[TOP_MX] - h * fy_base - u_ss * loads[TOP_FZ] + weight["side_side"]
    assert loads[BASE_MY] == pytest.approx(expected_my, rel=2e-3)  # lumping of the distributed weight
    assert loads[BASE_MX] == pytest.approx(expected_mx, rel=2e-3)


def test_a_lateral_force_alone_bends_the_base_by_its_arm_to_the_hub(five_mw):
    turbine, tower = five_mw
    lateral = 100e3
    _, loads = _rest(tower, lateral=lateral)
    # the base sees −F_y h_hub (a force towards +y rolls the tower about −x), plus a small P-Δ
    assert loads[BASE_MX] == pytest.approx(-lateral * turbine.rotor.hub_height, rel=0.05)
    # a roll moment alone reaches the base whole, amplified by the weight of the displaced top (P-Δ, ~5 %)
    _, loads = _rest(tower, roll=1e6)
    arm = 1e6 * math.cos(math.radians(turbine.rotor.shaft_tilt))
    assert arm < loads[BASE_MX] < 1.08 * arm


def test_the_weight_offset_leans_the_tower_upwind_at_rest(five_mw):
    turbine, tower = five_mw
    state, loads = _rest(tower)
    u_fa, theta_y, _, _ = _top(state, tower)
    assert u_fa < 0.0 and theta_y < 0.0  # the 5 MW's rotor-nacelle centre of mass is upwind
    assert loads[TOP_MY] == pytest.approx(G * (tower.rna_first_moment_x + tower.rna_first_moment_z * theta_y))


def test_rna_roll_inertia_leaves_the_rotors_spin_to_the_drivetrain():
    # zero tilt and cone: the blades' particles about the top's x axis are their spin about the shaft plus the
    # rotor's mass at the apex height; the spin is the drivetrain's, so what stays is m z² of the lumped bodies
    turbine = load_turbine("nrel_5mw", [("rotor.shaft_tilt", 0.0), ("rotor.precone", 0.0)])
    body = rotor_nacelle_body(turbine)
    z_apex = body.apex[1]
    nacelle_mass = turbine.tower.top_mass - turbine.rotor.mass
    expected = turbine.rotor.mass * z_apex**2 + nacelle_mass * turbine.tower.nacelle_cm_height**2
    assert body.roll_inertia == pytest.approx(expected, rel=1e-9)


def test_the_raised_centre_of_mass_softens_the_modes_by_its_weight(five_mw):
    turbine, tower = five_mw
    body = rotor_nacelle_body(turbine)
    slope = tower.top_slope
    same = tower.direction[:, None] == tower.direction[None, :]
    expected = np.diag(tower.modal_stiffness) - GRAVITY * body.first_moment_z * np.outer(slope, slope) * same
    np.testing.assert_allclose(tower.stiffness_matrix, expected, rtol=1e-12, atol=1e-9)


def test_the_rotor_sees_the_hub_move_with_the_top_s_rotation(five_mw):
    from dlcrunner.structure.tower import tower_top_velocity

    _, tower = five_mw
    state = np.zeros(tower.modal_mass.shape[0] * 2)
    fa = np.flatnonzero(tower.direction == FORE_AFT)
    # a pure tilt rate: the two fore-aft modes' rates chosen so that the top's own velocity is zero
    rates = np.linalg.solve(np.array([tower.top_shape[fa], tower.top_slope[fa]]), [0.0, 0.01])
    state[2 * fa + 1] = rates
    v_fa, v_ss, tilt_rate, roll_rate, _ = tower_top_velocity(state, tower)
    assert tilt_rate == pytest.approx(0.01) and roll_rate == 0.0 and v_ss == 0.0
    assert v_fa == pytest.approx(tower.shaft_height * 0.01, rel=1e-12)  # the apex above the top moves downwind


def test_a_yaw_moment_at_the_hub_rolls_the_top_through_the_shaft_tilt(five_mw):
    turbine, tower = five_mw
    body = rotor_nacelle_body(turbine)
    reaction, yaw = 2.0e6, 1.0e6  # [N m] about the shaft, about the hub's z axis (0, 0, 1) turned by the tilt
    state, loads = _rest(tower, roll=hub_roll_moment(tower, reaction, yaw))
    _, _, _, theta_x = _top(state, tower)
    tau = math.radians(turbine.rotor.shaft_tilt)  # ElastoDyn's −5°: the hub's z axis leans downwind
    shaft, normal = np.array([math.cos(tau), 0.0, math.sin(tau)]), np.array([-math.sin(tau), 0.0, math.cos(tau)])
    moment = reaction * shaft + yaw * normal  # in the tower-top frame
    assert loads[TOP_MX] == pytest.approx(moment[0] + G * body.first_moment_z * theta_x, rel=1e-9)
    assert moment[0] - reaction * math.cos(tau) == pytest.approx(0.0872 * yaw, rel=1e-3)  # sin 5° of the yaw moment
    # the tilt moment is the hub's y axis, the top's: the yaw moment leaves it alone
    assert loads[TOP_MY] == pytest.approx(_rest(tower, roll=reaction)[1][TOP_MY], rel=1e-9)


def test_a_yaw_moment_at_the_hub_of_an_untilted_shaft_does_not_roll_the_top():
    turbine = load_turbine("nrel_5mw", [("rotor.shaft_tilt", 0.0)])
    tower = tower_model(turbine, None, turbine.solver.time_step)
    assert hub_roll_moment(tower, 2.0e6, 1.0e6) == 2.0e6
