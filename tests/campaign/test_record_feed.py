"""The record feed: records put in completion order are taken in job-matrix order, and a stop ends the taking."""

import random
import threading
import time

import pytest

from dlcrunner.campaign.record_feed import FeedStopped, RecordFeed

IDS = [f"job{index:02d}" for index in range(40)]


def put_later(feed, order, gap=0.0005):
    def put():
        for job_id in order:
            feed.put({"job_id": job_id, "status": "done"})
            time.sleep(gap)
        feed.finish()

    thread = threading.Thread(target=put)
    thread.start()
    return thread


def test_records_put_in_any_order_are_taken_in_job_order():
    feed = RecordFeed(IDS)
    order = IDS.copy()
    random.Random(7).shuffle(order)
    thread = put_later(feed, order)
    taken = [record["job_id"] for record in feed]
    thread.join()
    assert taken == IDS and order != IDS


def test_the_taking_waits_for_the_next_jobs_record_not_for_the_others():
    feed = RecordFeed(["a", "b"])
    feed.put({"job_id": "b"})
    taken = []
    reader = threading.Thread(target=lambda: taken.extend(record["job_id"] for record in feed))
    reader.start()
    time.sleep(0.2)
    assert taken == []  # b is there, a is not: nothing is taken out of order
    feed.put({"job_id": "a"})
    reader.join(5)
    assert taken == ["a", "b"]


def test_a_stop_ends_the_taking_with_its_reason_at_the_next_missing_record():
    feed = RecordFeed(["a", "b", "c"])
    feed.put({"job_id": "a"})
    taking = iter(feed)
    assert next(taking)["job_id"] == "a"
    threading.Timer(0.1, feed.stop, ("the run stopped",)).start()
    with pytest.raises(FeedStopped, match="the run stopped"):
        next(taking)


def test_a_finish_without_every_record_names_the_missing_job():
    feed = RecordFeed(["a", "b"])
    feed.put({"job_id": "a"})
    feed.finish()
    with pytest.raises(FeedStopped, match="without a record of job b"):
        list(feed)


def test_wait_started_is_false_after_a_stop_before_any_record():
    feed = RecordFeed(["a"])
    threading.Timer(0.1, feed.stop, ("stopped",)).start()
    assert feed.wait_started() is False
    other = RecordFeed(["a"])
    other.put({"job_id": "a"})
    assert other.wait_started() is True


def test_a_taken_record_is_no_longer_held_by_the_feed():
    feed = RecordFeed(["a", "b"])
    for job_id in ("a", "b"):
        feed.put({"job_id": job_id})
    taking = iter(feed)
    next(taking)
    assert list(feed._arrived) == ["b"]
