"""The assembled report of campaigns without events or without fatigue jobs: each section says what is missing."""

from report_test_helpers import TABLE_HEADER, run_table, sections_by_title

from dlcrunner.report import build_report
from dlcrunner.report.document import Figure, Table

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
    # the events (1/year, analysis ultimate) still do their fatigue damage: the lifetime has only event groups,
    # without normal production
    (lifetime,) = [
        b for b in sections["Extremes and fatigue"].blocks if isinstance(b, Table) and "Lifetime" in b.caption
    ]
    column = lifetime.header.index("normal production")
    assert lifetime.rows and {row[column].text for row in lifetime.rows} == {"no"}
    assert "Droop lifts the nadir" in sections["Frequency support"].reading
