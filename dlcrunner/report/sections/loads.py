"""Section 5 of the report: design extremes with PSF and driving job, DELs, lifetime DELs, changes vs the baseline."""

from __future__ import annotations

from collections import defaultdict

import numpy as np
import pandas as pd

from dlcrunner.config import GEARBOX_NAMES
from dlcrunner.post.lifetime import pooled_damage_equivalent_load
from dlcrunner.post.variants import BASELINE_CONTROLLER
from dlcrunner.report.context import TOWER_TOP_SIDE_MOMENT, ReportContext, Variant
from dlcrunner.report.document import EXCEEDS, FAILED, NOWRAP, NUMBER, Block, Cell, Note, Section, Table
from dlcrunner.report.formatting import (
    change_cell,
    channel_sort_key,
    clean_value,
    comparison_cell,
    format_change,
    format_number,
    format_paired_change,
    metric_label,
    number_cell,
    paired_change,
    rank,
    sort_key,
)
from dlcrunner.report.sections.per_event import (
    DEL_CONFIGURATION_COLUMNS,
    lifetime_composition,
    per_event_del_table,
)
from dlcrunner.results import (
    DEL_METRIC,
    EXTREME_METRICS,
    NEAR_ZERO_SHARE,
    PAIRED_CONFIDENCE,
    del_metric,
    metric_key,
    result_file_name,
)

LOAD_CHANNELS = ("aero_torque", "lss_torque", "gen_torque", "thrust", TOWER_TOP_SIDE_MOMENT)
"""Load channels of the extremes table besides every channel with a Wöhler exponent."""
DESIGN_METRICS = (*EXTREME_METRICS, DEL_METRIC)
"""Comparison metrics that are design figures (PSF extremes, DELs), not raw seed maxima."""
WORST_CHANGES_IN_REPORT = 20
"""Largest relative changes the report's table lists [-]."""
WORST_CHANGES_IN_SUMMARY = 10
"""Largest relative changes the Markdown summary lists [-]."""
WINDOW_LABELS = {"run": "run", "event": "event window"}
"""Reader's name of the ``window`` of a comparison row: the whole analysed run or the window around the event."""


def design_figures(context: ReportContext) -> pd.DataFrame:
    """Design figures (PSF extremes, DELs) of the load channels in comparison.parquet."""
    comparison = context.results.frames["comparison"]
    if comparison.empty:
        return comparison
    is_design = comparison["metric"].astype(str).isin(DESIGN_METRICS)
    return comparison[is_design & comparison["channel"].isin(load_channels(context))]


def design_changes(context: ReportContext) -> pd.DataFrame:
    """:func:`design_figures` with a meaningful relative change (column ``change``: the paired mean over the
    seeds where the row has one, else the change of the pooled figures), the largest |change| first.

    Left out: an infinite change (zero baseline) and a near-zero baseline, below
    :data:`NEAR_ZERO_SHARE` of the largest |baseline| of the same channel's extremes (max and min
    together) or DELs of the same m.
    """
    design = design_figures(context)
    if design.empty:
        return design
    design = design.assign(change=[paired_change(row) for row in design.to_dict("records")])
    change = design["change"].to_numpy(float)
    magnitude = design["baseline"].abs()
    # an extreme (max or min) is measured against the channel's extremes, a DEL against its DELs
    keys = [metric_key(metric, m) for metric, m in zip(design["metric"].astype(str), design["m"], strict=True)]
    family = pd.Series(["extreme" if key.startswith("extreme") else key for key in keys], index=design.index)
    scale = magnitude.groupby([design["channel"], family, design["window"]]).transform("max").to_numpy(float)
    meaningful = np.isfinite(change) & (magnitude.to_numpy(float) >= NEAR_ZERO_SHARE * scale)
    ranked = design[meaningful]
    order = np.argsort(-np.abs(ranked["change"].to_numpy(float)), kind="stable")
    return ranked.iloc[order].reset_index(drop=True)


