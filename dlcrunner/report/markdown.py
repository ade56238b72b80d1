"""Render the :class:`~dlcrunner.report.document.Summary` as Markdown for a pull-request comment.

A comment must stay below :data:`CHARACTER_LIMIT` characters, so long tables are cut with a note
and, as a last resort, the text itself is cut with a note.
"""

from __future__ import annotations

from dlcrunner.report.document import EXCEEDS, Summary, Table

CHARACTER_LIMIT = 65_000
"""Largest Markdown summary [characters]; GitHub refuses comments of 65 536 characters and more."""
CELL_LIMIT = 200
"""Longest table cell [characters]; longer ones (failure reasons) are cut."""
FAILED_JOB_ROWS = 20
"""Failed jobs listed at most; the rest are counted."""
KPI_ROWS = 30
"""Rows of the frequency-support headline at most."""
TRADE_OFF_ROWS = 40
"""Rows of the cost-versus-benefit table at most."""
TRUNCATION_NOTE = "\n\n_… summary cut to fit a pull-request comment; the HTML report has everything._\n"


def escape(text: str) -> str:
    """Text safe in a GitHub Markdown table: HTML's ``&``, ``<``, ``>`` as entities (a ``<script>`` in a job
    name or failure reason stays text, never markup) and ``|`` behind a backslash (it would end the cell)."""
    text = str(text).replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
    return text.replace("|", "\\|")


def _cell_text(text: str, limit: int = CELL_LIMIT) -> str:
    text = " ".join(str(text).split())
    text = text if len(text) <= limit else text[: limit - 1] + "…"
    return escape(text)


def markdown_table(table: Table, max_rows: int, what: str = "rows") -> str:
    """A pipe table of the first ``max_rows`` rows, with a note of how many were left out.

    Cells classed ``exceeds`` are set in bold.
    """
    header = "| " + " | ".join(_cell_text(h) or " " for h in table.header) + " |"
    rule = "|" + "|".join("---" for _ in table.header) + "|"
    lines = [header, rule]
    for row in table.rows[:max_rows]:
        cells = []
        for cell in row:
            text = _cell_text(cell.text)
            if EXCEEDS in cell.css_class.split() and text:
                text = f"**{text}**"
            cells.append(text)
        lines.append("| " + " | ".join(cells) + " |")
    left_out = len(table.rows) - max_rows
    if left_out > 0:
        lines.append(f"\n_… {left_out} more {what} not shown (see the HTML report)._")
    if table.note:
        lines.append(f"\n_{_cell_text(table.note, 1000)}_")
    return "\n".join(lines)


def _render(summary: Summary, failed_rows: int, kpi_rows: int, trade_off_rows: int = TRADE_OFF_ROWS) -> str:
    parts = [f"## {escape(summary.title)}", "", f"**Campaign:** {escape(summary.campaign_line)}", ""]
    parts.append("### Failed jobs")
    if summary.failed_jobs is None:
        parts.append("None.")
    else:
        parts.append(markdown_table(summary.failed_jobs, failed_rows, "failed jobs"))
    parts += ["", "### Worst changes versus the baseline controller"]
    if summary.worst_changes is None:
        parts.append(escape(summary.worst_changes_note or "No comparison with the baseline in this campaign."))
    else:
        parts.append(markdown_table(summary.worst_changes, len(summary.worst_changes.rows)))
    parts += ["", "### Frequency support per controller"]
    if summary.kpi_headline is None:
        parts.append("No event jobs in this campaign.")
    else:
        parts.append(markdown_table(summary.kpi_headline, kpi_rows))
    parts += ["", "### Cost versus benefit per wind speed"]
    if summary.trade_off is None:
        parts.append("No support job paired with a baseline job of the same seed.")
    else:
        parts += [f"_{_cell_text(summary.trade_off.caption, 1000)}_", ""]
        parts.append(markdown_table(summary.trade_off, trade_off_rows))
    if summary.envelope_verdict is not None:
        parts += ["", "### Envelope check", f"**{escape(summary.envelope_verdict)}**"]
        if summary.envelope_offenders is not None:
            parts += ["", markdown_table(summary.envelope_offenders, len(summary.envelope_offenders.rows), "figures")]
    return "\n".join(parts) + "\n"


def render_markdown(summary: Summary, limit: int = CHARACTER_LIMIT) -> str:
    """The summary as Markdown, always shorter than ``limit`` characters.

    Parameters
    ----------
    summary : Summary
        Content of the summary [-].
    limit : int
        Largest length [characters].

    Returns
    -------
    str
        Markdown; long tables cut with a note, and as a last resort the text cut with a note [-].
    """
    text = _render(summary, FAILED_JOB_ROWS, KPI_ROWS)
    for failed_rows, kpi_rows in ((5, 10), (0, 0)):
        if len(text) < limit:
            break
        text = _render(summary, failed_rows, kpi_rows, kpi_rows)
    if len(text) >= limit:
        text = text[: limit - len(TRUNCATION_NOTE) - 1] + TRUNCATION_NOTE
    return text
