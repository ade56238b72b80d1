"""The tower in the time loop: steady start, free vibration at its mode, aero damping.

The loads' equilibrium is tested in ``tests/structure/test_tower_top_loads.py``.
"""

import numpy as np
import pytest
import scipy.linalg

from dlcrunner.channels import CHANNEL_LAYOUT
from dlcrunner.config import SimulationCase
from dlcrunner.io.templates import load_turbine
from dlcrunner.simulation.run import run_kernel
from dlcrunner.simulation.setup import kernel_inputs
from dlcrunner.structure.tower import FORE_AFT, SIDE_SIDE, tower_model
from dlcrunner.structure.tower_modes import tower_mode

FA_DISPLACEMENT, SS_DISPLACEMENT = 0, 4  # first fore-aft and first side-to-side mode's displacement in the state

STEADY = {"wind_speed": 8.0, "ti": 0.0, "duration": 60.0, "event_size": 0.0}
TABLE_ROTOR = [("rotor.model", "table")]  # uniform loads: the tower's own response, exactly


def free_vibration(direction_index, kick=0.1):
    """Run from the steady state with the tower top pushed by ``kick`` [m]; return time and deflection."""
    turbine = load_turbine("windpact_1.5mw", TABLE_ROTOR + [("plant.n_turbines", 0), ("solver.output_step", 0.01)])
    inputs = kernel_inputs(turbine, SimulationCase.from_dict(STEADY))
    inputs.initial_state.tower[:, direction_index] += kick
    output, _, code, _ = run_kernel(inputs)
    assert code == 0
    column = CHANNEL_LAYOUT.tower_top_fa_displacement if direction_index == FA_DISPLACEMENT else (
        CHANNEL_LAYOUT.tower_top_ss_displacement
    )
    return turbine, output[:, CHANNEL_LAYOUT.time], output[:, column]


def frequency_and_damping(time, signal):
    """Frequency [Hz] from upward zero crossings and damping ratio from successive peaks (log decrement)."""
    x = signal - signal[-500:].mean()
    up = np.nonzero((x[:-1] < 0) & (x[1:] >= 0))[0]
    crossings = time[up] - x[up] * (time[up + 1] - time[up]) / (x[up + 1] - x[up])
    frequency = 1.0 / np.mean(np.diff(crossings))
    peaks = [np.max(x[a:b]) for a, b in zip(up[:-1], up[1:], strict=True)]
    decrement = np.mean(np.log(np.array(peaks[:-1]) / np.array(peaks[1:])))
    return frequency, decrement / np.sqrt(4 * np.pi**2 + decrement**2)


def test_steady_start_has_no_tower_transient(runner):
    c = runner(overrides=TABLE_ROTOR, **STEADY).channels
    assert np.ptp(c["tower_top_fa_displacement"]) < 1e-9
    assert np.ptp(c["tower_top_ss_displacement"]) < 1e-9


def rigid_rna_frequencies(turbine, direction):
    """Undamped frequencies [Hz] of one direction's modes with the rotor-nacelle assembly as a rigid body."""
    tower = tower_model(turbine, None, turbine.solver.time_step)
    chosen = tower.direction == direction
    block = np.ix_(chosen, chosen)
    values = scipy.linalg.eigh(tower.stiffness_matrix[block], tower.mass_matrix[block], eigvals_only=True)
    return np.sqrt(values) / (2.0 * np.pi)


def test_side_to_side_free_vibration_at_the_mode_with_structural_damping():
    turbine, time, deflection = free_vibration(SS_DISPLACEMENT)
    frequency, damping = frequency_and_damping(time, deflection)
    expected = rigid_rna_frequencies(turbine, SIDE_SIDE)[0]
    # the rotor-nacelle assembly's centre of mass above the top lowers the point-mass mode
    assert expected < tower_mode(turbine.tower, turbine.tower.top_mass, "side_side").frequency
    assert frequency == pytest.approx(expected * np.sqrt(1 - turbine.tower.damping_ratio**2), rel=0.005)
    assert damping == pytest.approx(turbine.tower.damping_ratio, rel=0.1)


def test_fore_aft_free_vibration_is_damped_by_the_rotor():
    # the hub's velocity enters the rotor's relative wind: dT/dV > 0 gives aerodynamic damping
    turbine, time, deflection = free_vibration(FA_DISPLACEMENT)
    frequency, damping = frequency_and_damping(time, deflection)
    assert frequency == pytest.approx(rigid_rna_frequencies(turbine, FORE_AFT)[0], rel=0.03)
    assert damping > 1.5 * turbine.tower.damping_ratio  # the rotor adds about as much as the structure
