"""The SLURM/PBS recipe of docs/campaigns.md (dask-jobqueue) gives a sane job script: one 1-thread worker per job."""

import re
import shlex
import sys
from pathlib import Path

import pytest

jobqueue = pytest.importorskip("dask_jobqueue")

RECIPE_PAGE = Path(__file__).resolve().parents[2] / "docs" / "campaigns.md"


def recipe_arguments() -> str:
    """The keyword arguments of the page's ``SLURMCluster(...)`` line."""
    lines = RECIPE_PAGE.read_text(encoding="utf-8").splitlines()
    (line,) = [line for line in lines if line.startswith("cluster = SLURMCluster(")]
    return line.split("(", 1)[1].rsplit(")", 1)[0]


@pytest.mark.parametrize("kind", ["SLURMCluster", "PBSCluster"])
def test_the_recipe_gives_one_single_threaded_worker_per_batch_job(kind):
    arguments = eval(f"dict({recipe_arguments()})")  # the page's own arguments
    cluster_class = getattr(jobqueue, kind)
    with cluster_class(**arguments, scheduler_options={"host": "127.0.0.1"}) as cluster:
        script = cluster.job_script()
        address = cluster.scheduler_address
    command = [line for line in script.splitlines() if "distributed.cli.dask_worker" in line]
    assert len(command) == 1, script
    words = shlex.split(command[0])
    assert words[0] == sys.executable  # the worker runs where dlcrunner is installed
    assert words[words.index("-m") + 1 :][:2] == ["distributed.cli.dask_worker", address]
    assert words[words.index("--nthreads") + 1] == "1"
    assert "--nanny" in words  # a killed worker is restarted and its job rescheduled
    directive = "#SBATCH" if kind == "SLURMCluster" else "#PBS"
    assert re.search(rf"^{directive} .*(02:00:00)", script, re.MULTILINE), script
