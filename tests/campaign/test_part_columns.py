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
from dlcrunner.io.job_parts import CHECKSUM_KEY, PART_KEY, TABLE_KEY, job_contents, part_path, read_part, write_part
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
        if index == 3:  # times that are not counts of one step (one ulp off): the part keeps them as they are
            rows = [dict(row) for row in reduced["event_ldd"]]
            times = rows[1]["time_at_or_above"]
            rows[1]["time_at_or_above"] = [*times[:4], float(np.nextafter(times[4], np.inf)), *times[5:]]
            reduced["event_ldd"] = rows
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
    # the extreme events: the governing rows of all jobs' rows as dicts (the parts' values: float32 but each
    # row's own value, read row by row), against those of the batches in Arrow, bit for bit
    read = [{**record, **read_part(tmp_path / "parts" / record[PART_KEY], record[CHECKSUM_KEY])[0]}
            if record["status"] == "done" else record for record in small]  # fmt: skip
    rows = [row for record in read for row in aggregate.extreme_event_rows(record)]
    events = extreme_event_table(batches["jobs"][0], aggregate.extreme_rows_frame(rows))
    assert len(events) > 0
    got = batches["extreme_events"][0]
    pd.testing.assert_frame_equal(got, events, check_exact=True, check_dtype=True)
    # and against the worker's float64 values: the same governing jobs and times, each extreme itself exact,
    # the other concurrent values within float32's rounding (2^-24 relative)
    rows = [row for record in full for row in aggregate.extreme_event_rows(record)]
    exact = extreme_event_table(batches["jobs"][0], aggregate.extreme_rows_frame(rows))
    pd.testing.assert_frame_equal(got, exact, check_exact=False, rtol=2.0**-24, atol=0.0, check_dtype=True)
    for column in ("job_id", "channel", "extreme", "time"):
        assert got[column].tolist() == exact[column].tolist(), column
    own = [(row.channel, index) for index, row in enumerate(exact.itertuples())]
    assert all(got.at[index, channel] == exact.at[index, channel] for channel, index in own)
    assert not got.drop(columns=["job_id", "channel", "extreme", "time"]).equals(
        exact.drop(columns=["job_id", "channel", "extreme", "time"])
    )  # the others did round (format 9)


def test_a_batch_of_parts_of_several_schemas_merges_as_the_permissive_concatenation_of_every_part(
    tmp_path, reductions
):
    import pyarrow as pa

    from dlcrunner.campaign.part_columns import merged_parts
    from dlcrunner.io.job_parts import read_part_table

    tables = []
    for index in range(12):  # fatigue and event jobs interleaved: two schemas (the event kinds of no type)
        reduced = {"job_id": f"j{index}", **reductions[(1 + index % 2, index % 3 == 0)]}
        path = part_path(tmp_path, f"j{index}")
        table, problem = read_part_table(path, write_part(path, reduced))
        assert problem is None
        tables.append(table)
    assert len({table.schema for table in tables}) == 2
    expected = pa.concat_tables(tables, promote_options="permissive")
    merged = merged_parts(tables)
    assert merged.schema.equals(expected.schema, check_metadata=True)
    assert merged.column("job_id").to_pylist() == [f"j{index}" for index in range(12)]
    for name in expected.column_names:
        assert merged.column(name).combine_chunks().equals(expected.column(name).combine_chunks()), name
