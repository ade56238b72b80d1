"""The energy bookkeeping of one recorded run, room by room and interface by interface.

From the kernel's step record (:mod:`dlcrunner.simulation.recording`) every room's stored energy
(the rooms' ``*_energy`` functions), the work of each load it receives over each step and its
dissipation follow by the exact identities of its integrator (:mod:`dlcrunner.structure.energy`).
The figures cover the steps ``n = 1 … N − 2`` of the record (from sample 1 to sample N − 1: the
Newmark identity of step n needs the force of step n − 1), in joules over the run.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from types import SimpleNamespace

import numpy as np

from dlcrunner.aero.blade_rotor import (
    BLADE_Q_EDGE1,
    BLADE_Q_FLAP1,
    LOAD_LATERAL,
    LOAD_THRUST,
    LOAD_TILT,
    LOAD_TORQUE,
    LOAD_YAW,
    blade_load_index,
)
from dlcrunner.channels import CHANNEL_LAYOUT
from dlcrunner.drivetrain.edge_coupling import collective_edge_energy
from dlcrunner.drivetrain.room import ROLL_INPUT, angular_momentum_row
from dlcrunner.simulation.recording import record_layout
from dlcrunner.simulation.run import run_kernel_recording
from dlcrunner.structure.blade_energy import (
    blade_dissipation_power,
    blade_energy,
    blade_gravity_potential,
    blade_rotation_kinetic_coupling,
    blade_stiffness,
    blade_tower_kinetic_coupling,
)
from dlcrunner.structure.blade_hub import blade_hub_yaw, blade_weight_tilt
from dlcrunner.structure.blades import blade_centrifugal_tilt, collective_edge
from dlcrunner.structure.energy import newmark_step_terms, tower_state_space, zoh_step_integrals
from dlcrunner.structure.tower import (
    FORE_AFT,
    generalised_forces,
    hub_roll_moment,
    tower_dissipation_power,
    tower_energy,
    tower_top_motion,
    tower_top_velocity,
)

THRUST, TILT, LATERAL, ROLL, ROTOR = range(5)
EDGE = 2
STEPS = slice(1, -1)  # per-step arrays of the ZOH rooms: steps n = 1 … N − 2
INTERNAL = ("gravity_edges", "gravity_rotor", "tower_from_blade_inertia", "blades_from_tower_motion",
            "tower_from_roll", "centrifugal", "tower_from_blade_centrifugal", "tower_from_blade_yaw",
            "tower_from_blade_weight", "drivetrain_from_blade_rotation", "blades_from_rotation")  # fmt: skip
"""The exchanges inside the turbine: each is work one room receives that no other room's loads account for."""


