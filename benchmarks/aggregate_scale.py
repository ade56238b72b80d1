"""`python benchmarks/aggregate_scale.py N [SOURCE]`: the aggregation alone of N synthetic part files.

Issue 21's figures for the aggregation (`dlc run`'s last step) at 10 000 and 100 000 jobs without
running them. The parts are copies of the real parts of a small campaign (``SOURCE``, a finished
``dlc run`` folder of :func:`scale.scale_table`'s table; without it, 16 jobs of it are run first):
the job matrix of ``scale_table(N)`` is expanded, and each of its jobs gets the content of the real
part of the source job with the same DLC, wind speed, controller and seed index modulo the source's
seeds, its ``job_id`` replaced by its own, written as the real writer
(:func:`dlcrunner.io.job_parts.write_part`) writes it, with its small job record (the source's part
table made once, its ``job_id`` column replaced per job: the same bytes, at a tenth of the time). Then,
in a fresh process, the aggregation of ``dlc run`` (:func:`campaign_tables` over :func:`job_contents`, written by
:func:`write_campaign`) and its wall time and peak resident set (``ru_maxrss``) are printed.

``aggregate_scale.py aggregate FOLDER`` aggregates such a folder again, after the run as before;
``aggregate_scale.py streamed FOLDER [GAP_MS] [job|dispatch]`` as ``dlc run`` does it, alongside the jobs: their
records handed over one every ``GAP_MS`` (2 ms), and what is left after the last one is timed (:func:`streamed`).
"""

from __future__ import annotations

import inspect
import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from child import ChildFailed, child_measurement  # noqa: E402

OVERRIDES = (("rotor.model", "table"),)
"""Template overrides of :mod:`scale`'s campaigns [-]."""


def source_campaign(folder: Path) -> Path:
    """A finished 16-job campaign of :func:`scale.scale_table` under ``folder`` (run here)."""
    from scale import scale_table

    table = folder / "source.csv"
    table.write_text(scale_table(16))
    out = folder / "source"
    command = [sys.executable, "-m", "dlcrunner.cli", "run", str(table), "-o", str(out), "-j", "2"]
    command += ["--set", "rotor.model=table"]
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        raise SystemExit(f"benchmarks/aggregate_scale.py: the source campaign failed: {done.stderr.strip()}")
    return out


def job_key(job, seeds: int) -> tuple:
    return (job.dlc, job.case["wind_speed"], job.case["controller"], (job.seed_index - 1) % seeds)


def write_synthetic(n_jobs: int, source: Path, folder: Path) -> None:
    """``n_jobs`` parts under ``folder`` from the real parts of ``source`` (see the module)."""
    import hashlib

    import pyarrow as pa
    from scale import scale_table

    from dlcrunner.campaign.tables import expand_tables
    from dlcrunner.io.atomic import replacing
    from dlcrunner.io.job_parts import CHECKSUM_KEY, PART_KEY, compact_content, part_path, read_part, table_part_bytes
    from dlcrunner.results import PARTS_FOLDER

    source_table = folder / "source.csv"
    source_table.write_text(scale_table(16))
    source_jobs = expand_tables([source_table])
    seeds = max(job.seed_index for job in source_jobs)  # seed indices count from 1
    contents = {}
    for job in source_jobs:
        record = json.loads((source / "jobs" / f"{job.job_id}.json").read_text())
        content, problem = read_part(source / PARTS_FOLDER / record[PART_KEY], record[CHECKSUM_KEY])
        if problem:
            raise SystemExit(problem)
        table = pa.Table.from_pylist([compact_content(content)])  # the writer's table, made once a source job
        contents[job_key(job, seeds)] = (record, table)
    table = folder / "table.csv"
    table.write_text(scale_table(n_jobs))
    records = []
    for job in expand_tables([table], max_jobs=max(n_jobs, 100_000)):
        record, table = contents[job_key(job, seeds)]
        path = part_path(folder, job.job_id)
        # write_part's bytes of the content with this job's id (its column replaced: the same one-row table)
        own = pa.array([job.job_id], pa.string())
        if "job_id" in table.column_names:
            table = table.set_column(table.column_names.index("job_id"), "job_id", own)
        else:  # {**content, "job_id": …} puts it last
            table = table.append_column("job_id", own)
        data = table_part_bytes(table)
        with replacing(path) as temporary, temporary.open("wb") as stream:
            stream.write(data)
        checksum = hashlib.sha256(data).hexdigest()
        records.append({**record, "job_id": job.job_id, PART_KEY: path.name, CHECKSUM_KEY: checksum})
    (folder / "records.json").write_text(json.dumps(records))


