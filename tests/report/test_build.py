"""The assembled report of campaigns without events or without fatigue jobs: each section says what is missing."""

from report_test_helpers import TABLE_HEADER, run_table, sections_by_title

from dlcrunner.report import build_report
from dlcrunner.report.document import Figure, Note, Table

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
    # events (1/year) without normal production are no lifetime: the report says so and gives what one event adds
    blocks = sections["Extremes and fatigue"].blocks
    assert not [b for b in blocks if isinstance(b, Table) and "Lifetime" in b.caption]
    assert any(isinstance(b, Note) and "no normal production: it shows no lifetime DEL" in b.text for b in blocks)
    (per_event,) = [b for b in blocks if isinstance(b, Table) and b.caption.startswith("Per-event DEL increments")]
    assert per_event.rows and {row[6].text for row in per_event.rows} == {"droop"}
    assert "Droop lifts the nadir" in sections["Frequency support"].reading