@dataclass
class Ledger:
    """Energies [J] over the steps ``1 … N − 2`` of a run (positive into the room that receives them)."""

    aero_rotor_torque: float  # aerodynamic torque on the rotor speed
    aero_collective_edge: float  # aerodynamic collective edge force on q̇_c
    aero_blades: float  # aerodynamic modal forces on the flaps and asymmetric edges
    aero_tower: float  # aerodynamic thrust, tilt moment, lateral force and yaw moment (its roll) on the tower modes
    aero_rotor_view: float  # Σ element force · element velocity as the rotor sees them, Σ P_n Δt
    aero_tower_rotation: float  # of aero_tower: the part through the tower-top slopes (rotation)
    aero_rotor_view_rotation: float  # of aero_rotor_view: the hub's and elements' motion from the top's rotation
    aero_rotor_view_roll: float  # of aero_rotor_view: the rotor's torque on the top's roll rate
    gravity_edges: float  # the weight on the edge and flap modes
    gravity_rotor: float  # the deflected blades' weight moment on the rotor speed
    generator: float  # generator torque on the generator speed (to electrical + generator loss)
    electrical: float  # ∫ power_electric (the channel, trapezoid)
    dissipation_drivetrain: float
    dissipation_tower: float
    dissipation_blades: float
    dissipation_sampled: tuple  # (tower, blades): trapezoid of the rooms' *_dissipation_power at the samples
    stored_drivetrain: float  # Δ energy, collective edge included
    stored_tower: float
    stored_blades: float
    gravity_potential: float  # Δ of the deflections' weight potential
    gravity_tower: float  # the rotor-nacelle assembly's weight offset moment on the tower modes (conservative)
    tower_from_blade_inertia: float  # the blades' modal inertia on the hub, on the tower modes
    tower_from_blade_centrifugal: float  # the deflected blades' centrifugal tilt moment on the tower modes
    tower_from_blade_yaw: float  # the blades' inertial and centrifugal yaw moment, rolled by the tilt, on the tower
    tower_from_blade_weight: float  # the deflected blades' weight offset (tilt moment) on the tower modes
    blades_from_tower_motion: float  # the tower top's acceleration on the blade modes
    kinetic_coupling: float  # Δ cross kinetic energy blades × tower top
    kinetic_coupling_turn: float  # of it, the coupling's turn with the azimuth, Σ ∂T_c/∂ψ Ω Δt (the rotor's, unpaid)
    tower_from_roll: float  # the drivetrain's roll reaction on the tower modes
    drivetrain_from_roll: float  # the nacelle's roll acceleration on the drivetrain (d'Alembert, relative speeds)
    drivetrain_from_roll_gross: float  # Σ |its work per step|: it oscillates, so its net over a run can be small
    roll_kinetic_coupling: float  # Δ kinetic energy of the drivetrain in space beyond its relative one (the roll)
    centrifugal: float  # work of the blades' stiffness changing with the rotor speed
    drivetrain_from_blade_rotation: float  # the twisted flap modes' in-plane impulse torque on the rotor speed
    blades_from_rotation: float  # the rotor speed's change on the blade modes (−T_j ΔΩ impulses)
    rotation_kinetic_coupling: float  # Δ cross kinetic energy blades × rotation, Ω Σ T_j q̇_bj
    rotation_from_roll: float  # Σ P̄ (ΔΩ − ΔΩ_blades): the roll's share of the rotor speed's change, unseen by the flaps
    room_residuals: tuple  # (drivetrain, tower, blades) ΔE − Σ works + D, each [J]
    transition_error: float  # largest |x_{n+1} − Φ x_n − Γ u_n| of drivetrain and tower [state units]

    @property
    def aero(self) -> float:
        """The aerodynamic work the rooms receive [J]."""
        return self.aero_rotor_torque + self.aero_collective_edge + self.aero_blades + self.aero_tower

    @property
    def dissipation(self) -> float:
        return self.dissipation_drivetrain + self.dissipation_tower + self.dissipation_blades

    @property
    def stored(self) -> float:
        return self.stored_drivetrain + self.stored_tower + self.stored_blades

    def residual(self, drop=()) -> float:
        """``aero + internal exchanges − (generator + dissipation + ΔE)`` [J], the ``drop`` exchanges left out."""
        exchanges = sum(getattr(self, name) for name in INTERNAL if name not in drop)
        roll = self.drivetrain_from_roll  # always in: its net over a run is small (test: its gross work)
        return self.aero + self.gravity_tower + roll + exchanges - (self.generator + self.dissipation + self.stored)


def recorded_run(inputs):
    """Run the kernel with its step record; returns ``(output, record)`` (asserts the run did not fail)."""
    output, _, code, failed_step, record = run_kernel_recording(inputs)
    assert code == 0, (code, failed_step)
    return output, record


def _unpack(inputs, record):
    """The record's blocks by name (samples first) [SI]."""
    state, models = inputs.initial_state, inputs.models
    layout = record_layout(state.drivetrain.shape[1], state.tower.shape[1], state.blades.shape[1], models.rotor.n_loads)
    return SimpleNamespace(**{name: record[:, getattr(layout, name)] for name in layout._fields if name != "width"})


