"""The drivetrain's answer to a roll acceleration ``α`` of the nacelle, at zero torques, from rigid-body kinematics.

Every body ``i`` turns in space at its speed relative to the nacelle plus the roll rate, so with no
torque on it ``J_i (ẋ_i + α) = 0``: in a chain of shafts (2dof, 4dof) each relative speed falls at
``−α`` and no shaft twists, the LSS torque does not change and the drivetrain adds no roll inertia.
Rigid gearing ties the generator to ``N`` times the rotor, so the pair turns back at
``r = (J_0 + N J_g) / (J_0 + N² J_g)`` (angular momentum ``(J_0 + N J_g) ẋ`` about the shaft against
the inertia ``J_0 + N² J_g``), the LSS torque takes ``−J_rotor (1 − r) α`` and the pair adds
``J_0 + J_g − (J_0 + N J_g)² / (J_0 + N² J_g)`` of roll inertia at once. The mutation pass of issue 23
turned or dropped each of these terms without a failure of the drivetrain tests.
"""

import numpy as np
import pytest

from dlcrunner.config import SimulationCase
from dlcrunner.drivetrain.models import build_drivetrain
from dlcrunner.drivetrain.room import ROLL_INPUT, drivetrain_model, drivetrain_parameters, roll_acceleration_column
from dlcrunner.io.templates import load_turbine

TURBINE = load_turbine("nrel_5mw")


def models(gearbox):
    record, linear = drivetrain_model(TURBINE, SimulationCase.from_dict({"wind_speed": 8.0, "gearbox": gearbox}), 0.01)
    return record, build_drivetrain(gearbox, drivetrain_parameters(TURBINE))


@pytest.mark.parametrize("gearbox", ["2dof", "4dof"])
def test_in_a_chain_of_shafts_every_body_turns_back_with_the_roll_and_no_shaft_twists(gearbox):
    record, model = models(gearbox)
    column = roll_acceleration_column(model)
    speeds = sorted(inertia.speed_index for inertia in model.inertias)
    np.testing.assert_array_equal(column[speeds], -1.0)
    np.testing.assert_array_equal(np.delete(column, speeds), 0.0)
    assert record.lss_torque_input_row[ROLL_INPUT] == 0.0
    assert record.added_roll_inertia == 0.0


def test_rigid_gearing_turns_back_with_the_ratio_of_momentum_to_inertia():
    record, model = models("rigid")
    j0, jg, n = model.inertias[0].inertia, model.inertias[-1].inertia, record.gear_ratio
    ratio = (j0 + n * jg) / (j0 + n**2 * jg)
    column = roll_acceleration_column(model)
    assert column[model.inertias[0].speed_index] == pytest.approx(-ratio, rel=1e-12)
    assert column[model.inertias[-1].speed_index] == pytest.approx(-n * ratio, rel=1e-12)
    assert 0.8 < ratio < 0.95  # the 5 MW's generator, 97² × 534 kg m², is an eighth of the rotor's inertia
    assert record.lss_torque_input_row[ROLL_INPUT] == pytest.approx(-TURBINE.rotor.inertia * (1.0 - ratio), rel=1e-9)
    added = j0 + jg - (j0 + n * jg) ** 2 / (j0 + n**2 * jg)
    assert record.added_roll_inertia == pytest.approx(added, rel=1e-9)
