"""The step's table of blade azimuth sines and cosines gives the blade room what its azimuth gives.

The time loop takes each blade's ``sin ψ_b``, ``cos ψ_b`` at the step start and end once
(:func:`dlcrunner.structure.blade_angles.blade_angles_of`) and hands the table to the blade room's
functions in place of blade 1's azimuth; checked here against the float azimuth: the table's
entries against ``math.sin``/``math.cos`` of ``ψ + 2π b/B`` and ``(ψ + Ω Δt) + 2π b/B`` (blade 1's
exactly, the others' by the angle sum within the rounding of the direct argument ``ψ + 2π b/B``
itself, an ulp of numbers below 8 rad), and every
function the loop calls with it (weight moment, collective edge force, centrifugal tilt, the
interface response, one blade step) giving the same result, on a twisted flexible NREL 5 MW
blade state away from equilibrium.
"""

import math

import numpy as np
import pytest

from dlcrunner.aero.blade_rotor import rotor_load_size
from dlcrunner.io.templates import load_turbine
from dlcrunner.structure.blade_angles import ANGLE_COLUMNS, blade_angles_of
from dlcrunner.structure.blades import (
    blade_centrifugal_tilt,
    blade_interface_response,
    blade_model,
    collective_edge_force,
    edge_gravity_torque,
    step_blades,
)

AZIMUTH, ROTOR_SPEED, DT = 2.3, 1.2, 0.01  # [rad], [rad/s], [s]


@pytest.fixture(scope="module")
def case():
    blades, _ = blade_model(load_turbine("nrel_5mw", [("rotor.model", "bem"), ("blade.flexible", True)]))
    assert blades.flexible and np.any(blades.rotation_participation != 0.0)  # twisted: every mode both ways
    generator = np.random.default_rng(19)
    state = generator.normal(0.0, 0.2, blades.n_blades * 9)
    loads = generator.normal(0.0, 2e4, rotor_load_size(blades.n_blades))
    angles = np.zeros((blades.n_blades, ANGLE_COLUMNS))
    blade_angles_of(AZIMUTH, ROTOR_SPEED, blades, DT, angles)
    return blades, state, loads, angles


def test_the_table_holds_each_blades_sine_and_cosine_at_the_step_start_and_end(case):
    blades, _, _, angles = case
    for b in range(blades.n_blades):
        psi = AZIMUTH + 2.0 * math.pi * b / blades.n_blades
        psi_end = (AZIMUTH + ROTOR_SPEED * DT) + 2.0 * math.pi * b / blades.n_blades
        direct = (math.sin(psi), math.cos(psi), math.sin(psi_end), math.cos(psi_end))
        if b == 0:
            assert tuple(angles[b]) == direct
        else:
            np.testing.assert_allclose(angles[b], direct, rtol=0.0, atol=np.spacing(8.0))
    assert np.any(angles[1:] != 0.0)


def test_the_blade_rooms_functions_give_the_same_with_the_table(case):
    blades, state, loads, angles = case
    assert edge_gravity_torque(state, 0.05, angles, blades) == edge_gravity_torque(state, 0.05, AZIMUTH, blades)
    assert collective_edge_force(loads, angles, blades) == collective_edge_force(loads, AZIMUTH, blades)
    tilt = blade_centrifugal_tilt(state, AZIMUTH, ROTOR_SPEED, blades)
    assert blade_centrifugal_tilt(state, angles, ROTOR_SPEED, blades) == tilt
    assert blade_interface_response(state, loads, angles, ROTOR_SPEED, blades, DT) == blade_interface_response(
        state, loads, AZIMUTH, ROTOR_SPEED, blades, DT
    )
    with_table, with_azimuth = state.copy(), state.copy()
    change = (0.01, -0.002, 0.003, 1e-4)
    step_blades(with_table, loads, angles, ROTOR_SPEED, change, blades, DT)
    step_blades(with_azimuth, loads, AZIMUTH, ROTOR_SPEED, change, blades, DT)
    np.testing.assert_array_equal(with_table, with_azimuth)
    assert not np.array_equal(with_table, state)  # the step moved the modes
