"""Section 1 of the report: what ran, what failed and why, how long it took."""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

from dlcrunner import __version__
from dlcrunner.io.paths import path_text
from dlcrunner.report.context import ReportContext
from dlcrunner.report.document import FAILED, Block, Cell, Note, Section, Table
from dlcrunner.report.formatting import clean_value, format_duration, format_number, number_cell, sort_key


def failed_jobs_table(context: ReportContext, caption: str) -> Table | None:
    """The failed jobs with their table row and reason, None when every job finished."""
    failed = [job for job in context.jobs if not job.done]
    if not failed:
        return None
    rows = tuple(
        (
            Cell(job.name),
            Cell(job.job_id, "code"),
            Cell(job.source),
            number_cell(context.wind_speed(job.case)),
            Cell(context.variant_label(job.variant, with_gearbox=True)),
            Cell(job.error or "no reason recorded", FAILED),
        )
        for job in failed
    )
    return Table(caption, ("job", "job id", "table row", "wind speed [m/s]", "controller, gearbox", "reason"), rows)


def _distinct_text(values: Iterable[Any], digits: int = 4) -> str:
    cleaned = sorted({clean_value(v) for v in values}, key=sort_key)
    return ", ".join("–" if v is None else format_number(v, digits) for v in cleaned) or "–"


def campaign_line(context: ReportContext) -> str:
    """``7 jobs on windpact_1.5mw from smoke.csv: 7 done, 0 failed; 3.9 s of compute (dlcrunner 0.1.0).``"""
    metadata = context.results.metadata
    n_done = sum(job.done for job in context.jobs)
    n_failed = len(context.jobs) - n_done
    tables = ", ".join(metadata.get("tables") or []) or "unknown tables"
    compute = format_duration(sum(job.wall_time for job in context.jobs))
    version = metadata.get("dlcrunner_version", "unknown")
    return (
        f"{len(context.jobs)} jobs on {metadata.get('turbine', 'an unknown turbine')} from {tables}: "
        f"{n_done} done, {n_failed} failed; {compute} of compute (sum of job wall times), dlcrunner {version}."
    )


def campaign_section(context: ReportContext) -> Section:
    """Section 1: what ran, what failed and why, how long it took."""
    metadata = context.results.metadata
    jobs = context.jobs
    n_done = sum(job.done for job in jobs)
    overrides = metadata.get("overrides") or []
    overrides_text = ", ".join(f"{key}={value}" for key, value in overrides) if overrides else "none"
    version = metadata.get("dlcrunner_version", "unknown")
    items = [
        ("campaign folder", path_text(context.results.outdir)),
        ("turbine", str(metadata.get("turbine", "unknown"))),
        ("load-case tables", ", ".join(metadata.get("tables") or []) or "unknown"),
        ("--set overrides", overrides_text),
        ("jobs", f"{len(jobs)} ({n_done} done, {len(jobs) - n_done} failed)"),
        ("DLCs", ", ".join(sorted({job.dlc for job in jobs})) or "–"),
        ("wind speeds [m/s]", _distinct_text(context.wind_speed(job.case) for job in jobs)),
        ("event sizes [pu]", _distinct_text(job.event_size for job in jobs)),
        ("controllers", ", ".join(context.controllers) or "–"),
        ("gearbox models", ", ".join(context.gearboxes) or "–"),
        ("template keys set in tables", ", ".join(context.template_columns) or "none"),
        ("compute time (sum of job wall times)", format_duration(sum(job.wall_time for job in jobs))),
        ("dlcrunner version", version if version == __version__ else f"{version} (report by {__version__})"),
    ]
    blocks: list[Block] = [
        Table(
            "The campaign.", ("item", "value"), tuple((Cell(name), Cell(value)) for name, value in items), compact=True
        )
    ]
    failed = failed_jobs_table(context, "Failed jobs and their reasons (they are left out of every figure).")
    blocks.append(failed if failed is not None else Note("No job failed."))
    return Section("campaign", "Campaign", campaign_line(context), tuple(blocks))
