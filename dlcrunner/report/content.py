"""The sections of the campaign report, computed from the result tables (no files, no printing).

Vocabulary: a *variant* is what a line in a plot stands for, a controller on a gearbox model with
a set of template keys (``control.inertial.H_wt = 6``); a *case* is the wind (wind speed, and ti
and event time where present) a panel shows; a *figure group* is a DLC and an event size. The
seeds of a variant in a case are its jobs.
"""

from __future__ import annotations

import math
from collections import defaultdict
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd

from dlcrunner import __version__
from dlcrunner.channels import CHANNEL_INDEX
from dlcrunner.config import CONTROLLER_NAMES, GEARBOX_NAMES
from dlcrunner.post.comparison import pair_with_baseline
from dlcrunner.post.envelope import ENVELOPE_STATUSES, FAILING_STATUSES, check_failed
from dlcrunner.post.variants import BASELINE_CONTROLLER, template_key_columns
from dlcrunner.report import figures
from dlcrunner.report.data import CampaignResults
from dlcrunner.report.document import (
    EXCEEDS,
    FAILED,
    NOWRAP,
    NUMBER,
    RELIEF,
    Block,
    Cell,
    Figure,
    Note,
    Report,
    Section,
    Summary,
    Table,
)
from dlcrunner.results import DEL_METRIC_PREFIX, EXTREME_METRICS, LDD_LEVELS, del_metric, result_file_name

TOWER_TOP_SIDE_MOMENT = "tower_top_side_moment"
"""Channel of the tower-top side-to-side moment; plotted and analysed as soon as a campaign has it."""
EVENT_TORQUE_CHANNELS = ("gen_torque", "lss_torque")
"""Torques plotted around the event (the study's Fig. 10), before the tower-top moment."""
LOAD_CHANNELS = ("aero_torque", "lss_torque", "gen_torque", "thrust", TOWER_TOP_SIDE_MOMENT)
"""Load channels of the extremes table besides every channel with a Wöhler exponent."""
CASE_COLUMNS = ("wind_speed", "ti", "event_time")
"""Job columns that define the wind and event a panel shows."""
DESIGN_METRIC_PREFIXES = (*EXTREME_METRICS, DEL_METRIC_PREFIX)
"""Comparison metrics that are design figures (PSF extremes, DELs), not raw seed maxima."""
LDD_COMMON_LEVELS = 200
"""Levels of the summed load-duration distribution of a variant [-]."""
LDD_READING_SHARE = 0.01
"""Share of the time whose level the load-duration reading compares (the level exceeded 1 % of the time) [-]."""
WORST_CHANGES_IN_REPORT = 20
WORST_CHANGES_IN_SUMMARY = 10
ENVELOPE_ROWS_IN_REPORT = 25
ENVELOPE_ROWS_IN_SUMMARY = 10
REASON_IN_FIGURE = 70  # [characters] of a failure reason written into a plot
KPI_COLUMNS = (
    ("frequency_nadir", "nadir", 6),
    ("nadir_time", "nadir time after event", 3),
    ("max_rocof", "max RoCoF", 3),
    ("energy_delivered", "energy delivered", 3),
    ("min_rotor_speed", "min rotor speed", 4),
    ("recovery_power_dip", "recovery dip", 4),
)
"""KPI column, heading and significant digits of the frequency-support table."""


# --------------------------------------------------------------------------------------------
# values, keys and formatting


def clean_value(value: Any) -> Any:
    """A scalar with every missing value (None, NaN, pd.NA) as None and numpy scalars as Python ones."""
    if value is None:
        return None
    try:
        if pd.isna(value):
            return None
    except (TypeError, ValueError):
        return value
    if isinstance(value, np.generic):
        return value.item()
    return value


def _sort_key(value: Any) -> tuple:
    value = clean_value(value)
    if value is None:
        return (2, 0.0, "")
    if isinstance(value, bool | int | float):
        return (0, float(value), "")
    return (1, 0.0, str(value))


def _rank(name: str, order: Sequence[str]) -> tuple:
    return (order.index(name), "") if name in order else (len(order), str(name))


def format_number(value: Any, digits: int = 4) -> str:
    """``value`` with ``digits`` significant digits, "–" when missing, no exponent below 10^digits."""
    value = clean_value(value)
    if value is None:
        return "–"
    if isinstance(value, bool):
        return str(value)
    if isinstance(value, int | float):
        if math.isinf(value):
            return "∞" if value > 0 else "−∞"
        if value != 0 and abs(value) >= 10**digits:
            return f"{value:.0f}"
        return f"{value:.{digits}g}"
    return str(value)


def format_signed(value: Any, digits: int = 3) -> str:
    """``value`` with a sign and ``digits`` significant digits, "–" when missing."""
    value = clean_value(value)
    if value is None:
        return "–"
    return f"{value:+.{digits}g}"


def format_change(value: Any) -> str:
    """A relative change as a signed percentage, e.g. ``+7.1 %``; "n/a (zero baseline)" when infinite."""
    value = clean_value(value)
    if value is None:
        return "–"
    if math.isinf(value):
        return "n/a (zero baseline)"
    if abs(value) < 0.0005:
        return "±0.0 %"
    return f"{100.0 * value:+.1f} %"


def format_duration(seconds: float) -> str:
    """A compute time as ``12.3 s``, ``4 min 05 s`` or ``2 h 03 min``."""
    seconds = clean_value(seconds)
    if seconds is None:
        return "–"
    if seconds < 60.0:
        return f"{seconds:.1f} s"
    minutes, remainder = divmod(int(round(seconds)), 60)
    if minutes < 60:
        return f"{minutes} min {remainder:02d} s"
    hours, minutes = divmod(minutes, 60)
    return f"{hours} h {minutes:02d} min"


def change_cell(value: Any, threshold: float) -> Cell:
    """Cell of a relative change, classed :data:`EXCEEDS` above ``threshold`` and :data:`RELIEF` below minus it."""
    value = clean_value(value)
    css = NUMBER
    if value is not None and not math.isinf(value):
        if value > threshold:
            css += f" {EXCEEDS}"
        elif value < -threshold:
            css += f" {RELIEF}"
    return Cell(format_change(value), css)


