"""Section 3 of the report: cost versus benefit of each support setting, per wind speed.

The benefit is what a support job gives against its same-seed baseline (``paired_kpi.parquet``): the
nadir lift and the extra energy delivered while the frequency falls. The cost is the change of the
LSS torque against the baseline on the same wind (``comparison.parquet``): the maximum and the DEL of
the event window, beside the maximum of the whole run (where a turbulent gust usually sets it) and
the lifetime DEL of the configuration (normal production and N events a year). Nothing is averaged
over wind speeds: below and above rated a support law can cost and give opposite amounts.
"""

from __future__ import annotations

from collections import defaultdict

import numpy as np

from dlcrunner.control.controllers import ACTION_DELOAD, CONTROLLERS
from dlcrunner.report import figures
from dlcrunner.report.context import ReportContext, TradeOff, Variant
from dlcrunner.report.document import NOWRAP, NUMBER, Block, Cell, Figure, Note, Section, Table
from dlcrunner.report.formatting import (
    MILLI,
    change_cell,
    channel_label,
    clean_value,
    comparison_cell,
    format_number,
    format_paired_change,
    format_signed,
    number_cell,
    paired_change,
    sort_key,
)
from dlcrunner.report.sections.levers import lever_blocks
from dlcrunner.report.sections.loads import has_normal_production, is_lifetime_row
from dlcrunner.results import LARGEST_MAX, PAIRED_CONFIDENCE, del_metric

DELOADING_CONTROLLERS = tuple(name for name, c in CONTROLLERS.items() if c.action == ACTION_DELOAD)
"""Controllers that run below the baseline's power before the event (the reserve of de-loading)."""

COST_CHANNEL = "lss_torque"
"""The load whose change is the cost of the support (the study's drivetrain load)."""

TRADE_OFF_ROWS_IN_SUMMARY = 40
"""Rows of the trade-off table the Markdown summary lists at the most [-]."""


def _cost_exponent(context: ReportContext) -> float | None:
    dels = context.results.frames["event_del"]
    exponents = sorted(set(dels.loc[dels["channel"] == COST_CHANNEL, "m"].astype(float)))
    return exponents[-1] if exponents else None


def _lifetime_changes(context: ReportContext, m: float | None) -> dict[tuple, float]:
    """Relative change of the lifetime DEL of the cost channel per (event_size, variant) against its baseline."""
    lifetime = context.results.frames["lifetime"]
    if m is None or lifetime.empty:
        return {}
    # a lifetime with normal production compares only with one that has it too (and events alone with events alone)
    values: dict[tuple, dict[Variant, float]] = defaultdict(dict)
    for row in lifetime[(lifetime["channel"] == COST_CHANNEL) & (lifetime["m"] == m)].to_dict("records"):
        if not is_lifetime_row(row):  # N events a year alone are no lifetime
            continue
        value = clean_value(row["lifetime_del"])
        if value is not None:
            variant = Variant(str(row["controller"]), str(row["gearbox"]), context.settings_of(row))
            values[(float(row["event_size"]), has_normal_production(row))][variant] = value
    changes = {}
    for (event_size, _), by_variant in values.items():
        for variant, value in by_variant.items():
            baseline = None if variant.is_baseline else context.matching_baseline(variant, by_variant)
            if baseline is not None and by_variant[baseline]:
                changes[(event_size, variant)] = value / by_variant[baseline] - 1.0
    return changes


def trade_offs(context: ReportContext) -> list[TradeOff]:
    """Benefit and cost per figure group, wind speed and support variant, in report order."""
    paired = context.results.frames["paired_kpi"]
    grouped: dict[tuple, list[dict]] = defaultdict(list)
    for row in paired.to_dict("records"):
        job = context.job_by_id.get(str(row["job_id"]))
        if job is not None:
            grouped[(job.figure_group, float(context.wind_speed(job.case)), job.variant)].append(row)
    m = _cost_exponent(context)
    lifetime = _lifetime_changes(context, m)
    loads = context.results.frames.get("paired_loads")
    pulses = {}
    if loads is not None and not loads.empty:
        lss = loads[loads["channel"] == COST_CHANNEL]
        pulses = dict(zip(lss["job_id"], lss["peak_increment"].astype(float), strict=True))
    result = []
    for (group, wind_speed, variant), rows in grouped.items():
        dlc, event_size = group

        def change(metric, window, variant=variant, dlc=dlc, wind_speed=wind_speed, event_size=event_size):
            key = (COST_CHANNEL, metric, dlc, wind_speed, variant.gearbox, event_size, variant.controller)
            return context.comparison_rows.get((*key, variant.settings, window))

        benefit = {
            column: float(np.nanmean([row[column] for row in rows])) if rows else None
            for column in paired.columns
            if column not in ("job_id", "baseline_job_id")
        }
        cost_rows = {
            "event_max": change(LARGEST_MAX, "event"),
            "run_max": change(LARGEST_MAX, "run"),
            "event_del": change(del_metric(m), "event") if m is not None else None,
        }
        cost = {name: paired_change(row) for name, row in cost_rows.items()}
        cost["lifetime_del"] = lifetime.get((event_size, variant))
        increments = [pulses[row["job_id"]] for row in rows if row["job_id"] in pulses]
        cost["pulse"] = float(np.mean(increments)) if increments else None
        result.append(TradeOff(group, wind_speed, variant, len(rows), benefit, cost, cost_rows))
    result.sort(
        key=lambda t: (
            sort_key(t.figure_group[0]),
            sort_key(t.figure_group[1]),
            t.wind_speed,
            context.variant_sort_key(t.variant),
        )
    )
    return result