def _drivetrain_terms(inputs, r, dt):
    """Per-step works, dissipation and the energy of the drivetrain with the collective edge (exact ZOH)."""
    drive, blades, linear = inputs.models.drivetrain, inputs.models.blades, inputs.drivetrain_model
    edge = collective_edge(blades, inputs.operating_point.rotor_speed)
    rho, gen, n_mech = drive.rotor_speed_index, drive.generator_speed_index, drive.n_mechanical
    x, u, loads = r.drivetrain, r.inputs, r.loads
    weight = np.zeros((x.shape[1], x.shape[1]))
    weight[:n_mech, :n_mech] = linear.dissipation_matrix
    zeros = np.zeros(x.shape[0])
    a, b = drive.state_matrix, drive.input_matrix  # the room's own continuous model (roll input included)
    if edge is not None:
        weight[drive.edge_index + 1, drive.edge_index + 1] = edge.n_blades * edge.damping
    momentum = angular_momentum_row(linear, x.shape[1], edge)
    integral, quadratic = zoh_step_integrals(a, b, dt, weight)
    z = np.concatenate([x, u], axis=1)
    x_integral = z @ integral.T
    aero_edge = np.mean([loads[:, blade_load_index(k, BLADE_Q_EDGE1)] for k in range(blades.n_blades)], axis=0)
    t = SimpleNamespace(
        torque=loads[:, LOAD_TORQUE] * x_integral[:, rho],
        rotor_gravity=(u[:, 0] - loads[:, LOAD_TORQUE] - r.hub_loads[:, ROTOR]) * x_integral[:, rho],  # the weight
        blade_rotation=r.hub_loads[:, ROTOR] * x_integral[:, rho],  # the twisted flap modes' in-plane inertia
        generator=u[:, 1] * x_integral[:, gen],
        # the nacelle's roll turns every body in space: d'Alembert torques −J_i α (−S α on each edge mode)
        roll=-u[:, ROLL_INPUT] * (x_integral @ momentum),
        momentum=x @ momentum,
        dissipation=np.einsum("ni,ij,nj->n", z, quadratic, z),
        edge_aero=zeros,
        edge_gravity=zeros,
        q_c=zeros,
        q_c_rate=zeros,
        transition_error=np.max(np.abs(x[1:] - (x[:-1] @ drive.transition.T + u[:-1] @ drive.input_gain.T))),
    )
    energy = np.array([linear.total_energy(s[:n_mech]) for s in x])
    if edge is not None:
        rate = x_integral[:, drive.edge_index + 1]
        t.edge_aero = edge.n_blades * aero_edge * rate
        t.edge_gravity = edge.n_blades * (u[:, 2] - aero_edge) * rate
        t.q_c, t.q_c_rate = x[:, drive.edge_index], x[:, drive.edge_index + 1]
        energy = energy + collective_edge_energy(t.q_c, t.q_c_rate, x[:, rho], edge)
    t.energy = energy
    works = t.torque + t.rotor_gravity + t.blade_rotation + t.edge_aero + t.edge_gravity + t.roll - t.generator
    works = works - t.dissipation
    t.residual = (energy[-1] - energy[1]) - np.sum(works[STEPS])
    return t


def _tower_forces(tower, thrust, tilt, lateral, roll):
    """Generalised forces (samples, modes) of the hub loads [N] (the room's own function per sample)."""
    out = np.empty((thrust.shape[0], tower.modal_mass.shape[0]))
    for i in range(thrust.shape[0]):
        generalised_forces(tower, thrust[i], tilt[i], lateral[i], roll[i], out[i])
    return out


