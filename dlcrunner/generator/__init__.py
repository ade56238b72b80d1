"""The generator room of the time loop: electromagnetic torque and electrical power.

Generator models are chosen from :data:`GENERATOR_MODELS` (one today: the converter's
first-order torque lag of :mod:`.torque_lag`; the reduced-order DFIG comes next). Each model
module follows the kernel-room contract: a parameter record, a builder from the validated turbine
and case, its initial state, and numba step/output functions.
"""

from dlcrunner.generator.models import GENERATOR_MODELS, generator_model
from dlcrunner.generator.torque_lag import (
    GENERATOR_STATE_SIZE,
    GENERATOR_TORQUE,
    GeneratorModel,
    electrical_power,
    generator_initial_state,
    generator_status,
    generator_torque_of,
    step_generator,
    write_generator_channels,
)

__all__ = [
    "GENERATOR_MODELS",
    "GENERATOR_STATE_SIZE",
    "GENERATOR_TORQUE",
    "GeneratorModel",
    "electrical_power",
    "generator_initial_state",
    "generator_model",
    "generator_status",
    "generator_torque_of",
    "step_generator",
    "write_generator_channels",
]
