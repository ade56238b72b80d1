"""dlc modes --decoupled lists the tower's first modes beside the drivetrain's, at the kernel's ringing frequencies."""

import io

import pandas as pd
import pytest
from click.testing import CliRunner

from dlcrunner.cli import main
from dlcrunner.io.templates import load_turbine
from dlcrunner.structure.tower_modes import tower_mode


@pytest.mark.parametrize("turbine", ["windpact_1.5mw", "nrel_5mw"])
def test_modes_lists_the_tower_fore_aft_and_side_to_side_modes(turbine):
    result = CliRunner().invoke(main, ["modes", "--decoupled", "--turbine", turbine, "--format", "csv"])
    assert result.exit_code == 0, result.output
    frame = pd.read_csv(io.StringIO(result.output)).rename(columns=lambda c: c.split(" [")[0])
    model = load_turbine(turbine)
    for direction, label in (("fore_aft", "fore-aft"), ("side_side", "side-to-side")):
        row = frame[frame["mode"].str.startswith(f"tower 1st {label}")]
        assert len(row) == 1
        expected = tower_mode(model.tower, model.tower.top_mass, direction).frequency
        assert row["frequency"].iloc[0] == pytest.approx(expected, rel=1e-5)  # printed to 6 digits


def test_with_elastodyns_tower_shapes_the_listed_tower_modes_are_the_polynomials():
    # --set tower.mode_shapes=polynomial: ElastoDyn's shapes' first fore-aft mode, 0.3407 Hz, not the beam's 0.3310
    from dlcrunner.structure.tower_shapes import tower_shapes

    command = [
        "modes",
        "--decoupled",
        "--turbine",
        "nrel_5mw",
        "--set",
        "tower.mode_shapes=polynomial",
        "--format",
        "csv",
    ]
    result = CliRunner().invoke(main, command)
    assert result.exit_code == 0, result.output
    frame = pd.read_csv(io.StringIO(result.output)).rename(columns=lambda c: c.split(" [")[0])
    row = frame[frame["mode"].str.startswith("tower 1st fore-aft")]
    tower = load_turbine("nrel_5mw", [("tower.mode_shapes", "polynomial")]).tower
    expected = tower_shapes(tower, tower.top_mass, "fore_aft").frequency[0]
    assert row["frequency"].iloc[0] == pytest.approx(expected, rel=1e-5)
    assert expected / tower_mode(tower, tower.top_mass, "fore_aft").frequency - 1.0 == pytest.approx(0.029, abs=0.002)
