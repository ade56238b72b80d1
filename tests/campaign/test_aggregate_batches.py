"""A part that changed after its record stops the aggregation's pass with the one line, and leaves no spool.

The parts are read ahead and made Python values in reader threads (:func:`dlcrunner.io.job_parts.job_contents`):
the problem a thread finds is raised in the pass, in job order, as the ``InputError`` naming the part.
"""

import pytest

from dlcrunner.campaign import aggregate
from dlcrunner.campaign.tables import expand_tables
from dlcrunner.errors import InputError
from dlcrunner.io.job_parts import CHECKSUM_KEY, PART_KEY, job_contents, part_path, write_part
from dlcrunner.io.templates import load_turbine


def test_a_part_altered_after_its_record_stops_the_pass_with_one_line_and_no_spool_left(
    tmp_path, synthetic_table, reductions
):
    table = tmp_path / "t.csv"
    table.write_text(synthetic_table.format(seeds=3))
    jobs = expand_tables([table])
    records = []
    for job in jobs:
        reduced = {"job_id": job.job_id, **reductions[(1 + job.seed_index % 2, job.case["event_size"] != 0.0)]}
        path = part_path(tmp_path, job.job_id)
        record = {"job_id": job.job_id, "fingerprint": "f", "status": "done", "error": None, "wall_time": 0.1}
        records.append({**record, PART_KEY: path.name, CHECKSUM_KEY: write_part(path, reduced)})
    path = tmp_path / "parts" / records[-2][PART_KEY]
    path.write_bytes(path.read_bytes()[:-1])  # a part changed after its record was written
    out = tmp_path / "out"
    out.mkdir()
    tables = aggregate.campaign_tables(
        jobs, job_contents(tmp_path, records, tables=True), load_turbine("windpact_1.5mw"), batch_jobs=3, scratch=out
    )
    with pytest.raises(InputError) as error:
        aggregate.write_campaign(out, tables, {"tables": ["t.csv"]}, records)
    assert error.value.source == str(path)
    assert error.value.message == f"its part file {path} does not match the record's checksum: run dlc run again"
    assert not list(out.glob(".dlc-aggregate-*"))  # the spool gone
