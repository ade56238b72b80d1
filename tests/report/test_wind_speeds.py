"""The report never averages over wind speeds: the headline and the worst changes are per wind speed."""

import numpy as np
import pytest

from dlcrunner.io.report import read_campaign_results
from dlcrunner.report.context import ReportContext
from dlcrunner.report.sections.frequency_support import kpi_groups, kpi_headlines
from dlcrunner.report.sections.loads import design_changes


def test_the_kpi_headline_has_one_row_per_wind_speed(smoke_campaign):
    results = read_campaign_results(smoke_campaign)
    context = ReportContext(results, 0.05)
    headlines = kpi_headlines(context, kpi_groups(context))
    inertial = {h.wind_speed: h for h in headlines if h.support == ("inertial", ())}
    assert sorted(inertial) == [7.5, 15.0]
    jobs = results.jobs.set_index("job_id")
    kpi = results.frames["kpi"].set_index("job_id")
    for wind_speed, headline in inertial.items():
        # the only inertial job at this wind speed (H_wt unset) and its baseline: a difference of two numbers
        own = jobs[(jobs["controller"] == "inertial") & (jobs["wind_speed"] == wind_speed)]
        own = own[own["control.inertial.H_wt"].isna()].index[0]
        reference = jobs[(jobs["controller"] == "baseline") & (jobs["wind_speed"] == wind_speed)].index[0]
        lift = kpi.loc[own, "frequency_nadir"] - kpi.loc[reference, "frequency_nadir"]
        assert headline.mean_lift == pytest.approx(lift, abs=1e-12)
    assert inertial[7.5].mean_lift != pytest.approx(inertial[15.0].mean_lift)


def test_every_ranked_change_names_its_wind_speed(smoke_campaign):
    ranked = design_changes(ReportContext(read_campaign_results(smoke_campaign), 0.05))
    assert not ranked.empty and np.isfinite(ranked["wind_speed"].to_numpy(float)).all()
    event = ranked[(ranked["dlc"] == "1.2-FS") & (ranked["controller"] == "inertial")]
    assert {7.5, 15.0} <= set(event["wind_speed"])
