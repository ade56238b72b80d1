"""The coupled time loop: glue that calls the rooms in a fixed order, nothing else.

One fixed mechanical step ``Δt`` with non-iterative coupling (each room sees the others' outputs
at the start of the step, as in the study's co-simulation, Sec. II). For every turbine instance
(0: turbulent wind, 1: the plant's mean-wind companion, :mod:`dlcrunner.grid.power_system`):

1. **rotor** (:mod:`dlcrunner.aero.room`): aerodynamic loads at the current azimuth, rotor
   speed and pitch, each blade element sampling the **wind** room's field
   (:mod:`dlcrunner.wind.inflow`) less the tower top's and the blades' own velocities; the
   rotor's induction and stall states advance over the step;
2. **control** (:mod:`dlcrunner.control.room`): generator-speed filter, the support filter
   stepped with a first-order hold of the grid frequency, torque law plus frequency support,
   gain-scheduled PI pitch and servo;
3. **generator** (:mod:`dlcrunner.generator`): its electrical sub-steps towards the demand; the
   drivetrain receives the sub-steps' mean torque (multirate);
4. outputs of the turbulent instance at the start of the step, each room writing its channels;
5. **drivetrain** (:mod:`dlcrunner.drivetrain.room`): exact zero-order-hold step with
   ``u = [aerodynamic torque + the edge-deflected blades' weight moment, generator torque,
   collective edge force, the nacelle's roll acceleration]`` (its speeds are relative to the
   nacelle, which the tower top's roll turns in space);
6. **tower** (:mod:`dlcrunner.structure.tower`): exact step of its fore-aft and side-to-side
   modes, with the rotor-nacelle assembly as a rigid body on top, under the rotor's thrust,
   tilt moment and lateral force, the weight and the drivetrain's roll reaction (the
   angular-momentum balance of everything turning relative to the nacelle,
   :func:`dlcrunner.drivetrain.room.nacelle_roll_moment`) with the hub's yaw moment, which the
   shaft tilt turns into roll (:func:`dlcrunner.structure.tower.hub_roll_moment`); its top velocities enter the rotor's
   relative wind at the next step (aerodynamic damping);
7. **blades** (:mod:`dlcrunner.structure.blades`): their modes under the rotor's loads and the
   tower top's motion; blades and tower are coupled through the mass matrix and solved together
   once per step (:func:`dlcrunner.structure.blade_tower.solve_interface`: the blades' impulse on
   the hub, held over the tower's step, and the interface's velocity change the blades receive);
8. the new pitch and azimuth take effect; the rooms' divergence checks.

Then, once per step, the **grid** (:mod:`dlcrunner.grid.power_system`): the plant's power from
the instances and an exact zero-order-hold step of the frequency model with the event.

Before ``t = 0`` the turbines may **settle** (``settings.settle_steps``, the per-blade rotor's
``solver.settle_time``): the same steps in the mean wind with the grid held at nominal, no
output, so the run starts from the sheared, tilted equilibrium of the rotor; the plant's power
at the end of the settling is the grid's reference (its delta variables' zero). Instances that
start alike stay alike through the settling (every one in the mean wind, the same arithmetic), so
the first is settled alone and copied to the others at ``t = 0`` (:func:`_instances_alike`): the
same result, bit for bit, for the cost of one instance's settling.

Everything here is numba-compiled, takes arrays, floats and named tuples, and has no I/O.
Channels are addressed by glossary name (``channels.lss_torque``, :data:`dlcrunner.channels.CHANNEL_LAYOUT`).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from dlcrunner import status
from dlcrunner.aero.blade_rotor import LOAD_LATERAL, LOAD_THRUST, LOAD_TILT, LOAD_TORQUE, LOAD_YAW, SCRATCH_ROWS
from dlcrunner.aero.room import aim_azimuth, azimuth_of, step_aero, step_azimuth, write_aero_channels
from dlcrunner.control.room import advance_control, control_status, pitch_of, step_control, write_control_channels
from dlcrunner.drivetrain.room import (
    collective_edge_of,
    drivetrain_status,
    generator_speed_of,
    nacelle_roll_moment,
    rotor_speed_of,
    rotor_speed_response,
    step_drivetrain,
    write_drivetrain_channels,
)
from dlcrunner.generator import (
    electrical_power,
    generator_status,
    step_generator,
    write_generator_channels,
)
from dlcrunner.grid.power_system import frequency_deviation, grid_status, plant_power, step_grid, write_grid_channels
from dlcrunner.simulation.recording import record_step, record_width
from dlcrunner.structure.blade_angles import ANGLE_COLUMNS, blade_angles_of
from dlcrunner.structure.blade_channels import blade_status, write_blade_channels
from dlcrunner.structure.blade_hub import blade_hub_yaw, blade_weight_tilt
from dlcrunner.structure.blade_tower import solve_interface
from dlcrunner.structure.blades import (
    blade_centrifugal_tilt,
    blade_flap_deflections_of,
    blade_rates_of,
    collective_edge_force,
    edge_gravity_torque,
    step_blades,
)
from dlcrunner.structure.tower import (
    hub_roll_moment,
    step_tower,
    tower_status,
    tower_top_acceleration,
    tower_top_velocity,
    write_tower_channels,
)

__all__ = ["CONTRACT", "Workspace", "simulate_loop", "simulate_loop_recording"]

CONTRACT = {"contract"}
"""The time loop's fastmath flags: fused multiply-add only (LLVM ``contract``), no ``nnan``/``ninf``,
no reassociation, no approximate functions (about 12 % faster for the per-blade rotor)."""


class Workspace(NamedTuple):
    """Work arrays of the time loop, allocated once per run."""

    inputs: np.ndarray  # drivetrain inputs of each instance (drivetrain.room.INPUT_NAMES), (n_instances, 4)
    turbine_power: np.ndarray  # [W] electrical power of each instance at the step start
    drivetrain: np.ndarray  # scratch of the drivetrain state's size
    tower: np.ndarray  # scratch of the tower state's size
    tower_inputs: np.ndarray  # generalised forces of the tower modes [N]
    tower_forces: np.ndarray  # scratch of the tower modes' number, for its channels
    loads: np.ndarray  # the rotor's loads of one instance (aero.room layout) [N], [N m]
    rotor: np.ndarray  # the rotor step's work array (aero.room.aero_scratch_shape)
    blade_rates: np.ndarray  # blade modal velocities (n_blades, 3) [m/s]
    blade_flap: np.ndarray  # blade flap modal displacements (n_blades, 2) [m]
    blade_angles: np.ndarray  # the blades' azimuth sines and cosines of the step (structure.blade_angles) [-]
    accelerations: np.ndarray  # per instance: rotor [rad/s^2] and collective edge [m/s^2] over the last step
    support: np.ndarray  # scratch of the support filter's size
    grid: np.ndarray  # scratch of the grid state's size
    record: np.ndarray  # (n_out, width) the step record of instance 0 (recording.py); (0, 0): none


@njit(cache=True)
def simulate_loop(models, state, settings, channels):
    """Run the coupled time loop.

    Parameters
    ----------
    models : Subsystems
        Every room's parameter record [SI].
    state : KernelState
        Initial state, advanced in place to the final one [SI].
    settings : LoopSettings
        Time grid [-].
    channels : ChannelLayout
        Output column of each glossary channel [-].

    Returns
    -------
    output : ndarray, shape (n_out, n_channels)
        Channels in SI at the ``channels`` columns, every ``output_every`` steps; rows after a
        failure are left as NaN.
    drivetrain_states : ndarray, shape (n_out, n_states)
        The turbulent turbine's drivetrain state at the same samples (speeds [rad/s], twists
        [rad], in the model's ``state_names`` order), e.g. for its energy.
    code : int
        ``status.OK`` or the reason of the failure (:mod:`dlcrunner.status`).
    failed_step : int
        Step at which the simulation failed (-1 when it did not).
    """
    output, drivetrain_states, work = _allocate(models, state, settings, channels, False)
    code, failed_step = _advance(models, state, settings, channels, work, output, drivetrain_states)
    return output, drivetrain_states, code, failed_step


@njit(cache=True)
def simulate_loop_recording(models, state, settings, channels):
    """:func:`simulate_loop` that also returns the step record of the turbulent turbine.

    Returns
    -------
    output, drivetrain_states, code, failed_step
        As :func:`simulate_loop`.
    record : ndarray, shape (n_out, width)
        At each output sample, the states at the start of the step and the loads exchanged over
        it (:func:`dlcrunner.simulation.recording.record_layout`) [SI].
    """
    output, drivetrain_states, work = _allocate(models, state, settings, channels, True)
    code, failed_step = _advance(models, state, settings, channels, work, output, drivetrain_states)
    return output, drivetrain_states, code, failed_step, work.record


@njit(cache=True)
def _allocate(models, state, settings, channels, recording):
    """Output arrays and the loop's workspace (with the step record when ``recording``)."""
    n_out = settings.n_steps // settings.output_every + 1
    n_instances = state.drivetrain.shape[0]
    output = np.full((n_out, len(channels)), np.nan)
    drivetrain_states = np.full((n_out, models.drivetrain.n_mechanical), np.nan)
    n_tower_modes = state.tower.shape[1] // 2
    width = record_width(state.drivetrain.shape[1], state.tower.shape[1], state.blades.shape[1], models.rotor.n_loads)
    work = Workspace(
        inputs=np.zeros((n_instances, 4)),
        turbine_power=np.zeros(n_instances),
        drivetrain=np.empty(state.drivetrain.shape[1]),
        tower=np.empty(state.tower.shape[1]),
        tower_inputs=np.empty(n_tower_modes),
        tower_forces=np.empty(n_tower_modes),
        loads=np.zeros(models.rotor.n_loads),
        rotor=np.zeros((SCRATCH_ROWS, models.rotor.blades.n_blades * models.rotor.blades.radius.shape[0])),
        blade_rates=np.zeros((models.blades.n_blades, 3)),
        blade_flap=np.zeros((models.blades.n_blades, 2)),
        blade_angles=np.zeros((models.blades.n_blades, ANGLE_COLUMNS)),
        accelerations=np.zeros((n_instances, 2)),
        support=np.empty(state.support.shape[1]),
        grid=np.empty(state.grid.shape[0]),
        record=np.full((n_out, width), np.nan) if recording else np.zeros((0, 0)),
    )
    return output, drivetrain_states, work


