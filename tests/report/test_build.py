"""The assembled report of campaigns without events or without fatigue jobs: each section says what is missing."""

from report_test_helpers import TABLE_HEADER, run_table, sections_by_title

from dlcrunner.report import build_report
from dlcrunner.report.document import Figure, Note

NO_EVENT_TABLE = f"""{TABLE_HEADER}
1.2,8;12,1,20,5,10,0,baseline;inertial,2dof,fatigue,1.0
"""
NO_FATIGUE_TABLE = f"""{TABLE_HEADER}
1.2-FS,7.5,1,30,5,10,0.08,baseline;droop,2dof,ultimate,1/year
"""


def test_campaign_without_events_says_so(tmp_path):
    sections = sections_by_title(build_report(run_table(tmp_path, NO_EVENT_TABLE)))
    assert "No event jobs in this campaign" in sections["Frequency support"].reading
    assert "No event jobs in this campaign" in sections["Time series around the event"].reading
    assert any(isinstance(block, Figure) for block in sections["Load-duration distributions"].blocks)


def test_campaign_without_fatigue_jobs_says_so(tmp_path):
    sections = sections_by_title(build_report(run_table(tmp_path, NO_FATIGUE_TABLE)))
    notes = [block.text for block in sections["Extremes and fatigue"].blocks if isinstance(block, Note)]
    assert any("No fatigue jobs in this campaign" in text for text in notes)
    assert "Droop lifts the nadir" in sections["Frequency support"].reading
