"""Section 4 of the report: load-duration distributions, baseline against each controller and gearbox (Fig. 11)."""

from __future__ import annotations

from collections import defaultdict

from dlcrunner.post.ldd import SUMMED_LDD_LEVELS, job_distributions, level_at_share, summed_load_duration
from dlcrunner.report import figures
from dlcrunner.report.context import TOWER_TOP_SIDE_MOMENT, JobRow, ReportContext, Variant
from dlcrunner.report.document import FAILED, Block, Figure, Note, Section
from dlcrunner.report.formatting import channel_label, channel_sort_key, format_change, sort_key
from dlcrunner.results import LDD_LEVELS

LDD_READING_SHARE = 0.01
"""Share of the time whose level the load-duration reading compares (the level exceeded 1 % of the time) [-]."""


def _ldd_channels(context: ReportContext) -> list[str]:
    ldd_channels = set(context.results.frames["ldd"]["channel"].astype(str))
    fatigue = sorted(set(context.results.frames["del"]["channel"].astype(str)), key=channel_sort_key)
    ordered = ["lss_torque", TOWER_TOP_SIDE_MOMENT, *fatigue]
    chosen = []
    for channel in ordered:
        if channel in ldd_channels and channel not in chosen:
            chosen.append(channel)
    return chosen


def load_duration_section(context: ReportContext) -> Section:
    """Section 4: load-duration distributions, baseline vs each controller and gearbox (study Fig. 11)."""
    title = "Load-duration distributions"
    ldd = context.results.frames["ldd"]
    channels = _ldd_channels(context)
    if ldd.empty or not channels:
        return Section("load-duration", title, "No load-duration data in this campaign (no job finished).")
    distributions_of = job_distributions(ldd[ldd["channel"].isin(channels)])

    cases_by_group: dict[tuple, dict[tuple, dict[Variant, list[JobRow]]]] = defaultdict(
        lambda: defaultdict(lambda: defaultdict(list))
    )
    for job in context.jobs:
        cases_by_group[job.figure_group][job.case][job.variant].append(job)
    ordered_groups = sorted(cases_by_group, key=lambda g: (sort_key(g[0]), sort_key(g[1])))

    blocks: list[Block] = [
        Note(
            "Each curve sums the time at or above each level over the done seeds of a variant, at "
            f"{SUMMED_LDD_LEVELS} common levels (each job's {LDD_LEVELS}-level distribution interpolated linearly), "
            "transient excluded; the first seed alone would hide the seed-to-seed spread."
        )
    ]
    reading_candidates = []
    partial_failures = []
    for channel in channels:
        unit = context.results.channel_unit(channel)
        for group in ordered_groups:
            cases = cases_by_group[group]
            panels = []
            for case in sorted(cases, key=context.case_sort_key):
                lines, missing, curves = [], [], {}
                for variant in sorted(cases[case], key=context.variant_sort_key):
                    jobs = cases[case][variant]
                    distributions = []
                    for job in jobs:
                        distribution = distributions_of.get((job.job_id, channel)) if job.done else None
                        if distribution is not None and len(distribution[0]):
                            distributions.append(distribution)
                    if not distributions:
                        failed = [job for job in jobs if not job.done]
                        missing.append(context.missing_message(failed[0] if failed else jobs[0]))
                        continue
                    if len(distributions) < len(jobs) and channel == channels[0]:
                        partial_failures.append(
                            f"{context.variant_label(variant, with_gearbox=True)} at {context.case_label(case)}, "
                            f"{context.figure_group_label(group)}: {len(distributions)} of {len(jobs)} seeds"
                        )
                    levels, duration = summed_load_duration(distributions)
                    curves[variant] = (levels, duration)
                    lines.append(
                        figures.PlotLine(
                            context.variant_label(variant),
                            context.style(variant),
                            duration,
                            levels,
                            **context.legend_parts(variant),
                        )
                    )
                if channel == channels[0]:
                    for variant, (levels, duration) in curves.items():
                        baseline = None if variant.is_baseline else context.matching_baseline(variant, curves)
                        if baseline is None:
                            continue
                        own = level_at_share(levels, duration, LDD_READING_SHARE)
                        reference = level_at_share(*curves[baseline], LDD_READING_SHARE)
                        if own is not None and reference:
                            reading_candidates.append((own / reference - 1.0, variant, case, group))
                panels.append(figures.Panel(context.case_label(case), tuple(lines), tuple(missing)))
            image = figures.panel_grid_figure(
                figures.panels_in_rows(panels),
                "time at or above the level [s]",
                [channel_label(channel, unit)] * len(panels),
                log_x=True,
                share_x=True,
            )
            caption = (
                f"Load-duration distribution of {channel}, {context.figure_group_label(group)}, one panel per case: "
                "time at or above each level, summed over the done seeds of each variant (log time axis). "
                "Colour: controller; line style: gearbox model; marker: template keys."
            )
            blocks.append(Figure(image, caption))
    if partial_failures:
        blocks.append(Note("Curves from fewer seeds (the others failed): " + "; ".join(partial_failures) + ".", FAILED))
    if TOWER_TOP_SIDE_MOMENT not in channels:
        blocks.append(Note("The tower-top side-to-side moment arrives with the tower model (no such channel yet)."))
    if reading_candidates:
        change, variant, case, group = max(reading_candidates, key=lambda item: abs(item[0]))
        reading = (
            f"The {channels[0]} level exceeded {100 * LDD_READING_SHARE:g} % of the time changes most with "
            f"{context.variant_label(variant)}: {format_change(change)} against the baseline at "
            f"{context.case_label(case)} ({context.figure_group_label(group)}); DELs in section 5."
        )
    else:
        reading = (
            f"Load-duration distributions of {', '.join(channels)}; no support controller to compare with the "
            "baseline on the same wind."
        )
    return Section("load-duration", title, reading, tuple(blocks))
