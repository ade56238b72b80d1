"""The series kept around the event (``representative/``) as plot panels, for the frequency and event sections."""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterable

from dlcrunner.report import figures
from dlcrunner.report.context import JobRow, ReportContext
from dlcrunner.report.document import FAILED, Note
from dlcrunner.report.formatting import sort_key


def series_panel(
    context: ReportContext,
    jobs: list[JobRow],
    channel: str,
    title: str,
    window: tuple[float, float] | None = None,
) -> figures.Panel:
    """A panel of ``channel`` against the time after the event for representative ``jobs``.

    Parameters
    ----------
    context : ReportContext
        The campaign [-].
    jobs : list of JobRow
        Jobs of one case, one line each in variant order; a job without data is named in the
        panel's missing list [-].
    channel : str
        Channel plotted [-].
    title : str
        Panel title [-].
    window : tuple of float, optional
        Only the samples from ``window[0]`` to ``window[1]`` after the event (a zoom) [s].
    """
    lines, missing = [], []
    for job in sorted(jobs, key=lambda j: context.variant_sort_key(j.variant)):
        series = context.results.representative.get(job.job_id) if job.done else None
        if series is None or channel not in series.frame.columns or "time" not in series.frame.columns:
            missing.append(context.missing_message(job))
            continue
        frame = series.frame
        after = frame["time"].to_numpy(float) - job.event_time
        keep = slice(None) if window is None else (after >= window[0] - 1e-9) & (after <= window[1] + 1e-9)
        lines.append(
            figures.PlotLine(
                context.variant_label(job.variant),
                context.style(job.variant),
                after[keep],
                frame[channel].to_numpy(float)[keep],
                **context.legend_parts(job.variant),
            )
        )
    return figures.Panel(title, tuple(lines), tuple(missing))


def representative_by_figure(context: ReportContext) -> dict[tuple, dict[tuple, list[JobRow]]]:
    """The event jobs that keep a series, by figure group and then case, both in report order."""
    grouped: dict[tuple, dict[tuple, list[JobRow]]] = defaultdict(lambda: defaultdict(list))
    for job in context.event_jobs:
        if job.representative:
            grouped[job.figure_group][job.case].append(job)
    return {
        group: dict(sorted(cases.items(), key=lambda item: context.case_sort_key(item[0])))
        for group, cases in sorted(grouped.items(), key=lambda item: (sort_key(item[0][0]), sort_key(item[0][1])))
    }


def missing_notes(context: ReportContext, jobs: Iterable[JobRow], where: str) -> list[Note]:
    """A note for each job of ``jobs`` without a series at ``where``: failed (with the reason) or not kept."""
    notes = []
    for job in jobs:
        if not job.done:
            notes.append(
                Note(
                    f"No data for {context.variant_label(job.variant, with_gearbox=True)} at {where} "
                    f"({job.name}): failed: {job.error or 'no reason recorded'}",
                    FAILED,
                )
            )
        elif job.job_id not in context.results.representative:
            notes.append(
                Note(
                    f"No data for {job.name} at {where}: its representative series is not in the campaign folder.",
                    FAILED,
                )
            )
    return notes