@njit(cache=True, inline="always")
def _rows_alike(block, n_instances):
    """Whether every instance's row of the per-instance ``block`` equals the first's (exactly; NaN: no)."""
    for k in range(1, n_instances):
        for i in range(block.shape[1]):
            if not block[k, i] == block[0, i]:
                return False
    return True


@njit(cache=True, inline="always")
def _instances_alike(state, work, n_instances):
    """Whether every instance starts as the first: its state in every room and its loop inputs."""
    return (_rows_alike(state.rotor, n_instances) and _rows_alike(state.control, n_instances)
            and _rows_alike(state.support, n_instances) and _rows_alike(state.generator, n_instances)
            and _rows_alike(state.drivetrain, n_instances) and _rows_alike(state.tower, n_instances)
            and _rows_alike(state.blades, n_instances) and _rows_alike(work.inputs, n_instances)
            and _rows_alike(work.accelerations, n_instances))  # fmt: skip


@njit(cache=True, inline="always")
def _copy_first_row(block, n_instances):
    for k in range(1, n_instances):
        for i in range(block.shape[1]):
            block[k, i] = block[0, i]


@njit(cache=True, inline="always")
def _copy_first_instance(state, work, n_instances):
    """Every instance's state and loop inputs from the first's (the end of a settling run alone)."""
    _copy_first_row(state.rotor, n_instances)
    _copy_first_row(state.control, n_instances)
    _copy_first_row(state.support, n_instances)
    _copy_first_row(state.generator, n_instances)
    _copy_first_row(state.drivetrain, n_instances)
    _copy_first_row(state.tower, n_instances)
    _copy_first_row(state.blades, n_instances)
    _copy_first_row(work.inputs, n_instances)
    _copy_first_row(work.accelerations, n_instances)
    for k in range(1, n_instances):
        work.turbine_power[k] = work.turbine_power[0]


