"""The tower-top side-to-side moment of an inertial-response event is a load of its own, not ``N T_em``.

The study (HAWC2) saw the tower-top side moment rise less than the LSS torque (+10 % against
+13–15 %): the moment carries the tower's side-to-side dynamics and the rotor-nacelle
assembly's weight and inertia besides the generator torque's reaction.
"""

import numpy as np
import pytest
import scipy.linalg

from dlcrunner.io.templates import load_turbine
from dlcrunner.structure.tower import SIDE_SIDE, tower_model

EVENT = {"wind_speed": 7.5, "ti": 0.08, "seed": 2, "duration": 90.0, "event_time": 30.0, "event_size": 0.08,
         "controller": "inertial"}  # fmt: skip


@pytest.fixture(scope="module")
def event_run(runner):
    overrides = [("solver.output_step", 0.02)]
    return load_turbine("windpact_1.5mw", overrides), runner(overrides=overrides, **EVENT).channels


@pytest.fixture(scope="module")
def untilted_event_run(runner):
    # without the shaft tilt the rotor's yaw moment does not roll the top (−M_z sin τ): what the moment carries
    # beyond the drivetrain's reaction is then the lateral force's arm and the tower's own dynamics
    overrides = [("solver.output_step", 0.02), ("rotor.shaft_tilt", 0.0)]
    return load_turbine("windpact_1.5mw", overrides), runner(overrides=overrides, **EVENT).channels


def test_side_moment_is_not_proportional_to_the_generator_torque(event_run):
    turbine, c = event_run
    reaction = c["gen_torque"] * turbine.drivetrain.gear_ratio
    ratio = c["tower_top_side_moment"] / reaction
    assert np.std(ratio) > 0.003  # the old model: exactly 1.000000 at every sample
    # the reaction dominates: its share cos τ, and the rotor's yaw moment's roll −M_z sin τ (1.4 % of it here)
    assert abs(np.mean(ratio) - np.cos(np.radians(turbine.rotor.shaft_tilt))) < 0.02


def test_side_moment_rings_at_the_tower_side_to_side_mode(untilted_event_run):
    turbine, c = untilted_event_run
    tower = tower_model(turbine, None, turbine.solver.time_step)
    chosen = tower.direction == SIDE_SIDE
    block = np.ix_(chosen, chosen)
    first = np.sqrt(scipy.linalg.eigh(tower.stiffness_matrix[block], tower.mass_matrix[block], eigvals_only=True)[0])
    first /= 2.0 * np.pi
    # what the moment carries beyond the drivetrain's reaction about the tilted shaft
    rest = c["tower_top_side_moment"] - c["gen_torque"] * turbine.drivetrain.gear_ratio * np.cos(
        np.radians(turbine.rotor.shaft_tilt)
    )
    t = c["time"]
    keep = t > 10.0
    x = rest[keep] - rest[keep].mean()
    dt = t[1] - t[0]
    spectrum = np.abs(np.fft.rfft(x * np.hanning(x.size))) ** 2
    frequency = np.fft.rfftfreq(x.size, dt)
    near = np.abs(frequency / first - 1.0) < 0.05
    beside = (np.abs(frequency / first - 0.7) < 0.1) | (np.abs(frequency / first - 1.3) < 0.1)
    # a resonance peak of the tower at its 1st side-to-side mode, above the neighbouring turbulence
    assert spectrum[near].mean() > 3.0 * spectrum[beside].mean()
