"""Per-room cost of the full aeroelastic model: ns per call of each room's step on a realistic state.

numba has no line profiler, so the time loop's cost is split here by calling each room's numba
functions in a compiled loop of their own (``N_CALLS`` calls, the azimuth and step advancing as in
the kernel), on the NREL 5 MW kernel inputs of the model-level case (11 m/s, 12 % TI, Mann box,
4dof, inertial): the rotor of the turbulent instance (box sampled per element) and of the
mean-wind companion, each pass of the rotor step alone, the wind sampler alone (57 points), the
blades, the tower, the drivetrain, the generator (torque lag, 10 electrical steps) and the
controller. Each figure is the thread's CPU time, the best of ``REPEATS`` after a warm-up; the
loops are compiled with the kernel's flags (``_nrt=False``, :data:`dlcrunner.simulation.kernel.CONTRACT`),
afresh each run (numba's cache would keep a room's old code). ``python benchmarks/rooms.py`` (``make bench`` runs it).
"""

from __future__ import annotations

import math
import os
import time

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402
from numba import njit  # noqa: E402

from dlcrunner.aero import blade_rotor  # noqa: E402
from dlcrunner.aero.room import aero_scratch_shape, step_aero  # noqa: E402
from dlcrunner.config import SimulationCase  # noqa: E402
from dlcrunner.control.room import step_control  # noqa: E402
from dlcrunner.drivetrain.room import step_drivetrain  # noqa: E402
from dlcrunner.generator import step_generator  # noqa: E402
from dlcrunner.io.templates import load_turbine  # noqa: E402
from dlcrunner.simulation.kernel import CONTRACT  # noqa: E402
from dlcrunner.simulation.setup import kernel_inputs  # noqa: E402
from dlcrunner.structure.blade_tower import solve_interface  # noqa: E402
from dlcrunner.structure.blades import step_blades  # noqa: E402
from dlcrunner.structure.tower import step_tower  # noqa: E402
from dlcrunner.wind.inflow import wind_velocity_at  # noqa: E402

N_CALLS = 20_000
REPEATS = 5


STILL_TOP = (0.0, 0.0, 0.0, 0.0, 0.0)
"""The tower top's motion as the rotor sees it (aero.room): at rest."""


@njit(_nrt=False, fastmath=CONTRACT)
def _rotor_loop(rotor, state, wind, instance, rotor_speed, pitch, rates, loads, dt, scratch, n_calls):
    for n in range(n_calls):
        step_aero(rotor, state, wind, n, instance, rotor_speed, pitch, STILL_TOP, rates, rates[:, :2], loads, dt,
                  scratch)  # fmt: skip
        state[0] = (state[0] + rotor_speed * dt) % (2.0 * math.pi)
    return loads[0]


@njit(_nrt=False, fastmath=CONTRACT)
def _pass_loop(which, rotor, state, wind, instance, rotor_speed, pitch, rates, loads, dt, scratch, n_calls):
    # one of the rotor step's passes alone, on the scratch of a full step (blade_rotor.step_blade_rotor)
    for n in range(n_calls):
        if which == 0:
            blade_rotor._inflow_pass(rotor, state, wind, n, instance, rotor_speed, STILL_TOP, rates, rates[:, :2],
                                     scratch)  # fmt: skip
        elif which == 1:
            blade_rotor._angle_pass(rotor, pitch, scratch)
        elif which == 2:
            blade_rotor._lift_pass(rotor, state, dt, scratch, True)  # advance the stall states, as without the skew
        elif which == 3:
            blade_rotor._quasi_steady_pass(rotor, state, scratch)
        elif which == 4:
            blade_rotor._induction_pass(rotor, state, wind, dt, scratch)
        else:
            blade_rotor._load_pass(rotor, loads, scratch)
    return loads[0]


ROTOR_PASSES = ("inflow", "inflow angle, polar position", "lift and stall", "quasi-steady induction (Prandtl)",
                "Øye's filter", "load sums")  # fmt: skip


@njit(_nrt=False, fastmath=CONTRACT)
def _wind_loop(wind, radius, n_blades, rotor_speed, dt, n_calls):
    total = 0.0
    for n in range(n_calls):
        for b in range(n_blades):
            psi = rotor_speed * dt * n + 2.0 * math.pi * b / n_blades
            s, c = math.sin(psi), math.cos(psi)
            for i in range(radius.shape[0]):
                u, v, w = wind_velocity_at(wind, n, 0, -radius[i] * s, radius[i] * c)
                total += u + v + w
    return total


@njit(_nrt=False, fastmath=CONTRACT)
def _blades_loop(state, loads, rotor_speed, blades, dt, n_calls):
    for n in range(n_calls):
        step_blades(state, loads, rotor_speed * dt * n, rotor_speed, (0.0, 0.0, 0.0, 0.0), blades, dt)
    return state[0]


@njit(_nrt=False, fastmath=CONTRACT)
def _interface_loop(tower_state, blade_state, loads, rotor_speed, models, forces, dt, n_calls):
    total = 0.0
    for n in range(n_calls):
        total += solve_interface(tower_state, blade_state, (7e5, 0.0, 0.0, 4e6), loads, rotor_speed * dt * n,
                                 rotor_speed, models, forces, dt)[0]  # fmt: skip
    return total


