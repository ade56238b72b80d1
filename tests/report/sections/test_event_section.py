"""The event section: the tower-top side-to-side moment is plotted once the series carry it."""

import dataclasses

from report_test_helpers import sections_by_title

from dlcrunner.io.report import read_campaign_results
from dlcrunner.report import build_report
from dlcrunner.report.context import TOWER_TOP_SIDE_MOMENT
from dlcrunner.report.document import Figure, Note


def test_tower_top_side_moment_is_plotted_once_the_series_carry_it(smoke_campaign):
    results = read_campaign_results(smoke_campaign)
    with_tower = {}
    for job_id, series in results.representative.items():
        frame = series.frame.assign(**{TOWER_TOP_SIDE_MOMENT: 0.1 * series.frame["lss_torque"]})
        with_tower[job_id] = dataclasses.replace(
            series, frame=frame, units={**series.units, TOWER_TOP_SIDE_MOMENT: "kNm"}
        )
    section = sections_by_title(build_report(dataclasses.replace(results, representative=with_tower)))[
        "Time series around the event"
    ]
    captions = [block.caption for block in section.blocks if isinstance(block, Figure)]
    assert captions and all("tower-top side-to-side moment" in caption for caption in captions)
    assert not any("arrives with the tower model" in block.text for block in section.blocks if isinstance(block, Note))


def test_the_campaigns_event_figures_carry_the_tower_top_side_moment(smoke_campaign):
    # the representative windows keep the tower channels, so the study's Fig. 10 panel is drawn
    results = read_campaign_results(smoke_campaign)
    assert all(TOWER_TOP_SIDE_MOMENT in series.frame for series in results.representative.values())
    section = sections_by_title(build_report(results))["Time series around the event"]
    assert not any("arrives with the tower model" in block.text for block in section.blocks if isinstance(block, Note))
