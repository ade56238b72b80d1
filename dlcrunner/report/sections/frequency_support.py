"""Section 2 of the report: grid frequency after the event (the study's Fig. 9) and the KPI tables."""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass

import numpy as np

from dlcrunner.config import GEARBOX_NAMES
from dlcrunner.post.variants import BASELINE_CONTROLLER
from dlcrunner.report import figures
from dlcrunner.report.context import JobRow, ReportContext, Variant
from dlcrunner.report.document import FAILED, NOWRAP, NUMBER, Block, Cell, Figure, Section, Table
from dlcrunner.report.formatting import (
    channel_label,
    clean_value,
    format_change,
    format_number,
    format_signed,
    number_cell,
    rank,
    short_reason,
    sort_key,
)
from dlcrunner.report.representative import missing_notes, representative_by_figure, series_panel

KPI_TABLE_COLUMNS = (
    ("frequency_nadir", "nadir", 6),
    ("nadir_time", "nadir time after event", 3),
    ("max_rocof", "initial RoCoF", 3),
    ("rocof_500ms", "RoCoF 500 ms", 3),
    ("energy_delivered", "energy delivered", 3),
    ("min_rotor_speed", "min rotor speed", 4),
    ("recovery_power_dip", "recovery dip", 4),
)
"""KPI column, heading and significant digits of the frequency-support table."""

NADIR_ZOOM = (-1.0, 10.0)
"""Time after the event shown by the zoomed nadir figure [s]."""


@dataclass(frozen=True)
class KpiGroup:
    """KPIs of the seeds of one variant in one case.

    Parameters
    ----------
    figure_group, case : tuple
        ``(dlc, event_size)`` and the case [-].
    variant : Variant
        Controller, gearbox, template keys [-].
    jobs : tuple of JobRow
        The seeds [-].
    means : dict
        Mean of each KPI over the done seeds [KPI units].
    nadir_lift, rocof_change, extra_energy : float or None
        Mean over the pairs with the baseline of the nadir difference [Hz], of the 500 ms RoCoF
        difference [Hz/s] (positive slows the fall) and of the extra energy to the nadir
        (``paired_kpi.parquet``) [kWh]; None for the baseline or without pairs.
    """

    figure_group: tuple
    case: tuple
    variant: Variant
    jobs: tuple[JobRow, ...]
    means: dict
    nadir_lift: float | None
    rocof_change: float | None
    extra_energy: float | None = None

    @property
    def n_done(self) -> int:
        """Done seeds."""
        return sum(job.done for job in self.jobs)


def kpi_groups(context: ReportContext) -> list[KpiGroup]:
    """KPIs per figure group, case and variant, sorted, the baseline first in each case."""
    kpi = context.results.frames["kpi"]
    by_job = {str(row["job_id"]): row for row in kpi.to_dict("records")}
    paired = context.results.frames["paired_kpi"]
    extra_energy = dict(zip(paired["job_id"].astype(str), paired["extra_energy"], strict=True))
    grouped: dict[tuple, list[JobRow]] = defaultdict(list)
    for job in context.event_jobs:
        grouped[(job.figure_group, job.case, job.variant)].append(job)
    groups = []
    for (figure_group, case, variant), jobs in grouped.items():
        done = [by_job[job.job_id] for job in jobs if job.done and job.job_id in by_job]
        means = {
            column: (float(np.mean([row[column] for row in done])) if done else None)
            for column, _, _ in KPI_TABLE_COLUMNS
        }
        lifts, rocof_changes = [], []
        energies = [extra_energy[job.job_id] for job in jobs if clean_value(extra_energy.get(job.job_id)) is not None]
        for job in jobs:
            baseline_id = context.pairs.get(job.job_id)
            if baseline_id is None or job.job_id not in by_job or baseline_id not in by_job:
                continue
            own, reference = by_job[job.job_id], by_job[baseline_id]
            lifts.append(own["frequency_nadir"] - reference["frequency_nadir"])
            rocof_changes.append(own["rocof_500ms"] - reference["rocof_500ms"])
        groups.append(
            KpiGroup(
                figure_group,
                case,
                variant,
                tuple(jobs),
                means,
                float(np.mean(lifts)) if lifts else None,
                float(np.mean(rocof_changes)) if rocof_changes else None,
                float(np.mean(energies)) if energies else None,
            )
        )
    groups.sort(
        key=lambda g: (
            sort_key(g.figure_group[0]),
            sort_key(g.figure_group[1]),
            context.case_sort_key(g.case),
            rank(g.variant.gearbox, GEARBOX_NAMES),
            context.variant_sort_key(g.variant),
        )
    )
    return groups


