"""A finished job record is used on resume only when every value is of its type and finite."""

import json

import pytest

from dlcrunner.io.job_records import OLDER_VERSION, read_job_record, record_content_problem

GOOD = {
    "status": "done",
    "stats": [{"channel": "pitch", "unit": "deg", "min": 0.0, "max": 12.5, "mean": 3, "std": 1.0}],
    "ldd": [{"channel": "pitch", "level": [0.0, 6.25, 12.5], "time_at_or_above": [30.0, 10.0, 0.0]}],
    "del": [{"channel": "pitch", "m": 4.0, "n_eq": 25.0, "del": 2.0}],
    "markov": [{"channel": "pitch", "cycles": [1.0, 2.0], "first": [0, 3], "second": [1, 1], "n_bins": 32}],
    "extreme_events": [{"channel": "pitch", "extreme": "max", "time": 12.0, "values": [1e308, 1e308]}],
    "kpi": {"frequency_nadir": 49.5},
    "event_window": [10.0, 60.0],
    "simulated_ti": float("nan"),  # no turbulence: NaN is its honest value, not a reduction
}


def changed(path, value):
    record = json.loads(json.dumps(GOOD))
    *keys, last = path
    target = record
    for key in keys:
        target = target[key]
    target[last] = value
    return record


def test_a_good_record_has_no_problem_even_with_sums_that_overflow():
    assert record_content_problem(GOOD) is None


@pytest.mark.parametrize(
    ("path", "value", "problem"),
    [
        (("stats", 0, "max"), float("nan"), "stats[0] (channel 'pitch') max: nan, expected a finite number"),
        (("ldd", 0, "level", 1), float("inf"), "ldd[0] (channel 'pitch') level: inf, expected a finite number"),
        (("del", 0, "del"), "2.0", "del[0] (channel 'pitch') del: '2.0' is a JSON string, expected a number"),
        (("markov", 0, "first", 0), True, "markov[0] (channel 'pitch') first: True is a JSON true/false, expected"),
        (("stats", 0, "channel"), 3, "stats[0] channel: 3 is a JSON number, expected a string"),
        (("stats", 0), [1.0], "stats[0]: a JSON array, expected an object"),
        (("kpi", "frequency_nadir"), None, "kpi frequency_nadir: None is a JSON null, expected a number"),
        (("kpi", "frequency_nadir"), [49.5], "kpi frequency_nadir: [49.5] is a JSON array, expected a number"),
        (("event_window",), [10.0, float("nan")], "event_window: [10.0, nan], expected two finite numbers [s]"),
    ],
)
def test_the_first_bad_value_is_named_with_its_place_and_what_is_allowed(path, value, problem):
    assert record_content_problem(changed(path, value)).startswith(problem)


def test_a_finished_record_without_its_part_file_name_and_checksum_is_refused_on_read(tmp_path):
    path = tmp_path / "record.json"
    path.write_text(json.dumps({**GOOD, "version": 6}))  # today's format, its part's name and checksum lost
    record, problem = read_job_record(path)
    assert record is None
    assert problem == "a finished job record without 'part', 'part_sha256'"
    path.write_text(json.dumps({"status": "done", "part": "x.arrow", "part_sha256": "0" * 64}))
    assert read_job_record(path) == ({"status": "done", "part": "x.arrow", "part_sha256": "0" * 64}, None)


def test_a_failed_record_is_not_checked_it_runs_again_anyway(tmp_path):
    path = tmp_path / "record.json"
    path.write_text(json.dumps({"status": "failed", "error": "x", "wall_time": float("nan")}))
    assert read_job_record(path)[1] is None


@pytest.mark.parametrize("version", [None, 5, 1, "6", True])
def test_a_finished_record_of_a_version_before_part_files_is_named_as_such(tmp_path, version):
    path = tmp_path / "record.json"
    record = dict(GOOD) if version is None else {**GOOD, "version": version}
    path.write_text(json.dumps(record))  # the reductions inline, as dlcrunner wrote them before part files
    assert read_job_record(path) == (None, OLDER_VERSION)


def test_a_finished_record_of_format_6_whose_part_holds_every_level_is_named_as_older(tmp_path):
    path = tmp_path / "record.json"
    small = {"status": "done", "part": "x.arrow.zst", "part_sha256": "0" * 64}
    path.write_text(json.dumps({**small, "version": 6}))
    assert read_job_record(path) == (None, OLDER_VERSION)
    path.write_text(json.dumps({**small, "version": 7}))
    assert read_job_record(path) == ({**small, "version": 7}, None)