def _points(context: ReportContext, members: list[TradeOff], x: str, y: str, x_scale: float) -> list[figures.Point]:
    points = []
    for trade in members:
        benefit, cost = clean_value(trade.benefit.get(x)), clean_value(trade.cost.get(y))
        if benefit is None or cost is None:
            continue
        colour = context.style(trade.variant).colour
        markers = figures.TEMPLATE_SETTING_MARKERS
        settings = trade.variant.settings
        # no template keys: a circle; the template-key sets: the other markers, in the report's order
        marker = markers[(context.settings_order.index(settings) + 1) % len(markers)] if settings else markers[0]
        rank = context.gearboxes.index(trade.variant.gearbox)
        fill = figures.GEARBOX_FILL_STYLES[rank % len(figures.GEARBOX_FILL_STYLES)]
        label = context.support_label(trade.variant.support)
        row = trade.cost_rows.get(y)
        low = clean_value(row.get("paired_ci_low")) if row else None
        high = clean_value(row.get("paired_ci_high")) if row else None
        interval = (100.0 * low, 100.0 * high) if low is not None and high is not None else None
        points.append(figures.Point(label, colour, marker, fill, x_scale * benefit, 100.0 * cost, rank, interval))
    return points


def trade_off_table(context: ReportContext, trades: list[TradeOff], caption_prefix: str = "") -> Table:
    """The trade-off per figure group, wind speed, gearbox and support setting (report and Markdown summary)."""
    units = context.results.paired_kpi_unit
    several_groups = len({t.figure_group for t in trades}) > 1
    header = (
        *(("DLC, event",) if several_groups else ()),
        "wind speed [m/s]",
        "gearbox",
        "controller",
        "pairs",
        f"Δ nadir [m{units('delta_nadir')}]",
        f"Δ RoCoF 500 ms [m{units('delta_rocof_500ms')}]",
        f"extra energy to nadir [{units('extra_energy')}]",
        f"net extra energy [{units('net_extra_energy')}]",
        f"rotor-speed dip vs baseline [{units('rotor_speed_dip')}]",
        f"LSS torque pulse [{context.results.channel_unit(COST_CHANNEL)}]",
        f"Δ max LSS torque, event window [{PAIRED_CONFIDENCE:.0%} CI]",
        f"Δ max LSS torque, run [{PAIRED_CONFIDENCE:.0%} CI]",
        f"Δ DEL LSS torque, event window [{PAIRED_CONFIDENCE:.0%} CI]",
        "Δ lifetime DEL LSS torque",
    )
    rows = []
    for trade in trades:
        benefit = trade.benefit
        rows.append(
            (
                *((Cell(context.figure_group_label(trade.figure_group), NOWRAP),) if several_groups else ()),
                number_cell(trade.wind_speed),
                Cell(trade.variant.gearbox),
                Cell(context.support_label(trade.variant.support)),
                Cell(str(trade.n_pairs), NUMBER),
                Cell(format_signed(_scaled(benefit.get("delta_nadir"), MILLI), 3), NUMBER),
                Cell(format_signed(_scaled(benefit.get("delta_rocof_500ms"), MILLI), 3), NUMBER),
                Cell(format_signed(benefit.get("extra_energy"), 3), NUMBER),
                Cell(format_signed(benefit.get("net_extra_energy"), 3), NUMBER),
                Cell(format_signed(benefit.get("rotor_speed_dip"), 3), NUMBER),
                Cell(format_signed(trade.cost.get("pulse"), 3), NUMBER),
                comparison_cell(trade.cost_rows["event_max"], context.threshold),
                comparison_cell(trade.cost_rows["run_max"], context.threshold),
                comparison_cell(trade.cost_rows["event_del"], context.threshold),
                change_cell(trade.cost["lifetime_del"], context.threshold),
            )
        )
    caption = (
        f"{caption_prefix}Cost versus benefit per wind speed: each support setting against the baseline on the same "
        "seeds (mean over the pairs). Δ nadir > 0 lifts the nadir, Δ RoCoF > 0 slows the fall over 500 ms; extra "
        "energy is ∫(P_plant − P_plant,baseline) dt from the event to the nadir (net: to the window's end); the "
        "LSS torque pulse is the largest (support − baseline) over the event window of the same seed (mean over the "
        "pairs, paired_loads.parquet); the load changes are of the LSS torque against the baseline at the same wind "
        f"speed, the mean over the seeds of each seed's change with its {PAIRED_CONFIDENCE:.0%} Student-t interval."
    )
    note = ""
    if not several_groups and trades:
        note = f"All rows: {context.figure_group_label(trades[0].figure_group)}."
    note += (
        " The lifetime DEL covers every wind speed of its configuration (N events a year with the normal production "
        "of the same setting and of the baseline; – where either has none: events alone are no lifetime)."
    )
    return Table(caption, header, tuple(rows), note.strip())


