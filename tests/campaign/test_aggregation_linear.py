"""Aggregation is linear in the jobs: N and 4N synthetic job records cost exactly 4 times the work.

Not timed: the work is counted. The records are built as a worker builds them (``reduce_simulation`` of
a series, no simulation), written as part files and small records and read back with the runner's
writers and readers (:func:`dlcrunner.io.job_parts.job_contents`), then
aggregated (:func:`dlcrunner.campaign.aggregate.campaign_frames`, every result table). Counted: the
accesses to each record, the rows of the long tables, the rows that go through ``pd.concat`` and
``np.concatenate`` anywhere in the aggregation, and the frames built. A per-job concatenation (the
classic ``frame = pd.concat([frame, rows])`` in the loop) makes the concatenated rows grow as N², 16
times for 4 times the jobs, and the frame count grow with N.
"""

import numpy as np
import pandas as pd
import pytest

from dlcrunner.campaign import aggregate
from dlcrunner.campaign.records import RESULT_VERSION
from dlcrunner.campaign.tables import expand_tables
from dlcrunner.io.campaign import job_record_path, read_job_record, write_job_record
from dlcrunner.io.job_parts import CHECKSUM_KEY, PART_KEY, job_contents, part_path, write_part
from dlcrunner.io.templates import load_turbine


class CountingRecord(dict):
    """A job record that counts every read of its keys."""

    reads = 0

    def __getitem__(self, key):
        CountingRecord.reads += 1
        return super().__getitem__(key)

    def get(self, key, default=None):
        CountingRecord.reads += 1
        return super().get(key, default)


def aggregated_work(tmp_path, seeds: int, synthetic_table, reductions, monkeypatch) -> dict[str, int]:
    table = tmp_path / f"linear_{seeds}.csv"
    table.write_text(synthetic_table.format(seeds=seeds))
    jobs = expand_tables([table])
    outdir = tmp_path / f"out_{seeds}"
    (outdir / "jobs").mkdir(parents=True)
    for job in jobs:
        reduced = reductions[(1 + job.seed_index % 2, job.case["event_size"] != 0.0)]
        path = part_path(outdir, job.job_id)
        record = {"version": RESULT_VERSION, "job_id": job.job_id, "fingerprint": "f", "status": "done", "error": None,
                  "wall_time": 0.1, PART_KEY: path.name, CHECKSUM_KEY: write_part(path, reduced)}  # fmt: skip
        write_job_record(job_record_path(outdir, job.job_id), record)
    small = [read_job_record(job_record_path(outdir, job.job_id))[0] for job in jobs]
    records = [CountingRecord(record) for record in job_contents(outdir, small)]

    counts = {"concatenated_rows": 0, "concatenations": 0, "frames": 0}
    concat, concatenate, frame_init = pd.concat, np.concatenate, pd.DataFrame.__init__

    def counted_concat(objs, *args, **kwargs):
        objs = list(objs.values()) if isinstance(objs, dict) else list(objs)
        counts["concatenations"] += 1
        counts["concatenated_rows"] += sum(len(obj) for obj in objs if obj is not None)
        return concat(objs, *args, **kwargs)

    def counted_concatenate(arrays, *args, **kwargs):
        arrays = list(arrays)
        counts["concatenated_rows"] += sum(np.shape(a)[0] if np.ndim(a) else 1 for a in arrays)
        return concatenate(arrays, *args, **kwargs)

    def counted_frame(self, *args, **kwargs):
        counts["frames"] += 1
        frame_init(self, *args, **kwargs)

    monkeypatch.setattr(pd, "concat", counted_concat)
    monkeypatch.setattr(np, "concatenate", counted_concatenate)
    monkeypatch.setattr(pd.DataFrame, "__init__", counted_frame)
    CountingRecord.reads = 0
    try:
        frames = aggregate.campaign_frames(jobs, records, load_turbine("windpact_1.5mw"))
    finally:
        monkeypatch.undo()
    counts["record_reads"] = CountingRecord.reads
    counts["long_rows"] = sum(len(frames[kind]) for kind in ("stats", "ldd", "del", "markov", "event_ldd"))
    counts["jobs"] = len(jobs)
    assert (frames["jobs"]["status"] == "done").all()
    return counts


