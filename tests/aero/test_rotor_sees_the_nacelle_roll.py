"""The nacelle's roll turns the rotor in space: its elements see the roll rate added to the rotor's speed and,
through the shaft tilt, a yaw rate of the hub."""

import numpy as np
import pytest

from dlcrunner.aero.blade_rotor import LOAD_THRUST, LOAD_TORQUE, LOAD_YAW
from dlcrunner.aero.room import aero_scratch_shape, step_aero
from dlcrunner.config import SimulationCase
from dlcrunner.io.templates import load_turbine
from dlcrunner.simulation.setup import kernel_inputs

ROLL = 0.02  # [rad/s]


def _rotor(tilt):
    """``loads(rotor_speed, roll_rate)`` of one rotor step of the NREL 5 MW at 9 m/s, and the rotor's record."""
    turbine = load_turbine("nrel_5mw", [("plant.n_turbines", 0), ("rotor.shaft_tilt", tilt)])
    inputs = kernel_inputs(turbine, SimulationCase.from_dict({"wind_speed": 9.0, "ti": 0.0, "duration": 1.0}))
    rotor, wind, point = inputs.models.rotor, inputs.models.wind, inputs.operating_point

    def loads(rotor_speed, roll_rate):
        out = np.zeros(rotor.n_loads)
        state = inputs.initial_state.rotor[0].copy()
        rates, flap = np.zeros((rotor.blades.n_blades, 3)), np.zeros((rotor.blades.n_blades, 2))
        step_aero(rotor, state, wind, 0, 1, rotor_speed, point.pitch, (0.0, 0.0, 0.0, roll_rate, 0.0), rates, flap, out,
                  turbine.solver.time_step, np.zeros(aero_scratch_shape(rotor)))  # fmt: skip
        return out

    return loads, rotor, point.rotor_speed


def test_a_roll_rate_on_an_untilted_shaft_acts_on_the_elements_as_that_much_more_rotor_speed():
    loads, rotor, speed = _rotor(0.0)
    turned, spun, still = loads(speed, ROLL), loads(speed + ROLL, 0.0), loads(speed, 0.0)
    for index in (LOAD_TORQUE, LOAD_THRUST, LOAD_YAW):
        assert turned[index] == spun[index]  # the same element velocities, to the bit
    assert turned[LOAD_TORQUE] != still[LOAD_TORQUE]


def test_a_roll_rate_on_a_tilted_shaft_also_yaws_the_hub_and_its_yaw_moment_damps_that():
    loads, rotor, speed = _rotor(-5.0)
    turned, spun = loads(speed, ROLL), loads(speed + ROLL * rotor.blades.cos_tilt, 0.0)
    # the roll about the top's x axis is ω cos τ about the shaft and ω sin τ about the hub's z axis: the
    # elements at ±y move up- and downwind, so the yaw moment changes against the yaw rate (aerodynamic
    # damping) while the torque, whose changes at ±y cancel but for the rotor's asymmetry, changes little
    yawing = turned[LOAD_YAW] - spun[LOAD_YAW]
    assert yawing < 0.0
    assert abs(yawing) > 1e-3 * abs(spun[LOAD_YAW])
    assert turned[LOAD_TORQUE] == pytest.approx(spun[LOAD_TORQUE], rel=1e-3)
    # a damping: linear in the rate (the same steady inflow, a small perturbation)
    doubled = loads(speed, 2.0 * ROLL)[LOAD_YAW] - loads(speed + 2.0 * ROLL * rotor.blades.cos_tilt, 0.0)[LOAD_YAW]
    assert doubled == pytest.approx(2.0 * yawing, rel=0.02)