def _scaled(value, factor):
    value = clean_value(value)
    return None if value is None else factor * value


def _reading(context: ReportContext, trades: list[TradeOff]) -> str:
    best: dict[float, TradeOff] = {}
    for trade in trades:
        lift = clean_value(trade.benefit.get("delta_nadir"))
        if lift is None:
            continue
        current = best.get(trade.wind_speed)
        if current is None or lift > current.benefit["delta_nadir"]:
            best[trade.wind_speed] = trade
    parts = []
    for wind_speed, trade in sorted(best.items()):
        text = (
            f"at {format_number(wind_speed)} m/s {context.variant_label(trade.variant)} lifts the nadir most, by "
            f"{MILLI * trade.benefit['delta_nadir']:.1f} mHz"
        )
        if trade.cost["event_max"] is not None:
            text += (
                f", for {format_paired_change(trade.cost_rows['event_max'])} event-window max LSS torque "
                "(paired mean over the seeds)"
            )
        if trade.cost.get("pulse") is not None:
            unit = context.results.channel_unit(COST_CHANNEL)
            text += f" and a torque pulse of {format_signed(trade.cost['pulse'], 3)} {unit}"
        parts.append(text)
    return ("Per wind speed: " + "; ".join(parts) + ".") if parts else "No support job paired with its baseline."


def trade_off_section(context: ReportContext) -> tuple[Section, Table | None]:
    """Section 3: trade-off figures and table per wind speed; also returns the table for the summary."""
    title = "Cost versus benefit"
    trades = trade_offs(context)
    if not trades:
        reading = "No support job paired with a baseline job of the same seed: no cost-versus-benefit figures."
        return Section("cost-benefit", title, reading), None
    by_group: dict[tuple, dict[float, list[TradeOff]]] = defaultdict(lambda: defaultdict(list))
    for trade in trades:
        by_group[trade.figure_group][trade.wind_speed].append(trade)
    energy = context.results.paired_kpi_unit("extra_energy")
    nadir = f"Δ nadir vs baseline [m{context.results.paired_kpi_unit('delta_nadir')}]"
    cost_label = channel_label(COST_CHANNEL, context.results.channel_unit(COST_CHANNEL)).rsplit(" [", 1)[0]
    blocks: list[Block] = []
    axes = (
        ("delta_nadir", MILLI, nadir, "event_max", f"paired Δ max {cost_label}, event [%]"),
        (
            "extra_energy",
            1.0,
            f"extra energy to the nadir vs baseline [{energy}]",
            "event_del",
            f"paired Δ DEL {cost_label}, event [%]",
        ),
    )
    for group, speeds in by_group.items():
        for x, x_scale, x_label, y, y_label in axes:
            panels = [
                (f"{format_number(wind_speed)} m/s", _points(context, members, x, y, x_scale))
                for wind_speed, members in speeds.items()
            ]
            image = figures.scatter_grid_figure(panels, x_label, y_label, context.gearboxes)
            caption = (
                f"Cost versus benefit, {context.figure_group_label(group)}, one panel per wind speed: {x_label} "
                f"against {y_label}, mean over the seeds paired with the baseline (bar: its "
                f"{PAIRED_CONFIDENCE:.0%} Student-t interval). Colour: controller; marker: template keys; fill: "
                "gearbox model."
            )
            deloading = [name for name in context.controllers if name in DELOADING_CONTROLLERS]
            if x == "extra_energy" and deloading:
                caption += (
                    f" {', '.join(deloading)}: the plant runs below the baseline's power before the event (the "
                    "reserve), so its extra energy against the baseline includes that lower pre-event power and can "
                    "be negative although it releases its reserve."
                )
            blocks.append(Figure(image, caption))
    blocks += lever_blocks(context, trades)
    table = trade_off_table(context, trades)
    blocks.append(table)
    if any(t.cost["event_del"] is None for t in trades):
        blocks.append(
            Note(f"No event-window DEL of {COST_CHANNEL} in this campaign for some rows (no Wöhler exponent).")
        )
    return Section("cost-benefit", title, _reading(context, trades), tuple(blocks)), table
