"""Build every room's parameter record and initial state for one case.

This is the only place that calls the rooms' builders together; each room builds its own record
from the validated turbine and case (``x_model(turbine, case, time_step)``), and the steady
operating point of the mean wind gives every initial state, so a run starts without transient.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dlcrunner.aero.blade_rotor import LOAD_LATERAL, LOAD_THRUST, LOAD_TILT, LOAD_YAW
from dlcrunner.aero.room import ROTOR_BEM, aero_initial_state, aero_model, aero_scratch_shape, azimuth_of, step_aero
from dlcrunner.config import SimulationCase, Turbine
from dlcrunner.control.frequency_support import inertia_constant
from dlcrunner.control.operating_curve import OperatingPoint, steady_point
from dlcrunner.control.room import control_initial_state, control_model, support_state_size
from dlcrunner.drivetrain import LinearDrivetrain
from dlcrunner.drivetrain.room import drivetrain_initial_state, drivetrain_model
from dlcrunner.errors import InputError
from dlcrunner.generator import electrical_power, generator_initial_state, generator_model
from dlcrunner.grid.power_system import grid_initial_state, grid_model, plant_model
from dlcrunner.simulation.state import KernelState, LoopSettings, Subsystems, stack_instances
from dlcrunner.structure.blade_hub import blade_weight_tilt
from dlcrunner.structure.blade_tower import blade_tower_coupling
from dlcrunner.structure.blades import blade_initial_state, blade_model, collective_edge, collective_edge_force
from dlcrunner.structure.tower import hub_roll_moment, tower_initial_state, tower_model
from dlcrunner.wind.inflow import wind_model

__all__ = ["KernelInputs", "check_controllable", "check_turbine", "kernel_inputs", "output_times"]


@dataclass(frozen=True)
class KernelInputs:
    """Everything the kernel needs, plus what was derived on the way (for metadata and checks)."""

    models: Subsystems
    initial_state: KernelState  # copied for each run: the loop updates its state in place
    settings: LoopSettings
    drivetrain_model: LinearDrivetrain
    operating_point: OperatingPoint
    inertia_constant: float  # [s]
    event_time: float  # [s] event time actually used (on the step grid)
    n_steps: int


def check_controllable(turbine: Turbine) -> None:
    """Raise ``ValueError`` with the reason when no controller can be designed for ``turbine``.

    A property of the turbine, not of a case (e.g. a torque law that never lets the rotor reach
    rated speed leaves too few region-3 points for the pitch schedule), so a campaign can refuse
    it as bad input before any job runs.
    """
    control_model(turbine, SimulationCase(wind_speed=turbine.control.cut_out_wind_speed), turbine.solver.time_step)


def check_turbine(turbine: Turbine, source: str) -> None:
    """Refuse, as bad input naming ``source``, a turbine no controller can be designed for (:func:`check_controllable`).

    Raises
    ------
    InputError
        Under the key ``control``, with the reason.
    """
    try:
        check_controllable(turbine)
    except ValueError as error:
        raise InputError(source, "control", f"the turbine cannot be controlled: {error}") from error


def initial_rotor_loads(rotor, rotor_state, wind, point, time_step) -> np.ndarray:
    """The rotor's loads at the operating ``point`` in the mean wind, rigid and at rest (for the static start) [SI]."""
    loads = np.zeros(rotor.n_loads)
    rates = np.zeros((rotor.blades.n_blades, 3))
    at_rest = (0.0, 0.0, 0.0, 0.0, 0.0)  # the tower top's velocities, rates and tilt
    step_aero(rotor, rotor_state.copy(), wind, 0, 1, point.rotor_speed, point.pitch, at_rest, rates,
              np.zeros((rotor.blades.n_blades, 2)), loads, time_step, np.zeros(aero_scratch_shape(rotor)))  # fmt: skip
    return loads


