"""The aggregation's spool lives in the folder it is given (the campaign's output folder), and goes with the pass."""

import os
import tempfile
from pathlib import Path

from dlcrunner.campaign import aggregate
from dlcrunner.campaign.tables import expand_tables
from dlcrunner.io.spool import SPOOL_PREFIX
from dlcrunner.io.templates import load_turbine


def _ours(folder):
    return sorted(p.name for p in folder.glob(f"{SPOOL_PREFIX}{os.getpid()}-*"))


def test_the_spool_is_made_in_the_scratch_folder_not_the_system_temporary_one_and_removed_at_the_end(
    tmp_path, synthetic_table, reductions
):
    # a cluster node's /tmp is often small or memory-backed: the spool grows with the jobs (GBs at 100 000)
    table = tmp_path / "t.csv"
    table.write_text(synthetic_table.format(seeds=2))
    jobs = expand_tables([table])
    records = [{"job_id": job.job_id, "fingerprint": "f", "status": "done", "error": None, "wall_time": 0.1,
                **reductions[(1 + job.seed_index % 2, job.case["event_size"] != 0.0)]} for job in jobs]  # fmt: skip
    scratch = tmp_path / "out"
    scratch.mkdir()
    system = set(_ours(Path(tempfile.gettempdir())))
    during = []
    for _ in aggregate.campaign_tables(jobs, records, load_turbine("windpact_1.5mw"), batch_jobs=3, scratch=scratch):
        during.append(_ours(scratch))
    assert during and all(during)  # the spool's folder and files in the scratch folder while the pass runs
    assert _ours(scratch) == []  # gone with the pass
    assert set(_ours(Path(tempfile.gettempdir()))) == system  # none in the system's
