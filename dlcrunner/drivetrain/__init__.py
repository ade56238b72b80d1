"""Linear torsional drivetrain models for the dlcrunner time loop.

The time loop integrates the drivetrain as ``x' = A x + B u`` with ``u`` held over each step,
stepping it exactly with :func:`dlcrunner.numerics.zero_order_hold`. The rotor aerodynamics and the generator are
outside: they provide ``u = [aerodynamic torque on the rotor [N m] (LSS), generator
electromagnetic torque [N m] (HSS, positive = braking)]``.

Models (see :data:`MODELS`): ``"rigid"`` (one inertia), ``"2dof"`` (rotor and generator side on
one equivalent shaft, the seed study's Eqs. 4-6) and ``"4dof"`` (rotor, gear stages A, B, C and
the generator on four shafts, the seed study's 4-DOF gearbox plus the rotor).
"""

from dlcrunner.drivetrain.analysis import Mode, modes, steady_generator_torque, steady_state
from dlcrunner.drivetrain.models import (
    INPUT_NAMES,
    MODELS,
    SHAFT_NAMES,
    LinearDrivetrain,
    LumpedInertia,
    TorsionalSpring,
    build_drivetrain,
    two_inertia_equivalents,
)
from dlcrunner.drivetrain.parameters import DrivetrainParameters

__all__ = [
    "INPUT_NAMES",
    "MODELS",
    "SHAFT_NAMES",
    "DrivetrainParameters",
    "LinearDrivetrain",
    "LumpedInertia",
    "Mode",
    "TorsionalSpring",
    "build_drivetrain",
    "modes",
    "steady_generator_torque",
    "steady_state",
    "two_inertia_equivalents",
]
