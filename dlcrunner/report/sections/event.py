"""Section 3 of the report: generator torque, LSS torque (and the tower-top moment) around the event (Fig. 10)."""

from __future__ import annotations

import numpy as np

from dlcrunner.config import GEARBOX_NAMES
from dlcrunner.report import figures
from dlcrunner.report.context import TOWER_TOP_SIDE_MOMENT, JobRow, ReportContext
from dlcrunner.report.document import Block, Figure, Note, Section
from dlcrunner.report.formatting import format_change, rank
from dlcrunner.report.representative import missing_notes, representative_by_figure, series_panel

EVENT_TORQUE_CHANNELS = ("gen_torque", "lss_torque")
"""Torques plotted around the event (the study's Fig. 10), before the tower-top moment."""


def _peak_after_event(context: ReportContext, job: JobRow, channel: str) -> float | None:
    series = context.results.representative.get(job.job_id)
    if series is None or channel not in series.frame.columns:
        return None
    frame = series.frame
    after = frame["time"].to_numpy(float) >= job.event_time
    values = frame[channel].to_numpy(float)[after]
    return float(np.max(values)) if values.size else None


def _event_reading(context: ReportContext, by_figure: dict) -> str:
    best = None
    for group, cases in by_figure.items():
        for case, jobs in cases.items():
            done = [job for job in jobs if job.done and job.job_id in context.results.representative]
            variants = {job.variant: job for job in done}
            for job in done:
                if job.variant.is_baseline:
                    continue
                baseline = context.matching_baseline(job.variant, variants)
                if baseline is None:
                    continue
                own = _peak_after_event(context, job, "lss_torque")
                reference = _peak_after_event(context, variants[baseline], "lss_torque")
                if own is None or not reference:
                    continue
                change = own / reference - 1.0
                if best is None or change > best[0]:
                    generator = _peak_after_event(context, job, "gen_torque")
                    generator_reference = _peak_after_event(context, variants[baseline], "gen_torque")
                    generator_change = (
                        generator / generator_reference - 1.0 if generator is not None and generator_reference else None
                    )
                    best = (change, generator_change, job, case, group)
    if best is None:
        return "Generator and LSS torque around the event, first seed of each variant; no baseline to compare with."
    change, generator_change, job, case, group = best
    where = f"{context.case_label(case)}, {job.variant.gearbox}"
    if len(by_figure) > 1:
        where += f", {context.figure_group_label(group)}"
    text = (
        f"In the 40 s after the event (first seed), {context.support_label(job.variant.support)} "
        f"{'raises' if change >= 0 else 'lowers'} the LSS-torque peak most, by {abs(100 * change):.1f} % ({where})"
    )
    if generator_change is not None:
        text += f", and changes the generator-torque peak by {format_change(generator_change)}"
    return text + "."


def event_section(context: ReportContext) -> Section:
    """Section 3: generator torque, LSS torque (and the tower-top side moment) around the event (study Fig. 10)."""
    title = "Time series around the event"
    if not context.event_jobs:
        return Section("event-time-series", title, "No event jobs in this campaign: no time series around an event.")
    tower_present = any(
        TOWER_TOP_SIDE_MOMENT in series.frame.columns for series in context.results.representative.values()
    )
    channels = [*EVENT_TORQUE_CHANNELS, *([TOWER_TOP_SIDE_MOMENT] if tower_present else [])]
    by_figure = representative_by_figure(context)
    blocks: list[Block] = []
    if not tower_present:
        blocks.append(
            Note(
                "The tower-top side-to-side moment arrives with the tower model: no "
                f"{TOWER_TOP_SIDE_MOMENT} channel in this campaign yet (it is plotted here as soon as the "
                "series carry it)."
            )
        )
    for group, cases in by_figure.items():
        for case, jobs in cases.items():
            gearboxes = sorted({job.variant.gearbox for job in jobs}, key=lambda g: rank(g, GEARBOX_NAMES))
            grid = []
            for row_index, channel in enumerate(channels):
                grid.append(
                    [
                        series_panel(
                            context,
                            [job for job in jobs if job.variant.gearbox == gearbox],
                            channel,
                            f"{context.case_label(case)}, {gearbox} drivetrain" if row_index == 0 else "",
                        )
                        for gearbox in gearboxes
                    ]
                )
            y_labels = [f"{channel} [{context.results.channel_unit(channel)}]" for channel in channels]
            image = figures.panel_grid_figure(grid, "time after the event [s]", y_labels, share_y_in_rows=True)
            caption = (
                f"Generator electromagnetic torque (gen_torque, HSS), LSS torque"
                f"{' and tower-top side-to-side moment' if tower_present else ''} around the event, "
                f"{context.case_label(case)}, {context.figure_group_label(group)}: first seed of each variant, "
                "one column per gearbox model. Colour: controller; marker: template keys."
            )
            blocks.append(Figure(image, caption))
            blocks += missing_notes(context, jobs, f"{context.case_label(case)}, {context.figure_group_label(group)}")
    return Section("event-time-series", title, _event_reading(context, by_figure), tuple(blocks))
