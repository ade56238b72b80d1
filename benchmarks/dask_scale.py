"""`python benchmarks/dask_scale.py [N] [WORKERS]`: the `dlc` process's cost per job on Dask, with many workers.

Issue 21: how many jobs a minute one `dlc` process can feed on a cluster. A Dask ``LocalCluster`` of
WORKERS single-threaded worker processes (default 8, more than this machine's cores) runs N jobs
(default 2 000) through :func:`dlcrunner.campaign.dask_backend.dask_records`, with the payloads of a
real table (the whole turbine in each, as ``dlc run`` sends them) and a no-op job function that
returns a status record of the size a worker returns since it writes its own part file. Measured:
the CPU time of this process (the client and the local cluster's scheduler, which runs in it; not
the workers) per job, from before the first submission to the last record, and its wall time.
"""

from __future__ import annotations

import resource
import sys
import tempfile
import time
from pathlib import Path


def no_op_job(payload: dict) -> dict:
    """A job that simulates nothing: the status record a worker returns (``execute_job``'s keys)."""
    return {
        "version": 6,
        "job_id": payload["job_id"],
        "fingerprint": payload["fingerprint"],
        "status": "done",
        "error": None,
        "part": f"{payload['job_id']}.arrow.zst",
        "part_sha256": "0" * 64,
        "wall_time": 0.0,
    }


def payloads(n_jobs: int, folder: Path) -> list[dict]:
    """The payloads of a table of ``n_jobs`` short table-rotor jobs, as ``dlc run`` builds them."""
    from dlcrunner.campaign.runner import CampaignOptions, job_fingerprint, job_payload, overrides_key, validate_jobs
    from dlcrunner.campaign.tables import expand_tables
    from dlcrunner.io.templates import template_digest

    sys.path.insert(0, str(Path(__file__).parent))
    from scale import scale_table

    table = folder / "table.csv"
    table.write_text(scale_table(n_jobs))
    jobs = expand_tables([table], max_jobs=max(n_jobs, 100_000))
    options = CampaignOptions(turbine="windpact_1.5mw", overrides=(("rotor.model", "table"),))
    turbines = validate_jobs(jobs, options)
    digest = template_digest(options.turbine)
    return [
        job_payload(job, options, job_fingerprint(job, options, digest), turbines[overrides_key(job)], None, folder)
        for job in jobs
    ]


def own_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_SELF)
    return usage.ru_utime + usage.ru_stime


def main() -> None:
    from dlcrunner.campaign.dask_backend import dask_records

    n_jobs = int(sys.argv[1]) if len(sys.argv) > 1 else 2_000
    workers = int(sys.argv[2]) if len(sys.argv) > 2 else 8
    with tempfile.TemporaryDirectory(prefix="dlc-bench-dask-") as folder:
        jobs = payloads(n_jobs, Path(folder))
        cpu0, wall0 = own_cpu(), time.perf_counter()
        records = dask_records(no_op_job, jobs, scheduler=None, n_workers=workers)
        first = None
        count = 0
        for record in records:
            if first is None:
                first = (own_cpu(), time.perf_counter())
            count += 1
            assert record["status"] == "done", record
        cpu1, wall1 = own_cpu(), time.perf_counter()
    print(f"{count} no-op jobs on a LocalCluster of {workers} single-threaded workers")
    print(f"  dlc process (client + scheduler) CPU: {1e3 * (cpu1 - cpu0) / count:.2f} ms a job, cluster start included")
    print(f"  from the first record to the last: {1e3 * (cpu1 - first[0]) / max(count - 1, 1):.2f} ms CPU a job, "
          f"{count / max(wall1 - first[1], 1e-9) * 60:.0f} jobs a minute")  # fmt: skip
    print(f"  wall {wall1 - wall0:.1f} s")


if __name__ == "__main__":
    main()
