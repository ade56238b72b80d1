"""A worker process runs a job with the kernel and the reductions only: no pandas, no pyarrow.

Every loky or Dask worker pays its imports once before its first job, while the cores wait; the
campaign tables (pandas) and the Parquet files (pyarrow) are the ``dlc`` process's work. Not timed
(speed is ``make bench``'s): what a fresh worker-like process imports is checked.
"""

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
print(json.dumps({"status": record["status"], "error": record["error"], "modules": sorted(sys.modules)}))
"""


def test_a_worker_runs_a_job_without_importing_pandas_or_pyarrow(tmp_path):
    table = tmp_path / "table.csv"
    table.write_text(TABLE)
    (job,) = expand_tables([table])
    options = CampaignOptions(turbine="windpact_1.5mw")
    (turbine,) = validate_jobs([job], options).values()
    fingerprint = job_fingerprint(job, options, template_digest(options.turbine))
    payload = job_payload(job, options, fingerprint, turbine, str(tmp_path / "wind_cache"))
    (tmp_path / "payload.json").write_text(json.dumps(payload))
    output = subprocess.run(
        [sys.executable, "-c", PROBE, str(tmp_path / "payload.json")], capture_output=True, text=True, check=True
    ).stdout
    result = json.loads(output.strip().splitlines()[-1])
    assert result["status"] == "done", result["error"]
    modules = set(result["modules"])
    for unused in ("pandas", "pyarrow", "matplotlib", "dlcrunner.report", "dlcrunner.io.campaign"):
        assert unused not in modules, unused