def worst_changes_table(context: ReportContext, limit: int) -> tuple[Table | None, str]:
    """The ``limit`` largest |relative changes| of the design figures versus the baseline, and a note."""
    design = design_changes(context)
    if design.empty:
        return None, "No support controller paired with the baseline in this campaign: no relative changes."
    not_finite = len(design_figures(context)) - len(design)
    exceeding = int((design["change"] > context.threshold).sum())
    rows = []
    for row in design.head(limit).to_dict("records"):
        change = float(row["change"])
        flag = "▲" if change > context.threshold else ""
        rows.append(
            (
                Cell(flag, EXCEEDS if flag else ""),
                Cell(f"{row['channel']} [{row['unit']}]"),
                Cell(metric_label(str(row["metric"]), row["m"])),
                Cell(WINDOW_LABELS.get(str(row["window"]), str(row["window"]))),
                Cell(str(row["dlc"]), NOWRAP),
                number_cell(row["wind_speed"]),
                Cell(str(row["gearbox"])),
                number_cell(row["event_size"]),
                Cell(context.support_label((row["controller"], context.settings_of(row)))),
                number_cell(row["baseline"]),
                number_cell(row["value"]),
                change_cell(row["relative_change"], context.threshold),
                comparison_cell(row, context.threshold),
            )
        )
    note = (
        f"{exceeding} of {len(design)} design figures exceed {format_change(context.threshold)} (▲): design max/min "
        f"with PSF and pooled DELs of the load channels ({', '.join(load_channels(context))}), of the whole run and of "
        "the event window, over the jobs paired with the baseline on identical wind; every channel's changes are in "
        f"{result_file_name('comparison')}"
    )
    increase = design.loc[design["change"].idxmax()]
    if increase["change"] > 0:
        label = context.support_label((increase["controller"], context.settings_of(increase.to_dict())))
        note += (
            f"; the largest increase: {increase['channel']} {metric_label(str(increase['metric']), increase['m'])} "
            f"{format_paired_change(increase.to_dict())} ({label}, {format_number(increase['wind_speed'])} m/s, "
            f"{increase['gearbox']}, {format_number(increase['event_size'])} pu)"
        )
    if not_finite:
        note += (
            f"; {not_finite} figures with a zero or near-zero baseline (below {100 * NEAR_ZERO_SHARE:g} % of the "
            "largest extreme or DEL of their channel) are not ranked"
        )
    note += "."
    header = (
        "",
        "channel",
        "figure",
        "window",
        "DLC",
        "wind speed [m/s]",
        "gearbox",
        "event [pu]",
        "controller",
        "baseline",
        "value",
        "Δ of the pooled figures",
        f"Δ paired mean [{PAIRED_CONFIDENCE:.0%} CI]",
    )
    caption = (
        f"The {min(limit, len(design))} largest relative changes versus the baseline controller, each at one wind "
        "speed (never pooled over wind speeds), ranked by the mean over the seeds of each seed's change against its "
        f"baseline seed (DELs; its {PAIRED_CONFIDENCE:.0%} Student-t interval in brackets) or, for a design extreme "
        "(one figure of all seeds with PSF), by the change of the pooled figures."
    )
    return Table(caption, header, tuple(rows), note), note


def load_channels(context: ReportContext) -> list[str]:
    """Channels with a Wöhler exponent and the torques, thrust and tower moment of :data:`LOAD_CHANNELS`
    that the campaign has, in glossary order."""
    present = set(context.results.frames["extremes"]["channel"].astype(str)) | set(
        context.results.frames["comparison"]["channel"].astype(str)
    )
    fatigue = set(context.results.frames["del"]["channel"].astype(str))
    return sorted((fatigue | set(LOAD_CHANNELS)) & (present | fatigue), key=channel_sort_key)


def _configuration_key(context: ReportContext, row: dict) -> tuple:
    return (
        str(row["dlc"]),
        str(row["gearbox"]),
        float(row["event_size"]),
        str(row["controller"]),
        context.settings_of(row),
    )


def _configuration_sort_key(context: ReportContext, channel: str, configuration: tuple) -> tuple:
    dlc, gearbox, event_size, controller, settings = configuration
    return (
        channel_sort_key(channel),
        sort_key(dlc),
        rank(gearbox, GEARBOX_NAMES),
        sort_key(event_size),
        context.variant_sort_key(Variant(controller, gearbox, settings)),
    )