def _kpi_table(context: ReportContext, groups: list[KpiGroup]) -> Table:
    units = {column: context.results.kpi_unit(column) for column, _, _ in KPI_TABLE_COLUMNS}
    several_dlc = len({g.figure_group[0] for g in groups}) > 1
    several_events = len({g.figure_group[1] for g in groups}) > 1
    header = [
        *(["DLC"] if several_dlc else []),
        *(["event [pu]"] if several_events else []),
        "case",
        "gearbox",
        "controller",
        "seeds done",
    ]
    for column, heading, _ in KPI_TABLE_COLUMNS:
        header.append(f"{heading} [{units[column]}]")
        if column == "frequency_nadir":
            header.append(f"Δ nadir vs baseline [{units[column]}]")
    rows = []
    for group in groups:
        row = [
            *([Cell(group.figure_group[0], NOWRAP)] if several_dlc else []),
            *([number_cell(group.figure_group[1])] if several_events else []),
            Cell(context.case_label(group.case), NOWRAP),
            Cell(group.variant.gearbox),
            Cell(context.support_label(group.variant.support)),
            Cell(f"{group.n_done}/{len(group.jobs)}", NUMBER),
        ]
        if group.n_done == 0:
            reason = short_reason(next((j.error for j in group.jobs if j.error), ""), 120)
            row.append(Cell(f"no data: failed ({reason})", FAILED))
            row += [Cell("–", FAILED)] * len(KPI_TABLE_COLUMNS)
        else:
            for column, _, digits in KPI_TABLE_COLUMNS:
                row.append(number_cell(group.means[column], digits))
                if column == "frequency_nadir":
                    row.append(
                        Cell("ref." if group.variant.is_baseline else format_signed(group.nadir_lift, 3), NUMBER)
                    )
        rows.append(tuple(row))
    common = []
    if not several_dlc and groups:
        common.append(f"DLC {groups[0].figure_group[0]}")
    if not several_events and groups:
        common.append(f"event {format_number(groups[0].figure_group[1])} pu")
    caption = (
        "Frequency-support figures per case, gearbox and controller: mean over the done seeds; "
        "Δ nadir is the mean over the seeds of the difference with the baseline on the identical wind"
        "; nadir time after the event; initial RoCoF is the steepest sample slope after the event, the instant "
        "before any support acts; RoCoF 500 ms the largest (f(t + 0.5 s) − f(t)) / 0.5 s after it (signs kept); "
        "energy delivered is the plant's energy above its own pre-event power (turbulence included: see the "
        "paired extra energy of the cost-versus-benefit section)."
    )
    note = f"All rows: {', '.join(common)}." if common else ""
    return Table(caption, tuple(header), tuple(rows), note)


@dataclass(frozen=True)
class KpiHeadline:
    """KPIs of one controller (with its template keys), event size and wind speed, over gearboxes (and ti, event
    times): a headline never averages over wind speeds, whose changes can have opposite signs."""

    support: tuple
    event_size: float
    wind_speed: float | None
    n_done: int
    n_jobs: int
    mean_nadir: float | None
    mean_lift: float | None
    largest_lift: float | None
    largest_lift_where: str
    mean_rocof_change: float | None
    mean_rocof: float | None
    mean_energy: float | None
    lowest_rotor_speed: float | None


