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
    # no P-delta moment: the base carries the hub loads only, the statics of a rigid lever
    return tower._replace(weight_moment=np.zeros_like(tower.weight_moment)), turbine.rotor.hub_height


def base_moments(tower, thrust, tilt, lateral, roll):
    """The tower's written channels with the tower at rest, deflected in equilibrium with the loads."""
    state = tower_initial_state(tower, thrust, roll, tilt, lateral)  # q = Q/k, q' = 0: no modal acceleration
    row = np.full(len(CHANNEL_NAMES), np.nan)
    write_tower_channels(row, CHANNEL_LAYOUT, state, thrust, tilt, lateral, roll, tower, np.empty(len(state) // 2))
    return row[CHANNEL_LAYOUT.tower_base_ss_moment], row[CHANNEL_LAYOUT.tower_base_fa_moment]


def test_side_to_side_base_moment_is_the_roll_moment_less_the_lateral_force_times_hub_height(weightless):
    tower, hub_height = weightless
    side, _ = base_moments(tower, 0.0, 0.0, LATERAL, ROLL)
    assert side == pytest.approx(ROLL - LATERAL * hub_height, rel=1e-12)
    lateral_only, _ = base_moments(tower, 0.0, 0.0, LATERAL, 0.0)
    assert lateral_only == pytest.approx(-LATERAL * hub_height, rel=1e-12)  # about 2.5 MN m for 30 kN at 84 m


def test_fore_aft_base_moment_is_the_thrust_times_hub_height_plus_the_tilt_moment(weightless):
    tower, hub_height = weightless
    _, fore_aft = base_moments(tower, THRUST, TILT, 0.0, 0.0)
    assert fore_aft == pytest.approx(THRUST * hub_height + TILT, rel=1e-12)
