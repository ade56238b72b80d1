"""Values, sort keys and formatting of the report's cells (no campaign, no files)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
import pandas as pd

from dlcrunner.channels import CHANNEL_BY_NAME, CHANNEL_INDEX, CHANNELS
from dlcrunner.report.document import EXCEEDS, NUMBER, RELIEF, Cell
from dlcrunner.results import DEL_METRIC, DEL_METRIC_PREFIX

REASON_IN_FIGURE = 70  # [characters] of a failure reason written into a plot

MILLI = 1000.0
"""mHz per Hz (and mHz/s per Hz/s) for the report's frequency figures [-]."""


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


def sort_key(value: Any) -> tuple:
    """Sort key of a cell value: numbers in increasing order, then text, missing values last."""
    value = clean_value(value)
    if value is None:
        return (2, 0.0, "")
    if isinstance(value, bool | int | float):
        return (0, float(value), "")
    return (1, 0.0, str(value))


def rank(name: str, order: Sequence[str]) -> tuple:
    """Sort key of a name in its usual ``order`` (controllers, gearboxes); unknown names after it, by name."""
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


def format_paired_change(row: dict | None) -> str:
    """A comparison row's change as the report quotes it: the paired mean with its interval.

    ``+3.2 % [−0.4, +6.8]`` (the mean of the seeds' relative changes with its 90 % Student-t interval)
    where the row has one; below the near-zero floor the mean increment in the channel's unit,
    ``+2.05 kNm [+1.1, +3.0]``, never a percentage; for a design extreme (one figure of all seeds) its
    relative change, or its absolute change below the floor. "–" without a row.
    """
    if row is None:
        return "–"
    unit = str(row.get("unit") or "")
    interval = ""
    mean = clean_value(row.get("paired_mean_change"))
    if mean is not None:
        low, high = clean_value(row.get("paired_ci_low")), clean_value(row.get("paired_ci_high"))
        if low is not None and high is not None:
            interval = f" [{100.0 * low:+.1f}, {100.0 * high:+.1f}]"
        return format_change(mean) + interval
    increment = clean_value(row.get("paired_mean_increment"))
    if increment is not None:
        low, high = clean_value(row.get("paired_increment_ci_low")), clean_value(row.get("paired_increment_ci_high"))
        if low is not None and high is not None:
            interval = f" [{low:+.3g}, {high:+.3g}]"
        return f"{increment:+.3g} {unit}{interval}"
    relative = clean_value(row.get("relative_change"))
    if relative is not None:
        return format_change(relative)
    absolute = clean_value(row.get("absolute_change"))
    return "–" if absolute is None else f"{absolute:+.3g} {unit}"


def paired_change(row: dict | None) -> float | None:
    """The relative change a comparison row is judged by: the paired mean, else the pooled figures' change;
    None below the near-zero floor or without a row [-]."""
    if row is None:
        return None
    mean = clean_value(row.get("paired_mean_change"))
    if mean is not None or clean_value(row.get("paired_mean_increment")) is not None:
        return mean
    return clean_value(row.get("relative_change"))


def comparison_cell(row: dict | None, threshold: float) -> Cell:
    """Cell of :func:`format_paired_change`, classed as :func:`change_cell` by :func:`paired_change`."""
    css = change_cell(paired_change(row), threshold).css_class
    return Cell(format_paired_change(row), css)


def number_cell(value: Any, digits: int = 4) -> Cell:
    """Right-aligned cell of a number."""
    return Cell(format_number(value, digits), NUMBER)


def short_reason(error: str, limit: int = REASON_IN_FIGURE) -> str:
    """First line of a failure reason, cut to ``limit`` characters."""
    line = (str(error or "no reason recorded").strip().splitlines() or ["no reason recorded"])[0]
    return line if len(line) <= limit else line[: limit - 1] + "…"


def metric_label(metric: str, wohler_exponent: float | None = None) -> str:
    """Reader's name of a comparison metric: ``del`` at m 4 → ``DEL m=4``, ``extreme_max`` → ``design max``."""
    if metric == DEL_METRIC:
        return f"DEL m={wohler_exponent:g}"
    if metric.startswith(DEL_METRIC_PREFIX):
        return f"DEL m={metric[len(DEL_METRIC_PREFIX) :]}"
    names = {"extreme_max": "design max", "extreme_min": "design min", "largest_max": "max", "smallest_min": "min"}
    return names.get(metric, metric)


def channel_sort_key(channel: str) -> tuple:
    """Glossary order, then unknown channels by name."""
    return (CHANNEL_INDEX.get(channel, len(CHANNEL_INDEX)), channel)


CHANNEL_LABELS = {channel.name: channel.label for channel in CHANNELS}
"""Short reader's names of the glossary channels (:mod:`dlcrunner.channels`) for axis labels and tables."""


def channel_label(channel: str, unit: str | None = None) -> str:
    """``LSS torque [kNm]``: the channel's short name, else its glossary description, else its name, and the unit.

    Parameters
    ----------
    channel : str
        Glossary channel name [-].
    unit : str or None
        Unit to show; None takes the glossary's [-].
    """
    glossary = CHANNEL_BY_NAME.get(channel)
    name = CHANNEL_LABELS.get(channel) or (glossary.description if glossary else channel)
    unit = unit if unit is not None else (glossary.unit if glossary else "-")
    return f"{name} [{unit}]"