def kpi_headlines(context: ReportContext, groups: list[KpiGroup]) -> list[KpiHeadline]:
    """One headline per controller (with template keys), event size and wind speed, the baseline first."""
    collected: dict[tuple, list[KpiGroup]] = defaultdict(list)
    for group in groups:
        collected[(group.variant.support, group.figure_group[1], context.wind_speed(group.case))].append(group)
    headlines = []
    for (support, event_size, wind_speed), members in collected.items():
        done = [g for g in members if g.n_done]

        def mean_of(column, groups=done):
            values = [g.means[column] for g in groups if g.means[column] is not None]
            return float(np.mean(values)) if values else None

        lifted = [g for g in done if g.nadir_lift is not None]
        best = max(lifted, key=lambda g: g.nadir_lift) if lifted else None
        where = ""
        if best is not None:
            where = context.case_label(best.case)
            if len(context.gearboxes) > 1:
                where += f", {best.variant.gearbox}"
        rocof_changes = [g.rocof_change for g in done if g.rocof_change is not None]
        energies = [g.extra_energy for g in done if g.extra_energy is not None]
        speeds = [g.means["min_rotor_speed"] for g in done if g.means["min_rotor_speed"] is not None]
        headlines.append(
            KpiHeadline(
                support=support,
                event_size=event_size,
                wind_speed=wind_speed,
                n_done=sum(g.n_done for g in members),
                n_jobs=sum(len(g.jobs) for g in members),
                mean_nadir=mean_of("frequency_nadir"),
                mean_lift=float(np.mean([g.nadir_lift for g in lifted])) if lifted else None,
                largest_lift=best.nadir_lift if best is not None else None,
                largest_lift_where=where,
                mean_rocof_change=float(np.mean(rocof_changes)) if rocof_changes else None,
                mean_rocof=mean_of("rocof_500ms"),
                mean_energy=float(np.mean(energies)) if energies else None,
                lowest_rotor_speed=min(speeds) if speeds else None,
            )
        )
    headlines.sort(
        key=lambda h: (
            sort_key(h.event_size),
            sort_key(h.wind_speed),
            context.variant_sort_key(
                Variant(h.support[0], context.gearboxes[0] if context.gearboxes else "", h.support[1])
            ),
        )
    )
    return headlines


def kpi_headline_table(context: ReportContext, headlines: list[KpiHeadline]) -> Table:
    """The frequency-support headline per controller, for the report and the Markdown summary."""
    hz = context.results.kpi_unit("frequency_nadir")
    rocof = context.results.kpi_unit("rocof_500ms")
    energy = context.results.paired_kpi_unit("extra_energy")
    speed = context.results.kpi_unit("min_rotor_speed")
    header = (
        "controller",
        "event [pu]",
        "wind speed [m/s]",
        "jobs done",
        f"mean nadir [{hz}]",
        f"mean Δ nadir vs baseline [{hz}]",
        f"largest Δ nadir [{hz}] (where)",
        f"mean Δ RoCoF 500 ms vs baseline [{rocof}]",
        f"mean extra energy to nadir vs baseline [{energy}]",
        f"lowest rotor speed [{speed}]",
    )
    rows = []
    for h in headlines:
        is_baseline = h.support[0] == BASELINE_CONTROLLER
        largest = "ref." if is_baseline else format_signed(h.largest_lift, 3)
        if not is_baseline and h.largest_lift is not None:
            largest += f" ({h.largest_lift_where})"
        rows.append(
            (
                Cell(context.support_label(h.support)),
                number_cell(h.event_size),
                number_cell(h.wind_speed),
                Cell(f"{h.n_done}/{h.n_jobs}", NUMBER if h.n_done == h.n_jobs else f"{NUMBER} {FAILED}"),
                number_cell(h.mean_nadir, 6),
                Cell("ref." if is_baseline else format_signed(h.mean_lift, 3), NUMBER),
                Cell(largest, NUMBER),
                Cell("ref." if is_baseline else format_signed(h.mean_rocof_change, 3), NUMBER),
                Cell("ref." if is_baseline else format_signed(h.mean_energy, 3), NUMBER),
                number_cell(h.lowest_rotor_speed, 4),
            )
        )
    caption = (
        "Frequency support per controller, event size and wind speed (never averaged over wind speeds), over the "
        "gearbox models: "
        "Δ are differences with the baseline on the identical wind (a positive Δ nadir lifts the nadir, a positive "
        "Δ RoCoF slows the fall over 500 ms; the extra energy is the plant's beyond the baseline's until the nadir)."
    )
    return Table(caption, header, tuple(rows))


def extremes_by_case(context: ReportContext, channel: str, kind: str = "extremes") -> dict[tuple, dict[Variant, dict]]:
    """Rows of ``<kind>.parquet`` (``extremes`` or ``event_extremes``) of ``channel`` by (figure group, case), then by
    variant."""
    extremes = context.results.frames[kind]
    table: dict[tuple, dict[Variant, dict]] = defaultdict(dict)
    if extremes.empty:
        return table
    for row in extremes[extremes["channel"] == channel].to_dict("records"):
        variant = Variant(str(row["controller"]), str(row["gearbox"]), context.settings_of(row))
        case = tuple(clean_value(row.get(column)) for column in context.case_columns)
        table[((str(row["dlc"]), float(row["event_size"])), case)][variant] = row
    return table


