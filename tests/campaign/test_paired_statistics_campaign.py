"""The study case at 7.5 m/s: paired statistics of comparison.parquet, the load pulse of paired_loads.parquet."""

import csv
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from click.testing import CliRunner

from dlcrunner.cli import main
from dlcrunner.io.campaign import read_frame

STUDY = Path(__file__).resolve().parents[2] / "dlc_tables" / "study.csv"
T_95_2 = 2.919986  # Student t, 95th percentile, 2 degrees of freedom: the two-sided 90 % interval of 3 seeds


@pytest.fixture(scope="module")
def campaign(tmp_path_factory):
    """The shipped study table's first two rows (Figs. 9-11) cut to 7.5 m/s, 3 seeds and the rigid drivetrain."""
    folder = tmp_path_factory.mktemp("study")
    lines = [line for line in STUDY.read_text().splitlines() if not line.startswith("#")]
    rows = list(csv.DictReader(lines))[:2]
    for row in rows:
        row.update(wind_speed="7.5", seeds="3", gearbox="rigid")
    with (folder / "study.csv").open("w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    result = CliRunner().invoke(main, ["run", str(folder / "study.csv"), "-o", str(folder / "out"), "-j", "2"])
    assert result.exit_code == 0, result.output
    return folder / "out"


def test_paired_mean_and_interval_equal_a_hand_computation_from_event_stats(campaign):
    comparison, _ = read_frame(campaign / "comparison.parquet")
    jobs = pd.read_parquet(campaign / "jobs.parquet").set_index("job_id")
    stats = pd.read_parquet(campaign / "event_stats.parquet")
    peaks = stats[stats["channel"] == "lss_torque"].set_index("job_id")["max"]
    rows = comparison[
        (comparison["channel"] == "lss_torque")
        & (comparison["window"] == "event")
        & (comparison["metric"] == "largest_max")
        & (comparison["controller"] == "inertial")
    ]
    assert len(rows) == 3  # H_wt from Eq. 11, 7.2 s and 10.8 s
    inertial = jobs[(jobs["controller"] == "inertial")]
    baseline = jobs[jobs["controller"] == "baseline"].reset_index().set_index("seed")["job_id"]
    key = "control.inertial.H_wt"
    for _, row in rows.iterrows():
        same = inertial[key].isna() if pd.isna(row[key]) else inertial[key] == row[key]
        chosen = inertial[same]
        changes = np.array([peaks[job] / peaks[baseline[seed]] - 1.0 for job, seed in chosen["seed"].items()])
        half = T_95_2 * np.std(changes, ddof=1) / np.sqrt(changes.size)
        assert row["n_pairs"] == changes.size == 3
        assert row["paired_mean_change"] == pytest.approx(changes.mean(), rel=1e-9)
        assert row["paired_ci_low"] == pytest.approx(changes.mean() - half, rel=1e-5)
        assert row["paired_ci_high"] == pytest.approx(changes.mean() + half, rel=1e-5)
        assert row["share_above_threshold"] == pytest.approx(np.mean(changes > 0.05))
        largest = max(peaks[job] for job in chosen.index) / max(peaks[baseline[s]] for s in chosen["seed"]) - 1
        assert row["relative_change"] == pytest.approx(largest)  # the largest maxima, still there


def test_every_inertial_job_at_7_5_m_s_adds_a_positive_lss_torque_pulse(campaign):
    paired, metadata = read_frame(campaign / "paired_loads.parquet")
    jobs = pd.read_parquet(campaign / "jobs.parquet").set_index("job_id")
    lss = paired[paired["channel"] == "lss_torque"].join(jobs[["controller", "seed", "event_time"]], on="job_id")
    inertial = jobs.index[jobs["controller"] == "inertial"]
    assert sorted(lss["job_id"]) == sorted(inertial)  # every inertial job, each with its own seed's baseline
    assert (jobs.loc[lss["baseline_job_id"], "seed"].to_numpy() == lss["seed"].to_numpy()).all()
    # the support's torque pulse, not the gusts: a few % of the mean torque in every seed, within seconds of the event
    assert (lss["relative_peak_increment"] > 0.03).all(), lss[["peak_increment", "relative_peak_increment"]]
    assert ((lss["time_of_peak_increment"] > 0.0) & (lss["time_of_peak_increment"] < 5.0)).all()


def test_without_normal_production_the_report_gives_per_event_increments_not_a_lifetime(campaign, tmp_path):
    html = tmp_path / "report.html"
    result = CliRunner().invoke(main, ["report", str(campaign), "-o", str(html)])
    assert result.exit_code == 0, result.output
    text = html.read_text(encoding="utf-8")
    assert "This campaign has no normal production: it shows no lifetime DEL" in text
    assert "Per-event DEL increments" in text
    assert "Lifetime damage-equivalent loads" not in text  # N events a year alone are no lifetime