def _tower_terms(inputs, r, dt):
    """Per-step works of each load, dissipation and the energy of the tower (exact ZOH: ``Q_n (q_{n+1} − q_n)``)."""
    tower = inputs.models.tower
    t, hub, loads = r.tower, r.hub_loads, r.loads
    zero = np.zeros(t.shape[0])
    total = _tower_forces(tower, hub[:, THRUST], hub[:, TILT], hub[:, LATERAL], hub[:, ROLL])
    a, b = tower_state_space(tower)
    weight = np.zeros((t.shape[1], t.shape[1]))
    weight[1::2, 1::2] = np.diag(tower.modal_damping)
    _, quadratic = zoh_step_integrals(a, b, dt, weight)
    z = np.concatenate([t, total], axis=1)
    step = np.zeros_like(t[:, 0::2])
    step[:-1] = t[1:, 0::2] - t[:-1, 0::2]
    weight = _tower_forces(tower, zero, zero, zero, zero)  # the constant weight offset moment, in every call
    per_yaw = hub_roll_moment(tower, 0.0, 1.0)  # the roll input of a unit yaw moment at the hub (the shaft tilt's)
    aero_yaw = per_yaw * loads[:, LOAD_YAW]
    omega = r.drivetrain[:, inputs.models.drivetrain.rotor_speed_index]
    blade_yaw = per_yaw * np.array([blade_hub_yaw(b, a, w, inputs.models.blades)
                                    for b, a, w in zip(r.blades, r.azimuth, omega, strict=True)])  # fmt: skip
    aero = _tower_forces(tower, loads[:, LOAD_THRUST], loads[:, LOAD_TILT], loads[:, LOAD_LATERAL], aero_yaw) - weight
    fore_aft = tower.direction == FORE_AFT
    translation = np.where(fore_aft, tower.top_shape * tower.shaft_cos * loads[:, LOAD_THRUST, None],
                           -tower.top_shape * loads[:, LOAD_LATERAL, None])  # fmt: skip
    spun = np.array([blade_centrifugal_tilt(b, a, w, inputs.models.blades)
                     for b, a, w in zip(r.blades, r.azimuth, omega, strict=True)])  # fmt: skip
    bent = np.array([blade_weight_tilt(b, inputs.models.blades) for b in r.blades])
    inertia = _tower_forces(tower, hub[:, THRUST] - loads[:, LOAD_THRUST],
                            hub[:, TILT] - loads[:, LOAD_TILT] - spun - bent,
                            hub[:, LATERAL] - loads[:, LOAD_LATERAL], zero) - weight  # fmt: skip
    centrifugal = _tower_forces(tower, zero, spun, zero, zero) - weight
    roll = _tower_forces(tower, zero, zero, zero, hub[:, ROLL] - aero_yaw - blade_yaw) - weight  # the drivetrain's
    yawed = _tower_forces(tower, zero, zero, zero, blade_yaw) - weight
    offset = _tower_forces(tower, zero, bent, zero, zero) - weight
    s = SimpleNamespace(
        weight=np.sum(weight * step, axis=1),
        aero=np.sum(aero * step, axis=1),
        rotation=np.sum((aero - translation) * step, axis=1),  # the slope terms: the top's rotation
        inertia=np.sum(inertia * step, axis=1),
        centrifugal=np.sum(centrifugal * step, axis=1),
        roll=np.sum(roll * step, axis=1),
        blade_yaw=np.sum(yawed * step, axis=1),
        blade_weight=np.sum(offset * step, axis=1),
        dissipation=np.einsum("ni,ij,nj->n", z, quadratic, z),
        energy=tower_energy(t, tower),
        transition_error=np.max(np.abs(t[1:] - (t[:-1] @ tower.transition.T + total[:-1] @ tower.input_gain.T))),
    )
    works = s.aero + s.weight + s.inertia + s.centrifugal + s.roll + s.blade_yaw + s.blade_weight - s.dissipation
    s.residual = (s.energy[-1] - s.energy[1]) - np.sum(works[STEPS])
    return s


