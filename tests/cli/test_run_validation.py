"""dlc run refuses an uncontrollable turbine before any job, and takes list-valued template columns."""

import pandas as pd
from click.testing import CliRunner

from dlcrunner.cli import main

SMOKE_ROW = "dlc,wind_speed,seeds,ti,duration,event_time,event_size,controller,gearbox,analysis{extra_header}\n"


def invoke(*args):
    result = CliRunner().invoke(main, [str(a) for a in args])
    return result.exit_code, result.output + (result.stderr if result.stderr_bytes is not None else "")


def test_an_uncontrollable_turbine_is_bad_input_before_any_job(tmp_path):
    table = tmp_path / "t.csv"
    table.write_text(SMOKE_ROW.format(extra_header="") + "1.2,8,1,0.1,30,10,0,baseline,2dof,fatigue\n")
    out = tmp_path / "out"
    code, text = invoke("run", table, "-o", out, "--set", "control.region2_gain=1000")
    assert code == 2, text
    assert "Traceback" not in text
    assert "cannot be controlled" in text and "region-3" in text
    assert not (out / "jobs").exists() or not any((out / "jobs").iterdir())


def test_a_list_valued_template_column_sets_its_values_per_row(tmp_path):
    table = tmp_path / "t.csv"
    table.write_text(
        SMOKE_ROW.format(extra_header=",fatigue.wohler_exponents.lss_torque")
        + '1.2,8,1,0.1,30,10,0,baseline,2dof,fatigue,"[3.0, 5.0]"\n'
    )
    out = tmp_path / "out"
    code, text = invoke("run", table, "-o", out, "-j", 1)
    assert code == 0, text
    dels = pd.read_parquet(out / "del.parquet").query("channel == 'lss_torque'")
    assert sorted(dels["m"]) == [3.0, 5.0]
    jobs = pd.read_parquet(out / "jobs.parquet")
    assert jobs["fatigue.wohler_exponents.lss_torque"].tolist() == ["[3.0, 5.0]"]
