"""The settling of instances that start alike runs once: the same result, bit for bit, as settling each.

The kernel settles the plant's instances in the mean wind before t = 0; when they start alike
(the usual case) it settles the first alone and copies it to the others at t = 0
(:func:`dlcrunner.simulation.kernel._instances_alike`). Checked against the loop that settles every
instance, the kernel's own glue run by Python (``py_func``) with the shortcut switched off: the
channels and every room's final state must agree exactly, so nothing an instance carries through
the settling (its state, its drivetrain inputs, its power, its accelerations) is left out.
"""

import numpy as np

from dlcrunner.channels import CHANNEL_LAYOUT
from dlcrunner.config import SimulationCase
from dlcrunner.io.templates import load_turbine
from dlcrunner.simulation import kernel
from dlcrunner.simulation.setup import kernel_inputs

FULL_MODEL = [("rotor.model", "bem"), ("aero.dynamic_stall", "oye"), ("blade.flexible", True)]
CASE = {"wind_speed": 11.0, "ti": 0.12, "seed": 1, "duration": 1.0, "event_time": 0.2, "event_size": 0.08,
        "controller": "inertial", "gearbox": "4dof"}  # fmt: skip


def _run(inputs, monkeypatch=None):
    """Channels and final state of the kernel's glue (``py_func``) over 40 settling and 20 steps."""
    settings = inputs.settings._replace(n_steps=20, settle_steps=40)
    state = inputs.initial_state.copy()
    output, drivetrain_states, work = kernel._allocate(inputs.models, state, settings, CHANNEL_LAYOUT, False)
    code, _ = kernel._advance.py_func(inputs.models, state, settings, CHANNEL_LAYOUT, work, output, drivetrain_states)
    assert code == 0
    return output, drivetrain_states, state


def test_settling_the_first_instance_alone_is_settling_each(monkeypatch):
    inputs = kernel_inputs(load_turbine("nrel_5mw", FULL_MODEL), SimulationCase.from_dict(CASE))
    assert inputs.initial_state.rotor.shape[0] == 2  # the plant connected: the turbulent and the mean-wind instance
    _, _, work = kernel._allocate(inputs.models, inputs.initial_state, inputs.settings, CHANNEL_LAYOUT, False)
    assert kernel._instances_alike(inputs.initial_state, work, 2)  # so the shortcut is taken below
    output, drivetrain_states, state = _run(inputs)
    monkeypatch.setattr(kernel, "_instances_alike", lambda *arguments: False)
    each_output, each_drivetrain, each_state = _run(inputs)
    np.testing.assert_array_equal(output, each_output)
    np.testing.assert_array_equal(drivetrain_states, each_drivetrain)
    for name, block in state._asdict().items():
        np.testing.assert_array_equal(block, getattr(each_state, name), err_msg=name)
    # and the instances really differ after t = 0 (the turbulent one in the box), so the check sees instance 1
    assert not np.array_equal(state.rotor[0], state.rotor[1])
