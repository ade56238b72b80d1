"""The reductions over all jobs, computed a run of channels at a time from the spool, equal those of all rows.

Two paths over the same worker reductions (event and fatigue jobs, a failed one, damage rows, the
campaign streamed in batches of 3 jobs): the aggregation's (per-job tables spooled by channel, read back
in runs of channels, the LRDs as the parts hold them, one row per job and channel pair) and the ``post``
functions called once on the whole long frames of :func:`dlcrunner.campaign.aggregate.record_frames`.
Every reduced table must be equal, dtypes and bits; with one channel a run (``CHUNK_ROWS`` = 1) and with
all channels in one run.
"""

import pandas as pd
import pytest

from dlcrunner.campaign import aggregate, channel_reductions
from dlcrunner.campaign.tables import expand_tables
from dlcrunner.io.templates import load_turbine
from dlcrunner.post.comparison import comparison_table
from dlcrunner.post.extremes import characteristic_extremes
from dlcrunner.post.lifetime import wind_class_mean_speed
from dlcrunner.post.lifetime_spectra import lifetime_damage_table, lifetime_lrd_table
from dlcrunner.post.lifetime_table import lifetime_table

REDUCED = ("extremes", "event_extremes", "lifetime", "lifetime_damage", "lifetime_lrd", "comparison")


def whole_reductions(frames: dict[str, pd.DataFrame], turbine) -> dict[str, pd.DataFrame]:
    """The reductions of all rows at once, as the aggregation made them before it spooled them."""
    jobs = frames["jobs"]
    lifetime = {
        "mean_speed": wind_class_mean_speed(turbine.fatigue.wind_class),
        "lifetime_years": turbine.fatigue.lifetime_years,
        "combine_with_normal_production": True,
        "event_analyses": aggregate.EVENT_ANALYSES,
    }
    cycles = turbine.fatigue.lifetime_equivalent_cycles
    out = {
        "extremes": characteristic_extremes(jobs, frames["stats"]),
        "event_extremes": characteristic_extremes(jobs, frames["event_stats"]),
        "lifetime": lifetime_table(jobs, frames["del"], lifetime_equivalent_cycles=cycles, **lifetime),
        "lifetime_damage": lifetime_damage_table(jobs, frames["damage"], **lifetime),
        "lifetime_lrd": lifetime_lrd_table(jobs, frames["lrd"], **lifetime),
    }
    run = comparison_table(jobs, frames["stats"], frames["del"], out["extremes"], window="run")
    event = comparison_table(jobs, frames["event_stats"], frames["event_del"], out["event_extremes"], window="event")
    out["comparison"] = pd.concat([run, event], ignore_index=True)
    return out


@pytest.mark.parametrize("chunk_rows", [1, 10**9])
def test_reductions_of_runs_of_channels_equal_those_of_all_rows(
    tmp_path, synthetic_table, reductions, monkeypatch, chunk_rows
):
    table = tmp_path / "channels.csv"
    table.write_text(synthetic_table.format(seeds=3))
    jobs = expand_tables([table])
    records = []
    for index, job in enumerate(jobs):
        record = {"job_id": job.job_id, "fingerprint": "f", "status": "done", "error": None, "wall_time": 0.1}
        if index == 4:
            record.update(status="failed", error="diverged")
        else:
            record.update(reductions[(1 + job.seed_index % 2, job.case["event_size"] != 0.0)])
            damage = [{"channel": name, "damage": 1e-3 * (index + 1), "record_time": 110.0}
                      for name in ("lss_torque", "tower_base_fa_moment")]  # fmt: skip
            record["damage"] = damage
        records.append(record)
    turbine = load_turbine("windpact_1.5mw")
    monkeypatch.setattr(channel_reductions, "CHUNK_ROWS", chunk_rows)  # the default of the aggregation's call
    got = aggregate.campaign_frames(jobs, records, turbine)  # batches of BATCH_JOBS: one here
    streamed: dict[str, list] = {}
    for kind, frame in aggregate.campaign_tables(jobs, records, turbine, batch_jobs=3):
        streamed.setdefault(kind, []).append(aggregate.batch_frame(frame))
    frames = {"jobs": got["jobs"], **aggregate.record_frames(records)}
    expected = whole_reductions(frames, turbine)
    for kind in REDUCED:
        assert len(expected[kind]) > 0, kind
        pd.testing.assert_frame_equal(got[kind], expected[kind], check_exact=True, obj=kind)
        (batched,) = streamed[kind]
        pd.testing.assert_frame_equal(batched, expected[kind], check_exact=True, obj=f"{kind}, batches of 3")
    assert got["lifetime_lrd"]["channel"].nunique() >= 1
    assert got["lifetime_damage"]["channel"].nunique() == 2