def output_times(turbine: Turbine, duration: float) -> np.ndarray:
    """Times of the samples the kernel writes for a run of ``duration``, as :func:`kernel_inputs` sets it up.

    Parameters
    ----------
    turbine : Turbine
        Its ``solver.time_step`` and ``solver.output_step`` [s].
    duration : float
        Simulated time [s].

    Returns
    -------
    numpy.ndarray
        ``k · n_out · Δt`` for ``k = 0 … ⌊n / n_out⌋``, with ``n = round(duration/Δt)`` steps and
        ``n_out = round(output_step/Δt)`` steps per sample [s].
    """
    dt = turbine.solver.time_step
    every = int(round(turbine.solver.output_step / dt))
    return np.arange(int(round(duration / dt)) // every + 1) * (every * dt)


def kernel_inputs(turbine: Turbine, case: SimulationCase) -> KernelInputs:
    """Build every room of ``turbine`` for ``case`` and their steady initial states.

    Raises
    ------
    ValueError
        When no steady operating point exists at the case's mean wind.
    """
    dt = turbine.solver.time_step
    n_steps = int(round(case.duration / dt))
    control = control_model(turbine, case, dt)  # first: a failed pitch design names its own reason
    point = steady_point(turbine, case.wind_speed, case.controller)
    blades, shapes = blade_model(turbine, case, dt)
    edge = collective_edge(blades, point.rotor_speed)
    drivetrain, linear_drivetrain = drivetrain_model(turbine, case, dt, edge)
    generator = generator_model(turbine, case, dt)
    grid = grid_model(turbine, case, dt)
    tower = tower_model(turbine, case, dt, drivetrain.added_roll_inertia)
    generator_speed = point.rotor_speed * turbine.drivetrain.gear_ratio
    generator_state = generator_initial_state(generator, point.generator_torque, generator_speed)
    plant = plant_model(turbine, electrical_power(generator_state, generator_speed, generator))
    rotor = aero_model(turbine, case, dt, *(shapes or (None, None)))
    wind = wind_model(turbine, case, dt)
    models = Subsystems(
        wind=wind,
        rotor=rotor,
        control=control,
        generator=generator,
        drivetrain=drivetrain,
        tower=tower,
        blades=blades,
        grid=grid,
        plant=plant,
        coupling=blade_tower_coupling(tower),
    )

    settle = turbine.solver.settle_time if rotor.model == ROTOR_BEM else 0.0  # the table rotor starts in equilibrium
    rotor_state = aero_initial_state(rotor, turbine, case.wind_speed, point.rotor_speed, point.pitch, settle)
    loads = initial_rotor_loads(rotor, rotor_state, wind, point, dt)
    thrust = loads[LOAD_THRUST] if rotor.model == ROTOR_BEM else point.thrust
    blade_state = blade_initial_state(blades, loads, azimuth_of(rotor_state), point.rotor_speed)
    edge_deflection = (
        0.0 if edge is None else collective_edge_force(loads, azimuth_of(rotor_state), blades) / edge.stiffness
    )
    x0 = drivetrain_initial_state(linear_drivetrain, point.rotor_speed, point.aero_torque, drivetrain, edge_deflection)
    instances = plant.n_instances
    roll = hub_roll_moment(tower, turbine.drivetrain.gear_ratio * point.generator_torque, loads[LOAD_YAW])
    state = KernelState(
        rotor=stack_instances(rotor_state, instances),
        control=stack_instances(control_initial_state(control, point, x0[drivetrain.generator_speed_index]), instances),
        support=stack_instances([0.0] * support_state_size(control), instances),
        generator=stack_instances(generator_state, instances),
        drivetrain=stack_instances(x0, instances),
        tower=stack_instances(
            tower_initial_state(
                tower, thrust, roll, loads[LOAD_TILT] + blade_weight_tilt(blade_state, blades), loads[LOAD_LATERAL]
            ),
            instances,
        ),
        grid=grid_initial_state(grid),
        blades=stack_instances(blade_state, instances),
    )
    settings = LoopSettings(
        time_step=dt,
        n_steps=n_steps,
        output_every=int(round(turbine.solver.output_step / dt)),
        settle_steps=int(round(settle / dt)),
    )
    return KernelInputs(
        models=models,
        initial_state=state,
        settings=settings,
        drivetrain_model=linear_drivetrain,
        operating_point=point,
        inertia_constant=inertia_constant(turbine),
        event_time=int(round(case.event_time / dt)) * dt,
        n_steps=n_steps,
    )
