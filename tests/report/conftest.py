"""Campaigns for the report tests: the smoke campaign (with its report and envelope) and one with failed jobs."""

from pathlib import Path

import pytest
from report_test_helpers import TABLE_HEADER, dlc

REPOSITORY = Path(__file__).resolve().parents[2]
SMOKE_TABLE = REPOSITORY / "dlc_tables" / "smoke.csv"

FAILING_TABLE = f"""{TABLE_HEADER},grid.Ki
1.2-FS,7.5,1,30,5,10,0.08,baseline;inertial,2dof,ultimate,1/year,
1.2-FS,20,1,30,5,10,0.08,baseline;inertial,2dof,ultimate,1/year,100
1.2,8;12,1,30,5,10,0,baseline,2dof,fatigue,1.0,
"""
"""Two event jobs at 20 m/s on an unstable grid (governor integral far too fast): their runs diverge."""


@pytest.fixture(scope="session")
def smoke_campaign(tmp_path_factory):
    """Folder of `dlc run dlc_tables/smoke.csv`."""
    outdir = tmp_path_factory.mktemp("smoke") / "campaign"
    code, output = dlc("run", SMOKE_TABLE, "-o", outdir, "-j", 2)
    assert code == 0, output
    return outdir


@pytest.fixture(scope="session")
def smoke_envelope(smoke_campaign, tmp_path_factory):
    """Envelope of the smoke campaign from `dlc envelope`."""
    path = tmp_path_factory.mktemp("envelope") / "envelope.parquet"
    code, output = dlc("envelope", smoke_campaign, "-o", path)
    assert code == 0, output
    return path


@pytest.fixture(scope="session")
def smoke_report(smoke_campaign, smoke_envelope, tmp_path_factory):
    """HTML report and Markdown summary of the smoke campaign, checked against its own envelope."""
    folder = tmp_path_factory.mktemp("report")
    html, markdown = folder / "report.html", folder / "summary.md"
    code, output = dlc("report", smoke_campaign, "-o", html, "--markdown", markdown, "--baseline", smoke_envelope)
    assert code == 0, output
    return {
        "html": html.read_text(encoding="utf-8"),
        "markdown": markdown.read_text(encoding="utf-8"),
        "output": output,
    }


@pytest.fixture(scope="session")
def failed_campaign(tmp_path_factory):
    """Folder of a campaign where two event jobs failed at set-up (dlc run exits 1 but writes the results)."""
    folder = tmp_path_factory.mktemp("failing")
    table = folder / "table.csv"
    table.write_text(FAILING_TABLE)
    code, output = dlc("run", table, "-o", folder / "campaign", "-j", 2)
    assert code == 1 and "2 failed" in output, output
    return folder / "campaign"
