"""The extreme events that govern within a batch, picked in Arrow, are those the rule picks by hand.

A batch of event rows (three jobs, two DLCs, maxima and minima of two channels, a tie between two jobs,
a row of a job outside the batch) as an Arrow table, as the aggregation makes it
(:func:`dlcrunner.campaign.part_columns.extreme_frame`), and as the frame of it: both paths of
:func:`dlcrunner.campaign.extreme_candidates.extreme_event_candidates` keep, per (channel, extreme, DLC),
the row with the largest maximum (smallest minimum) of its own channel, the first in job order on a tie.
"""

import numpy as np
import pandas as pd
import pyarrow as pa

from dlcrunner.campaign.extreme_candidates import extreme_event_candidates

JOBS = pd.DataFrame({"job_id": ["a", "b", "c"], "name": ["na", "nb", "nc"], "dlc": ["1.2", "1.2", "2.1"]})
JOBS["status"] = "done"


def event_rows() -> pa.Table:
    rows = [  # job, channel, extreme, own value; the other channel's value is the row index
        ("b", "lss_torque", "max", 5.0),  # tie with a's below: a is first in job order
        ("a", "lss_torque", "max", 5.0),
        ("a", "lss_torque", "min", -1.0),
        ("b", "lss_torque", "min", -2.0),  # the smallest minimum of DLC 1.2
        ("c", "lss_torque", "max", 1.0),  # alone in DLC 2.1
        ("a", "thrust", "max", 3.0),
        ("b", "thrust", "max", 4.0),  # the largest
        ("z", "thrust", "max", 99.0),  # not a job of the batch
    ]
    columns = {"job_id": [], "channel": [], "extreme": [], "time": [], "lss_torque": [], "thrust": []}
    for index, (job, channel, extreme, own) in enumerate(rows):
        other = "thrust" if channel == "lss_torque" else "lss_torque"
        for name, value in (("job_id", job), ("channel", channel), ("extreme", extreme), ("time", 0.1 * index)):
            columns[name].append(value)
        columns[channel].append(own)
        columns[other].append(float(index))
    return pa.table(columns)


def picked(frame: pd.DataFrame) -> set[tuple]:
    return set(zip(frame["job_id"], frame["channel"], frame["extreme"], frame["time"], strict=True))


def test_the_arrow_path_picks_the_governing_row_of_each_channel_extreme_and_dlc():
    rows = event_rows()
    got = extreme_event_candidates(JOBS, rows)
    assert picked(got) == {
        ("a", "lss_torque", "max", 0.1),
        ("b", "lss_torque", "min", 0.30000000000000004),
        ("c", "lss_torque", "max", 0.4),
        ("b", "thrust", "max", 0.6000000000000001),
    }
    assert list(got.columns) == rows.column_names
    expected = rows.to_pandas()
    expected = expected.loc[[1, 3, 4, 6]].reset_index(drop=True)  # the kept rows, in the batch's order
    pd.testing.assert_frame_equal(got.reset_index(drop=True), expected, check_exact=True)


def test_the_arrow_and_frame_paths_keep_the_same_rows():
    rows = event_rows()
    from_table = extreme_event_candidates(JOBS, rows).reset_index(drop=True)
    from_frame = extreme_event_candidates(JOBS, rows.to_pandas()).reset_index(drop=True)
    pd.testing.assert_frame_equal(from_table, from_frame, check_exact=True)
    assert np.isfinite(from_table["lss_torque"]).all()