def _case_change(context: ReportContext, by_case: dict, group: KpiGroup, column: str) -> float | None:
    """Relative change of ``column`` of extremes.parquet of the group's variant against its baseline, same case."""
    variants = by_case.get((group.figure_group, group.case), {})
    baseline = context.matching_baseline(group.variant, variants)
    own = variants.get(group.variant)
    if baseline is None or own is None:
        return None
    value, reference = clean_value(own[column]), clean_value(variants[baseline][column])
    return value / reference - 1.0 if value is not None and reference else None


def _frequency_reading(context: ReportContext, groups: list[KpiGroup]) -> str:
    by_support: dict[tuple, list[KpiGroup]] = defaultdict(list)
    for group in groups:
        if not group.variant.is_baseline and group.nadir_lift is not None:
            by_support[group.variant.support].append(group)
    if not by_support:
        done = [g for g in groups if g.means["frequency_nadir"] is not None]
        if not done:
            return "No event job finished: no frequency response to show."
        lowest = min(done, key=lambda g: g.means["frequency_nadir"])
        return (
            f"No support controller to compare with the baseline; the lowest nadir is "
            f"{format_number(lowest.means['frequency_nadir'], 6)} Hz at {context.case_label(lowest.case)} "
            f"({context.variant_label(lowest.variant)})."
        )
    lss_extremes = extremes_by_case(context, "lss_torque", "event_extremes")
    several_events = len({g.figure_group[1] for g in groups}) > 1
    findings = []
    for support, members in by_support.items():
        best = max(members, key=lambda g: g.nadir_lift)
        where = context.case_label(best.case)
        if len(context.gearboxes) > 1:
            where += f", {best.variant.gearbox}"
        if several_events:
            where += f", {format_number(best.figure_group[1])} pu"
        findings.append((best.nadir_lift, support, where, _case_change(context, lss_extremes, best, "largest_max")))
    findings.sort(key=lambda item: -item[0])
    lift, support, where, change = findings[0]
    verb = "lifts" if lift >= 0 else "lowers"
    reading = f"{context.support_label(support)} {verb} the nadir most, by up to {abs(lift):.3f} Hz ({where})"
    if change is not None and abs(change) < 0.0005:
        reading += ", and leaves the event-window maximum LSS torque there unchanged"
    elif change is not None:
        reading += (
            f", and {'raises' if change > 0 else 'lowers'} the event-window maximum LSS torque there by "
            f"{abs(100 * change):.1f} %"
        )
    others = [
        f"{context.support_label(s)} {lift:+.3f} Hz"
        + (f" (event-window LSS max {format_change(change)})" if change is not None else "")
        for lift, s, _, change in findings[1:]
    ]
    if others:
        reading += "; " + ", ".join(others)
    return reading[0].upper() + reading[1:] + "."


def frequency_section(context: ReportContext) -> tuple[Section, list[KpiHeadline]]:
    """Section 2: grid frequency after the event per wind speed (study Fig. 9) and the KPI tables."""
    title = "Frequency support"
    if not context.event_jobs:
        reading = "No event jobs in this campaign (event size 0 everywhere): no frequency response to show."
        return Section("frequency-support", title, reading), []
    frequency_label = channel_label("grid_frequency", context.results.channel_unit("grid_frequency"))
    blocks: list[Block] = []
    for group, cases in representative_by_figure(context).items():
        for window in (None, NADIR_ZOOM):
            panels = [
                series_panel(context, jobs, "grid_frequency", context.case_label(case), window)
                for case, jobs in cases.items()
            ]
            image = figures.panel_grid_figure(
                figures.panels_in_rows(panels),
                "time after the event [s]",
                [frequency_label] * len(panels),
                share_x=True,
            )
            what = (
                "Grid frequency after the generation loss"
                if window is None
                else f"The nadir zoomed, {format_number(window[0])}…{format_number(window[1])} s after the event"
            )
            caption = (
                f"{what}, {context.figure_group_label(group)}, one panel per case: first seed of each variant. "
                "Colour: controller; line style: gearbox model; marker: template keys."
            )
            blocks.append(Figure(image, caption))
        for case, jobs in cases.items():
            blocks += missing_notes(context, jobs, f"{context.case_label(case)}, {context.figure_group_label(group)}")
    groups = kpi_groups(context)
    headlines = kpi_headlines(context, groups)
    blocks.append(kpi_headline_table(context, headlines))
    blocks.append(_kpi_table(context, groups))
    return Section("frequency-support", title, _frequency_reading(context, groups), tuple(blocks)), headlines