@njit(_nrt=False, fastmath=CONTRACT)
def _tower_loop(state, thrust, tower, inputs, scratch, n_calls):
    for _ in range(n_calls):
        step_tower(state, thrust, 0.0, 0.0, 4e6, tower, inputs, scratch)
    return state[0]


@njit(_nrt=False, fastmath=CONTRACT)
def _drivetrain_loop(state, inputs, drive, scratch, n_calls):
    for _ in range(n_calls):
        step_drivetrain(state, inputs, drive, scratch)
    return state[0]


@njit(_nrt=False, fastmath=CONTRACT)
def _generator_loop(state, demand, speed, generator, n_calls):
    total = 0.0
    for _ in range(n_calls):
        total += step_generator(state, demand, speed, 0.0, generator)
    return total


@njit(_nrt=False, fastmath=CONTRACT)
def _control_loop(control_state, support_state, speed, control, scratch, n_calls):
    total = 0.0
    for n in range(n_calls):
        demand, support = step_control(control_state, support_state, speed, 1e-4, 0.0, n == 0, control, scratch)
        total += demand
    return total


def _best_ns(function, n_calls):
    """Shortest CPU time of this thread per call over ``REPEATS`` runs, after a warm-up [ns]."""
    function()
    best = math.inf
    for _ in range(REPEATS):
        start = time.thread_time()
        function()
        best = min(best, time.thread_time() - start)
    return 1e9 * best / n_calls


def main():
    turbine = load_turbine("nrel_5mw")
    case = SimulationCase.from_dict(
        {"wind_speed": 11.0, "ti": 0.12, "seed": 1, "duration": 600.0, "event_time": 60.0, "event_size": 0.08,
         "controller": "inertial", "gearbox": "4dof"}
    )  # fmt: skip
    inputs = kernel_inputs(turbine, case)
    m, s0 = inputs.models, inputs.initial_state
    point = inputs.operating_point
    dt = inputs.settings.time_step
    omega, pitch = point.rotor_speed, point.pitch
    rates = np.zeros((m.blades.n_blades, 3))
    loads = np.zeros(m.rotor.n_loads)
    scratch = np.zeros(aero_scratch_shape(m.rotor))
    n = N_CALLS
    elements = m.rotor.blades.radius.size * m.rotor.blades.n_blades
    rows = [
        ("rotor, turbulent instance (Mann box)",
         lambda: _rotor_loop(m.rotor, s0.rotor[0].copy(), m.wind, 0, omega, pitch, rates, loads, dt, scratch, n)),
        ("rotor, mean-wind companion",
         lambda: _rotor_loop(m.rotor, s0.rotor[1 % s0.rotor.shape[0]].copy(), m.wind, 1, omega, pitch, rates,
                             loads, dt, scratch, n)),
        (f"wind sampler, {elements} points", lambda: _wind_loop(m.wind, m.rotor.blades.radius, m.rotor.blades.n_blades,
                                                               omega, dt, n)),
        ("blades (flap 1, 2, asymmetric edge)",
         lambda: _blades_loop(s0.blades[0].copy(), loads, omega, m.blades, dt, n)),
        ("blade-tower interface (3 x 3 solve)",
         lambda: _interface_loop(s0.tower[0].copy(), s0.blades[0].copy(), loads, omega, (m.tower, m.blades, m.coupling),
                                 np.empty(4), dt, n)),
        ("tower (4 modes)",
         lambda: _tower_loop(s0.tower[0].copy(), 7e5, m.tower, np.empty(4), np.empty(s0.tower.shape[1]), n)),
        ("drivetrain (4dof + collective edge)",
         lambda: _drivetrain_loop(s0.drivetrain[0].copy(), np.array([4e6, 4e4, 0.0]), m.drivetrain,
                                  np.empty(s0.drivetrain.shape[1]), n)),
        ("generator (torque lag, 10 sub-steps)",
         lambda: _generator_loop(s0.generator[0].copy(), 4.0e4, omega * turbine.drivetrain.gear_ratio, m.generator, n)),
        ("control (filters, torque law, PI pitch)",
         lambda: _control_loop(s0.control[0].copy(), s0.support[0].copy(), omega * turbine.drivetrain.gear_ratio,
                               m.control, np.empty(s0.support.shape[1]), n)),
    ]  # fmt: skip
    for instance, label in ((0, "turbulent"), (1, "companion")):
        state = s0.rotor[0].copy()
        step_aero(m.rotor, state, m.wind, 0, instance, omega, pitch, STILL_TOP, rates, rates[:, :2], loads, dt, scratch)
        for which, name in enumerate(ROTOR_PASSES):
            rows.append((f"  {label}: {name}", lambda which=which, state=state, instance=instance: _pass_loop(
                which, m.rotor.blades, state, m.wind, instance, omega, pitch, rates, loads, dt, scratch, n)))
    print()
    print("per-room cost of the full model: NREL 5 MW, 11 m/s, Mann box, 4dof (CPU ns per call, best of 5 x 20 000)")
    for name, function in rows:
        print(f"{name:<46}{_best_ns(function, n):>8.0f}")


if __name__ == "__main__":
    main()