def driving_job(row: dict, side: str) -> str:
    """The readable name of the job that drives a design extreme (``side``: "max" or "min"), else its id."""
    return str(clean_value(row.get(f"{side}_name")) or row[f"{side}_job_id"])


def design_extremes_table(context: ReportContext) -> Table | None:
    """Governing design extremes (over the cases) per load channel and configuration, with PSF,
    the driving job and the change versus the baseline."""
    extremes = context.results.frames["extremes"]
    channels = load_channels(context)
    if extremes.empty or not channels:
        return None
    governing: dict[tuple, dict] = {}
    for row in extremes[extremes["channel"].isin(channels)].to_dict("records"):
        key = (row["channel"], _configuration_key(context, row))
        entry = governing.setdefault(key, {"max": row, "min": row})
        if clean_value(row["design_max"]) is not None and (
            clean_value(entry["max"]["design_max"]) is None or row["design_max"] > entry["max"]["design_max"]
        ):
            entry["max"] = row
        if clean_value(row["design_min"]) is not None and (
            clean_value(entry["min"]["design_min"]) is None or row["design_min"] < entry["min"]["design_min"]
        ):
            entry["min"] = row
    rows = []
    for channel, configuration in sorted(governing, key=lambda k: _configuration_sort_key(context, *k)):
        dlc, gearbox, event_size, controller, settings = configuration
        entry = governing[(channel, configuration)]
        at_max, at_min = entry["max"], entry["min"]
        is_baseline = controller == BASELINE_CONTROLLER
        changes = []
        for metric, at in zip(EXTREME_METRICS, (at_max, at_min), strict=True):
            wind_speed = float(at["wind_speed"])
            found = context.comparison_rows.get(
                (channel, metric, dlc, wind_speed, gearbox, event_size, controller, settings, "run")
            )
            if is_baseline:
                changes.append(Cell("ref.", NUMBER))
            else:
                changes.append(comparison_cell(found, context.threshold))
        rows.append(
            (
                Cell(f"{channel} [{at_max['unit']}]"),
                Cell(dlc, NOWRAP),
                Cell(gearbox),
                number_cell(event_size),
                Cell(context.support_label((controller, settings))),
                number_cell(at_max["psf"], 3),
                number_cell(at_max["design_max"]),
                changes[0],
                Cell(driving_job(at_max, "max"), "code"),
                number_cell(at_min["design_min"]),
                changes[1],
                Cell(driving_job(at_min, "min"), "code"),
            )
        )
    header = (
        "channel",
        "DLC",
        "gearbox",
        "event [pu]",
        "controller",
        "PSF [-]",
        "design max",
        "Δ max vs baseline",
        "driving job (max)",
        "design min",
        "Δ min vs baseline",
        "driving job (min)",
    )
    caption = (
        "Design extremes of the load channels (PSF × characteristic extreme; the largest over the cases of each "
        f"configuration) with the job that drives them; every channel is in {result_file_name('extremes')}."
    )
    note = (
        "Characteristic extreme: the largest maximum over the seeds for events, the mean of the seed maxima "
        f"without; Δ from {result_file_name('comparison')}: against the baseline at the wind speed of the driving "
        f"job, highlighted beyond ±{100 * context.threshold:g} %."
    )
    return Table(caption, header, tuple(rows), note)