def number_cell(value: Any, digits: int = 4) -> Cell:
    """Right-aligned cell of a number."""
    return Cell(format_number(value, digits), NUMBER)


def short_reason(error: str, limit: int = REASON_IN_FIGURE) -> str:
    """First line of a failure reason, cut to ``limit`` characters."""
    line = (str(error or "no reason recorded").strip().splitlines() or ["no reason recorded"])[0]
    return line if len(line) <= limit else line[: limit - 1] + "…"


def metric_label(metric: str) -> str:
    """Reader's name of a comparison metric: ``del_m4`` → ``DEL m=4``, ``extreme`` → ``design max``."""
    if metric.startswith(DEL_METRIC_PREFIX):
        return f"DEL m={metric[len(DEL_METRIC_PREFIX) :]}"
    return {"extreme": "design max", "extreme_min": "design min", "max": "max", "min": "min"}.get(metric, metric)


def channel_sort_key(channel: str) -> tuple:
    """Glossary order, then unknown channels by name."""
    return (CHANNEL_INDEX.get(channel, len(CHANNEL_INDEX)), channel)


# --------------------------------------------------------------------------------------------
# variants, cases and styles


@dataclass(frozen=True)
class Variant:
    """What one line stands for.

    Parameters
    ----------
    controller : str
        Frequency-support controller [-].
    gearbox : str
        Drivetrain model [-].
    settings : tuple of (str, object)
        Template keys the job sets, ``(dotted key, value)``, sorted [template units].
    """

    controller: str
    gearbox: str
    settings: tuple[tuple[str, Any], ...] = ()

    @property
    def is_baseline(self) -> bool:
        """Whether this is the reference controller."""
        return self.controller == BASELINE_CONTROLLER

    @property
    def support(self) -> tuple[str, tuple]:
        """Controller and settings, without the gearbox model."""
        return (self.controller, self.settings)


@dataclass(frozen=True)
class JobRow:
    """One job of the matrix with its report keys.

    Parameters
    ----------
    job_id, name, source : str
        Identity and table row of the job [-].
    variant : Variant
        Controller, gearbox and template keys [-].
    figure_group : tuple
        ``(dlc, event_size)`` [-, pu].
    case : tuple
        Values of :data:`CASE_COLUMNS` present in the job matrix, missing as None [m/s, -, s].
    seed_index : int
        1 for the first seed [-].
    event_time : float
        Time of the event [s].
    done : bool
        Whether the job finished [-].
    error : str
        Reason of a failure, empty when done [-].
    representative : bool
        Whether the job keeps a series around its event [-].
    wall_time : float
        Compute time of the job [s].
    """

    job_id: str
    name: str
    source: str
    variant: Variant
    figure_group: tuple
    case: tuple
    seed_index: int
    event_time: float
    done: bool
    error: str
    representative: bool
    wall_time: float

    @property
    def dlc(self) -> str:
        """Load-case family [-]."""
        return self.figure_group[0]

    @property
    def event_size(self) -> float:
        """Generation lost [pu]."""
        return self.figure_group[1]

    @property
    def has_event(self) -> bool:
        """Whether the job has a frequency event."""
        return self.event_size not in (None, 0.0)


