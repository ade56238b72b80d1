"""A campaign run with its aggregation alongside: the pass over the parts reads each job's part as the jobs
end, so that at the last job only the reductions over all jobs are left.

``dlc run`` runs the jobs (:func:`dlcrunner.campaign.runner.run_campaign`) in the calling thread and the
aggregation (:func:`dlcrunner.campaign.aggregate.campaign_tables` over :func:`dlcrunner.io.job_parts.job_contents`,
written by :func:`dlcrunner.campaign.result_set.write_campaign`) in a second one, fed the records through a
:class:`dlcrunner.campaign.record_feed.RecordFeed` in job-matrix order: the pass is the one made after a run,
on the same records in the same order, so the files are the same bytes (their campaign id, which needs
every job's outcome, goes into each file's footer when the last job has ended,
:func:`dlcrunner.io.campaign.write_result_set`).
While the jobs run, the pass takes the `dlc` process's idle time (a cluster's workers elsewhere, or a
local run's waits); a job that ends out of order holds the pass back until it comes, never changes it.
"""

from __future__ import annotations

import threading
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from dlcrunner.campaign.record_feed import FeedStopped, RecordFeed


def run_and_aggregate(
    jobs: Sequence, outdir: Path, options, base, context: dict[str, Any], **run_options
) -> list[dict[str, Any]]:
    """Run a campaign's jobs and write its result set, the aggregation's pass made while the jobs run.

    Parameters
    ----------
    jobs : sequence of Job
        The job matrix, in its order [-].
    outdir : Path
        The campaign folder [-].
    options : CampaignOptions
        The campaign's turbine and shared overrides [-].
    base : Turbine
        The campaign's base turbine (fatigue assumptions, Campbell diagram) [-].
    context : dict
        The command's context for the files' metadata (:func:`dlcrunner.campaign.result_set.write_campaign`) [-].
    **run_options
        The other arguments of :func:`dlcrunner.campaign.runner.run_campaign` [-].

    Returns
    -------
    list of dict
        :func:`dlcrunner.campaign.runner.run_campaign`'s records, in job order [-].

    Raises
    ------
    Exception
        What the run raised (the aggregation is then stopped and its partial set removed), else what the
        aggregation raised, once the jobs have ended (an ``InputError`` for a part changed since its job).
    """
    from dlcrunner.campaign.runner import run_campaign

    aggregation = Aggregation(jobs, outdir, base, context)
    try:
        records = run_campaign(jobs, outdir, options, on_record=aggregation.feed.put, **run_options)
        aggregation.finish(records)
    except BaseException:  # a stop or an error: the pass stopped, or waited for once it has every record
        aggregation.close("the run stopped")
        raise
    return records


class Aggregation:
    """A campaign's aggregation in a thread of its own, fed the jobs' records as they end (:attr:`feed`).

    Parameters
    ----------
    jobs : sequence of Job
        The job matrix, in its order [-].
    outdir : Path
        The campaign folder (its parts, its result set, the pass's spool) [-].
    base : Turbine
        The campaign's base turbine [-].
    context : dict
        The command's context for the files' metadata [-].
    """

    def __init__(self, jobs: Sequence, outdir: Path, base, context: dict[str, Any]):
        self.feed = RecordFeed([job.job_id for job in jobs])
        self._records: list[dict[str, Any]] | None = None  # every job's, for the campaign id (:meth:`finish`)
        self._ended = threading.Event()  # the run has returned them, or has stopped
        self._failure: list[BaseException] = []
        self._done = threading.Event()  # the pass's end (its thread's: an interrupted join is not waited again)
        self._outdir = Path(outdir)
        self._thread = threading.Thread(target=self._run, args=(jobs, base, context), name="dlc-aggregate")
        self._thread.daemon = True  # a second stop while it winds down must not keep the process alive
        self._thread.start()

    def finish(self, records: Sequence[dict[str, Any]]) -> None:
        """Every record has been put (``records``, all of them in job order): wait for the set to be written.

        Raises what the aggregation raised.
        """
        self._records = list(records)
        self._ended.set()
        self.feed.finish()
        self._wait()
        if self._failure:
            raise self._failure[0]

    def close(self, reason: str) -> None:
        """After a stop or an error: stop the pass at its next record and wait for it to end, then remove the
        set it had begun (never used, so not left for the next run). A pass that had taken every record is
        in its last reductions: they end and the set is written before the caller lets the folder go (a
        second stop ends the process, as a kill, whose staged set the next run completes or discards)."""
        from dlcrunner.io.campaign import recover_result_set

        self.feed.stop(reason)
        self._ended.set()
        self._wait()
        try:
            recover_result_set(self._outdir)
        except OSError:  # a folder the run could not use: its own error is the one to report
            pass

    def _wait(self) -> None:
        """Wait for the pass to end. On Python 3.11 a ``Thread.join`` interrupted by a signal marks the thread
        ended, and a second join returns at once while it still runs; an event is waited again."""
        self._done.wait()
        self._thread.join()

    def _all_records(self) -> list[dict[str, Any]]:
        """Every job's record, once the run has returned them: the pass may have taken the last job's record
        (and made its tables) while the run still winds down (its executor closing) [-].

        Raises :class:`FeedStopped` when the run stopped instead (after the last record, before it returned
        them): the set, whose campaign id they make, is then not committed."""
        self._ended.wait()
        if self._records is None:
            raise FeedStopped("the run stopped before it returned its records")
        return self._records

    def _run(self, jobs, base, context) -> None:
        from dlcrunner.campaign.aggregate import campaign_tables
        from dlcrunner.campaign.result_set import write_campaign
        from dlcrunner.io.job_parts import job_contents

        outdir = self._outdir
        try:
            if not self.feed.wait_started():  # the run recovers or discards a killed run's set before this begins
                return
            contents = job_contents(outdir, self.feed, tables=True)
            tables = campaign_tables(jobs, contents, base, scratch=outdir)
            write_campaign(outdir, tables, context, self._all_records)
        except FeedStopped:
            return
        except BaseException as error:  # raised in the caller's thread when the jobs have ended
            self._failure.append(error)
        finally:
            self._done.set()