def test_four_times_the_jobs_is_four_times_the_work(tmp_path, synthetic_table, reductions, monkeypatch):
    small = aggregated_work(tmp_path, 2, synthetic_table, reductions, monkeypatch)
    large = aggregated_work(tmp_path, 8, synthetic_table, reductions, monkeypatch)
    assert large["jobs"] == 4 * small["jobs"]
    assert large["record_reads"] == 4 * small["record_reads"]  # each record read the same number of times
    assert large["long_rows"] == 4 * small["long_rows"]
    # concatenation in the aggregation: linear (at most 4 times the rows, and never per job)
    assert small["concatenated_rows"] > 0
    assert large["concatenated_rows"] <= 4 * small["concatenated_rows"]
    assert large["concatenations"] == small["concatenations"]
    # frames are built per result kind and per group of cases, not per job: the seeds add none
    assert large["frames"] == small["frames"]


def test_the_long_tables_are_built_once_per_kind_from_one_append_per_job_and_row_list(reductions):
    records = [{"job_id": f"j{i}", "status": "done", **reductions[(1, True)]} for i in range(5)]
    columns = aggregate.record_columns(records)
    one = aggregate.record_columns(records[:1])
    for kind in ("stats", "ldd", "markov", "event_ldd"):
        assert columns[kind].blocks == 5 * one[kind].blocks > 0, kind
        assert columns[kind].n_rows == 5 * one[kind].n_rows, kind


@pytest.mark.parametrize("batch_jobs", [1, 7])
def test_tables_streamed_in_batches_of_jobs_are_the_tables_of_one_batch(
    tmp_path, synthetic_table, reductions, batch_jobs
):
    table = tmp_path / "batches.csv"
    table.write_text(synthetic_table.format(seeds=3))
    jobs = expand_tables([table])
    records = []
    for index, job in enumerate(jobs):
        reduced = reductions[(1 + job.seed_index % 2, job.case["event_size"] != 0.0)]  # ties: first in job order
        record = {"job_id": job.job_id, "fingerprint": "f", "status": "done", "error": None, "wall_time": 0.1}
        if index == 4:  # a failed job between the batches' done ones
            record.update(status="failed", error="diverged")
        else:
            record.update(reduced)
        records.append(record)
    turbine = load_turbine("windpact_1.5mw")
    whole = dict(aggregate.campaign_tables(jobs, records, turbine, batch_jobs=len(jobs)))
    batches: dict[str, list] = {}
    for kind, frame in aggregate.campaign_tables(jobs, records, turbine, batch_jobs=batch_jobs):
        batches.setdefault(kind, []).append(aggregate.batch_frame(frame))
    assert set(batches) == set(whole)
    for kind, frames in batches.items():  # a batch without rows of a kind (no event, failed) gives no frame
        streamed = kind in aggregate.STREAMED_KINDS and len(whole[kind])  # a kind without rows: one empty frame
        assert len(frames) >= 2 if streamed else len(frames) == 1, kind
        pd.testing.assert_frame_equal(pd.concat(frames, ignore_index=True), whole[kind], check_exact=True)
    assert len(whole["extreme_events"]) > 0


def test_the_extreme_event_groups_are_numbered_as_the_factorized_tuples():
    from dlcrunner.campaign.aggregate import _group_codes

    rng = np.random.default_rng(0)
    for n in (1, 7, 5000):
        keys = [rng.choice(names, n).astype(object) for names in (["a", "b", "cc"], ["max", "min"], ["1.2", "2.1"])]
        expected, _ = pd.factorize(pd.MultiIndex.from_arrays(keys))
        assert np.array_equal(_group_codes(*keys), expected)
