"""Inertial response against the baseline on the identical wind, per wind speed: the paired figures show the support."""

import pandas as pd
import pytest
from click.testing import CliRunner

from dlcrunner.cli import main
from dlcrunner.io.campaign import read_frame
from dlcrunner.results import PAIRED_KPI_UNITS

TABLE = """dlc,wind_speed,ti,seeds,duration,transient,event_time,event_size,controller,gearbox,analysis,probability
1.2-FS,7.5;15,0.10,2,60,5,20,0.08,baseline;inertial,2dof,ultimate,1/year
"""


@pytest.fixture(scope="module")
def campaign(tmp_path_factory):
    folder = tmp_path_factory.mktemp("paired")
    (folder / "table.csv").write_text(TABLE)
    result = CliRunner().invoke(main, ["run", str(folder / "table.csv"), "-o", str(folder / "out"), "-j", "2"])
    assert result.exit_code == 0, result.output
    return folder / "out"


def test_inertial_response_lifts_the_nadir_slows_the_fall_and_delivers_energy_at_each_wind_speed(campaign):
    paired, metadata = read_frame(campaign / "paired_kpi.parquet")
    assert metadata["paired_kpi_units"] == PAIRED_KPI_UNITS
    jobs = pd.read_parquet(campaign / "jobs.parquet").set_index("job_id")
    paired = paired.join(jobs[["wind_speed", "seed", "controller"]], on="job_id")
    assert sorted(paired["wind_speed"]) == [7.5, 7.5, 15.0, 15.0]  # every inertial job paired, none pooled
    assert (jobs.loc[paired["baseline_job_id"], "seed"].to_numpy() == paired["seed"].to_numpy()).all()
    for wind_speed, group in paired.groupby("wind_speed"):
        assert (group["delta_nadir"] > 0).all(), wind_speed
        assert (group["delta_rocof_500ms"] > 0).all(), wind_speed
        assert (group["extra_energy"] > 0).all(), wind_speed
        assert (group["rotor_speed_dip"] < 0).all(), wind_speed  # the energy comes out of the rotor
        # the steepest sample slope is the instant before the support acts: it hardly moves
        assert (group["delta_max_rocof"].abs() < 0.2 * group["delta_rocof_500ms"]).all(), wind_speed


def test_the_unpaired_energy_kpi_is_dominated_by_the_turbulence(campaign):
    paired = pd.read_parquet(campaign / "paired_kpi.parquet")
    kpi = pd.read_parquet(campaign / "kpi.parquet").set_index("job_id")
    unpaired = (
        kpi.loc[paired["job_id"], "energy_delivered"].to_numpy()
        - kpi.loc[paired["baseline_job_id"], "energy_delivered"].to_numpy()
    )
    # the unpaired KPI (plant energy above its own pre-event mean) differs between seeds by the turbulence;
    # its difference between the paired jobs is the support's net energy over the rest of the run [MWh]
    # (about 10 x on the reheat grid, whose slow recovery keeps the support acting longer)
    spread = kpi["energy_delivered"].max() - kpi["energy_delivered"].min()
    assert spread > 5 * abs(unpaired).max()
