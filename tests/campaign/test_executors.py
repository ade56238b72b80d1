"""The worker count: chosen from the job count and the expected job time, tiny campaigns in-process; short
jobs go to loky a batch at a time."""

import pytest

from dlcrunner.campaign.executors import BATCH_TIME, WORKER_START_UP, batch_size, choose_workers, expected_job_time


def test_a_campaign_of_seconds_runs_in_process():
    # smoke.csv: seven 60 s jobs, about a second of work: a worker's start-up alone costs more
    assert 7 * expected_job_time(60.0) < WORKER_START_UP
    assert choose_workers([60.0] * 7, None, cores=2) == 1


def test_a_campaign_of_many_seconds_uses_every_core():
    # make bench's 216 jobs of 200 s: about 90 s of work, so 2 workers (2 s + 45 s) beat one process
    assert choose_workers([200.0] * 216, None, cores=2) == 2
    assert choose_workers([200.0] * 216, None, cores=8) == 8


def test_the_break_even_is_where_start_up_plus_shared_work_equals_the_work():
    # with n cores, workers pay off when S + W/n < W, i.e. W > S n / (n - 1)
    per_job = expected_job_time(600.0)
    break_even = WORKER_START_UP * 2 / (2 - 1) / per_job
    assert choose_workers([600.0] * int(break_even * 0.9), None, cores=2) == 1
    assert choose_workers([600.0] * int(break_even * 1.1 + 1), None, cores=2) == 2


@pytest.mark.parametrize(("requested", "jobs", "expected"), [(1, 100, 1), (3, 100, 3), (-1, 100, 4), (8, 2, 2)])
def test_a_requested_count_is_kept_but_never_above_the_jobs(requested, jobs, expected):
    assert choose_workers([60.0] * jobs, requested, cores=4) == expected


def _payloads(table_text, tmp_path):
    from dlcrunner.campaign.tables import expand_tables

    path = tmp_path / "table.csv"
    path.write_text(table_text)
    return [{"job_id": job.job_id, "case": dict(job.case), "turbine_key": "t"} for job in expand_tables([path])]


HEADER = "dlc,wind_speed,seeds,duration,transient,event_time,event_size,controller,gearbox,analysis,probability\n"


def test_the_first_jobs_dispatched_need_different_stencils_and_boxes(tmp_path):
    from dlcrunner.campaign.executors import dispatch_order

    row = "1.2-FS,7.5;15,3,20,5,10,0.08,baseline;inertial,rigid;2dof,ultimate,1/year\n"
    payloads = _payloads(HEADER + row, tmp_path)
    ordered = dispatch_order(payloads)
    assert sorted(p["job_id"] for p in ordered) == sorted(p["job_id"] for p in payloads)  # the same jobs
    box = [(p["case"]["wind_speed"], p["case"]["seed"]) for p in ordered]
    assert len(set(box[:6])) == 6  # one job of each of the 6 boxes first
    assert box[0][0] != box[1][0]  # the two workers' first jobs need different stencils
    assert [b[0] for b in box[2:6]] == [7.5, 7.5, 15.0, 15.0]  # then the other boxes, stencil by stencil
    for key in set(box):  # a box's users keep their job-matrix order
        users = [p["job_id"] for p in ordered if (p["case"]["wind_speed"], p["case"]["seed"]) == key]
        assert users == [p["job_id"] for p in payloads if (p["case"]["wind_speed"], p["case"]["seed"]) == key]


def test_a_batch_is_about_a_second_of_expected_work():
    # the scale bench's 10 s jobs of the table rotor: 0.07 s expected each, 14 to a batch
    assert batch_size([10.0] * 10_000, 2) == int(BATCH_TIME / expected_job_time(10.0)) == 14


def test_jobs_of_a_second_or_more_go_alone():
    assert expected_job_time(600.0) > BATCH_TIME
    assert batch_size([600.0] * 10_000, 2) == 1


def test_a_batch_never_exceeds_a_quarter_of_a_workers_share():
    assert batch_size([0.0] * 100_000, 2) == 20  # a job's expected overhead alone, 0.05 s, bounds the batch
    assert batch_size([10.0] * 40, 2) == 5  # 40 jobs on 2 workers: 20 each, batches of 5
    assert batch_size([10.0] * 7, 2) == 1
    assert batch_size([], 2) == 1
