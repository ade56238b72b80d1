"""An event-time spread: each seed meets the event at its own phase of the turbulence, drawn from the case."""

import numpy as np
import pytest

from dlcrunner.campaign import jobs_frame, read_table
from dlcrunner.errors import InputError
from dlcrunner.post.variants import variant_columns

HEADER = "dlc,wind_speed,seeds,duration,transient,event_time,event_size,controller,gearbox,analysis,probability\n"


def jobs_of(tmp_path, event_time, seeds=8, name="t.csv"):
    path = tmp_path / name
    path.write_text(HEADER + f"1.2-FS,7.5,{seeds},120,20,{event_time},0.08,baseline;inertial,2dof,ultimate,1/year\n")
    return read_table(path)


def event_times(jobs, controller):
    return [job.case["event_time"] for job in jobs if job.case["controller"] == controller]


def test_a_range_gives_each_seed_its_own_time_the_same_for_every_controller(tmp_path):
    jobs = jobs_of(tmp_path, "40..80")
    baseline, inertial = event_times(jobs, "baseline"), event_times(jobs, "inertial")
    assert baseline == inertial  # the baseline and the support of a seed stay paired
    assert len(set(baseline)) == 8 and all(40.0 <= t <= 80.0 for t in baseline)
    assert all(abs(round(t / 0.01) * 0.01 - t) < 1e-9 for t in baseline)  # on the 0.01 s grid
    # drawn from the case only: the same table elsewhere, or with more seeds, keeps the first seeds' times
    again = jobs_of(tmp_path, "40..80", seeds=12, name="other.csv")
    assert event_times(again, "baseline")[:8] == baseline
    assert {job.event_time_spread for job in jobs} == {"40..80"}


def test_the_draws_fill_the_range(tmp_path):
    times = np.array(event_times(jobs_of(tmp_path, "40..80", seeds=400), "baseline"))
    # uniform on [40, 80]: mean 60 ± 3 σ/√n with σ = 40/√12
    assert abs(times.mean() - 60.0) < 3 * (40.0 / np.sqrt(12)) / np.sqrt(400)
    assert times.min() < 42.0 and times.max() > 78.0


def test_a_list_is_taken_in_turn_by_the_seeds(tmp_path):
    assert event_times(jobs_of(tmp_path, "50;60;70", seeds=5), "inertial") == [50.0, 60.0, 70.0, 50.0, 60.0]


def test_the_seeds_of_a_spread_are_one_variant(tmp_path):
    frame = jobs_frame(jobs_of(tmp_path, "40..80"))
    columns = variant_columns(frame)
    assert "event_time" not in columns and "event_time_spread" in columns
    assert frame.groupby(columns, dropna=False).ngroups == 2  # baseline and inertial, 8 seeds each


def test_a_fixed_event_time_leaves_the_jobs_table_as_it_was(tmp_path):
    frame = jobs_frame(jobs_of(tmp_path, "60"))
    assert "event_time_spread" not in frame.columns and "event_time" in variant_columns(frame)


@pytest.mark.parametrize(
    ("cell", "message"),
    [
        ("80..40", "needs low < high"),
        ("40..130", "must be < duration"),
        ("10..50", "transient"),
        ("40..50..60", "low..high"),
        ("50;50", "listed twice"),
        ("40..x", "not a number"),
    ],
)
def test_a_bad_spread_names_the_cell(tmp_path, cell, message):
    with pytest.raises(InputError, match=message) as error:
        jobs_of(tmp_path, cell)
    assert "event_time" in str(error.value) or "t.csv" in str(error.value)


def test_a_campaign_over_a_spread_gives_the_distribution_of_the_paired_change(tmp_path):
    from click.testing import CliRunner

    from dlcrunner.cli import main

    table = tmp_path / "spread.csv"
    table.write_text(HEADER + "1.2-FS,7.5,4,60,5,20..40,0.08,baseline;inertial,2dof,ultimate,1/year\n")
    out = tmp_path / "out"
    result = CliRunner().invoke(main, ["run", str(table), "-o", str(out), "-j", "2"])
    assert result.exit_code == 0, result.output
    import pandas as pd

    jobs = pd.read_parquet(out / "jobs.parquet").set_index("job_id")
    assert jobs["event_time"].nunique() == 4 and set(jobs["event_time_spread"]) == {"20..40"}
    comparison = pd.read_parquet(out / "comparison.parquet")
    row = comparison[
        (comparison["channel"] == "lss_torque")
        & (comparison["window"] == "event")
        & (comparison["metric"] == "largest_max")
    ]
    assert len(row) == 1 and int(row["n_pairs"].iloc[0]) == 4  # the four phases pooled into one distribution
    stats = pd.read_parquet(out / "event_stats.parquet")
    peaks = stats[stats["channel"] == "lss_torque"].set_index("job_id")["max"]
    baseline = jobs[jobs["controller"] == "baseline"].reset_index().set_index("seed")["job_id"]
    inertial = jobs[jobs["controller"] == "inertial"]
    changes = [peaks[job] / peaks[baseline[seed]] - 1.0 for job, seed in inertial["seed"].items()]
    assert row["paired_mean_change"].iloc[0] == pytest.approx(np.mean(changes))
    assert row["paired_p90_change"].iloc[0] == pytest.approx(np.percentile(changes, 90))
    report = CliRunner().invoke(main, ["report", str(out), "-o", str(tmp_path / "r.html")])
    assert report.exit_code == 0, report.output
    assert "event at 20..40 s" in (tmp_path / "r.html").read_text()
