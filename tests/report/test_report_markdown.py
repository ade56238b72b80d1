"""The Markdown summary: fits a pull-request comment, lists the worst changes and the envelope verdict."""

import pandas as pd
from report_test_helpers import dlc

from dlcrunner.report import CHARACTER_LIMIT, render_markdown
from dlcrunner.report.document import Cell, Summary, Table


def test_summary_fits_a_pull_request_comment(smoke_report):
    assert 0 < len(smoke_report["markdown"]) < CHARACTER_LIMIT


def test_summary_lists_the_worst_changes_with_the_threshold(smoke_report):
    text = smoke_report["markdown"]
    assert "### Worst changes versus the baseline controller" in text
    section = text.split("### Worst changes")[1].split("###")[0]
    table_lines = [line for line in section.splitlines() if line.startswith("| ")]
    assert 2 <= len(table_lines) <= 11  # header and at most 10 rows
    assert "+5.0 %" in text and "▲" in text


def test_summary_has_the_campaign_line_and_the_headline_per_controller(smoke_report):
    text = smoke_report["markdown"]
    assert "**Campaign:** 7 jobs" in text and "7 done, 0 failed" in text
    assert "### Frequency support per controller" in text and "| inertial |" in text


def test_summary_gives_the_envelope_verdict_of_dlc_check(smoke_report, smoke_campaign, smoke_envelope):
    code, output = dlc("check", smoke_campaign, "--baseline", smoke_envelope)
    assert code == 0 and "passed" in output
    assert "### Envelope check" in smoke_report["markdown"]
    assert "→ passed" in smoke_report["markdown"]


def test_summary_names_an_envelope_failure(smoke_campaign, smoke_envelope, tmp_path):
    envelope = pd.read_parquet(smoke_envelope)
    envelope.loc[envelope["channel"] == "lss_torque", "value"] *= 0.5
    tightened = tmp_path / "tight.parquet"
    envelope.to_parquet(tightened)
    summary = tmp_path / "summary.md"
    code, output = dlc(
        "report", smoke_campaign, "-o", tmp_path / "r.html", "--markdown", summary, "--baseline", tightened
    )
    assert code == 0, output
    text = summary.read_text(encoding="utf-8")
    assert "→ FAILED" in text and "lss_torque" in text.split("### Envelope check")[1]


def test_a_huge_summary_is_cut_below_the_limit():
    reason = "diverged: " + "x" * 5_000
    failed = Table(
        "Failed jobs",
        ("job", "reason"),
        tuple((Cell(f"job{i}"), Cell(reason)) for i in range(20_000)),
    )
    worst = Table("worst", ("channel", "change"), tuple((Cell("lss_torque"), Cell("+9 %")) for _ in range(10)))
    summary = Summary("title", "a campaign line " * 10_000, failed_jobs=failed, worst_changes=worst)
    text = render_markdown(summary)
    assert len(text) < CHARACTER_LIMIT
    assert "cut to fit" in text or "not shown" in text


def test_summary_carries_the_cost_versus_benefit_table_per_wind_speed(smoke_report):
    section = smoke_report["markdown"].split("### Cost versus benefit per wind speed")[1].split("###")[0]
    rows = [line for line in section.splitlines() if line.startswith("| 7.5 ") or line.startswith("| 15 ")]
    assert {row.split("|")[1].strip() for row in rows} == {"7.5", "15"}
    assert all("inertial" in row for row in rows)


def test_cells_and_notes_are_escaped():
    # a job name or a failure reason is the user's text: it must stay text in a pull-request comment
    failed = Table(
        "Failed jobs", ("job", "reason"), ((Cell("<script>alert(1)</script>"), Cell("a | b & <c>")),), "x < y | z"
    )
    text = render_markdown(Summary("t <b>", "line | with pipe", failed_jobs=failed))
    assert "<script>" not in text and "<b>" not in text and "<c>" not in text
    assert "&lt;script&gt;alert(1)&lt;/script&gt;" in text
    row = next(line for line in text.splitlines() if "alert" in line)
    assert row.count("|") - row.count("\\|") == 3  # two cells: the | of the reason does not open a third
    assert "a \\| b &amp; &lt;c&gt;" in row
