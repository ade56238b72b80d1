"""``ldd.parquet`` and ``event_ldd.parquet``: one row per job and channel, the worker's levels and times as lists.

The written files (the aggregation of part files written by the worker's writer, in batches of 3 jobs, then
:func:`dlcrunner.campaign.aggregate.write_campaign`) are compared with the worker's reductions themselves, not
with another path of the aggregation: every row is a done job's channel in job and channel order, its two
lists the worker's values bit for bit, the field units those of the long layout before.
"""

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

from dlcrunner.campaign import aggregate
from dlcrunner.campaign.tables import expand_tables
from dlcrunner.io.job_parts import CHECKSUM_KEY, PART_KEY, job_contents, part_path, write_part
from dlcrunner.io.templates import load_turbine
from dlcrunner.results import LDD_LEVELS, LIST_COLUMNS


def test_the_load_duration_tables_hold_each_job_and_channel_once_with_the_workers_lists(
    tmp_path, synthetic_table, reductions
):
    table = tmp_path / "ldd.csv"
    table.write_text(synthetic_table.format(seeds=3))
    jobs = expand_tables([table])
    records, reduced_of = [], {}
    for index, job in enumerate(jobs):
        record = {"job_id": job.job_id, "fingerprint": "f", "status": "done", "error": None, "wall_time": 0.1}
        if index == 4:  # a failed job: no rows
            records.append({**record, "status": "failed", "error": "diverged"})
            continue
        reduced = {"job_id": job.job_id, **reductions[(1 + job.seed_index % 2, job.case["event_size"] != 0.0)]}
        path = part_path(tmp_path, job.job_id)
        records.append({**record, PART_KEY: path.name, CHECKSUM_KEY: write_part(path, reduced)})
        reduced_of[job.job_id] = reduced
    contents = job_contents(tmp_path, records, tables=True)
    turbine = load_turbine("windpact_1.5mw")
    aggregate.write_campaign(tmp_path, aggregate.campaign_tables(jobs, contents, turbine, batch_jobs=3), {}, records)
    for kind, lists in LIST_COLUMNS.items():
        written = pq.read_table(tmp_path / f"{kind}.parquet")
        expected = [(job_id, row) for job_id, reduced in reduced_of.items() for row in reduced.get(kind) or ()]
        assert len(expected) > 0, kind
        assert written.num_rows == len(expected), kind  # one row per job and channel, not one per level
        assert written.column("job_id").to_pylist() == [job_id for job_id, _ in expected]
        assert written.column("channel").to_pylist() == [row["channel"] for _, row in expected]
        for name in lists:
            assert pa.types.is_list(written.schema.field(name).type), (kind, name)
            got = written.column(name).to_pylist()
            assert all(len(values) == LDD_LEVELS for values in got)
            want = [row[name] for _, row in expected]
            assert np.array_equal(np.array(got).view(np.int64), np.array(want).view(np.int64)), (kind, name)  # bits
        units = {field.name: (field.metadata or {}).get(b"unit") for field in written.schema}
        assert units["level"] == b"channel unit" and units["time_at_or_above"] == b"s", kind