def _blade_terms(inputs, r, rotor_speed, dt):
    """Works of the aerodynamic, weight and base-excitation forces, dissipation and energy of the blades (Newmark)."""
    blades = inputs.models.blades
    n_blades = blades.n_blades
    shaped = r.blades.reshape(r.blades.shape[0], n_blades, 3, 3)
    q, v = shaped[..., 0], shaped[..., 1]
    stiffness = np.broadcast_to(blade_stiffness(rotor_speed, blades)[:, None, :], q.shape)
    psi = r.azimuth[:, None] + 2.0 * math.pi * np.arange(n_blades) / n_blades
    aero = np.stack(
        [r.loads[:, [blade_load_index(k, BLADE_Q_FLAP1 + j) for k in range(n_blades)]] for j in range(3)], axis=-1
    )
    modal_aero = aero.copy()
    modal_aero[..., EDGE] -= modal_aero[..., EDGE].mean(axis=1, keepdims=True)  # the asymmetric part's force
    gravity = np.zeros_like(aero)
    if blades.flexible:
        psi_end = psi + rotor_speed[:, None] * dt  # the room takes the weight at the step's end azimuth
        flap_weight = blades.shaft_gravity * blades.cone_cos + blades.gravity_factor * blades.cone_sin * np.cos(psi_end)
        for j in range(3):  # out of the plane along the flap direction, in it along the rotation
            in_plane = blades.gravity_factor * blades.in_plane_participation[j] * np.sin(psi_end)
            gravity[..., j] = blades.mass_participation[j] * flap_weight + in_plane
        gravity[..., EDGE] -= gravity[..., EDGE].mean(axis=1, keepdims=True)
    (w_aero, w_gravity), dissipation, centrifugal = newmark_step_terms(
        (modal_aero, gravity), q, v, stiffness, blades.damping, dt
    )
    # the tower's motion reaches each mode as the impulse −g_bj · Δẏ of the interface's velocity
    # change over the step (structure.blades.step_blades): its work is −q̄̇ g · Δẏ
    change = r.hub_acceleration[STEPS]  # Δẏ of steps 1 … N − 2
    cos = np.cos(psi[STEPS])
    kick = np.zeros_like(aero[STEPS])
    for j in range(3):
        kick[..., j] = (blades.mass_participation[j] * change[:, 0, None]
                        + blades.axis_participation[j] * cos * change[:, 1, None]
                        + blades.in_plane_participation[j] * cos * change[:, 2, None])  # fmt: skip
    w_base = -0.5 * (v[1:-1] + v[2:]) * kick
    w_rotation = -0.5 * (v[1:-1] + v[2:]) * blades.rotation_participation * change[:, 3, None, None]
    energy = blade_energy(r.blades, rotor_speed, blades)
    total = np.sum(w_aero + w_gravity + w_base + w_rotation - dissipation + centrifugal)
    return SimpleNamespace(
        aero=np.sum(w_aero), gravity=np.sum(w_gravity), base=np.sum(w_base), rotation=np.sum(w_rotation),
        dissipation=np.sum(dissipation),
        centrifugal=np.sum(centrifugal), energy=energy, residual=(energy[-1] - energy[1]) - total,
        aero_forces=aero, rates=v,
    )  # fmt: skip