def synthetic_campaign(folder: Path) -> tuple:
    """The job matrix, the records, the base turbine and the command context of the synthetic campaign in
    ``folder``, as ``dlc run`` has them for its aggregation."""
    from dlcrunner.campaign.tables import expand_tables
    from dlcrunner.io.templates import load_turbine

    jobs = expand_tables([folder / "table.csv"], max_jobs=10**6)
    records = json.loads((folder / "records.json").read_text())
    base = load_turbine("windpact_1.5mw", OVERRIDES)
    context = {"tables": ["table.csv"], "turbine": "windpact_1.5mw", "overrides": [list(o) for o in OVERRIDES]}
    return jobs, records, base, context


def aggregate(folder: Path, profile: str | None = None) -> dict:
    """Aggregate the synthetic campaign in ``folder`` as ``dlc run`` does; wall time [s], peak RSS [B]."""
    from dlcrunner.campaign.aggregate import campaign_tables, write_campaign
    from dlcrunner.io.job_parts import job_contents

    jobs, records, base, context = synthetic_campaign(folder)
    arrow = "tables" in inspect.signature(job_contents).parameters  # dlcrunner before it: Python objects

    def run():
        contents = job_contents(folder, records, tables=True) if arrow else job_contents(folder, records)
        write_campaign(folder, campaign_tables(jobs, contents, base), context, records)

    start = time.perf_counter()
    if profile:  # a cProfile of the aggregation, to the file ``profile``
        import cProfile

        profiler = cProfile.Profile()
        profiler.runcall(run)
        profiler.dump_stats(profile)
    else:
        run()
    wall = time.perf_counter() - start
    return {"jobs": len(jobs), "wall": wall, "peak": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024}


def streamed(folder: Path, gap: float, order: str) -> dict:
    """The aggregation of ``dlc run`` alongside its jobs (:class:`dlcrunner.campaign.streamed_run.Aggregation`):
    the synthetic campaign's records handed over one every ``gap`` seconds, in job order (``order = "job"``)
    or in the order loky's workers are given them (``"dispatch"``, :func:`dlcrunner.campaign.executors.dispatch_order`:
    the first job of each wind box first, so the pass waits for the last round); the time from the last
    record to the set written (what is left when the last job ends) [s], the whole [s], peak RSS [B]."""
    from dlcrunner.campaign.executors import dispatch_order
    from dlcrunner.campaign.streamed_run import Aggregation

    jobs, records, base, context = synthetic_campaign(folder)
    by_id = {record["job_id"]: record for record in records}
    if order == "dispatch":
        payloads = [{"case": job.case, "job_id": job.job_id} for job in jobs]
        arriving = [by_id[payload["job_id"]] for payload in dispatch_order(payloads)]
    else:
        arriving = records
    start = time.perf_counter()
    aggregation = Aggregation(jobs, folder, base, context)
    for index, record in enumerate(arriving):  # the run: a record every ``gap`` seconds
        delay = start + (index + 1) * gap - time.perf_counter()
        if delay > 0:
            time.sleep(delay)
        aggregation.feed.put(record)
    last = time.perf_counter()
    aggregation.finish(records)
    end = time.perf_counter()
    return {
        "jobs": len(jobs),
        "tail": end - last,
        "run": last - start,
        "wall": end - start,
        "peak": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024,
    }


def main() -> None:
    if len(sys.argv) >= 3 and sys.argv[1] == "aggregate":
        print(json.dumps(aggregate(Path(sys.argv[2]), sys.argv[3] if len(sys.argv) > 3 else None)))
        return
    if len(sys.argv) >= 3 and sys.argv[1] == "streamed":  # streamed FOLDER [GAP_MS] [job|dispatch]
        gap = float(sys.argv[3]) / 1e3 if len(sys.argv) > 3 else 0.002
        print(json.dumps(streamed(Path(sys.argv[2]), gap, sys.argv[4] if len(sys.argv) > 4 else "job")))
        return
    n_jobs = int(sys.argv[1]) if len(sys.argv) > 1 else 10_000
    keep = os.environ.get("DLC_BENCH_KEEP")  # a folder to write the campaign into and keep (aggregate it again)
    folder = Path(keep) if keep else Path(tempfile.mkdtemp(prefix="dlc-bench-aggregate-"))
    folder.mkdir(parents=True, exist_ok=True)
    try:
        source = Path(sys.argv[2]) if len(sys.argv) > 2 else source_campaign(folder)
        campaign = folder / "campaign"
        campaign.mkdir()
        start = time.perf_counter()
        write_synthetic(n_jobs, source, campaign)
        size = sum(p.stat().st_size for p in (campaign / "parts").iterdir())
        print(f"{n_jobs} parts written in {time.perf_counter() - start:.0f} s, {size / n_jobs / 1e3:.1f} kB a part")
        try:
            row = child_measurement(__file__, "aggregate", str(campaign))
        except ChildFailed as failure:
            raise SystemExit(str(failure)) from None
        print(f"aggregation of {row['jobs']} parts: {row['wall']:.1f} s, peak RSS {row['peak'] / 1e6:.0f} MB")
    finally:
        if not keep:
            shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    main()
