"""What the report's lifetime figures are made of, and the per-event DEL increments of the event jobs.

A lifetime DEL combines normal production weighted by the wind distribution with N events a year
(:mod:`dlcrunner.post.lifetime_table`). A campaign of event jobs alone (the study table) has no normal
production: a "lifetime" of N events a year alone says nothing about the turbine's life, so the report
gives no lifetime then, only what one event adds: the paired change of the event window's DEL against
the same seed's baseline (``comparison.parquet``, window ``event``, metric ``del``).
"""

from __future__ import annotations

from dlcrunner.post.variants import BASELINE_CONTROLLER
from dlcrunner.report.context import ReportContext
from dlcrunner.report.document import NOWRAP, NUMBER, Cell, Table
from dlcrunner.report.formatting import (
    channel_sort_key,
    clean_value,
    comparison_cell,
    format_number,
    number_cell,
    sort_key,
)
from dlcrunner.results import DEL_METRIC, PAIRED_CONFIDENCE, result_file_name

DEL_CONFIGURATION_COLUMNS = ("channel", "m [-]", "DLC", "wind speed [m/s]", "gearbox", "event [pu]", "controller")
"""The leading columns of the DEL tables (per wind speed here and in :mod:`.loads`): which DEL of which variant."""


def campaign_composition(context: ReportContext) -> tuple[bool, bool]:
    """Whether the campaign has done normal-production fatigue jobs (no event) and done event jobs."""
    normal = any(job.done and not job.has_event for job in context.jobs)
    events = any(job.done and job.has_event for job in context.jobs)
    return normal, events


def lifetime_composition(context: ReportContext) -> str:
    """One sentence saying what the lifetime figures of this campaign are, or why there are none."""
    normal, events = campaign_composition(context)
    lifetime = context.results.frames["lifetime"]
    years = clean_value(lifetime["lifetime_years"].iloc[0]) if not lifetime.empty else None
    span = f" over {format_number(years)} years" if years else ""
    if normal and events:
        return (
            f"Lifetime DELs{span}: the normal-production jobs weighted by the wind distribution of the template's "
            "class, plus N events a year of each event group (N from the table's probability column, n/year) "
            "together with the normal production of the same controller and gearbox."
        )
    if normal:
        return f"Lifetime DELs{span}: the normal-production jobs weighted by the wind distribution; no events."
    if events:
        return (
            "This campaign has no normal production: it shows no lifetime DEL (N events a year alone are not a "
            "lifetime), only the DEL each event adds: the per-event increments below, the paired change of each "
            "event window's DEL against the same seed's baseline. Run the table with normal-production rows "
            "(e.g. DLC 1.2) for lifetime DELs."
        )
    return "No job finished: no lifetime DELs."


def per_event_del_table(context: ReportContext, channels: list[str]) -> Table | None:
    """The paired change of the event window's DEL per load channel, wind speed and support setting.

    Parameters
    ----------
    context : ReportContext
        The campaign [-].
    channels : list of str
        Load channels to list, in report order [-].

    Returns
    -------
    Table or None
        None when the campaign has normal production (its lifetime table says it) or no event DEL.
    """
    normal, events = campaign_composition(context)
    comparison = context.results.frames["comparison"]
    if normal or not events or comparison.empty:
        return None
    rows = comparison[
        (comparison["window"] == "event")
        & (comparison["metric"] == DEL_METRIC)
        & (comparison["channel"].isin(channels))
        & (comparison["controller"] != BASELINE_CONTROLLER)
    ]
    if rows.empty:
        return None
    records = rows.to_dict("records")
    records.sort(
        key=lambda r: (
            channel_sort_key(r["channel"]),
            r["m"],
            sort_key(r["dlc"]),
            r["wind_speed"],
            sort_key(r["gearbox"]),
            sort_key(r["event_size"]),
            context.support_label((r["controller"], context.settings_of(r))),
        )
    )
    table_rows = []
    for row in records:
        increment = clean_value(row.get("paired_mean_increment"))
        table_rows.append(
            (
                Cell(f"{row['channel']} [{row['unit']}]"),
                number_cell(row["m"], 3),
                Cell(str(row["dlc"]), NOWRAP),
                number_cell(row["wind_speed"]),
                Cell(str(row["gearbox"])),
                number_cell(row["event_size"]),
                Cell(context.support_label((row["controller"], context.settings_of(row)))),
                Cell(str(int(row["n_pairs"])), NUMBER),
                Cell("–" if increment is None else f"{increment:+.3g}", NUMBER),
                comparison_cell(row, context.threshold),
            )
        )
    header = (
        *DEL_CONFIGURATION_COLUMNS,
        "pairs",
        "Δ DEL per event [channel unit]",
        f"Δ DEL per event [{PAIRED_CONFIDENCE:.0%} CI]",
    )
    caption = (
        "Per-event DEL increments (no normal production in this campaign, so no lifetime): the mean over the seeds of "
        "each event window's DEL minus the same seed's baseline's, in the channel's unit and relative with its "
        f"{PAIRED_CONFIDENCE:.0%} Student-t interval ({result_file_name('comparison')}, window event, metric del)."
    )
    return Table(caption, header, tuple(table_rows))