@njit(cache=True, _nrt=False, fastmath=CONTRACT)
def _advance(models, state, settings, channels, work, output, drivetrain_states):
    """The time loop proper, compiled without reference counting.

    Every room function is inlined here (``inline="always"``) and none allocates; compiling this
    loop without numba's reference-counted memory management (``_nrt=False``) removes the atomic
    reference-count updates that each use of an array held in a parameter record would otherwise
    cost per step (they made the loop 2–3 times slower). Steps ``n < 0`` are the settling phase.
    Returns ``(code, failed_step)``.

    Its only floating-point licence is :data:`CONTRACT`: a product and a sum may be fused into
    one instruction (rounded once, so more accurate, not less); NaN and infinity keep their IEEE
    meaning, so the rooms' status checks still see a diverged state.
    """
    dt = settings.time_step
    n_steps = settings.n_steps
    n_instances = state.drivetrain.shape[0]
    inputs = work.inputs  # drivetrain inputs: aerodynamic and generator torque [N m]
    turbine_power = work.turbine_power  # electrical power at the start of the step [W]
    scratch_drive, scratch_filter, scratch_grid = work.drivetrain, work.support, work.grid
    scratch_tower, tower_inputs, tower_forces = work.tower, work.tower_inputs, work.tower_forces
    loads, blade_rates, accelerations, rotor_scratch = work.loads, work.blade_rates, work.accelerations, work.rotor
    blade_flap, angles = work.blade_flap, work.blade_angles
    previous_deviation = 0.0
    reference_power = models.plant.initial_power
    # the blocks and records as locals, once: the loop below then works on plain arrays
    wind, rotor, control, generator = models.wind, models.rotor, models.control, models.generator
    drivetrain, tower, blades, grid, plant = models.drivetrain, models.tower, models.blades, models.grid, models.plant
    coupling = models.coupling
    rotor_state, control_state, support_state = state.rotor, state.control, state.support
    generator_state, drivetrain_state, grid_state = state.generator, state.drivetrain, state.grid
    tower_state, blade_state = state.tower, state.blades
    # the settling of instances that start alike: the first alone, copied to the others at t = 0
    settle_first = settings.settle_steps > 0 and n_instances > 1 and _instances_alike(state, work, n_instances)

    for n in range(-settings.settle_steps, n_steps + 1):
        settling = n < 0
        if n == 0 and settle_first:
            _copy_first_instance(state, work, n_instances)
        write = not settling and n % settings.output_every == 0
        sample = n // settings.output_every
        deviation = 0.0 if settling else frequency_deviation(grid_state)
        if n == 0 and settings.settle_steps > 0:
            reference_power = plant_power(turbine_power, plant)  # the settled plant: the grid's zero
        for k in range(1 if settling and settle_first else n_instances):
            x = drivetrain_state[k]
            rotor_speed = rotor_speed_of(x, drivetrain)
            if n == 0 and settings.settle_steps > 0:  # the settling ends at the initial azimuth
                aim_azimuth(rotor_state[k], rotor, rotor_speed, 0.0)
            generator_speed = generator_speed_of(x, drivetrain)
            pitch = pitch_of(control_state[k])
            azimuth = azimuth_of(rotor_state[k])
            edge_deflection, edge_rate = collective_edge_of(x, drivetrain)
            blade_rates_of(blade_state[k], edge_rate, blades, blade_rates)
            blade_flap_deflections_of(blade_state[k], blade_flap)
            # the blades' sin ψ_b, cos ψ_b at the step start and end, once for the blade room's functions below
            blade_angles_of(azimuth, rotor_speed, blades, dt, angles)
            step_aero(
                rotor,
                rotor_state[k],
                wind,
                0 if settling else n,
                1 if settling else k,  # settling: every instance in the mean wind
                rotor_speed,
                pitch,
                tower_top_velocity(tower_state[k], tower),
                blade_rates,
                blade_flap,
                loads,
                dt,
                rotor_scratch,
            )
            demand, support_torque = step_control(
                control_state[k],
                support_state[k],
                generator_speed,
                deviation,
                previous_deviation,
                n == -settings.settle_steps,
                control,
                scratch_filter,
            )
            turbine_power[k] = electrical_power(generator_state[k], generator_speed, generator)
            u = inputs[k]
            u[0] = loads[LOAD_TORQUE] + edge_gravity_torque(blade_state[k], edge_deflection, angles, blades)
            u[1] = step_generator(generator_state[k], demand, generator_speed, deviation, generator)
            u[2] = collective_edge_force(loads, angles, blades)
            # the drivetrain's reaction about the shaft and the hub's yaw moment, which the shaft tilt turns into roll
            yaw_load = loads[LOAD_YAW] + blade_hub_yaw(blade_state[k], angles, rotor_speed, blades)
            roll_moment = hub_roll_moment(tower, nacelle_roll_moment(x, u, drivetrain), yaw_load)
            # hub loads on the tower: the rotor's aerodynamics and the blades' modal inertia, solved
            # with the blades' response to the tower top's motion over the step (implicit); the tilt
            # moment with the deflected blades' centrifugal force and their weight's offset
            tilt_load = (loads[LOAD_TILT] + blade_centrifugal_tilt(blade_state[k], angles, rotor_speed, blades)
                         + blade_weight_tilt(blade_state[k], blades))  # fmt: skip
            aero_hub = (loads[LOAD_THRUST], tilt_load, loads[LOAD_LATERAL], roll_moment)
            # and the twisted flap modes' in-plane inertia with the rotor's speed change (its torque into u_0)
            f_s, m_b, f_l, f_r, d_s, d_t, d_l, d_r = solve_interface(
                tower_state[k], blade_state[k], aero_hub, loads, angles, rotor_speed, (tower, blades, coupling),
                tower_forces, dt, rotor_speed_response(x, u, drivetrain),
            )  # fmt: skip
            u[0] += f_r
            thrust, tilt, lateral = loads[LOAD_THRUST] + f_s, tilt_load + m_b, loads[LOAD_LATERAL] - f_l
            interface_change = (d_s, d_t, d_l, d_r)
            top_fa, top_ss, top_roll = tower_top_acceleration(
                tower_state[k], thrust, tilt, lateral, roll_moment, tower, tower_forces
            )
            u[3] = top_roll * tower.shaft_cos  # the nacelle's roll about the shaft turns the drivetrain in space

            if k == 0 and write:
                row = output[sample]
                row[channels.time] = n * dt
                write_aero_channels(row, channels, rotor_state[k], loads, rotor_speed)
                write_control_channels(row, channels, control_state[k], support_torque)
                write_generator_channels(row, channels, generator_state[k], turbine_power[k])
                write_drivetrain_channels(row, channels, x, u, drivetrain)
                write_tower_channels(row, channels, tower_state[k], thrust, tilt, lateral, roll_moment, tower,
                                     tower_forces)  # fmt: skip
                write_blade_channels(
                    row,
                    channels,
                    blade_state[k],
                    loads,
                    azimuth,
                    (edge_deflection, accelerations[k, 1]),
                    (rotor_speed, accelerations[k, 0]),
                    (d_s / dt, d_t / dt, d_l / dt, d_r / dt),  # the interface's mean acceleration over the step
                    blades,
                )
                for i in range(drivetrain.n_mechanical):
                    drivetrain_states[sample, i] = x[i]
                if work.record.shape[0] > 0:
                    record_step(work.record[sample], x, tower_state[k], blade_state[k], azimuth, accelerations[k],
                                loads, u, (thrust, tilt, lateral, roll_moment, f_r), interface_change)  # fmt: skip

            step_drivetrain(x, u, drivetrain, scratch_drive)
            accelerations[k, 0] = (rotor_speed_of(x, drivetrain) - rotor_speed) / dt
            accelerations[k, 1] = (collective_edge_of(x, drivetrain)[1] - edge_rate) / dt
            step_tower(tower_state[k], thrust, tilt, lateral, roll_moment, tower, tower_inputs, scratch_tower)
            step_blades(blade_state[k], loads, angles, rotor_speed, interface_change, blades, dt)
            advance_control(control_state[k])
            step_azimuth(rotor_state[k], rotor_speed, dt)
            # the first failure among the rooms of this instance after its step
            code = generator_status(generator_state[k], generator)
            if code == status.OK:
                code = control_status(control_state[k])
            if code == status.OK:
                code = drivetrain_status(x, drivetrain)
            if code == status.OK:
                code = tower_status(tower_state[k], tower)
            if code == status.OK:
                code = blade_status(blade_state[k], collective_edge_of(x, drivetrain)[0], blades)
            if code != status.OK:
                return code, n

        if settling:
            continue
        previous_deviation = deviation
        power = plant_power(turbine_power, plant)
        if write:
            write_grid_channels(output[sample], channels, grid_state, power, grid)
        step_grid(grid_state, power, reference_power, n, grid, plant, scratch_grid)
        code = grid_status(grid_state)
        if code != status.OK:
            return code, n
    return status.OK, -1
