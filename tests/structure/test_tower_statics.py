"""Tower statics through the tower room's output function: a weightless tower at rest under given hub loads
carries them to its base by the moment balance about the base (issue 23's mutation pass: the sign of the
lateral force's ``F_y h_hub`` term flipped moved the 8 m/s side-to-side mean from 455 to 350 kN m, unnoticed)."""

import numpy as np
import pytest

from dlcrunner.channels import CHANNEL_LAYOUT, CHANNEL_NAMES
from dlcrunner.io.templates import load_turbine
from dlcrunner.structure.tower import tower_initial_state, tower_model, write_tower_channels

THRUST, TILT, LATERAL, ROLL = 250e3, -400e3, 30e3, 800e3  # [N], [N m], [N], [N m]


@pytest.fixture(scope="module")
def weightless():
    turbine = load_turbine("windpact_1.5mw")
    tower = tower_model(turbine, None, turbine.solver.time_step)
    # no weight (the tower's, the rotor-nacelle assembly's and their P-delta): the base carries the hub loads
    # only, the statics of a rigid lever; at rest the inertia terms vanish
    weightless = tower._replace(weight_moment=np.zeros_like(tower.weight_moment), rna_mass=0.0,
                                rna_first_moment_x=0.0, rna_first_moment_z=0.0)  # fmt: skip
    return weightless, turbine.rotor.hub_height


def base_moments(tower, thrust, tilt, lateral, roll):
    """The tower's written channels with the tower at rest, deflected in equilibrium with the loads."""
    state = tower_initial_state(tower, thrust, roll, tilt, lateral)  # q = Q/k, q' = 0: no modal acceleration
    row = np.full(len(CHANNEL_NAMES), np.nan)
    write_tower_channels(row, CHANNEL_LAYOUT, state, thrust, tilt, lateral, roll, tower, np.empty(len(state) // 2))
    return row[CHANNEL_LAYOUT.tower_base_ss_moment], row[CHANNEL_LAYOUT.tower_base_fa_moment]


def tower_top_displacement(tower, thrust, tilt, lateral, roll):
    """The tower top's fore-aft displacement [m] in equilibrium with the loads."""
    state = tower_initial_state(tower, thrust, roll, tilt, lateral)
    row = np.full(len(CHANNEL_NAMES), np.nan)
    write_tower_channels(row, CHANNEL_LAYOUT, state, thrust, tilt, lateral, roll, tower, np.empty(len(state) // 2))
    return row[CHANNEL_LAYOUT.tower_top_fa_displacement]


def test_side_to_side_base_moment_is_the_roll_moment_less_the_lateral_force_times_hub_height(weightless):
    tower, hub_height = weightless
    side, _ = base_moments(tower, 0.0, 0.0, LATERAL, ROLL)
    # the roll reaction acts about the tilted shaft: its share about the tower's x axis is R cos τ
    assert side == pytest.approx(ROLL * tower.shaft_cos - LATERAL * hub_height, rel=1e-12)
    lateral_only, _ = base_moments(tower, 0.0, 0.0, LATERAL, 0.0)
    assert lateral_only == pytest.approx(-LATERAL * hub_height, rel=1e-12)  # about 2.5 MN m for 30 kN at 84 m


def test_fore_aft_base_moment_is_the_thrust_times_hub_height_plus_the_tilt_moment(weightless):
    tower, hub_height = weightless
    _, fore_aft = base_moments(tower, THRUST, TILT, 0.0, 0.0)
    # the thrust along the tilted shaft at the apex (x_h upwind, h_hub up): T (h_hub cos τ − x_h sin τ)
    lever = hub_height * tower.shaft_cos - tower.apex_downwind * tower.shaft_sin
    # and the thrust's vertical part on the deflected top's arm u (second order: 8 kN m of 20 MN m)
    u = tower_top_displacement(tower, THRUST, TILT, 0.0, 0.0)
    assert fore_aft == pytest.approx(THRUST * lever + TILT - u * THRUST * tower.shaft_sin, rel=1e-12)
