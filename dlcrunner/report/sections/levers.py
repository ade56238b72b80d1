"""The trade-offs along the design levers: benefit and cost of a support law against one template key.

A support law's parameters (the inertia constant ``H_wt``, the filter's time constant ``T_filter``)
decide what it gives and costs; a table that sets one of them in a list (``dlc_tables/study.csv``)
traces the lever. For each template key the support jobs set to several values, with no other key
set, the report draws per wind speed the nadir lift, the LSS-torque pulse and the paired change of
the event window's LSS-torque maximum against the key's value, one line per controller and gearbox.
"""

from __future__ import annotations

import functools
from collections import defaultdict

from dlcrunner.report import figures
from dlcrunner.report.context import ReportContext, TradeOff
from dlcrunner.report.document import Block, Figure
from dlcrunner.report.formatting import MILLI, clean_value, format_number

LEVER_FIGURES = (
    ("benefit", "delta_nadir", MILLI, "Δ nadir [mHz]"),
    ("cost", "pulse", 1.0, "LSS torque pulse [{unit}]"),
    ("cost", "event_max", 100.0, "paired Δ max LSS torque, event window [%]"),
)
"""Rows of a lever figure: (benefit or cost, key, factor to the axis unit, axis label)."""


def lever_keys(trades: list[TradeOff]) -> list[str]:
    """Template keys set alone (no other key) to at least two values by the support settings, in key order."""
    values: dict[str, set] = defaultdict(set)
    for trade in trades:
        if len(trade.variant.settings) == 1:
            key, value = trade.variant.settings[0]
            if isinstance(clean_value(value), int | float):
                values[key].add(value)
    return sorted(key for key, seen in values.items() if len(seen) >= 2)


def lever_blocks(context: ReportContext, trades: list[TradeOff]) -> list[Block]:
    """One figure per lever of :func:`lever_keys` (none when the campaign varies no support parameter alone)."""
    blocks: list[Block] = []
    unit = context.results.channel_unit("lss_torque")
    for key in lever_keys(trades):
        chosen = [t for t in trades if len(t.variant.settings) == 1 and t.variant.settings[0][0] == key]
        speeds = sorted({t.wind_speed for t in chosen})
        series: dict[tuple, list[TradeOff]] = defaultdict(list)
        for trade in chosen:
            variant = trade.variant
            series[(trade.wind_speed, trade.figure_group, variant.controller, variant.gearbox)].append(trade)
        lines: dict[tuple[int, int], list[figures.LeverLine]] = defaultdict(list)
        for (wind_speed, group, controller, gearbox), members in sorted(series.items(), key=lambda item: str(item[0])):
            members.sort(key=lambda t: float(t.variant.settings[0][1]))
            x = [float(t.variant.settings[0][1]) for t in members]
            style = context.style(members[0].variant)
            label = f"{controller}, {gearbox}" + (
                f", {context.figure_group_label(group)}" if len({t.figure_group for t in chosen}) > 1 else ""
            )
            for row, (side, name, factor, _) in enumerate(LEVER_FIGURES):
                y = [_value(getattr(t, side).get(name), factor) for t in members]
                lines[(row, speeds.index(wind_speed))].append(
                    figures.LeverLine(label, style.colour, style.line_style, x, y)
                )
        setting = context.setting_names.get(key, key)
        key_unit = _key_units().get(key, "-")
        image = figures.lever_figure(
            [f"{format_number(v)} m/s" for v in speeds],
            [label.format(unit=unit) for *_, label in LEVER_FIGURES],
            lines,
            f"{setting} [{key_unit}]",
        )
        caption = (
            f"The lever {setting} ({key}): with no other template key set, the nadir lift against the baseline, "
            "the LSS torque's pulse (largest support − baseline of the same seed over the event window, "
            "paired_loads.parquet) and the paired mean change of the event window's LSS-torque maximum, mean over "
            "the seeds, one panel per wind speed; one line per controller and gearbox model."
        )
        blocks.append(Figure(image, caption))
    return blocks


def _value(value, factor: float) -> float:
    value = clean_value(value)
    return float("nan") if value is None else factor * float(value)


@functools.cache
def _key_units() -> dict[str, str]:
    """Unit of every dotted template key."""
    from dlcrunner.config.fields import describe
    from dlcrunner.config.turbine import Turbine

    return {key: unit for key, _, unit, _ in describe(Turbine)}
