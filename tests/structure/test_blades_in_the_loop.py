"""Flexible blades: their modal oscillators, the rotor–edge coupling of the drivetrain, and the kernel's signatures."""

import math

import numpy as np
import pytest

from dlcrunner.aero.blade_rotor import rotor_load_size
from dlcrunner.config import SimulationCase
from dlcrunner.drivetrain.room import drivetrain_model
from dlcrunner.io.templates import load_turbine
from dlcrunner.structure.blade_modes import blade_modes_of
from dlcrunner.structure.blades import blade_model, collective_edge, step_blades

FLEXIBLE = [("rotor.model", "bem"), ("blade.flexible", True)]


def free_blade(mode, rotor_speed, dt=0.01, seconds=20.0, damping=False):
    """Blade 1's ``mode`` after a unit initial displacement with no load; returns time and displacement."""
    turbine = load_turbine("nrel_5mw", FLEXIBLE)
    blades, _ = blade_model(turbine)
    if not damping:
        blades = blades._replace(damping=np.zeros(3))
    state = np.zeros(blades.n_blades * 9)
    state[mode * 3] = 1.0
    stiffness = blades.stiffness[mode] + rotor_speed**2 * blades.centrifugal[mode]
    state[mode * 3 + 2] = -stiffness / blades.modal_mass[mode]
    loads = np.zeros(rotor_load_size(3))
    blades = blades._replace(gravity_factor=0.0, shaft_gravity=0.0)  # no weight on the edge or the flap modes
    out = []
    for _ in range(int(round(seconds / dt))):
        step_blades(state, loads, 0.0, rotor_speed, (0.0, 0.0, 0.0, 0.0), blades, dt)
        out.append(state[mode * 3])
    return np.arange(1, len(out) + 1) * dt, np.array(out), blades


def crossing_frequency(time, signal):
    up = np.nonzero((signal[:-1] < 0) & (signal[1:] >= 0))[0]
    crossings = time[up] - signal[up] * (time[up + 1] - time[up]) / (signal[up + 1] - signal[up])
    return 1.0 / np.mean(np.diff(crossings))


@pytest.mark.parametrize("mode", [0, 1, 2])
def test_blade_mode_oscillates_at_its_rotating_frequency(mode):
    rotor_speed = 12.1 * math.pi / 30
    time, q, blades = free_blade(mode, rotor_speed, dt=0.002)
    stiffness = blades.stiffness[mode] + rotor_speed**2 * blades.centrifugal[mode]
    expected = math.sqrt(stiffness / blades.modal_mass[mode]) / (2 * math.pi)
    assert crossing_frequency(time, q) == pytest.approx(expected, rel=2e-3)
    # Newmark's average acceleration conserves the undamped oscillator's energy
    assert np.max(np.abs(q[-500:])) == pytest.approx(1.0, rel=1e-3)


def test_centrifugal_stiffening_raises_flap_and_the_edge_loses_its_own_centripetal_term():
    # untwisted; twisted every mode loses its in-plane part's −Ω² ∫ μ a_y² (tests/structure/test_blade_twisted_modes.py)
    turbine = load_turbine("nrel_5mw", [*FLEXIBLE, ("blade.structural_twist", [])])
    modes = blade_modes_of(turbine)
    blades, _ = blade_model(turbine)
    assert blades.centrifugal[0] == pytest.approx(modes.centrifugal_stiffness[0])
    assert blades.centrifugal[2] == pytest.approx(modes.centrifugal_stiffness[2] - modes.modal_mass[2])


def coupled_torsion_frequency(flexible):
    """Lowest torsional frequency [Hz] of the 2-DOF drivetrain with a locked (very heavy) generator.

    The gearbox shafts are made rigid so that the spring is the LSS alone, as in FAST's model of
    Jonkman's table.
    """
    overrides = FLEXIBLE + [
        ("blade.flexible", flexible),
        ("drivetrain.generator_inertia", 1e9),
        ("drivetrain.stage_shaft_stiffness", [1e16, 1e16, 1e16]),
    ]
    turbine = load_turbine("nrel_5mw", overrides)
    blades, _ = blade_model(turbine)
    edge = collective_edge(blades, 0.0)
    record, _ = drivetrain_model(turbine, SimulationCase(wind_speed=8.0, gearbox="2dof"), 0.01, edge)
    eigenvalues = np.log(np.linalg.eigvals(record.transition).astype(complex)) / 0.01
    oscillating = eigenvalues[np.abs(eigenvalues.imag) > 1e-6]
    return np.sort(np.abs(oscillating.imag))[0] / (2 * math.pi)


def test_flexible_blades_lower_the_locked_generator_torsion_mode_towards_jonkmans_value():
    rigid = coupled_torsion_frequency(False)
    flexible = coupled_torsion_frequency(True)
    assert rigid == pytest.approx(math.sqrt(867.637e6 / 38.677e6) / (2 * math.pi), rel=0.01)  # 0.754 Hz
    # Jonkman 2009 Table 9-1: drivetrain 0.6205 Hz (FAST), the rotor's edge flexibility included
    assert flexible == pytest.approx(0.6205, rel=0.05)


def test_flexible_and_rigid_blades_give_the_same_mean_loads_and_the_tip_deflects(runner):
    case = {"wind_speed": 8.0, "ti": 0.0, "duration": 20.0, "event_size": 0.0}
    base = [("rotor.model", "bem"), ("plant.n_turbines", 0)]
    rigid = runner("nrel_5mw", base + [("blade.flexible", False)], **case).channels
    flexible = runner("nrel_5mw", base + [("blade.flexible", True)], **case).channels
    for name in ("aero_power", "thrust"):
        assert flexible[name].mean() == pytest.approx(rigid[name].mean(), rel=0.03), name
    # the root moment differs by what the centrifugal force does on the deflected blade, −Ω² ∫ μ r w dx
    # (cos²β ≈ 1): with the tip's deflection w = q φ, −Ω² q ∫ μ r φ dx (the flap-1 shape; flap 2 is small)
    turbine = load_turbine("nrel_5mw")
    modes = blade_modes_of(turbine)
    omega = flexible["rotor_speed"].mean() * np.pi / 30.0
    pull = -(omega**2) * flexible["blade1_tip_flap_deflection"].mean() * modes.moment_participation[0] / 1e3  # kN m
    difference = flexible["blade1_root_flap_moment"].mean() - rigid["blade1_root_flap_moment"].mean()
    assert pull < -0.02 * rigid["blade1_root_flap_moment"].mean()  # several per cent
    assert difference == pytest.approx(pull, rel=0.25)  # the aerodynamic moments differ by the flap motion too
    # the steady tip deflection is its flap force over the stiffness: metres for a 61.5 m blade at 8 m/s
    assert 2.0 < flexible["blade1_tip_flap_deflection"].mean() < 5.0
    assert np.all(rigid["blade1_tip_flap_deflection"] == 0.0)


def test_an_absurd_blade_deflection_fails_the_run_with_the_reason(runner):
    from dlcrunner.errors import SimulationError

    turbine = load_turbine("nrel_5mw")
    soft = [("blade.flap_stiffness", [value * 1e-4 for value in turbine.blade.flap_stiffness])]
    case = {"wind_speed": 8.0, "ti": 0.0, "duration": 5.0, "event_size": 0.0}
    with pytest.raises(SimulationError, match="blade tip deflected more than 30 %"):
        runner("nrel_5mw", soft + [("plant.n_turbines", 0)], **case)
