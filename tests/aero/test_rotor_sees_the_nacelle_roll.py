"""The nacelle's roll turns the rotor in space: its elements see the roll rate added to the rotor's speed."""

import numpy as np

from dlcrunner.aero.blade_rotor import LOAD_THRUST, LOAD_TORQUE
from dlcrunner.aero.room import aero_scratch_shape, step_aero
from dlcrunner.config import SimulationCase
from dlcrunner.io.templates import load_turbine
from dlcrunner.simulation.setup import kernel_inputs


def test_a_roll_rate_acts_on_the_elements_as_that_much_more_rotor_speed():
    turbine = load_turbine("nrel_5mw", [("plant.n_turbines", 0)])
    inputs = kernel_inputs(turbine, SimulationCase.from_dict({"wind_speed": 9.0, "ti": 0.0, "duration": 1.0}))
    rotor, wind, point = inputs.models.rotor, inputs.models.wind, inputs.operating_point
    dt, roll = turbine.solver.time_step, 0.02  # [s], [rad/s]

    def loads(rotor_speed, roll_rate):
        out = np.zeros(rotor.n_loads)
        state = inputs.initial_state.rotor[0].copy()
        rates, flap = np.zeros((rotor.blades.n_blades, 3)), np.zeros((rotor.blades.n_blades, 2))
        step_aero(rotor, state, wind, 0, 1, rotor_speed, point.pitch, (0.0, 0.0, 0.0, roll_rate, 0.0), rates, flap, out,
                  dt, np.zeros(aero_scratch_shape(rotor)))  # fmt: skip
        return out

    turned = loads(point.rotor_speed, roll)
    spun = loads(point.rotor_speed + roll * rotor.blades.cos_tilt, 0.0)
    still = loads(point.rotor_speed, 0.0)
    for index in (LOAD_TORQUE, LOAD_THRUST):
        assert turned[index] == spun[index]  # the same element velocities, to the bit
        assert turned[index] != still[index]
