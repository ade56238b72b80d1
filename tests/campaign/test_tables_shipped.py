"""The load-case tables shipped in dlc_tables/ expand without error, to the stated job counts."""

from pathlib import Path

import pytest

from dlcrunner.campaign import expand_tables, read_table

TABLES = Path(__file__).resolve().parents[2] / "dlc_tables"
SHIPPED = sorted(TABLES.glob("*.csv"))


def test_tables_are_shipped():
    assert {path.name for path in SHIPPED} >= {"smoke.csv", "frequency_support.csv", "iec61400-1_dlc12.csv"}


@pytest.mark.parametrize("path", SHIPPED, ids=lambda path: path.name)
def test_shipped_table_expands(path):
    jobs = read_table(path)
    assert jobs and all(job.simulation_case() for job in jobs)


def test_shipped_tables_expand_together_without_duplicate_jobs():
    # demo.csv (make run) is by design a small subset of the study's frequency_support.csv,
    # so it is left out here; combining it with the study is rightly refused as duplicate jobs
    jobs = expand_tables([path for path in SHIPPED if path.name != "demo.csv"])
    assert len({job.job_id for job in jobs}) == len(jobs)


def test_demo_is_a_subset_of_the_study():
    study = {job.job_id for job in read_table(TABLES / "frequency_support.csv")}
    demo_events = [job for job in read_table(TABLES / "demo.csv") if job.case["event_size"] != 0]
    assert demo_events and {job.job_id for job in demo_events} <= study


def test_frequency_support_job_count():
    # (2 wind speeds at 10 % TI + 11 of the 4:2:24 NTM sweep) x 6 seeds x 3 event sizes
    # x 6 controllers x 3 gearboxes = 13 x 6 x 3 x 6 x 3
    assert len(read_table(TABLES / "frequency_support.csv")) == 4212


def test_frequency_support_events_are_counted_per_year():
    jobs = read_table(TABLES / "frequency_support.csv")
    assert all(job.events_per_year == (job.case["event_size"] != 0) for job in jobs)


def test_dlc12_job_count_and_ten_minute_series():
    jobs = read_table(TABLES / "iec61400-1_dlc12.csv")
    assert len(jobs) == 11 * 6
    assert all(job.case["duration"] - job.transient == 600.0 and job.analysis == "fatigue" for job in jobs)


def test_smoke_is_short():
    jobs = read_table(TABLES / "smoke.csv")
    assert len(jobs) == 7 and all(10 <= job.case["duration"] <= 60 for job in jobs)
    assert {job.analysis for job in jobs} == {"fatigue", "ultimate"}


def test_study_table_is_the_studys_case():
    # 2 wind speeds x 6 seeds x (3 gearboxes x (baseline + inertial at Eq. 11, 2 x and 3 x H_wt)
    # + on the 2-DOF drivetrain the levers: H_wt 1 and 1.5 x Eq. 11, five filter constants, their combination)
    jobs = read_table(TABLES / "study.csv")
    assert len(jobs) == 2 * 6 * (3 * 4 + 2 + 5 + 1)
    filters = {dict(job.overrides).get("control.inertial.T_filter") for job in jobs}
    assert filters == {None, 0.05, 0.1, 0.2, 0.5, 1.0}
    assert {job.case["wind_speed"] for job in jobs} == {7.5, 15.0}
    assert {job.case["event_size"] for job in jobs} == {0.08}
    assert {job.case["ti"] for job in jobs} == {0.1}