class ReportContext:
    """The campaign's jobs with their keys, labels and line styles, shared by every section.

    Parameters
    ----------
    results : CampaignResults
        The campaign tables [-].
    threshold : float
        Relative change above which a figure is highlighted [-].
    """

    def __init__(self, results: CampaignResults, threshold: float):
        self.results = results
        self.threshold = threshold
        jobs = results.jobs
        self.template_columns = template_key_columns(jobs)
        self.case_columns = [column for column in CASE_COLUMNS if column in jobs.columns]
        records = jobs.to_dict("records")
        self.jobs = [self._job_row(record) for record in records]
        self.job_by_id = {job.job_id: job for job in self.jobs}
        self.controllers = sorted(
            {job.variant.controller for job in self.jobs}, key=lambda c: _rank(c, CONTROLLER_NAMES)
        )
        self.gearboxes = sorted({job.variant.gearbox for job in self.jobs}, key=lambda g: _rank(g, GEARBOX_NAMES))
        settings = {job.variant.settings for job in self.jobs if job.variant.settings}
        self.settings_order = sorted(settings, key=lambda s: [(k, _sort_key(v)) for k, v in s])
        self.varying_case_columns = {
            column
            for index, column in enumerate(self.case_columns)
            if len({clean_value(job.case[index]) for job in self.jobs}) > 1
        }
        short = [column.rsplit(".", 1)[-1] for column in self.template_columns]
        self.setting_names = {
            column: (name if short.count(name) == 1 else column)
            for column, name in zip(self.template_columns, short, strict=True)
        }
        self.pairs = self._baseline_pairs()

    def _job_row(self, record: dict) -> JobRow:
        settings = tuple(
            sorted(
                (column, clean_value(record.get(column)))
                for column in self.template_columns
                if clean_value(record.get(column)) is not None
            )
        )
        event_size = clean_value(record.get("event_size")) or 0.0
        seed_index = int(clean_value(record.get("seed_index")) or 1)
        representative = clean_value(record.get("representative"))
        if representative is None:  # campaigns written before the representative column
            representative = seed_index == 1 and event_size != 0.0
        return JobRow(
            job_id=str(record["job_id"]),
            name=str(clean_value(record.get("name")) or record["job_id"]),
            source=str(clean_value(record.get("source")) or ""),
            variant=Variant(str(record.get("controller")), str(record.get("gearbox")), settings),
            figure_group=(str(clean_value(record.get("dlc")) or ""), float(event_size)),
            case=tuple(clean_value(record.get(column)) for column in self.case_columns),
            seed_index=seed_index,
            event_time=float(clean_value(record.get("event_time")) or 0.0),
            done=clean_value(record.get("status")) == "done",
            error=str(clean_value(record.get("error")) or ""),
            representative=bool(representative),
            wall_time=float(clean_value(record.get("wall_time")) or 0.0),
        )

    def _baseline_pairs(self) -> dict[str, str]:
        try:
            pairs = pair_with_baseline(self.results.jobs)
        except (ValueError, KeyError):
            return {}
        return dict(zip(pairs["job_id"].astype(str), pairs["baseline_job_id"].astype(str), strict=True))

    # ---- keys and labels

    def variant_sort_key(self, variant: Variant) -> tuple:
        """Baseline first, then the controllers in their usual order; no template keys first."""
        settings_rank = self.settings_order.index(variant.settings) + 1 if variant.settings else 0
        return (
            _rank(variant.controller, CONTROLLER_NAMES),
            settings_rank,
            _rank(variant.gearbox, GEARBOX_NAMES),
        )

    def case_sort_key(self, case: tuple) -> tuple:
        """Wind speed, ti, event time in increasing order; missing values last."""
        return tuple(_sort_key(value) for value in case)

    def settings_text(self, settings: tuple) -> str:
        """``H_wt=6`` for ``(("control.inertial.H_wt", 6.0),)``."""
        return ", ".join(f"{self.setting_names.get(key, key)}={format_number(value, 6)}" for key, value in settings)

    def variant_label(self, variant: Variant, with_gearbox: bool | None = None) -> str:
        """Legend text: controller, template keys, and the gearbox when the campaign has several."""
        parts = [variant.controller]
        if variant.settings:
            parts.append(self.settings_text(variant.settings))
        if with_gearbox if with_gearbox is not None else len(self.gearboxes) > 1:
            parts.append(variant.gearbox)
        return ", ".join(parts)

    def support_label(self, support: tuple[str, tuple]) -> str:
        """Controller with its template keys, e.g. ``inertial, H_wt=6``."""
        controller, settings = support
        return f"{controller}, {self.settings_text(settings)}" if settings else controller

    def case_label(self, case: tuple) -> str:
        """``7.5 m/s``, with ti and event time when they vary in the campaign."""
        values = dict(zip(self.case_columns, case, strict=True))
        parts = [f"{format_number(values.get('wind_speed'), 4)} m/s"]
        if "ti" in self.varying_case_columns:
            ti = values.get("ti")
            parts.append("TI NTM" if ti is None else f"TI {format_number(ti, 3)}")
        if "event_time" in self.varying_case_columns:
            parts.append(f"event at {format_number(values.get('event_time'), 4)} s")
        return ", ".join(parts)

    def wind_speed(self, case: tuple) -> float | None:
        """Wind speed of a case [m/s]."""
        return dict(zip(self.case_columns, case, strict=True)).get("wind_speed")

    @staticmethod
    def figure_group_label(group: tuple) -> str:
        """``DLC 1.2-FS, event 0.08 pu`` or ``DLC 1.2, no event``."""
        dlc, event_size = group
        event = f"event {format_number(event_size, 4)} pu" if event_size else "no event"
        return f"DLC {dlc}, {event}"

    def style(self, variant: Variant) -> figures.LineStyle:
        """Colour of the controller, line style of the gearbox, marker of the template keys."""
        marker = None
        if variant.settings:
            index = self.settings_order.index(variant.settings)
            marker = figures.TEMPLATE_SETTING_MARKERS[index % len(figures.TEMPLATE_SETTING_MARKERS)]
        return figures.LineStyle(
            figures.controller_colour(variant.controller, self.controllers),
            figures.gearbox_line_style(variant.gearbox, self.gearboxes),
            marker,
        )

    def legend_parts(self, variant: Variant) -> dict[str, str]:
        """Controller, gearbox and template-key text of a variant for a legend of its parts."""
        return {
            "controller": variant.controller,
            "gearbox": variant.gearbox,
            "settings": self.settings_text(variant.settings),
        }

    def matching_baseline(self, variant: Variant, candidates: Iterable[Variant]) -> Variant | None:
        """The baseline among ``candidates`` a variant compares with: same gearbox, template keys
        equal or unset on the baseline, the most shared keys first."""
        best, best_shared = None, -1
        own = dict(variant.settings)
        for candidate in candidates:
            if not candidate.is_baseline or candidate.gearbox != variant.gearbox:
                continue
            theirs = dict(candidate.settings)
            if any(own.get(key) != value for key, value in theirs.items()):
                continue
            shared = len(theirs)
            if shared > best_shared:
                best, best_shared = candidate, shared
        return best

    def missing_message(self, job: JobRow) -> str:
        """Why a job has no data, for a plot: ``inertial, 2dof: failed (reason)``."""
        label = self.variant_label(job.variant)
        if not job.done:
            return f"{label}: failed ({short_reason(job.error)})"
        return f"{label}: series not kept"

    @property
    def event_jobs(self) -> list[JobRow]:
        """Jobs with a frequency event."""
        return [job for job in self.jobs if job.has_event]


def _comparison_index(context: ReportContext) -> dict[tuple, dict]:
    """Rows of comparison.parquet by (channel, metric, dlc, gearbox, event_size, controller, settings)."""
    comparison = context.results.frames["comparison"]
    columns = [column for column in context.template_columns if column in comparison.columns]
    index = {}
    for row in comparison.to_dict("records"):
        settings = tuple(sorted((c, clean_value(row[c])) for c in columns if clean_value(row[c]) is not None))
        key = (
            row["channel"],
            row["metric"],
            str(row["dlc"]),
            row["gearbox"],
            float(row["event_size"]),
            row["controller"],
            settings,
        )
        index[key] = row
    return index


# --------------------------------------------------------------------------------------------
# 1. campaign


def _failed_jobs_table(context: ReportContext, caption: str) -> Table | None:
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
    cleaned = sorted({clean_value(v) for v in values}, key=_sort_key)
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
        ("campaign folder", context.results.outdir),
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
    failed = _failed_jobs_table(context, "Failed jobs and their reasons (they are left out of every figure).")
    blocks.append(failed if failed is not None else Note("No job failed."))
    return Section("campaign", "Campaign", campaign_line(context), tuple(blocks))


