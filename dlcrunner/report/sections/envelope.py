"""Section 6 of the report: the envelope check of ``dlc check`` when ``--baseline`` is given."""

from __future__ import annotations

import pandas as pd

from dlcrunner.post.envelope import ENVELOPE_STATUSES, FAILING_STATUSES, check_failed
from dlcrunner.report.document import EXCEEDS, NUMBER, Block, Cell, Note, Section, Table
from dlcrunner.report.formatting import clean_value, format_change, number_cell

ENVELOPE_ROWS_IN_REPORT = 25
"""Figures outside tolerance the report's envelope table lists at the most [-]."""
ENVELOPE_ROWS_IN_SUMMARY = 10
"""Figures the Markdown summary's envelope table lists at the most [-]."""


def readable_envelope_key(key: str) -> str:
    """``dlc=1.2|wind_speed=15|ti=nan`` → ``dlc=1.2, wind_speed=15`` (unset parts left out)."""
    parts = [part for part in str(key or "").split("|") if part and not part.endswith("=nan")]
    return ", ".join(parts) or "–"


def envelope_counts(envelope_check: pd.DataFrame) -> dict[str, int]:
    """Figures per status: pass, fail, missing, new."""
    counts = envelope_check["status"].value_counts().to_dict()
    return {status: int(counts.get(status, 0)) for status in ENVELOPE_STATUSES}


def envelope_verdict(envelope_check: pd.DataFrame, rtol: float, baseline_name: str) -> str:
    """``Envelope check against env.parquet (rtol 2.00 %): 201 pass, 0 fail, 0 missing, 0 new → passed.``"""
    counts = envelope_counts(envelope_check)
    summary = ", ".join(f"{count} {status}" for status, count in counts.items())
    verdict = "FAILED" if check_failed(envelope_check) else "passed"
    return f"Envelope check against {baseline_name} (rtol {100 * rtol:.2f} %): {summary} → {verdict}."


def envelope_table(envelope_check: pd.DataFrame, limit: int, only_offenders: bool) -> Table | None:
    """The worst figures of an envelope check (all statuses, or only fail and missing)."""
    rows_frame = envelope_check
    if only_offenders:
        rows_frame = envelope_check[envelope_check["status"].isin(FAILING_STATUSES)]
    if rows_frame.empty:
        return None
    rows = []
    for row in rows_frame.head(limit).to_dict("records"):
        offending = row["status"] in FAILING_STATUSES
        rows.append(
            (
                Cell(str(row["status"]), EXCEEDS if offending else ""),
                Cell(str(row["kind"])),
                Cell(f"{row['channel']} [{clean_value(row.get('unit')) or '-'}]"),
                Cell(readable_envelope_key(row["key"])),
                number_cell(row["baseline"]),
                number_cell(row["value"]),
                Cell(format_change(row["relative_change"]), f"{NUMBER} {EXCEEDS}" if offending else NUMBER),
            )
        )
    note = f"{len(rows_frame) - len(rows)} more not shown." if len(rows_frame) > len(rows) else ""
    header = ("status", "kind", "channel", "group", "envelope", "now", "change")
    caption = (
        "Figures outside tolerance (or missing), worst first."
        if only_offenders
        else "The largest relative changes against the envelope (all within tolerance)."
    )
    return Table(caption, header, tuple(rows), note)


def envelope_section(envelope_check: pd.DataFrame | None, rtol: float, baseline_name: str | None) -> Section:
    """Section 6: the envelope check of ``dlc check`` when ``--baseline`` is given."""
    title = "Envelope check"
    if envelope_check is None:
        return Section(
            "envelope",
            title,
            "No envelope given: run `dlc report OUTDIR --baseline envelope.parquet` with an envelope from "
            "`dlc envelope` to check this campaign against it.",
        )
    verdict = envelope_verdict(envelope_check, rtol, baseline_name or "the envelope")
    counts = envelope_counts(envelope_check)
    blocks: list[Block] = [
        Table(
            "Figures per status (fail and missing fail the check; new is informative).",
            ("status", "figures"),
            tuple(
                (Cell(status, EXCEEDS if status in FAILING_STATUSES and count else ""), Cell(str(count), NUMBER))
                for status, count in counts.items()
            ),
            compact=True,
        ),
        Note(
            "The same comparison as `dlc check`: the campaign's design extremes (max and min, with PSF) and lifetime "
            "DELs against the frozen envelope."
        ),
    ]
    offenders = envelope_table(envelope_check, ENVELOPE_ROWS_IN_REPORT, only_offenders=True)
    largest = envelope_table(envelope_check, ENVELOPE_ROWS_IN_SUMMARY, only_offenders=False)
    if offenders is not None:
        blocks.append(offenders)
    elif largest is not None:
        blocks.append(largest)
    return Section("envelope", title, verdict, tuple(blocks))
