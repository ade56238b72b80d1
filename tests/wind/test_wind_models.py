"""The wind-model registry end to end: Mann and Kaimal cases and replayed box files run through the table rotor."""

import re
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from dlcrunner.cli import main
from dlcrunner.config import SimulationCase
from dlcrunner.io.templates import load_turbine
from dlcrunner.io.wind_boxes import read_box, write_hawc2_set
from dlcrunner.simulation.run import simulate
from dlcrunner.wind.box import rotor_effective_series
from dlcrunner.wind.generate import generated_box
from dlcrunner.wind.inflow import WIND_MODEL_SUMMARIES, WIND_MODELS

CASE = {"wind_speed": 10.0, "ti": 0.1, "seed": 2, "duration": 30.0}


def test_every_registered_model_has_its_summary_and_mann_is_the_templates_default():
    assert tuple(WIND_MODEL_SUMMARIES) == tuple(WIND_MODELS) == ("rotor_effective", "mann", "kaimal")
    for name in ("windpact_1.5mw", "nrel_5mw"):
        turbine = load_turbine(name)
        assert (turbine.wind.turbulence, turbine.rotor.model) == ("mann", "bem")  # as the study's HAWC2 runs


def test_the_model_page_lists_every_wind_model_of_the_registry_in_order():
    readme = (Path(__file__).resolve().parents[2] / "docs" / "model.md").read_text(encoding="utf-8")
    label = "one of the wind models (`wind.turbulence`):"
    start = readme.index(label) + len(label)
    assert re.findall(r"`([^`]+)`", readme[start : readme.index(".", start)]) == list(WIND_MODELS)


@pytest.mark.parametrize("model", ["mann", "kaimal"])
def test_a_box_case_runs_and_the_table_rotor_sees_the_box_disk_average(model):
    turbine = load_turbine("nrel_5mw", [("wind.turbulence", model)])
    case = SimulationCase.from_dict(CASE)
    result = simulate(turbine, case)
    box = generated_box(model, turbine, case)
    dt = turbine.solver.time_step
    expected = rotor_effective_series(box, turbine.rotor.tip_radius, 10.0, dt, int(round(30.0 / dt)))
    every = int(round(turbine.solver.output_step / dt))
    np.testing.assert_allclose(result.channels["wind_speed"], expected[::every][: len(result.channels["wind_speed"])])
    assert np.std(result.channels["wind_speed"]) > 0.02  # 30 s of a rotor average: small but turbulent
    assert np.isfinite(result.channels["power_electric"]).all()


def test_steady_wind_with_a_box_model_is_steady():
    turbine = load_turbine("nrel_5mw", [("wind.turbulence", "mann")])
    result = simulate(turbine, SimulationCase.from_dict({**CASE, "ti": 0.0}))
    assert np.ptp(result.channels["wind_speed"]) == 0.0


def test_a_written_box_is_replayed_through_wind_box(tmp_path):
    turbine = load_turbine("nrel_5mw", [("wind.turbulence", "mann")])
    case = SimulationCase.from_dict(CASE)
    write_hawc2_set(tmp_path, generated_box("mann", turbine, case))
    replay = load_turbine("nrel_5mw", [("wind.box", str(tmp_path / "box.json"))])
    generated, replayed = simulate(turbine, case), simulate(replay, case)
    np.testing.assert_allclose(replayed.channels["wind_speed"], generated.channels["wind_speed"], atol=1e-6)


def test_dlc_wind_writes_a_box_set_and_its_statistics(tmp_path):
    result = CliRunner().invoke(
        main,
        ["wind", "--wind-speed", "10", "--ti", "0.1", "--seed", "1", "--turbine", "nrel_5mw", "--duration", "60",
         "-o", str(tmp_path)],
    )  # fmt: skip
    assert result.exit_code == 0, result.output
    assert "mann box 256 × 32 × 32" in result.output and "σ_v/σ_u" in result.output
    box = read_box(tmp_path, 90.0, 10.0)
    assert box.u.shape == (256, 32, 32)
    assert float(np.std(box.u)) == pytest.approx(1.0, rel=0.5)


def test_dlc_wind_turbsim_format_and_a_bad_grid(tmp_path):
    runner = CliRunner()
    ok = runner.invoke(
        main, ["wind", "--wind-speed", "8", "--model", "kaimal", "--duration", "20", "--format", "turbsim",
               "-o", str(tmp_path)],
    )  # fmt: skip
    assert ok.exit_code == 0, ok.output
    assert read_box(tmp_path / "box.bts", 84.3, 8.0).u.shape[1:] == (32, 32)
    bad = runner.invoke(main, ["wind", "--wind-speed", "8", "--grid", "8192x32", "-o", str(tmp_path)])
    assert bad.exit_code == 2
    assert bad.output.strip().splitlines() == [
        "error: command line: --grid: '8192x32': expected three point counts NXxNYxNZ, e.g. 8192x32x32"
    ]


def test_a_mann_case_runs_through_the_per_blade_rotor_and_loads_the_blades_more_than_uniform_wind():
    # the per-blade rotor samples the box at every element: rotationally sampled turbulence (rigid
    # blades, no tower shadow, so that the turbulence is the only difference)
    case = SimulationCase.from_dict({"wind_speed": 11.0, "ti": 0.12, "seed": 1, "duration": 30.0})
    flap = {}
    for model in ("rotor_effective", "mann"):
        rigid_no_shadow = [("rotor.model", "bem"), ("blade.flexible", False), ("aero.tower_shadow", False)]
        turbine = load_turbine("nrel_5mw", [*rigid_no_shadow, ("wind.turbulence", model)])
        channels = simulate(turbine, case).channels
        assert np.isfinite(channels["power_electric"]).all()
        flap[model] = np.std(channels["blade1_root_flap_moment"])
    assert flap["mann"] > 1.2 * flap["rotor_effective"]
