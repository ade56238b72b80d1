"""`dlc run`'s aggregation alongside its jobs: the files of the pass made after the run, a stop leaves nothing."""

import shutil
import threading

import pytest

from dlcrunner.campaign import runner
from dlcrunner.campaign.aggregate import campaign_tables
from dlcrunner.campaign.result_set import write_campaign
from dlcrunner.campaign.runner import CampaignOptions
from dlcrunner.campaign.streamed_run import run_and_aggregate
from dlcrunner.campaign.tables import expand_tables
from dlcrunner.io.campaign import STAGING_FOLDER
from dlcrunner.io.job_parts import job_contents
from dlcrunner.io.templates import load_turbine
from dlcrunner.results import JOBS_FOLDER, RESULT_KINDS

TABLE = """dlc,wind_speed,seeds,duration,transient,event_time,event_size,controller,gearbox,analysis,probability
1.2-FS,8,2,20,5,10,0.08,baseline;inertial,2dof,ultimate,1/year
1.2,10,1,20,5,10,0,baseline,rigid,fatigue,1.0
"""
OPTIONS = CampaignOptions(turbine="windpact_1.5mw", overrides=(("rotor.model", "table"),))
CONTEXT = {"tables": ["table.csv"], "turbine": "windpact_1.5mw"}


@pytest.fixture(scope="module")
def jobs(tmp_path_factory):
    path = tmp_path_factory.mktemp("table") / "table.csv"
    path.write_text(TABLE)
    return expand_tables([path])


def base():
    return load_turbine(OPTIONS.turbine, OPTIONS.overrides)


@pytest.fixture(scope="module")
def reversed_run(jobs, tmp_path_factory):
    """A streamed run whose records come last job first: the pass waits for the first one all along."""
    out = tmp_path_factory.mktemp("streamed") / "out"
    real = runner._records

    def last_first(*arguments):
        yield from reversed(list(real(*arguments)))

    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(runner, "_records", last_first)
        records = run_and_aggregate(jobs, out, OPTIONS, base(), CONTEXT, n_workers=1)
    return out, records


def test_the_files_are_those_of_the_pass_made_after_the_run(jobs, reversed_run, tmp_path):
    out, records = reversed_run
    again = tmp_path / "again"
    shutil.copytree(out, again)
    contents = job_contents(again, records, tables=True)
    write_campaign(again, campaign_tables(jobs, contents, base(), scratch=again), CONTEXT, records)
    for kind in RESULT_KINDS:
        assert (out / f"{kind}.parquet").read_bytes() == (again / f"{kind}.parquet").read_bytes(), kind
    assert [record["job_id"] for record in records] == [job.job_id for job in jobs]


def test_a_stopped_run_leaves_no_partial_set_and_no_aggregation_thread(jobs, reversed_run, tmp_path):
    out = tmp_path / "out"
    shutil.copytree(reversed_run[0], out)
    shutil.rmtree(out / JOBS_FOLDER)  # every job runs again
    before = {kind: (out / f"{kind}.parquet").read_bytes() for kind in RESULT_KINDS}
    seen = []

    def stop_after_two(progress):
        seen.append(progress)
        if progress.done == 2:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_and_aggregate(jobs, out, OPTIONS, base(), CONTEXT, n_workers=1, on_progress=stop_after_two)
    assert not (out / STAGING_FOLDER).exists()
    assert not [thread for thread in threading.enumerate() if thread.name == "dlc-aggregate" and thread.is_alive()]
    assert {kind: (out / f"{kind}.parquet").read_bytes() for kind in RESULT_KINDS} == before


def test_an_aggregation_error_is_raised_once_every_job_has_ended(jobs, tmp_path, monkeypatch):
    from dlcrunner.campaign import aggregate

    def broken(*arguments, **options):
        raise RuntimeError("the pass broke")
        yield

    monkeypatch.setattr(aggregate, "campaign_tables", broken)
    out = tmp_path / "out"
    with pytest.raises(RuntimeError, match="the pass broke"):
        run_and_aggregate(jobs, out, OPTIONS, base(), CONTEXT, n_workers=1)
    assert len(list((out / JOBS_FOLDER).glob("*.json"))) == len(jobs)  # the run went on to its end
    assert not (out / "stats.parquet").exists()


def test_the_campaign_id_waits_for_the_run_to_return_every_record(jobs, tmp_path, monkeypatch):
    """The pass has every record (and its tables) as soon as the last job's is put; the run returns them
    later (its executor closing, here 1 s): the files' id is that of all the records, not of none."""
    import json
    import time

    import pyarrow.parquet as pq

    from dlcrunner.campaign.result_set import campaign_id

    real = runner.run_campaign

    def slow_to_return(*arguments, **options):
        records = real(*arguments, **options)
        time.sleep(1.0)
        return records

    monkeypatch.setattr(runner, "run_campaign", slow_to_return)
    out = tmp_path / "out"
    records = run_and_aggregate(jobs, out, OPTIONS, base(), CONTEXT, n_workers=1)
    metadata = json.loads(pq.read_schema(out / "stats.parquet").metadata[b"dlcrunner"])
    assert metadata["campaign_id"] == campaign_id(records, CONTEXT)


def test_a_stop_during_the_last_reductions_waits_for_them_before_it_goes_on(jobs, tmp_path, monkeypatch):
    """A stop (here a KeyboardInterrupt out of the caller's first wait, as SIGINT gives) once the run has
    returned its records, while the last reductions run: the set is written whole before the stop goes
    on (the outdir lock is not let go under a thread still writing)."""
    import time

    from dlcrunner.campaign.streamed_run import Aggregation
    from dlcrunner.io.campaign import read_result_tables

    real_records, real_wait, waits = Aggregation._all_records, Aggregation._wait, []
    last_reductions = threading.Event()

    def slow(self):  # the reductions' end (every record taken), 1 s long
        last_reductions.set()
        records = real_records(self)
        time.sleep(1.0)
        return records

    def interrupted_once(self):
        if not waits:
            last_reductions.wait(30)
        waits.append(self._done.is_set())
        if len(waits) == 1:
            raise KeyboardInterrupt
        real_wait(self)

    monkeypatch.setattr(Aggregation, "_all_records", slow)
    monkeypatch.setattr(Aggregation, "_wait", interrupted_once)
    out = tmp_path / "out"
    with pytest.raises(KeyboardInterrupt):
        run_and_aggregate(jobs, out, OPTIONS, base(), CONTEXT, n_workers=1)
    assert waits == [False, False]  # interrupted while the pass still ran, then waited for
    assert not [thread for thread in threading.enumerate() if thread.name == "dlc-aggregate" and thread.is_alive()]
    read_result_tables(out, RESULT_KINDS)  # the whole set, one campaign id


def test_a_stop_after_the_last_record_before_the_run_returns_commits_no_set(jobs, tmp_path, monkeypatch):
    """Every record put, then the run stops while it winds down (its executor closing): the pass has all it
    needs for the tables but not the records that make the campaign id, so no set is committed."""
    from dlcrunner.io.campaign import STAGING_FOLDER

    real = runner.run_campaign

    def stopped_while_closing(*arguments, **options):
        real(*arguments, **options)
        raise KeyboardInterrupt

    monkeypatch.setattr(runner, "run_campaign", stopped_while_closing)
    out = tmp_path / "out"
    with pytest.raises(KeyboardInterrupt):
        run_and_aggregate(jobs, out, OPTIONS, base(), CONTEXT, n_workers=1)
    assert not (out / "stats.parquet").exists() and not (out / STAGING_FOLDER).exists()
