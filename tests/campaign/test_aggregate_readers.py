"""The aggregation's reader processes make the same result files as the pass in one process.

The same parts (event and fatigue jobs, a failed one) aggregated by :func:`campaign_tables` in the ``dlc``
process (``readers=0``) and with one and two reader processes (``ReaderPool``, batches of 3 jobs: several
batches per reader, taken back in order): every one of the 21 result files byte-identical. A part altered
after its record: the reader's error is the one line the ``dlc`` process raises, and no reader is left.
"""

import hashlib

import pytest

from dlcrunner.campaign import aggregate
from dlcrunner.campaign.tables import expand_tables
from dlcrunner.errors import InputError
from dlcrunner.io.job_parts import CHECKSUM_KEY, PART_KEY, job_contents, part_path, write_part
from dlcrunner.io.templates import load_turbine
from dlcrunner.results import RESULT_KINDS


def _campaign(tmp_path, synthetic_table, reductions):
    table = tmp_path / "t.csv"
    table.write_text(synthetic_table.format(seeds=3))
    jobs = expand_tables([table])
    records = []
    for index, job in enumerate(jobs):
        record = {"job_id": job.job_id, "fingerprint": "f", "status": "done", "error": None, "wall_time": 0.1}
        if index == 5:
            records.append({**record, "status": "failed", "error": "diverged"})
            continue
        reduced = {"job_id": job.job_id, **reductions[(1 + job.seed_index % 2, job.case["event_size"] != 0.0)]}
        path = part_path(tmp_path, job.job_id)
        records.append({**record, PART_KEY: path.name, CHECKSUM_KEY: write_part(path, reduced)})
    return jobs, records


def _digests(tmp_path, jobs, records, readers, name):
    out = tmp_path / name
    out.mkdir()
    turbine = load_turbine("windpact_1.5mw")
    contents = job_contents(tmp_path, records, tables=True)
    tables = aggregate.campaign_tables(jobs, contents, turbine, batch_jobs=3, scratch=out, readers=readers)
    aggregate.write_campaign(out, tables, {"tables": ["t.csv"]}, records)
    return {kind: hashlib.sha256((out / f"{kind}.parquet").read_bytes()).hexdigest() for kind in RESULT_KINDS}


def test_reader_processes_write_the_same_bytes_as_the_pass_in_one_process(tmp_path, synthetic_table, reductions):
    jobs, records = _campaign(tmp_path, synthetic_table, reductions)
    assert len(jobs) > 4 * 3  # batches enough for each reader to make several
    alone = _digests(tmp_path, jobs, records, 0, "alone")
    assert len(alone) == 21
    assert _digests(tmp_path, jobs, records, 1, "one") == alone
    assert _digests(tmp_path, jobs, records, 2, "two") == alone


def test_a_readers_error_is_raised_in_the_dlc_process_and_no_reader_is_left(tmp_path, synthetic_table, reductions):
    import multiprocessing

    jobs, records = _campaign(tmp_path, synthetic_table, reductions)
    altered = records[-2]
    path = tmp_path / "parts" / altered[PART_KEY]
    path.write_bytes(path.read_bytes()[:-1])  # a part changed after its record was written
    with pytest.raises(InputError, match="does not match the record's checksum: run dlc run again"):
        _digests(tmp_path, jobs, records, 2, "bad")
    assert multiprocessing.active_children() == []
    assert not list((tmp_path / "bad").glob(".dlc-aggregate-*"))  # the spool and the batches' files gone


AGGREGATE = """
import json, sys
from pathlib import Path
from dlcrunner.campaign import aggregate
from dlcrunner.campaign.tables import expand_tables
from dlcrunner.io.job_parts import job_contents
from dlcrunner.io.templates import load_turbine

if __name__ == "__main__":  # a reader is spawned: it imports this module again
    folder = Path(sys.argv[1])
    records = json.loads((folder / "records.json").read_text())
    jobs = expand_tables([folder / "t.csv"])
    contents = job_contents(folder, records, tables=True)
    for _ in aggregate.campaign_tables(jobs, contents, load_turbine("windpact_1.5mw"), batch_jobs=1, readers=1):
        pass
"""


def test_a_reader_does_not_outlive_a_killed_dlc_process(tmp_path, synthetic_table, reductions):
    import json
    import os
    import signal
    import subprocess
    import sys
    import time

    jobs, records = _campaign(tmp_path, synthetic_table, reductions)
    (tmp_path / "records.json").write_text(json.dumps(records * 40))  # long enough to be killed in its pass
    script = tmp_path / "aggregate.py"
    script.write_text(AGGREGATE)
    (tmp_path / "t.csv").write_text(synthetic_table.format(seeds=3 * 40))
    parent = subprocess.Popen([sys.executable, str(script), str(tmp_path)], env={**os.environ})
    try:
        readers = []
        for _ in range(600):  # the reader's start (spawn: a second or two)
            readers = _children(parent.pid)
            if readers or parent.poll() is not None:
                break
            time.sleep(0.05)
        assert readers, "no reader process started"
        parent.send_signal(signal.SIGKILL)
        parent.wait()
        deadline = time.monotonic() + 10
        while any(_alive(pid) for pid in readers) and time.monotonic() < deadline:
            time.sleep(0.05)
        assert not [pid for pid in readers if _alive(pid)]
    finally:
        if parent.poll() is None:
            parent.kill()


def _children(pid: int) -> list[int]:
    from pathlib import Path

    found = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rpartition(")")[2].split()
        except OSError:
            continue
        if int(fields[1]) == pid:
            found.append(int(stat.parent.name))
    return found


def _alive(pid: int) -> bool:
    from pathlib import Path

    try:
        state = Path(f"/proc/{pid}/stat").read_text().rpartition(")")[2].split()[0]
    except OSError:
        return False
    return state != "Z"
