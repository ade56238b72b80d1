"""What a worker hands back for one job: the record's format version, its keys, and the record of a lost job.

A leaf module (it imports nothing of the campaign), so every executor (:mod:`.executors`,
:mod:`.dask_backend`) and the runner (:mod:`.runner`) can build records without importing one another.
"""

from __future__ import annotations

from typing import Any

RESULT_VERSION = 9  # 2: event window; 3: rocof_500ms, compact KPI series; 4: LRD, Markov, damage; 5: campaign ids;
# 6: the reductions in the worker's part file (dlcrunner.io.job_parts), the record only its status and checksum;
# 7: the parts hold the LDD and LRD levels as their first and last (np.linspace rebuilds them bit for bit);
# 8: load-duration times as sample counts and a step (an older reader would misread them) and the kernel's
# structural twist, coned element inflow and flap-rotation coupling (every earlier folder's loads differ);
# 9: the extreme events' concurrent values as float32 in the part (their own channel's value in float64)
WARNINGS_KEY = "warnings"
"""Key of a worker's record holding the lines the ``dlc`` process reports as warnings (a cached wind box
that failed its checksum, …); never part of a job record on disk."""


WRITTEN_KEY = "written"
"""Key of a worker's record that is True when the worker wrote the job record itself
(:func:`dlcrunner.campaign.worker.execute_job`); never part of a job record on disk."""


def failed_record(payload: dict[str, Any], reason: str) -> dict[str, Any]:
    """The record of a job that never came back from its worker (killed, lost with its cluster).

    Parameters
    ----------
    payload : dict
        The job's payload (:func:`dlcrunner.campaign.runner.job_payload`): ``job_id`` and ``fingerprint`` [-].
    reason : str
        Why the job has no results, for the failed-jobs list and ``jobs.parquet`` [-].

    Returns
    -------
    dict
        A record with status ``failed``, the reason as its ``error`` and an unknown (NaN) wall time [-].
    """
    return {
        "version": RESULT_VERSION,
        "job_id": payload["job_id"],
        "fingerprint": payload["fingerprint"],
        "status": "failed",
        "error": reason,
        "wall_time": float("nan"),
    }
