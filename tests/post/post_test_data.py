"""Small hand-made jobs, stats and DEL frames whose campaign tables are computed by hand in the tests."""

import numpy as np
import pandas as pd

JOB_COLUMNS = [
    "job_id", "name", "dlc", "wind_speed", "seed", "seed_index", "controller", "gearbox", "event_size",
    "analysis", "psf", "probability", "events_per_year", "duration", "transient", "status",
]  # fmt: skip


def make_jobs():
    """DLC 1.2 (normal production, 6 and 10 m/s, 2 seeds) and E1 (event 0.08 pu at 6 m/s, 2 seeds),
    each for baseline and inertial; the inertial event seed 2 (job 12) failed."""
    rows = []
    job_id = 0
    for controller in ("baseline", "inertial"):
        for wind_speed in (6.0, 10.0):
            for seed_index, seed in enumerate((101, 102)):
                job_id += 1
                rows.append([job_id, f"j{job_id}", "1.2", wind_speed, seed, seed_index, controller, "2dof", 0.0,
                             "fatigue", 1.25, 0.9, np.nan, 660.0, 60.0, "done"])  # fmt: skip
    for controller in ("baseline", "inertial"):
        for seed_index, seed in enumerate((201, 202)):
            job_id += 1
            rows.append([job_id, f"j{job_id}", "E1", 6.0, seed, seed_index, controller, "2dof", 0.08,
                         "fatigue", 1.35, np.nan, 2.0, 160.0, 60.0, "done"])  # fmt: skip
    jobs = pd.DataFrame(rows, columns=JOB_COLUMNS)
    jobs.loc[jobs["job_id"] == 12, "status"] = "failed"
    jobs["ti"], jobs["event_time"] = np.nan, 60.0  # optional variant columns, as jobs_frame writes them
    return jobs


# job_id: (min, max) of lss_torque [kNm]
LSS_EXTREMES = {
    1: (10.0, 100.0), 2: (20.0, 110.0), 3: (30.0, 200.0), 4: (40.0, 190.0),  # baseline 1.2
    5: (12.0, 104.0), 6: (18.0, 116.0), 7: (28.0, 210.0), 8: (36.0, 198.0),  # inertial 1.2
    9: (-5.0, 150.0), 10: (-9.0, 170.0),  # baseline E1
    11: (-20.0, 180.0), 12: (-99.0, 999.0),  # inertial E1; job 12 failed (a stale row that must be ignored)
}  # fmt: skip
# job_id: DEL of lss_torque at m = 4 [kNm]
LSS_DELS = {
    1: 10.0,
    2: 12.0,
    3: 20.0,
    4: 22.0,
    5: 11.0,
    6: 13.0,
    7: 21.0,
    8: 24.0,
    9: 30.0,
    10: 40.0,
    11: 45.0,
    12: 99.0,
}


def make_stats():
    return pd.DataFrame(
        [(job, "lss_torque", "kNm", low, high, 0.5 * (low + high), 1.0) for job, (low, high) in LSS_EXTREMES.items()],
        columns=["job_id", "channel", "unit", "min", "max", "mean", "std"],
    )


def make_dels():
    n_eq = {job: 600.0 if job <= 8 else 100.0 for job in LSS_DELS}
    return pd.DataFrame(
        [(job, "lss_torque", 4.0, n_eq[job], value) for job, value in LSS_DELS.items()],
        columns=["job_id", "channel", "m", "n_eq", "del"],
    )


def row(frame, **where):
    selected = frame
    for column, value in where.items():
        selected = selected[selected[column] == value]
    assert len(selected) == 1, where
    return selected.iloc[0]