def del_table(context: ReportContext) -> Table | None:
    """Short-term DELs per channel, Wöhler exponent and configuration, with the change versus the baseline."""
    dels = context.results.frames["del"]
    if dels.empty:
        return None
    collected: dict[tuple, list[tuple[float, float]]] = defaultdict(list)
    units = {}
    stats_units = dict(
        zip(context.results.frames["stats"]["channel"], context.results.frames["stats"]["unit"], strict=False)
    )
    for row in dels.to_dict("records"):
        job = context.job_by_id.get(str(row["job_id"]))
        if job is None or not job.done:
            continue
        variant = job.variant
        configuration = (job.dlc, variant.gearbox, job.event_size, variant.controller, variant.settings)
        wind_speed = float(context.wind_speed(job.case))
        collected[(str(row["channel"]), float(row["m"]), wind_speed, configuration)].append((row["del"], row["n_eq"]))
        units[str(row["channel"])] = stats_units.get(row["channel"]) or context.results.channel_unit(row["channel"])
    rows = []

    def order(key):
        channel, m, wind_speed, configuration = key
        configuration_order = _configuration_sort_key(context, channel, configuration)[1:]
        return (channel_sort_key(channel), m, configuration_order[0], wind_speed, configuration_order[1:])

    for channel, m, wind_speed, configuration in sorted(collected, key=order):
        dlc, gearbox, event_size, controller, settings = configuration
        values = np.array(collected[(channel, m, wind_speed, configuration)], dtype=float)
        value = pooled_damage_equivalent_load(values[:, 0], values[:, 1], m)
        found = context.comparison_rows.get(
            (channel, del_metric(m), dlc, wind_speed, gearbox, event_size, controller, settings, "run")
        )
        change = (
            Cell("ref.", NUMBER) if controller == BASELINE_CONTROLLER else comparison_cell(found, context.threshold)
        )
        rows.append(
            (
                Cell(f"{channel} [{units[channel]}]"),
                number_cell(m, 3),
                Cell(dlc, NOWRAP),
                number_cell(wind_speed),
                Cell(gearbox),
                number_cell(event_size),
                Cell(context.support_label((controller, settings))),
                Cell(str(len(values)), NUMBER),
                number_cell(value),
                change,
            )
        )
    header = (
        *DEL_CONFIGURATION_COLUMNS,
        "jobs",
        "DEL",
        "Δ vs baseline",
    )
    caption = (
        "Short-term damage-equivalent loads (1 Hz equivalent over the analysed record), pooled over the done seeds "
        "of each configuration and wind speed at their summed equivalent cycles."
    )
    note = (
        f"Δ from {result_file_name('comparison')}: the mean over the seeds of each seed's DEL against its "
        f"baseline seed's on identical wind, with its {PAIRED_CONFIDENCE:.0%} Student-t interval in brackets; "
        "below the near-zero floor the mean change in the channel's unit."
    )
    return Table(caption, header, tuple(rows), note)


def has_normal_production(row: dict) -> bool:
    """Whether a row of ``lifetime.parquet`` includes normal production (its binned wind probability is set)."""
    return clean_value(row.get("binned_wind_probability")) is not None


def is_lifetime_row(row: dict) -> bool:
    """Whether a row of ``lifetime.parquet`` is a lifetime: normal production (weighted by the wind
    distribution), alone or with N events a year; an event group without it is not."""
    return clean_value(row.get("event_size")) in (None, 0.0) or has_normal_production(row)


