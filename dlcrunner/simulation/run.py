"""Run one simulation case: wind series, kernel, channels in their written units."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from dlcrunner import __version__, status
from dlcrunner.channels import CHANNEL_LAYOUT, CHANNELS
from dlcrunner.config import SimulationCase, Turbine
from dlcrunner.errors import SimulationError
from dlcrunner.simulation.kernel import simulate_loop, simulate_loop_recording
from dlcrunner.simulation.setup import KernelInputs, kernel_inputs
from dlcrunner.wind.turbulence import turbulence_sigma


@dataclass(frozen=True)
class SimulationResult:
    """Channels of one simulation in their written units (see ``dlcrunner.channels``)."""

    channels: dict[str, np.ndarray]
    units: dict[str, str]
    case: dict[str, Any]
    derived: dict[str, Any] = field(default_factory=dict)
    drivetrain_states: np.ndarray | None = None  # (n_samples, n_states) SI, in memory only (not written)

    def metadata(self) -> dict[str, Any]:
        """Everything needed to reproduce and interpret the series."""
        return {"units": self.units, "case": self.case, "derived": self.derived, "dlcrunner_version": __version__}


def run_kernel(inputs: KernelInputs):
    """Run the compiled loop from a fresh copy of the initial state.

    Returns ``(output, drivetrain_states, status, failed_step)``, see
    :func:`dlcrunner.simulation.kernel.simulate_loop`.
    """
    return simulate_loop(inputs.models, inputs.initial_state.copy(), inputs.settings, CHANNEL_LAYOUT)


def run_kernel_recording(inputs: KernelInputs):
    """:func:`run_kernel` with the step record of the turbulent turbine (for energy bookkeeping).

    Returns ``(output, drivetrain_states, status, failed_step, record)``, see
    :func:`dlcrunner.simulation.kernel.simulate_loop_recording`.
    """
    return simulate_loop_recording(inputs.models, inputs.initial_state.copy(), inputs.settings, CHANNEL_LAYOUT)


def simulate(turbine: Turbine, case: SimulationCase) -> SimulationResult:
    """Simulate ``case`` on ``turbine``.

    Raises
    ------
    SimulationError
        When no steady starting point exists or the simulation diverges; the message names the
        time and the reason.
    """
    try:
        inputs = kernel_inputs(turbine, case)
    except ValueError as error:
        raise SimulationError(str(error)) from error
    output, drivetrain_states, code, failed_step = run_kernel(inputs)
    if code != status.OK:
        time = failed_step * turbine.solver.time_step
        raise SimulationError(f"simulation diverged at t = {time:.3f} s: {status.TEXT.get(code, code)}")
    channels = {c.name: output[:, getattr(CHANNEL_LAYOUT, c.name)] * c.scale for c in CHANNELS}
    point = inputs.operating_point
    pitch = inputs.models.control.pitch
    derived = {
        "inertia_constant_H_wt": inputs.inertia_constant,
        "event_time_used": inputs.event_time,
        "turbulence_sigma": turbulence_sigma(turbine, case),
        "pitch_schedule": {
            "pitch_deg": np.degrees(pitch.schedule_pitch).tolist(),
            "proportional_gain": (pitch.proportional_numerator / -pitch.schedule_sensitivity).tolist(),
            "integral_gain": (pitch.integral_numerator / -pitch.schedule_sensitivity).tolist(),
        },
        "initial_operating_point": {
            "rotor_speed_rpm": point.rotor_speed * 30.0 / math.pi,
            "pitch_deg": math.degrees(point.pitch),
            "region": point.region,
        },
        "turbine": turbine.meta.name,
    }
    return SimulationResult(
        channels=channels,
        units={c.name: c.unit for c in CHANNELS},
        case={"turbine": turbine.to_dict(), **case.to_dict()},
        derived=derived,
        drivetrain_states=drivetrain_states,
    )


__all__ = ["SimulationResult", "run_kernel", "run_kernel_recording", "simulate"]