# --------------------------------------------------------------------------------------------
# 2. frequency support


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
    nadir_lift, rocof_change : float or None
        Mean over the pairs with the baseline of the nadir difference [Hz] and of the change of
        |max RoCoF| [Hz/s]; None for the baseline or without pairs.
    """

    figure_group: tuple
    case: tuple
    variant: Variant
    jobs: tuple[JobRow, ...]
    means: dict
    nadir_lift: float | None
    rocof_change: float | None

    @property
    def n_done(self) -> int:
        """Done seeds."""
        return sum(job.done for job in self.jobs)


def kpi_groups(context: ReportContext) -> list[KpiGroup]:
    """KPIs per figure group, case and variant, sorted, the baseline first in each case."""
    kpi = context.results.frames["kpi"]
    by_job = {str(row["job_id"]): row for row in kpi.to_dict("records")}
    grouped: dict[tuple, list[JobRow]] = defaultdict(list)
    for job in context.event_jobs:
        grouped[(job.figure_group, job.case, job.variant)].append(job)
    groups = []
    for (figure_group, case, variant), jobs in grouped.items():
        done = [by_job[job.job_id] for job in jobs if job.done and job.job_id in by_job]
        means = {
            column: (float(np.mean([row[column] for row in done])) if done else None) for column, _, _ in KPI_COLUMNS
        }
        lifts, rocof_changes = [], []
        for job in jobs:
            baseline_id = context.pairs.get(job.job_id)
            if baseline_id is None or job.job_id not in by_job or baseline_id not in by_job:
                continue
            own, reference = by_job[job.job_id], by_job[baseline_id]
            lifts.append(own["frequency_nadir"] - reference["frequency_nadir"])
            rocof_changes.append(abs(own["max_rocof"]) - abs(reference["max_rocof"]))
        groups.append(
            KpiGroup(
                figure_group,
                case,
                variant,
                tuple(jobs),
                means,
                float(np.mean(lifts)) if lifts else None,
                float(np.mean(rocof_changes)) if rocof_changes else None,
            )
        )
    groups.sort(
        key=lambda g: (
            _sort_key(g.figure_group[0]),
            _sort_key(g.figure_group[1]),
            context.case_sort_key(g.case),
            _rank(g.variant.gearbox, GEARBOX_NAMES),
            context.variant_sort_key(g.variant),
        )
    )
    return groups


def _kpi_table(context: ReportContext, groups: list[KpiGroup]) -> Table:
    units = {column: context.results.kpi_unit(column) for column, _, _ in KPI_COLUMNS}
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
    for column, heading, _ in KPI_COLUMNS:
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
            row += [Cell("–", FAILED)] * len(KPI_COLUMNS)
        else:
            for column, _, digits in KPI_COLUMNS:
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
        "; nadir time after the event; max RoCoF is the steepest df/dt after the event (sign kept)."
    )
    note = f"All rows: {', '.join(common)}." if common else ""
    return Table(caption, tuple(header), tuple(rows), note)


@dataclass(frozen=True)
class KpiHeadline:
    """KPIs of one controller (with its template keys) and event size, over cases and gearboxes."""

    support: tuple
    event_size: float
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
    """One headline per controller (with template keys) and event size, the baseline first."""
    collected: dict[tuple, list[KpiGroup]] = defaultdict(list)
    for group in groups:
        collected[(group.variant.support, group.figure_group[1])].append(group)
    headlines = []
    for (support, event_size), members in collected.items():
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
        speeds = [g.means["min_rotor_speed"] for g in done if g.means["min_rotor_speed"] is not None]
        headlines.append(
            KpiHeadline(
                support=support,
                event_size=event_size,
                n_done=sum(g.n_done for g in members),
                n_jobs=sum(len(g.jobs) for g in members),
                mean_nadir=mean_of("frequency_nadir"),
                mean_lift=float(np.mean([g.nadir_lift for g in lifted])) if lifted else None,
                largest_lift=best.nadir_lift if best is not None else None,
                largest_lift_where=where,
                mean_rocof_change=float(np.mean(rocof_changes)) if rocof_changes else None,
                mean_rocof=mean_of("max_rocof"),
                mean_energy=mean_of("energy_delivered"),
                lowest_rotor_speed=min(speeds) if speeds else None,
            )
        )
    headlines.sort(
        key=lambda h: (
            _sort_key(h.event_size),
            context.variant_sort_key(
                Variant(h.support[0], context.gearboxes[0] if context.gearboxes else "", h.support[1])
            ),
        )
    )
    return headlines


def kpi_headline_table(context: ReportContext, headlines: list[KpiHeadline]) -> Table:
    """The frequency-support headline per controller, for the report and the Markdown summary."""
    hz = context.results.kpi_unit("frequency_nadir")
    rocof = context.results.kpi_unit("max_rocof")
    energy = context.results.kpi_unit("energy_delivered")
    speed = context.results.kpi_unit("min_rotor_speed")
    header = (
        "controller",
        "event [pu]",
        "jobs done",
        f"mean nadir [{hz}]",
        f"mean Δ nadir vs baseline [{hz}]",
        f"largest Δ nadir [{hz}] (where)",
        f"mean Δ|max RoCoF| [{rocof}]",
        f"mean energy delivered [{energy}]",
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
                Cell(f"{h.n_done}/{h.n_jobs}", NUMBER if h.n_done == h.n_jobs else f"{NUMBER} {FAILED}"),
                number_cell(h.mean_nadir, 6),
                Cell("ref." if is_baseline else format_signed(h.mean_lift, 3), NUMBER),
                Cell(largest, NUMBER),
                Cell("ref." if is_baseline else format_signed(h.mean_rocof_change, 3), NUMBER),
                number_cell(h.mean_energy, 3),
                number_cell(h.lowest_rotor_speed, 4),
            )
        )
    caption = (
        "Frequency support per controller and event size, over every case and gearbox model: "
        "Δ are differences with the baseline on the identical wind (a positive Δ nadir lifts the nadir; "
        "a negative Δ|max RoCoF| slows the fall)."
    )
    return Table(caption, header, tuple(rows))


def extremes_by_case(context: ReportContext, channel: str) -> dict[tuple, dict[Variant, dict]]:
    """Rows of extremes.parquet of ``channel`` by (figure group, case), then by variant."""
    extremes = context.results.frames["extremes"]
    table: dict[tuple, dict[Variant, dict]] = defaultdict(dict)
    if extremes.empty:
        return table
    for row in extremes[extremes["channel"] == channel].to_dict("records"):
        variant = Variant(str(row["controller"]), str(row["gearbox"]), _comparison_settings(context, row))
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
    lss_extremes = extremes_by_case(context, "lss_torque")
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
        reading += ", and leaves the maximum LSS torque there unchanged"
    elif change is not None:
        reading += (
            f", and {'raises' if change > 0 else 'lowers'} the maximum LSS torque there by {abs(100 * change):.1f} %"
        )
    others = [
        f"{context.support_label(s)} {lift:+.3f} Hz"
        + (f" (LSS max {format_change(change)})" if change is not None else "")
        for lift, s, _, change in findings[1:]
    ]
    if others:
        reading += "; " + ", ".join(others)
    return reading[0].upper() + reading[1:] + "."


def _series_panels(
    context: ReportContext,
    jobs: list[JobRow],
    channel: str,
    title: str,
) -> figures.Panel:
    """A panel of ``channel`` against the time after the event for representative ``jobs``."""
    lines, missing = [], []
    for job in sorted(jobs, key=lambda j: context.variant_sort_key(j.variant)):
        series = context.results.representative.get(job.job_id) if job.done else None
        if series is None or channel not in series.frame.columns or "time" not in series.frame.columns:
            missing.append(context.missing_message(job))
            continue
        frame = series.frame
        lines.append(
            figures.PlotLine(
                context.variant_label(job.variant),
                context.style(job.variant),
                frame["time"].to_numpy(float) - job.event_time,
                frame[channel].to_numpy(float),
                **context.legend_parts(job.variant),
            )
        )
    return figures.Panel(title, tuple(lines), tuple(missing))


def _representative_by_figure(context: ReportContext) -> dict[tuple, dict[tuple, list[JobRow]]]:
    grouped: dict[tuple, dict[tuple, list[JobRow]]] = defaultdict(lambda: defaultdict(list))
    for job in context.event_jobs:
        if job.representative:
            grouped[job.figure_group][job.case].append(job)
    return {
        group: dict(sorted(cases.items(), key=lambda item: context.case_sort_key(item[0])))
        for group, cases in sorted(grouped.items(), key=lambda item: (_sort_key(item[0][0]), _sort_key(item[0][1])))
    }


def _missing_notes(context: ReportContext, jobs: Iterable[JobRow], where: str) -> list[Note]:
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


def frequency_section(context: ReportContext) -> tuple[Section, list[KpiHeadline]]:
    """Section 2: grid frequency after the event per wind speed (study Fig. 9) and the KPI tables."""
    title = "Frequency support"
    if not context.event_jobs:
        reading = "No event jobs in this campaign (event size 0 everywhere): no frequency response to show."
        return Section("frequency-support", title, reading), []
    frequency_unit = context.results.channel_unit("grid_frequency")
    blocks: list[Block] = []
    for group, cases in _representative_by_figure(context).items():
        panels = [
            _series_panels(context, jobs, "grid_frequency", context.case_label(case)) for case, jobs in cases.items()
        ]
        image = figures.panel_grid_figure(
            figures.panels_in_rows(panels),
            "time after the event [s]",
            [f"grid frequency [{frequency_unit}]"] * len(panels),
            share_x=True,
        )
        caption = (
            f"Grid frequency after the generation loss, {context.figure_group_label(group)}, one panel per case: "
            "first seed of each variant. Colour: controller; line style: gearbox model; marker: template keys."
        )
        blocks.append(Figure(image, caption))
        for case, jobs in cases.items():
            blocks += _missing_notes(context, jobs, f"{context.case_label(case)}, {context.figure_group_label(group)}")
    groups = kpi_groups(context)
    headlines = kpi_headlines(context, groups)
    blocks.append(kpi_headline_table(context, headlines))
    blocks.append(_kpi_table(context, groups))
    return Section("frequency-support", title, _frequency_reading(context, groups), tuple(blocks)), headlines


# --------------------------------------------------------------------------------------------
# 3. time series around the event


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
    by_figure = _representative_by_figure(context)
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
            gearboxes = sorted({job.variant.gearbox for job in jobs}, key=lambda g: _rank(g, GEARBOX_NAMES))
            grid = []
            for row_index, channel in enumerate(channels):
                grid.append(
                    [
                        _series_panels(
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
            blocks += _missing_notes(context, jobs, f"{context.case_label(case)}, {context.figure_group_label(group)}")
    return Section("event-time-series", title, _event_reading(context, by_figure), tuple(blocks))


# --------------------------------------------------------------------------------------------
# 4. load-duration distributions


def summed_load_duration(
    distributions: Sequence[tuple[np.ndarray, np.ndarray]], n_levels: int = LDD_COMMON_LEVELS
) -> tuple[np.ndarray, np.ndarray]:
    """Sum the load-duration distributions of several jobs at common levels.

    Parameters
    ----------
    distributions : sequence of (levels, duration)
        Each job's increasing levels [channel unit] and time at or above them [s].
    n_levels : int
        Common levels, evenly spaced from the smallest to the largest level of all jobs [-].

    Returns
    -------
    levels : numpy.ndarray
        The common levels [channel unit].
    duration : numpy.ndarray
        Summed time at or above each level [s].

    Notes
    -----
    Each job's distribution is interpolated linearly between its levels; below its smallest level
    it counts its whole record, above its largest level nothing.
    """
    low = min(float(levels[0]) for levels, _ in distributions)
    high = max(float(levels[-1]) for levels, _ in distributions)
    common = np.linspace(low, high, n_levels) if high > low else np.array([low])
    total = np.zeros_like(common)
    for levels, duration in distributions:
        total += np.interp(common, levels, duration, left=float(duration[0]), right=0.0)
    return common, total


def level_at_share(levels: np.ndarray, duration: np.ndarray, share: float) -> float | None:
    """Level exceeded ``share`` of the time of a load-duration distribution [channel unit]."""
    if duration.size == 0 or duration[0] <= 0:
        return None
    target = share * float(duration[0])
    # duration decreases with level: interpolate the level on the reversed, increasing duration
    return float(np.interp(target, duration[::-1], levels[::-1]))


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
    ldd = ldd[ldd["channel"].isin(channels)]
    positions = ldd.groupby(["job_id", "channel"], sort=False).indices
    levels_all = ldd["level"].to_numpy(float)
    durations_all = ldd["duration"].to_numpy(float)

    cases_by_group: dict[tuple, dict[tuple, dict[Variant, list[JobRow]]]] = defaultdict(
        lambda: defaultdict(lambda: defaultdict(list))
    )
    for job in context.jobs:
        cases_by_group[job.figure_group][job.case][job.variant].append(job)
    ordered_groups = sorted(cases_by_group, key=lambda g: (_sort_key(g[0]), _sort_key(g[1])))

    blocks: list[Block] = [
        Note(
            "Each curve sums the time at or above each level over the done seeds of a variant, at "
            f"{LDD_COMMON_LEVELS} common levels (each job's {LDD_LEVELS}-level distribution interpolated linearly), "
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
                        index = positions.get((job.job_id, channel)) if job.done else None
                        if index is not None and len(index):
                            distributions.append((levels_all[index], durations_all[index]))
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
                [f"{channel} [{unit}]"] * len(panels),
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


# --------------------------------------------------------------------------------------------
# 5. extremes and DELs


def design_figures(context: ReportContext) -> pd.DataFrame:
    """Design figures (PSF extremes, DELs) of the load channels in comparison.parquet."""
    comparison = context.results.frames["comparison"]
    if comparison.empty:
        return comparison
    is_design = comparison["metric"].astype(str).str.startswith(DESIGN_METRIC_PREFIXES)
    return comparison[is_design & comparison["channel"].isin(load_channels(context))]


NEAR_ZERO_SHARE = 0.05
"""A baseline below this share of the largest |baseline| of its channel's extremes (for a design
max or min) or of its channel's DELs of the same m is near zero: its
relative change (e.g. a torque reversal of −1.6 kNm on a 1000 kNm shaft becoming +1.2 kNm) says
nothing about the load and is not ranked."""


def design_changes(context: ReportContext) -> pd.DataFrame:
    """:func:`design_figures` with a meaningful relative change, the largest |change| first.

    Left out: an infinite change (zero baseline) and a near-zero baseline, below
    :data:`NEAR_ZERO_SHARE` of the largest |baseline| of the same channel's extremes (max and min
    together) or DELs of the same m.
    """
    design = design_figures(context)
    if design.empty:
        return design
    change = design["relative_change"].to_numpy(float)
    magnitude = design["baseline"].abs()
    # an extreme (max or min) is measured against the channel's extremes, a DEL against its DELs
    family = design["metric"].astype(str).map(lambda metric: "extreme" if metric.startswith("extreme") else metric)
    scale = magnitude.groupby([design["channel"], family]).transform("max").to_numpy(float)
    meaningful = np.isfinite(change) & (magnitude.to_numpy(float) >= NEAR_ZERO_SHARE * scale)
    ranked = design[meaningful]
    order = np.argsort(-np.abs(ranked["relative_change"].to_numpy(float)), kind="stable")
    return ranked.iloc[order].reset_index(drop=True)


def _comparison_settings(context: ReportContext, row: dict) -> tuple:
    return tuple(
        sorted(
            (column, clean_value(row.get(column)))
            for column in context.template_columns
            if clean_value(row.get(column)) is not None
        )
    )


def worst_changes_table(context: ReportContext, limit: int) -> tuple[Table | None, str]:
    """The ``limit`` largest |relative changes| of the design figures versus the baseline, and a note."""
    design = design_changes(context)
    if design.empty:
        return None, "No support controller paired with the baseline in this campaign: no relative changes."
    not_finite = len(design_figures(context)) - len(design)
    exceeding = int((design["relative_change"] > context.threshold).sum())
    rows = []
    for row in design.head(limit).to_dict("records"):
        change = float(row["relative_change"])
        flag = "▲" if change > context.threshold else ""
        rows.append(
            (
                Cell(flag, EXCEEDS if flag else ""),
                Cell(f"{row['channel']} [{row['unit']}]"),
                Cell(metric_label(str(row["metric"]))),
                Cell(str(row["dlc"]), NOWRAP),
                Cell(str(row["gearbox"])),
                number_cell(row["event_size"]),
                Cell(context.support_label((row["controller"], _comparison_settings(context, row)))),
                number_cell(row["baseline"]),
                number_cell(row["value"]),
                change_cell(change, context.threshold),
            )
        )
    note = (
        f"{exceeding} of {len(design)} design figures exceed {format_change(context.threshold)} (▲): design max/min "
        f"with PSF and pooled DELs of the load channels ({', '.join(load_channels(context))}) over the jobs paired "
        f"with the baseline on identical wind; every channel's changes are in {result_file_name('comparison')}"
    )
    increase = design.loc[design["relative_change"].idxmax()]
    if increase["relative_change"] > 0:
        label = context.support_label((increase["controller"], _comparison_settings(context, increase.to_dict())))
        note += (
            f"; the largest increase: {increase['channel']} {metric_label(str(increase['metric']))} "
            f"{format_change(increase['relative_change'])} ({label}, "
            f"{increase['gearbox']}, {format_number(increase['event_size'])} pu)"
        )
    if not_finite:
        note += (
            f"; {not_finite} figures with a zero or near-zero baseline (below {100 * NEAR_ZERO_SHARE:g} % of the "
            "largest extreme or DEL of their channel) are not ranked"
        )
    note += "."
    header = ("", "channel", "figure", "DLC", "gearbox", "event [pu]", "controller", "baseline", "value", "change")
    caption = f"The {min(limit, len(design))} largest relative changes versus the baseline controller."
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
        _comparison_settings(context, row),
    )


def _configuration_sort_key(context: ReportContext, channel: str, configuration: tuple) -> tuple:
    dlc, gearbox, event_size, controller, settings = configuration
    return (
        channel_sort_key(channel),
        _sort_key(dlc),
        _rank(gearbox, GEARBOX_NAMES),
        _sort_key(event_size),
        context.variant_sort_key(Variant(controller, gearbox, settings)),
    )


def design_extremes_table(context: ReportContext, comparison: dict) -> Table | None:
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
        for metric in EXTREME_METRICS:
            found = comparison.get((channel, metric, dlc, gearbox, event_size, controller, settings))
            if is_baseline:
                changes.append(Cell("ref.", NUMBER))
            else:
                changes.append(change_cell(found["relative_change"] if found else None, context.threshold))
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
                Cell(f"{at_max['max_job_id']} ({format_number(at_max['wind_speed'])} m/s)", "code"),
                number_cell(at_min["design_min"]),
                changes[1],
                Cell(f"{at_min['min_job_id']} ({format_number(at_min['wind_speed'])} m/s)", "code"),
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
        f"without; Δ from {result_file_name('comparison')}, highlighted beyond ±{100 * context.threshold:g} %."
    )
    return Table(caption, header, tuple(rows), note)


def pooled_damage_equivalent_load(dels: np.ndarray, equivalent_cycles: np.ndarray, m: float) -> float:
    """DEL of several records together at their summed equivalent cycles.

    Parameters
    ----------
    dels : numpy.ndarray
        DEL of each record [channel unit].
    equivalent_cycles : numpy.ndarray
        Equivalent cycles n_eq of each record [-].
    m : float
        Wöhler exponent [-].

    Returns
    -------
    float
        ``(Σ n_eq,j DEL_j^m / Σ n_eq,j)^{1/m}`` [channel unit].
    """
    total = float(np.sum(equivalent_cycles))
    return float((np.sum(equivalent_cycles * dels**m) / total) ** (1.0 / m)) if total > 0 else float("nan")


def del_table(context: ReportContext, comparison: dict) -> Table | None:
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
        collected[(str(row["channel"]), float(row["m"]), configuration)].append((row["del"], row["n_eq"]))
        units[str(row["channel"])] = stats_units.get(row["channel"]) or context.results.channel_unit(row["channel"])
    rows = []

    def order(key):
        channel, m, configuration = key
        return (channel_sort_key(channel), m, _configuration_sort_key(context, channel, configuration)[1:])

    for channel, m, configuration in sorted(collected, key=order):
        dlc, gearbox, event_size, controller, settings = configuration
        values = np.array(collected[(channel, m, configuration)], dtype=float)
        value = pooled_damage_equivalent_load(values[:, 0], values[:, 1], m)
        found = comparison.get((channel, del_metric(m), dlc, gearbox, event_size, controller, settings))
        change = (
            Cell("ref.", NUMBER)
            if controller == BASELINE_CONTROLLER
            else change_cell(found["relative_change"] if found else None, context.threshold)
        )
        rows.append(
            (
                Cell(f"{channel} [{units[channel]}]"),
                number_cell(m, 3),
                Cell(dlc, NOWRAP),
                Cell(gearbox),
                number_cell(event_size),
                Cell(context.support_label((controller, settings))),
                Cell(str(len(values)), NUMBER),
                number_cell(value),
                change,
            )
        )
    header = ("channel", "m [-]", "DLC", "gearbox", "event [pu]", "controller", "jobs", "DEL", "Δ vs baseline")
    caption = (
        "Short-term damage-equivalent loads (1 Hz equivalent over the analysed record), pooled over the done jobs "
        "of each configuration at their summed equivalent cycles."
    )
    note = (
        f"Δ from {result_file_name('comparison')}: the pooled DELs of the jobs paired with the baseline on "
        "identical wind."
    )
    return Table(caption, header, tuple(rows), note)


def lifetime_table(context: ReportContext) -> Table | None:
    """Lifetime DELs per channel, Wöhler exponent and configuration, with the change versus the baseline."""
    lifetime = context.results.frames["lifetime"]
    if lifetime.empty:
        return None
    records = lifetime.to_dict("records")
    for row in records:
        row["_settings"] = _comparison_settings(context, row)
    baselines = [row for row in records if row["controller"] == BASELINE_CONTROLLER]

    def baseline_of(row):
        best, best_shared = None, -1
        own = dict(row["_settings"])
        for candidate in baselines:
            same = all(
                clean_value(candidate[c]) == clean_value(row[c]) for c in ("channel", "m", "gearbox", "event_size")
            )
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
            _rank(row["gearbox"], GEARBOX_NAMES),
            _sort_key(row["event_size"]),
            context.variant_sort_key(Variant(row["controller"], row["gearbox"], row["_settings"])),
        )
    )
    rows = []
    for row in records:
        if row["controller"] == BASELINE_CONTROLLER:
            change = Cell("ref.", NUMBER)
        else:
            reference = baseline_of(row)
            value = clean_value(row["lifetime_del"])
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
                number_cell(row["lifetime_del"]),
                change,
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
        "lifetime DEL",
        "Δ vs baseline",
        "N_eq [-]",
        "lifetime [year]",
        "jobs",
        "failed jobs",
    )
    caption = (
        "Lifetime damage-equivalent loads of the fatigue jobs (Weibull-weighted normal production, events per "
        "year; event rows include the normal production)."
    )
    note = "Δ against the baseline lifetime of the same gearbox and event size (template keys equal or unset)."
    return Table(caption, header, tuple(rows), note)


def loads_section(context: ReportContext, comparison: dict) -> tuple[Section, Table | None, str]:
    """Section 5: extremes with PSF and driving job, DELs, lifetime DELs, changes versus the baseline."""
    worst, worst_note = worst_changes_table(context, WORST_CHANGES_IN_REPORT)
    design = design_changes(context)
    blocks: list[Block] = [worst] if worst is not None else [Note(worst_note)]
    extremes = design_extremes_table(context, comparison)
    blocks.append(extremes if extremes is not None else Note("No extremes in this campaign (no job finished)."))
    dels = del_table(context, comparison)
    blocks.append(dels if dels is not None else Note("No DELs in this campaign (no channel with a Wöhler exponent)."))
    lifetime = lifetime_table(context)
    blocks.append(lifetime if lifetime is not None else Note("No fatigue jobs in this campaign: no lifetime DELs."))
    if design.empty:
        reading = "No support controller paired with the baseline: extremes and DELs of the campaign as they are."
    else:
        top = design.iloc[0]
        exceeding = int((design["relative_change"] > context.threshold).sum())
        settings = _comparison_settings(context, top.to_dict())
        reading = (
            f"{exceeding} of {len(design)} design load figures exceed {format_change(context.threshold)} against "
            f"the baseline; the largest change: {top['channel']} {metric_label(str(top['metric']))} "
            f"{format_change(top['relative_change'])} ({context.support_label((top['controller'], settings))}, "
            f"{top['gearbox']}, DLC {top['dlc']}, {format_number(top['event_size'])} pu)."
        )
    summary_worst, _ = worst_changes_table(context, WORST_CHANGES_IN_SUMMARY)
    return Section("loads", "Extremes and fatigue", reading, tuple(blocks)), summary_worst, worst_note


# --------------------------------------------------------------------------------------------
# 6. envelope check


def readable_envelope_key(key: str) -> str:
    """``dlc=1.2|wind_speed=15|ti=nan`` → ``dlc=1.2, wind_speed=15`` (unset parts left out)."""
    parts = [part for part in str(key or "").split("|") if part and not part.endswith("=nan")]
    return ", ".join(parts) or "–"


def envelope_counts(envelope_check: pd.DataFrame) -> dict[str, int]:
    """Figures per status: pass, fail, missing, new."""
    counts = envelope_check["status"].value_counts().to_dict()
    return {status: int(counts.get(status, 0)) for status in ENVELOPE_STATUSES}


def envelope_verdict(envelope_check: pd.DataFrame, rtol: float, baseline_name: str) -> str:
    """``Envelope check against env.parquet (rtol 2.00 %): 201 pass, 0 fail, 0 missing, 0 new → passed.``"""
    counts = envelope_counts(envelope_check)
    summary = ", ".join(f"{count} {status}" for status, count in counts.items())
    verdict = "FAILED" if check_failed(envelope_check) else "passed"
    return f"Envelope check against {baseline_name} (rtol {100 * rtol:.2f} %): {summary} → {verdict}."


def envelope_table(envelope_check: pd.DataFrame, limit: int, only_offenders: bool) -> Table | None:
    """The worst figures of an envelope check (all statuses, or only fail and missing)."""
    rows_frame = envelope_check
    if only_offenders:
        rows_frame = envelope_check[envelope_check["status"].isin(FAILING_STATUSES)]
    if rows_frame.empty:
        return None
    rows = []
    for row in rows_frame.head(limit).to_dict("records"):
        offending = row["status"] in FAILING_STATUSES
        rows.append(
            (
                Cell(str(row["status"]), EXCEEDS if offending else ""),
                Cell(str(row["kind"])),
                Cell(f"{row['channel']} [{clean_value(row.get('unit')) or '-'}]"),
                Cell(readable_envelope_key(row["key"])),
                number_cell(row["baseline"]),
                number_cell(row["value"]),
                Cell(format_change(row["relative_change"]), f"{NUMBER} {EXCEEDS}" if offending else NUMBER),
            )
        )
    note = f"{len(rows_frame) - len(rows)} more not shown." if len(rows_frame) > len(rows) else ""
    header = ("status", "kind", "channel", "group", "envelope", "now", "change")
    caption = (
        "Figures outside tolerance (or missing), worst first."
        if only_offenders
        else "The largest relative changes against the envelope (all within tolerance)."
    )
    return Table(caption, header, tuple(rows), note)


def envelope_section(envelope_check: pd.DataFrame | None, rtol: float, baseline_name: str | None) -> Section:
    """Section 6: the envelope check of ``dlc check`` when ``--baseline`` is given."""
    title = "Envelope check"
    if envelope_check is None:
        return Section(
            "envelope",
            title,
            "No envelope given: run `dlc report OUTDIR --baseline envelope.parquet` with an envelope from "
            "`dlc envelope` to check this campaign against it.",
        )
    verdict = envelope_verdict(envelope_check, rtol, baseline_name or "the envelope")
    counts = envelope_counts(envelope_check)
    blocks: list[Block] = [
        Table(
            "Figures per status (fail and missing fail the check; new is informative).",
            ("status", "figures"),
            tuple(
                (Cell(status, EXCEEDS if status in FAILING_STATUSES and count else ""), Cell(str(count), NUMBER))
                for status, count in counts.items()
            ),
            compact=True,
        ),
        Note(
            "The same comparison as `dlc check`: the campaign's design extremes (max and min, with PSF) and lifetime "
            "DELs against the frozen envelope."
        ),
    ]
    offenders = envelope_table(envelope_check, ENVELOPE_ROWS_IN_REPORT, only_offenders=True)
    largest = envelope_table(envelope_check, ENVELOPE_ROWS_IN_SUMMARY, only_offenders=False)
    if offenders is not None:
        blocks.append(offenders)
    elif largest is not None:
        blocks.append(largest)
    return Section("envelope", title, verdict, tuple(blocks))


# --------------------------------------------------------------------------------------------
# the report


def build_report(
    results: CampaignResults,
    *,
    threshold: float = 0.05,
    envelope_check: pd.DataFrame | None = None,
    rtol: float = 0.02,
    baseline_name: str | None = None,
) -> Report:
    """All sections of the report and the Markdown summary's content.

    Parameters
    ----------
    results : CampaignResults
        The campaign tables and representative series [-].
    threshold : float
        Relative change versus the baseline controller above which a figure is highlighted [-].
    envelope_check : pandas.DataFrame or None
        Output of :func:`dlcrunner.post.envelope.compare_envelopes`, None without ``--baseline`` [-].
    rtol : float
        Tolerance the envelope check used [-].
    baseline_name : str or None
        Name of the envelope file, for the verdict [-].
    """
    context = ReportContext(results, threshold)
    comparison = _comparison_index(context)
    frequency, headlines = frequency_section(context)
    loads, summary_worst, worst_note = loads_section(context, comparison)
    sections = (
        campaign_section(context),
        frequency,
        event_section(context),
        load_duration_section(context),
        loads,
        envelope_section(envelope_check, rtol, baseline_name),
    )
    metadata = results.metadata
    turbine = metadata.get("turbine", "unknown turbine")
    tables = ", ".join(metadata.get("tables") or []) or "unknown tables"
    title = f"dlc report: {turbine}, {tables}"
    subtitle = f"Campaign folder {results.outdir} · dlcrunner {metadata.get('dlcrunner_version', 'unknown')}"
    summary = Summary(
        title=title,
        campaign_line=campaign_line(context),
        failed_jobs=_failed_jobs_table(context, "Failed jobs"),
        worst_changes=summary_worst,
        worst_changes_note=worst_note,
        kpi_headline=kpi_headline_table(context, headlines) if headlines else None,
        envelope_verdict=envelope_verdict(envelope_check, rtol, baseline_name or "the envelope")
        if envelope_check is not None
        else None,
        envelope_offenders=envelope_table(envelope_check, ENVELOPE_ROWS_IN_SUMMARY, only_offenders=True)
        if envelope_check is not None
        else None,
    )
    return Report(title, subtitle, sections, summary)
