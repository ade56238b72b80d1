"""The report: its ten sections built from one context, and the Markdown summary's content.

Each section is a module of :mod:`dlcrunner.report.sections` computed from a
:class:`dlcrunner.report.context.ReportContext` (the campaign tables with the keys, labels and
styles every section uses); this module only orders them and picks what the summary repeats.
"""

from __future__ import annotations

import pandas as pd

from dlcrunner.io.paths import path_text
from dlcrunner.report.context import ReportContext
from dlcrunner.report.data import CampaignResults
from dlcrunner.report.document import Report, Summary
from dlcrunner.report.sections.campaign import campaign_line, campaign_section, failed_jobs_table
from dlcrunner.report.sections.envelope import (
    ENVELOPE_ROWS_IN_SUMMARY,
    envelope_section,
    envelope_table,
    envelope_verdict,
)
from dlcrunner.report.sections.event import event_section
from dlcrunner.report.sections.extreme_events import extreme_events_section
from dlcrunner.report.sections.frequency_support import frequency_section, kpi_headline_table
from dlcrunner.report.sections.load_duration import load_duration_section
from dlcrunner.report.sections.loads import loads_section
from dlcrunner.report.sections.modes import campbell_section
from dlcrunner.report.sections.trade_off import trade_off_section
from dlcrunner.report.sections.wind_speed import wind_speed_section


def build_report(
    results: CampaignResults,
    *,
    threshold: float = 0.05,
    envelope_check: pd.DataFrame | None = None,
    rtol: float = 0.02,
    baseline_name: str | None = None,
) -> Report:
    """All sections of the report and the Markdown summary's content.

    Parameters
    ----------
    results : CampaignResults
        The campaign tables and representative series [-].
    threshold : float
        Relative change versus the baseline controller above which a figure is highlighted [-].
    envelope_check : pandas.DataFrame or None
        Output of :func:`dlcrunner.post.envelope.compare_envelopes`, None without ``--baseline`` [-].
    rtol : float
        Tolerance the envelope check used [-].
    baseline_name : str or None
        Name of the envelope file, for the verdict [-].
    """
    context = ReportContext(results, threshold)
    frequency, headlines = frequency_section(context)
    trade_off, trade_off_table = trade_off_section(context)
    loads, summary_worst, worst_note = loads_section(context)
    sections = (
        campaign_section(context),
        frequency,
        trade_off,
        event_section(context),
        load_duration_section(context),
        loads,
        wind_speed_section(context),
        extreme_events_section(context),
        campbell_section(context),
        envelope_section(envelope_check, rtol, baseline_name),
    )
    metadata = results.metadata
    turbine = metadata.get("turbine", "unknown turbine")
    tables = ", ".join(metadata.get("tables") or []) or "unknown tables"
    title = f"dlc report: {turbine}, {tables}"
    subtitle = f"Campaign folder {path_text(results.outdir)} · dlcrunner {metadata.get('dlcrunner_version', 'unknown')}"
    summary = Summary(
        title=title,
        campaign_line=campaign_line(context),
        failed_jobs=failed_jobs_table(context, "Failed jobs"),
        worst_changes=summary_worst,
        worst_changes_note=worst_note,
        kpi_headline=kpi_headline_table(context, headlines) if headlines else None,
        trade_off=trade_off_table,
        envelope_verdict=envelope_verdict(envelope_check, rtol, baseline_name or "the envelope")
        if envelope_check is not None
        else None,
        envelope_offenders=envelope_table(envelope_check, ENVELOPE_ROWS_IN_SUMMARY, only_offenders=True)
        if envelope_check is not None
        else None,
    )
    return Report(title, subtitle, sections, summary)