def lifetime_table(context: ReportContext) -> Table | None:
    """Lifetime DELs per channel, Wöhler exponent and configuration, with the change versus the baseline."""
    lifetime = context.results.frames["lifetime"]
    if lifetime.empty:
        return None
    # an event group without normal production is N events a year alone: no lifetime (per_event_del_table)
    records = [row for row in lifetime.to_dict("records") if is_lifetime_row(row)]
    if not records:
        return None
    for row in records:
        row["_settings"] = context.settings_of(row)
    baselines = [row for row in records if row["controller"] == BASELINE_CONTROLLER]

    def baseline_of(row):
        best, best_shared = None, -1
        own = dict(row["_settings"])
        for candidate in baselines:
            same = all(
                clean_value(candidate[c]) == clean_value(row[c]) for c in ("channel", "m", "gearbox", "event_size")
            ) and has_normal_production(candidate) == has_normal_production(row)
            theirs = dict(candidate["_settings"])
            if not same or any(own.get(k) != v for k, v in theirs.items()):
                continue
            if len(theirs) > best_shared:
                best, best_shared = candidate, len(theirs)
        return best

    records.sort(
        key=lambda row: (
            channel_sort_key(row["channel"]),
            row["m"],
            rank(row["gearbox"], GEARBOX_NAMES),
            sort_key(row["event_size"]),
            context.variant_sort_key(Variant(row["controller"], row["gearbox"], row["_settings"])),
        )
    )
    without_events = {
        (row["channel"], row["m"], row["gearbox"], row["controller"], row["_settings"]): clean_value(
            row["lifetime_del"]
        )
        for row in records
        if clean_value(row["event_size"]) == 0.0
    }
    rows = []
    for row in records:
        is_event_group = clean_value(row["event_size"]) not in (None, 0.0)
        none = without_events.get((row["channel"], row["m"], row["gearbox"], row["controller"], row["_settings"]))
        value = clean_value(row["lifetime_del"])
        price = value / none - 1.0 if is_event_group and value is not None and none else None
        price_cell = change_cell(price, context.threshold) if is_event_group else Cell("", NUMBER)
        with_normal = "yes" if has_normal_production(row) else "no"
        if row["controller"] == BASELINE_CONTROLLER:
            change = Cell("ref.", NUMBER)
        else:
            reference = baseline_of(row)
            base = clean_value(reference["lifetime_del"]) if reference else None
            ratio = value / base - 1.0 if value is not None and base else None
            change = change_cell(ratio, context.threshold)
        failed = int(clean_value(row.get("n_failed_jobs")) or 0)
        rows.append(
            (
                Cell(f"{row['channel']} [{row['unit']}]"),
                number_cell(row["m"], 3),
                Cell(str(row["gearbox"])),
                number_cell(row["event_size"]),
                Cell(context.support_label((row["controller"], row["_settings"]))),
                Cell(with_normal),
                number_cell(row["lifetime_del"]),
                change,
                price_cell,
                number_cell(row["lifetime_equivalent_cycles"], 3),
                number_cell(row["lifetime_years"], 3),
                Cell(str(int(row["n_jobs"])), NUMBER),
                Cell(str(failed), f"{NUMBER} {FAILED}" if failed else NUMBER),
            )
        )
    header = (
        "channel",
        "m [-]",
        "gearbox",
        "event [pu]",
        "controller",
        "normal production",
        "lifetime DEL",
        "Δ vs baseline",
        "Δ vs no events",
        "N_eq [-]",
        "lifetime [year]",
        "jobs",
        "failed jobs",
    )
    caption = (
        "Lifetime damage-equivalent loads: Weibull-weighted normal production (fatigue rows) and, in the event "
        "groups (event > 0), N events a year of every analysis with the normal production of the same controller "
        "and gearbox where the campaign has it: the price of the service."
    )
    note = (
        "Δ vs baseline: against the baseline lifetime of the same gearbox and event size (template keys equal or "
        "unset) and with normal production alike, for an event group what the support costs against the same events "
        "without it; Δ vs no events: the event group against the same configuration's normal production alone."
    )
    return Table(caption, header, tuple(rows), note)


def loads_section(context: ReportContext) -> tuple[Section, Table | None, str]:
    """Section 5: extremes with PSF and driving job, DELs, lifetime DELs, changes versus the baseline."""
    worst, worst_note = worst_changes_table(context, WORST_CHANGES_IN_REPORT)
    design = design_changes(context)
    blocks: list[Block] = [worst] if worst is not None else [Note(worst_note)]
    extremes = design_extremes_table(context)
    blocks.append(extremes if extremes is not None else Note("No extremes in this campaign (no job finished)."))
    dels = del_table(context)
    blocks.append(dels if dels is not None else Note("No DELs in this campaign (no channel with a Wöhler exponent)."))
    lifetime = lifetime_table(context)
    blocks.append(Note(lifetime_composition(context)))
    if lifetime is not None:
        blocks.append(lifetime)
    per_event = per_event_del_table(context, load_channels(context))
    if per_event is not None:
        blocks.append(per_event)
    if design.empty:
        reading = "No support controller paired with the baseline: extremes and DELs of the campaign as they are."
    else:
        top = design.iloc[0]
        exceeding = int((design["change"] > context.threshold).sum())
        settings = context.settings_of(top.to_dict())
        reading = (
            f"{exceeding} of {len(design)} design load figures exceed {format_change(context.threshold)} against "
            f"the baseline; the largest change: {top['channel']} {metric_label(str(top['metric']), top['m'])} "
            f"{format_paired_change(top.to_dict())} ({context.support_label((top['controller'], settings))}, "
            f"{format_number(top['wind_speed'])} m/s, {top['gearbox']}, DLC {top['dlc']}, "
            f"{format_number(top['event_size'])} pu)."
        )
    summary_worst, _ = worst_changes_table(context, WORST_CHANGES_IN_SUMMARY)
    return Section("loads", "Extremes and fatigue", reading, tuple(blocks)), summary_worst, worst_note
