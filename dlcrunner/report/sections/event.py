"""Section 4 of the report: torques (tower-top moment), rotor speed, powers and pitch around the event (Fig. 10)."""

from __future__ import annotations

import numpy as np

from dlcrunner.report import figures
from dlcrunner.report.context import TOWER_TOP_SIDE_MOMENT, JobRow, ReportContext
from dlcrunner.report.document import Block, Figure, Note, Section
from dlcrunner.report.formatting import channel_label, format_change
from dlcrunner.report.representative import missing_notes, representative_by_figure, series_panel

EVENT_TORQUE_CHANNELS = ("gen_torque", "lss_torque")
"""Torques plotted around the event (the study's Fig. 10), before the tower-top moment."""

EVENT_RESPONSE_CHANNELS = ("rotor_speed", "power_electric", "plant_power", "pitch")
"""What the turbine and the plant do around the event, plotted beside the torques."""

EVENT_PANEL_COLUMNS = 2
"""Panels per row of the event figure [-]."""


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
    """Section 4: torques (tower-top side moment), rotor speed, powers and pitch around the event (study Fig. 10)."""
    title = "Time series around the event"
    if not context.event_jobs:
        return Section("event-time-series", title, "No event jobs in this campaign: no time series around an event.")
    tower_present = any(
        TOWER_TOP_SIDE_MOMENT in series.frame.columns for series in context.results.representative.values()
    )
    channels = [
        *EVENT_TORQUE_CHANNELS,
        *([TOWER_TOP_SIDE_MOMENT] if tower_present else []),
        *EVENT_RESPONSE_CHANNELS,
    ]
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
            panels = [
                series_panel(context, jobs, channel, channel_label(channel, context.results.channel_unit(channel)))
                for channel in channels
            ]
            grid = figures.panels_in_rows(panels, EVENT_PANEL_COLUMNS)
            image = figures.panel_grid_figure(grid, "time after the event [s]", [""] * len(grid))
            caption = (
                f"Around the event, {context.case_label(case)}, {context.figure_group_label(group)}: "
                f"{', '.join(channel_label(channel).rsplit(' [', 1)[0] for channel in channels)}; first seed of "
                "each variant, every gearbox model on the same axes (the study's Fig. 10). Colour: controller; "
                "line style: gearbox model; marker: template keys."
            )
            blocks.append(Figure(image, caption))
            blocks += missing_notes(context, jobs, f"{context.case_label(case)}, {context.figure_group_label(group)}")
    return Section("event-time-series", title, _event_reading(context, by_figure), tuple(blocks))