def ledger(inputs, output, record) -> Ledger:
    """The bookkeeping of the recorded run of ``inputs`` (a :class:`KernelInputs` with ``output_every`` 1)."""
    assert inputs.settings.output_every == 1
    dt = inputs.settings.time_step
    tower, blades, rotor = inputs.models.tower, inputs.models.blades, inputs.models.rotor.blades
    r = _unpack(inputs, record)
    omega = r.drivetrain[:, inputs.models.drivetrain.rotor_speed_index]
    d = _drivetrain_terms(inputs, r, dt)
    t = _tower_terms(inputs, r, dt)
    b = _blade_terms(inputs, r, omega, dt)

    # the rotor's own view: element forces × the element velocities it uses, at the step start
    motion = np.array([tower_top_motion(s, tower) for s in r.tower])
    v_fa, v_ss = motion[:, 1], motion[:, 3]
    rates = b.rates.copy()
    rates[..., EDGE] += d.q_c_rate[:, None]
    seen = np.array([tower_top_velocity(s, tower) for s in r.tower])  # hub velocities, tilt and roll rates, tilt
    hub_fa, hub_ss, tilt_rate, roll_rate, _ = seen.T
    translation_view = v_fa * rotor.cos_tilt * r.loads[:, LOAD_THRUST] - v_ss * r.loads[:, LOAD_LATERAL]
    rotation_view = (
        (hub_fa - v_fa) * rotor.cos_tilt * r.loads[:, LOAD_THRUST] - (hub_ss - v_ss) * r.loads[:, LOAD_LATERAL]
        + tilt_rate * rotor.cos_tilt * rotor.cos_cone * r.loads[:, LOAD_TILT]
        + roll_rate * rotor.sin_tilt * rotor.cos_cone * r.loads[:, LOAD_YAW]  # the roll about the tilted hub's z
    )  # fmt: skip
    roll_view = roll_rate * rotor.cos_tilt * r.loads[:, LOAD_TORQUE]
    rotor_view = (
        r.loads[:, LOAD_TORQUE] * omega + np.sum(b.aero_forces * rates, axis=(1, 2))
        + translation_view + rotation_view + roll_view
    )  # fmt: skip
    # the drivetrain's kinetic energy in space beyond its relative one: h ω + ½ (Σ J − added) ω², ω = ω_x cos τ
    # (the rigid gearing's added roll inertia is in the tower's mass matrix already)
    spin_inertia = sum(j.inertia for j in inputs.drivetrain_model.inertias)
    spin_inertia -= inputs.models.drivetrain.added_roll_inertia
    roll = roll_rate * tower.shaft_cos
    roll_coupling = roll * d.momentum + 0.5 * spin_inertia * roll**2
    interface = r.tower[:, 1::2] @ inputs.models.coupling.interface_gain.T  # ẏ: along the shaft, tilt, lateral
    coupling = blade_tower_kinetic_coupling(r.blades, d.q_c_rate, r.azimuth, interface.T, blades)
    # ∂/∂ψ of the cos ψ_b terms (tilt, lateral) is the same terms a quarter turn on: cos(ψ + π/2) = −sin ψ
    turning = interface.T * np.array([[0.0], [1.0], [1.0]])
    turn_power = omega * blade_tower_kinetic_coupling(r.blades, d.q_c_rate, r.azimuth + 0.5 * math.pi, turning, blades)
    potential = blade_gravity_potential(r.blades, d.q_c, r.azimuth, blades)
    rotation_coupling = blade_rotation_kinetic_coupling(r.blades, omega, blades)
    moment = blade_rotation_kinetic_coupling(r.blades, 1.0, blades)  # P = Σ T_j q̇_bj [N m s]
    unseen = 0.5 * (moment[1:-1] + moment[2:]) * (omega[2:] - omega[1:-1] - r.hub_acceleration[STEPS, 3])
    sampled = (
        np.trapezoid(tower_dissipation_power(r.tower, tower)[1:], dx=dt),
        np.trapezoid(blade_dissipation_power(r.blades, blades)[1:], dx=dt),
    )

    def total(per_step):
        return float(np.sum(per_step[STEPS]))

    return Ledger(
        aero_rotor_torque=total(d.torque),
        aero_collective_edge=total(d.edge_aero),
        aero_blades=float(b.aero),
        aero_tower=total(t.aero),
        aero_rotor_view=total(rotor_view) * dt,
        aero_tower_rotation=total(t.rotation),
        aero_rotor_view_rotation=total(rotation_view) * dt,
        aero_rotor_view_roll=total(roll_view) * dt,
        gravity_edges=total(d.edge_gravity) + float(b.gravity),
        gravity_rotor=total(d.rotor_gravity),
        generator=total(d.generator),
        electrical=float(np.trapezoid(output[1:, CHANNEL_LAYOUT.power_electric], dx=dt)),
        dissipation_drivetrain=total(d.dissipation),
        dissipation_tower=total(t.dissipation),
        dissipation_blades=float(b.dissipation),
        dissipation_sampled=tuple(float(value) for value in sampled),
        stored_drivetrain=float(d.energy[-1] - d.energy[1]),
        stored_tower=float(t.energy[-1] - t.energy[1]),
        stored_blades=float(b.energy[-1] - b.energy[1]),
        gravity_potential=float(potential[-1] - potential[1]),
        gravity_tower=total(t.weight),
        tower_from_blade_inertia=total(t.inertia),
        tower_from_blade_centrifugal=total(t.centrifugal),
        tower_from_blade_yaw=total(t.blade_yaw),
        tower_from_blade_weight=total(t.blade_weight),
        blades_from_tower_motion=float(b.base),
        kinetic_coupling=float(coupling[-1] - coupling[1]),
        kinetic_coupling_turn=total(turn_power) * dt,
        tower_from_roll=total(t.roll),
        drivetrain_from_roll=total(d.roll),
        drivetrain_from_roll_gross=total(np.abs(d.roll)),
        roll_kinetic_coupling=float(roll_coupling[-1] - roll_coupling[1]),
        centrifugal=float(b.centrifugal),
        drivetrain_from_blade_rotation=total(d.blade_rotation),
        blades_from_rotation=float(b.rotation),
        rotation_kinetic_coupling=float(rotation_coupling[-1] - rotation_coupling[1]),
        rotation_from_roll=float(np.sum(unseen)),
        room_residuals=(float(d.residual), float(t.residual), float(b.residual)),
        transition_error=float(max(d.transition_error, t.transition_error)),
    )
