"""The campaign's Campbell diagram is computed on a thread beside the jobs: the same frame, its errors re-raised."""

import pandas as pd
import pytest

from dlcrunner.campaign import aggregate
from dlcrunner.io.templates import load_turbine


def test_the_frame_computed_beside_the_jobs_is_the_frame_computed_after_them():
    turbine = load_turbine("windpact_1.5mw")
    wait = aggregate.start_campbell_frame(turbine, ["rigid"])
    pd.testing.assert_frame_equal(wait(), aggregate.campbell_frame(turbine, ["rigid"]))


def test_an_error_of_the_thread_is_raised_where_the_frame_is_awaited(monkeypatch):
    def broken(turbine, gearboxes):
        raise RuntimeError("no diagram")

    monkeypatch.setattr(aggregate, "campbell_frame", broken)
    wait = aggregate.start_campbell_frame(None, ["rigid"])
    with pytest.raises(RuntimeError, match="no diagram"):
        wait()
