"""Job records handed over as the jobs finish and taken in job-matrix order: the aggregation's input while
the jobs still run (:func:`dlcrunner.campaign.streamed_run.run_and_aggregate`).

The runner puts each record when it has it (the reused ones first, then the others in completion order);
the aggregation iterates the feed in job order, waiting for the next job's record when it has not come yet.
So the aggregation's pass reads the same records in the same order as after the run, whatever the order the
workers finish in: the same result files, bit for bit.
"""

from __future__ import annotations

import threading
from collections.abc import Iterator, Sequence
from typing import Any


class FeedStopped(Exception):
    """The feed was stopped before every record came (the run failed or was stopped)."""


class RecordFeed:
    """Records put in any order, iterated once in the order of ``job_ids``.

    Parameters
    ----------
    job_ids : sequence of str
        The job matrix's ids, in its order [-].
    """

    def __init__(self, job_ids: Sequence[str]):
        self._order = list(job_ids)
        self._arrived: dict[str, dict[str, Any]] = {}
        self._ready = threading.Condition()
        self._stopped: str | None = None
        self._finished = False

    def put(self, record: dict[str, Any]) -> None:
        """Hand over a job's record (its ``job_id`` one of the feed's) [-]."""
        with self._ready:
            self._arrived[record["job_id"]] = record
            self._ready.notify_all()

    def finish(self) -> None:
        """Every record has been put: a job still missing is an error of the caller's."""
        with self._ready:
            self._finished = True
            self._ready.notify_all()

    def stop(self, reason: str) -> None:
        """Stop the feed: the iteration raises :class:`FeedStopped` with ``reason`` at its next record."""
        with self._ready:
            self._stopped = reason
            self._ready.notify_all()

    def wait_started(self) -> bool:
        """Wait for the first record, the end or a stop; True when there are records to take."""
        with self._ready:
            self._ready.wait_for(lambda: self._arrived or self._finished or self._halted())
            return not self._halted()

    def _halted(self) -> bool:
        return self._stopped is not None

    def __iter__(self) -> Iterator[dict[str, Any]]:
        for job_id in self._order:
            with self._ready:
                self._ready.wait_for(lambda job_id=job_id: job_id in self._arrived or self._finished or self._halted())
                if self._halted():
                    raise FeedStopped(self._stopped)
                if job_id not in self._arrived:
                    raise FeedStopped(f"the run ended without a record of job {job_id}")
                record = self._arrived.pop(job_id)  # taken once: the feed holds only the records not yet taken
            yield record
