"""A worker process runs a job with the kernel, the reductions and its file writers only: no campaign tables.

Every loky or Dask worker pays its imports once before its first job, while the cores wait. A
worker writes its own part file and series (pyarrow, which imports pandas for its type checks of
Python values: about 0.6 s once per worker process, not per job); the campaign tables, the report
and the result set are the ``dlc`` process's work. Not timed (speed is ``make bench``'s): what a
fresh worker-like process imports, and that it hands back only a small status record, is checked.
"""

import hashlib
import json
import subprocess
import sys

from dlcrunner.campaign.runner import CampaignOptions, job_fingerprint, job_payload, validate_jobs
from dlcrunner.campaign.tables import expand_tables
from dlcrunner.io.templates import template_digest

TABLE = (
    "dlc,wind_speed,seeds,duration,transient,event_time,event_size,controller,gearbox,analysis,probability\n"
    "1.2-FS,8,1,4,1,2,0.05,inertial,2dof,ultimate,1/year\n"
)

PROBE = """
import json, sys
from dlcrunner.campaign.worker import execute_job
record = execute_job(json.load(open(sys.argv[1])))
print(json.dumps({"record": record, "modules": sorted(sys.modules)}))
"""


def test_a_worker_writes_its_part_and_returns_a_small_record_without_importing_the_campaign_tables(tmp_path):
    table = tmp_path / "table.csv"
    table.write_text(TABLE)
    (job,) = expand_tables([table])
    options = CampaignOptions(turbine="windpact_1.5mw")
    (turbine,) = validate_jobs([job], options).values()
    fingerprint = job_fingerprint(job, options, template_digest(options.turbine))
    payload = job_payload(job, options, fingerprint, turbine, str(tmp_path / "wind_cache"), tmp_path / "out")
    (tmp_path / "payload.json").write_text(json.dumps(payload))
    output = subprocess.run(
        [sys.executable, "-c", PROBE, str(tmp_path / "payload.json")], capture_output=True, text=True, check=True
    ).stdout
    result = json.loads(output.strip().splitlines()[-1])
    record = result["record"]
    assert record["status"] == "done", record["error"]
    keys = ["error", "fingerprint", "job_id", "part", "part_sha256", "status", "version", "wall_time", "written"]
    assert sorted(record) == keys
    assert record.pop("written") is True  # the worker wrote the job record: the dlc process has only to read it
    assert json.loads((tmp_path / "out" / "jobs" / f"{job.job_id}.json").read_text()) == record
    part = tmp_path / "out" / "parts" / record["part"]
    assert hashlib.sha256(part.read_bytes()).hexdigest() == record["part_sha256"]
    assert (tmp_path / "out" / "representative" / f"{job.job_id}.parquet").is_file()  # the first seed's event
    modules = set(result["modules"])
    for unused in ("matplotlib", "dlcrunner.report", "dlcrunner.io.campaign", "dlcrunner.campaign.aggregate"):
        assert unused not in modules, unused
