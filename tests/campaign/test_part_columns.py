"""The reduction tables flattened from part files in Arrow equal those built row by row from the records.

Two independent paths over the same worker reductions (``reduce_simulation`` of synthetic series, event
and fatigue jobs, a failed job among them): :func:`dlcrunner.campaign.aggregate.record_frames` (Python
objects, one row dict at a time) and the aggregation's path (the parts written by the worker's writer,
read back as one-row Arrow tables, flattened batch by batch with Arrow compute,
:mod:`dlcrunner.campaign.part_columns`). Every table must be equal: columns, dtypes, values bit for bit.
"""

import numpy as np
import pandas as pd
import pytest

from dlcrunner.campaign import aggregate
from dlcrunner.campaign.tables import expand_tables
from dlcrunner.io.job_parts import CHECKSUM_KEY, PART_KEY, TABLE_KEY, job_contents, part_path, write_part
from dlcrunner.io.templates import load_turbine
from dlcrunner.post.extreme_events import extreme_event_table
from dlcrunner.results import REDUCTION_COLUMNS


@pytest.mark.parametrize("batch_jobs", [3, 500])
def test_arrow_flattened_tables_equal_the_row_by_row_frames(tmp_path, synthetic_table, reductions, batch_jobs):
    table = tmp_path / "flat.csv"
    table.write_text(synthetic_table.format(seeds=3))
    jobs = expand_tables([table])
    small, full = [], []
    for index, job in enumerate(jobs):
        record = {"job_id": job.job_id, "fingerprint": "f", "status": "done", "error": None, "wall_time": 0.1}
        if index == 4:  # a failed job: no rows
            record.update(status="failed", error="diverged")
            small.append(record)
            full.append(record)
            continue
        reduced = {"job_id": job.job_id, **reductions[(1 + job.seed_index % 2, job.case["event_size"] != 0.0)]}
        # this template has no S-N curves: damage rows as the worker gives them with one
        reduced["damage"] = [{"channel": "lss_torque", "damage": 1e-3 * (index + 1) / 3, "record_time": 110.0}]
        if index == 2:  # a row whose levels np.linspace does not rebuild: the part keeps them whole
            ldd = [dict(row) for row in reduced["ldd"]]
            ldd[0]["level"] = [*ldd[0]["level"][:2], float(np.nextafter(ldd[0]["level"][2], 0)), *ldd[0]["level"][3:]]
            reduced["ldd"] = ldd
        path = part_path(tmp_path, job.job_id)
        small.append({**record, PART_KEY: path.name, CHECKSUM_KEY: write_part(path, reduced)})
        full.append({**record, **reduced})
    expected = aggregate.record_frames(full)
    contents = list(job_contents(tmp_path, small, tables=True))
    assert all(TABLE_KEY in record for record in contents if record["status"] == "done")
    turbine = load_turbine("windpact_1.5mw")
    batches: dict[str, list] = {}
    for kind, frame in aggregate.campaign_tables(jobs, contents, turbine, batch_jobs=batch_jobs):
        batches.setdefault(kind, []).append(aggregate.batch_frame(frame))
    for kind in REDUCTION_COLUMNS:
        got = pd.concat(batches[kind], ignore_index=True) if len(batches[kind]) > 1 else batches[kind][0]
        assert len(got) > 0, kind
        pd.testing.assert_frame_equal(got, expected[kind], check_exact=True, check_dtype=True, obj=kind)
    # the extreme events: the governing rows of all jobs' rows as dicts, against those of the batches in Arrow
    rows = [row for record in full for row in aggregate.extreme_event_rows(record)]
    events = extreme_event_table(batches["jobs"][0], aggregate.extreme_rows_frame(rows))
    assert len(events) > 0
    pd.testing.assert_frame_equal(batches["extreme_events"][0], events, check_exact=True, check_dtype=True)
