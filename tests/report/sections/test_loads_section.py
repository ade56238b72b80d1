"""The extremes-and-fatigue section ranks only meaningful relative changes."""

from dlcrunner.io.report import read_campaign_results
from dlcrunner.report.context import ReportContext
from dlcrunner.report.sections.loads import design_changes


def test_near_zero_baselines_are_not_ranked(smoke_campaign):
    # a torque reversal of -1 kNm becoming +1 kNm is a -200 % "change" that says nothing about the load
    import pandas as pd

    results = read_campaign_results(smoke_campaign)
    comparison = results.frames["comparison"]
    reversal = comparison[(comparison["channel"] == "lss_torque") & (comparison["metric"] == "extreme_min")].iloc[[0]]
    reversal = reversal.assign(baseline=-1.0, value=1.0, relative_change=-2.0)
    results.frames["comparison"] = pd.concat([comparison, reversal], ignore_index=True)
    ranked = design_changes(ReportContext(results, 0.05))
    assert not ((ranked["baseline"] == -1.0) & (ranked["relative_change"] == -2.0)).any()
    assert len(ranked) == len(design_changes(ReportContext(read_campaign_results(smoke_campaign), 0.05)))
