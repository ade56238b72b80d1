"""The aggregation's spool gives back what was appended, in order, and leaves no file behind."""

import pyarrow as pa

from dlcrunner.io.spool import SeriesSpool, TableSpool


def test_tables_come_back_per_key_in_the_order_appended_and_a_new_schema_is_unified(tmp_path):
    spool = TableSpool(tmp_path)
    spool.append(("stats", "b"), pa.table({"x": [1.0, 2.0]}))
    spool.append(("stats", "a"), pa.table({"x": [3.0]}))
    spool.append(("stats", "b"), pa.table({"x": [4.0]}))
    spool.append(("stats", "b"), pa.table({"x": [5.0], "y": ["five"]}))  # another schema: a new file
    assert spool.keys() == [("stats", "b"), ("stats", "a")]
    table = spool.read(("stats", "b"))
    assert table.column("x").to_pylist() == [1.0, 2.0, 4.0, 5.0]
    assert table.column("y").to_pylist() == [None, None, None, "five"]
    assert spool.read(("stats", "a")).column("x").to_pylist() == [3.0]
    assert spool.read(("del", "a")) is None
    spool.close()
    assert list(tmp_path.iterdir()) == []


def test_series_come_back_by_job_and_the_file_is_removed(tmp_path):
    spool = SeriesSpool(tmp_path)
    assert not spool and "j1" not in spool
    spool.put("j1", {"start": 1.5, "channels": {"p": "AAAA"}})
    spool.put("j2", {"start": 2.5, "channels": {}})
    spool.put("j1", {"start": 9.0, "channels": {}})  # replaced
    assert len(spool) == 2 and "j2" in spool and sorted(spool) == ["j1", "j2"]
    assert spool["j2"] == {"start": 2.5, "channels": {}}
    assert spool["j1"]["start"] == 9.0
    spool.close()
    assert list(tmp_path.iterdir()) == []


def test_the_spool_of_a_process_that_no_longer_runs_is_swept_not_a_running_ones(tmp_path):
    import subprocess
    import sys

    from dlcrunner.io.spool import SPOOL_PREFIX, sweep_stale

    ended = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True)
    dead = tmp_path / f"{SPOOL_PREFIX}{int(ended.stdout)}-abc"
    dead.mkdir()
    (dead / "0-0.arrows").write_bytes(b"x")
    (tmp_path / f"{SPOOL_PREFIX}{int(ended.stdout)}-def.series").write_bytes(b"x")
    alive = TableSpool(tmp_path)  # this process's
    other = tmp_path / "unrelated"
    other.mkdir()
    assert sorted(path.name for path in sweep_stale(tmp_path)) == sorted([dead.name, f"{dead.name[:-4]}-def.series"])
    assert sorted(path.name for path in tmp_path.iterdir()) == sorted([alive.path.name, "unrelated"])
    alive.close()
