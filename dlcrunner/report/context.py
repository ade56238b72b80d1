"""The report's context: the campaign's jobs with the keys, labels and styles every section uses.

Vocabulary: a *variant* is what a line in a plot stands for, a controller on a gearbox model with
a set of template keys (``control.inertial.H_wt = 6``); a *case* is the wind (wind speed, and ti
and event time where present) a panel shows; a *figure group* is a DLC and an event size. The
seeds of a variant in a case are its jobs.
"""

from __future__ import annotations

import functools
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

from dlcrunner.config import CONTROLLER_NAMES, GEARBOX_NAMES
from dlcrunner.post.comparison import pair_with_baseline
from dlcrunner.post.variants import BASELINE_CONTROLLER, EVENT_TIME_SPREAD, template_key_columns
from dlcrunner.report import figures
from dlcrunner.report.data import CampaignResults
from dlcrunner.report.formatting import clean_value, format_number, rank, short_reason, sort_key
from dlcrunner.results import metric_key

TOWER_TOP_SIDE_MOMENT = "tower_top_side_moment"
"""Channel of the tower-top side-to-side moment; plotted and analysed as soon as a campaign has it."""

CASE_COLUMNS = ("wind_speed", "ti", "event_time")
"""Job columns that define the wind and event a panel shows."""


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
class TradeOff:
    """Benefit and cost of one support setting on one gearbox model at one wind speed.

    Parameters
    ----------
    figure_group : tuple
        ``(dlc, event_size)`` [-, pu].
    wind_speed : float
        Mean wind speed [m/s].
    variant : Variant
        Controller, gearbox, template keys [-].
    n_pairs : int
        Support jobs paired with their same-seed baseline [-].
    benefit : dict
        Mean over the pairs of each figure of ``paired_kpi.parquet`` [its unit].
    cost : dict
        Relative changes of the LSS torque against the baseline [-]: ``event_max``, ``run_max``,
        ``event_del`` (the paired means over the seeds of ``comparison.parquet``), ``lifetime_del``
        (None when the campaign has no such figure); ``pulse``, the mean over the pairs of the LSS
        torque's peak increment of ``paired_loads.parquet`` [channel unit].
    cost_rows : dict
        The ``comparison.parquet`` rows behind ``event_max``, ``run_max`` and ``event_del`` (None where
        missing), for their intervals [-].
    """

    figure_group: tuple
    wind_speed: float
    variant: Variant
    n_pairs: int
    benefit: dict
    cost: dict
    cost_rows: dict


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

    Besides the tables of ``results`` it holds what several sections look up: the jobs as
    :class:`JobRow`, the baseline job of each paired job, the controllers, gearboxes and template
    keys in their report order, and the rows of ``comparison.parquet`` by their key.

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
        if EVENT_TIME_SPREAD in jobs.columns:  # the seeds drawn over an event-time spread are one case
            self.case_columns = [EVENT_TIME_SPREAD if c == "event_time" else c for c in self.case_columns]
        records = jobs.to_dict("records")
        self.jobs = [self._job_row(record) for record in records]
        self.job_by_id = {job.job_id: job for job in self.jobs}
        self.controllers = sorted(
            {job.variant.controller for job in self.jobs}, key=lambda c: rank(c, CONTROLLER_NAMES)
        )
        self.gearboxes = sorted({job.variant.gearbox for job in self.jobs}, key=lambda g: rank(g, GEARBOX_NAMES))
        settings = {job.variant.settings for job in self.jobs if job.variant.settings}
        self.settings_order = sorted(settings, key=lambda s: [(k, sort_key(v)) for k, v in s])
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
        settings = self.settings_of(record)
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

    def settings_of(self, row: dict) -> tuple:
        """Template keys a row of a campaign table sets, ``((dotted key, value), …)`` sorted, unset keys left out.

        Parameters
        ----------
        row : dict
            A row of ``jobs``, ``extremes``, ``lifetime`` or ``comparison`` [column units].
        """
        return tuple(
            sorted(
                (column, clean_value(row.get(column)))
                for column in self.template_columns
                if clean_value(row.get(column)) is not None
            )
        )

    def _baseline_pairs(self) -> dict[str, str]:
        try:
            pairs = pair_with_baseline(self.results.jobs)
        except (ValueError, KeyError):
            return {}
        return dict(zip(pairs["job_id"].astype(str), pairs["baseline_job_id"].astype(str), strict=True))

    @functools.cached_property
    def comparison_rows(self) -> dict[tuple, dict]:
        """Rows of ``comparison.parquet`` by (channel, metric key, dlc, wind_speed, gearbox, event_size,
        controller, settings, window): one wind speed each, as the table has them; the metric key is
        :func:`dlcrunner.results.metric_key` (``del_m4``), window ``"run"`` or ``"event"``."""
        index = {}
        for row in self.results.frames["comparison"].to_dict("records"):
            key = (
                row["channel"],
                metric_key(row["metric"], row.get("m")),
                str(row["dlc"]),
                float(row["wind_speed"]),
                row["gearbox"],
                float(row["event_size"]),
                row["controller"],
                self.settings_of(row),
                str(row.get("window", "run")),
            )
            index[key] = row
        return index

    # ---- keys and labels

    def variant_sort_key(self, variant: Variant) -> tuple:
        """Baseline first, then the controllers in their usual order; no template keys first."""
        settings_rank = self.settings_order.index(variant.settings) + 1 if variant.settings else 0
        return (
            rank(variant.controller, CONTROLLER_NAMES),
            settings_rank,
            rank(variant.gearbox, GEARBOX_NAMES),
        )

    def case_sort_key(self, case: tuple) -> tuple:
        """Wind speed, ti, event time in increasing order; missing values last."""
        return tuple(sort_key(value) for value in case)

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
        spread = str(values.get(EVENT_TIME_SPREAD, ""))
        if EVENT_TIME_SPREAD in self.varying_case_columns or ".." in spread or ";" in spread:
            parts.append(f"event at {spread} s")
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
