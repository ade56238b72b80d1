"""Cells of a load-case table: where they are, and how their text becomes values.

A :class:`Cell` knows its ``file:line:column``, so every parser here raises an
:class:`~dlcrunner.errors.InputError` that names the place, shows the bad text and says what is
allowed. List cells are ``;``-separated; number lists may hold ranges ``start:step:stop`` (stop
included within :data:`RANGE_TOLERANCE`). The table format is described in
:mod:`dlcrunner.campaign.tables`.
"""

from __future__ import annotations

import dataclasses
import decimal
import json
import math
import re
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from dlcrunner.campaign.jobs import EventTimeSpread
from dlcrunner.config.case import SimulationCase
from dlcrunner.config.overrides import parse_value
from dlcrunner.errors import InputError

__all__ = [
    "MAXIMUM_RANGE_VALUES",
    "RANGE_TOLERANCE",
    "Cell",
    "check_case_bounds",
    "check_distinct",
    "parse_integer",
    "parse_name_list",
    "parse_number",
    "parse_number_list",
    "parse_probability",
    "parse_template_value",
    "single_value",
    "split_items",
]

RANGE_TOLERANCE = 1e-9  # [same unit as the range] a stop this close to the grid is included
MAXIMUM_RANGE_VALUES = 10_000  # [-] guards against a mistyped step such as 4:0.0001:24

_PROBABILITY_PER_YEAR = re.compile(r"^(?P<count>[^/]+?)\s*/\s*year$")


@dataclass(frozen=True)
class Cell:
    """One cell of a row, with its location for messages."""

    path: str
    line: int
    column: str
    text: str

    @property
    def where(self) -> str:
        """``file:line:column`` of the cell, for messages."""
        return f"{self.path}:{self.line}:{self.column}"

    def error(self, message: str) -> InputError:
        """An :class:`InputError` at this cell showing its text, then ``message``."""
        return InputError(self.where, "", f"{self.text!r}: {message}")


def split_items(cell: Cell) -> list[str]:
    """The ``;``-separated items of a list cell."""
    items = [item.strip() for item in cell.text.split(";")]
    if any(not item for item in items):
        raise cell.error("empty item in the list; write values separated by ';', e.g. 4;6;8")
    return items


def single_value(cell: Cell) -> str:
    """The text of a cell that takes one value (no ``;`` list)."""
    if ";" in cell.text:
        raise cell.error(f"column {cell.column!r} takes one value, not a list")
    return cell.text


def parse_number(cell: Cell, text: str) -> float:
    """``text`` (the cell's or one item of it) as a finite float [unit of the column]."""
    try:
        value = float(text)
    except ValueError:
        raise cell.error(f"{text!r} is not a number") from None
    if not math.isfinite(value):
        raise cell.error(f"{text!r} is not a finite number")
    return value


def _parse_decimal(cell: Cell, text: str) -> decimal.Decimal:
    """One part of a range as an exact finite decimal [unit of the column]."""
    try:
        value = decimal.Decimal(text)
    except decimal.InvalidOperation:
        raise cell.error(f"{text!r} is not a number in the range start:step:stop") from None
    if not value.is_finite():
        raise cell.error(f"{text!r} is not a finite number in the range start:step:stop")
    return value


def _parse_range(cell: Cell, text: str) -> list[float]:
    """Values of ``start:step:stop``, stop included when within 1e-9 of the grid."""
    parts = [part.strip() for part in text.split(":")]
    if len(parts) != 3:
        raise cell.error("a range is start:step:stop, e.g. 4:2:24")
    start, step, stop = (_parse_decimal(cell, part) for part in parts)
    if step <= 0:
        raise cell.error(f"bad range: step {step} must be > 0 (start:step:stop, e.g. 4:2:24)")
    if stop < start:
        raise cell.error(f"bad range: stop {stop} is below start {start} (start:step:stop, e.g. 4:2:24)")
    last_index = int(((stop - start + decimal.Decimal(RANGE_TOLERANCE)) / step).to_integral_value(decimal.ROUND_FLOOR))
    if last_index + 1 > MAXIMUM_RANGE_VALUES:
        raise cell.error(f"the range has {last_index + 1} values; at most {MAXIMUM_RANGE_VALUES} are allowed")
    return [float(start + index * step) for index in range(last_index + 1)]


def parse_number_list(cell: Cell, *, allow_range: bool) -> list[float]:
    """The distinct numbers of a list cell, ranges expanded when ``allow_range`` [unit of the column]."""
    values: list[float] = []
    for item in split_items(cell):
        if allow_range and ":" in item:
            values.extend(_parse_range(cell, item))
        else:
            values.append(parse_number(cell, item))
    check_distinct(cell, values)
    return values


def parse_event_time_spread(cell: Cell):
    """The event-time spread of an ``event_time`` cell: ``low..high`` or a list ``a;b;c``; None for one value.

    Returns
    -------
    EventTimeSpread or None
        The spread the row's seeds draw their event times from (:class:`dlcrunner.campaign.jobs.EventTimeSpread`) [s].
    """
    text = cell.text.strip()
    if ".." in text:
        if ";" in text:
            raise cell.error("an event-time spread is one range low..high or a list a;b;c, not both")
        parts = [part.strip() for part in text.split("..")]
        if len(parts) != 2:
            raise cell.error(f"{text!r}: an event-time range is low..high, e.g. 50..70")
        low, high = (parse_number(cell, part) for part in parts)
        if not low < high:
            raise cell.error(f"{text!r}: the event-time range low..high needs low < high")
        return EventTimeSpread(low, high)
    if ";" in text:
        values = [parse_number(cell, item) for item in split_items(cell)]
        check_distinct(cell, values)
        return EventTimeSpread(min(values), max(values), tuple(values))
    return None


def check_distinct(cell: Cell, values: Sequence[Any]) -> None:
    """Raise when a value of a list cell is listed twice."""
    seen: list[Any] = []
    for value in values:
        if value in seen:
            raise cell.error(f"value {value!r} is listed twice; each value of a list must be different")
        seen.append(value)


def check_case_bounds(cell: Cell, field_name: str, value: float) -> None:
    """Check ``value`` against the bounds of a :class:`SimulationCase` field."""
    meta = {field.name: field.metadata for field in dataclasses.fields(SimulationCase)}[field_name]
    unit = meta.get("unit", "")
    unit_text = f" {unit}" if unit and unit != "-" else ""
    low, high = meta.get("minimum"), meta.get("maximum")
    allowed = []
    if low is not None:
        allowed.append(f"{'>' if meta.get('exclusive_minimum') else '>='} {low}{unit_text}")
    if high is not None:
        allowed.append(f"<= {high}{unit_text}")
    too_low = low is not None and (value <= low if meta.get("exclusive_minimum") else value < low)
    too_high = high is not None and value > high
    if too_low or too_high:
        raise cell.error(f"{value!r} is out of range; {cell.column} must be " + " and ".join(allowed))


def parse_name_list(cell: Cell, choices: Sequence[str]) -> list[str]:
    """The distinct names of a list cell, each one of ``choices``."""
    names = split_items(cell)
    for name in names:
        if name not in choices:
            raise cell.error(f"{name!r} is not allowed; allowed: {', '.join(choices)}")
    check_distinct(cell, names)
    return names


def parse_integer(cell: Cell) -> int:
    """A whole number, written as ``3`` or ``3.0``."""
    text = single_value(cell)
    try:
        value = int(text)
    except ValueError:
        number = parse_number(cell, text)
        if not number.is_integer():
            raise cell.error(f"{text!r} is not a whole number") from None
        value = int(number)
    return value


def parse_probability(cell: Cell) -> tuple[float, bool]:
    """``(value, events_per_year)`` of a probability cell."""
    text = single_value(cell)
    match = _PROBABILITY_PER_YEAR.match(text)
    if match:
        count = parse_number(cell, match.group("count"))
        if count <= 0:
            raise cell.error(f"{count!r} events per year must be > 0")
        return count, True
    if "/" in text:
        raise cell.error(
            "expected a share of the lifetime in (0, 1] such as 0.975, or events per year n/year such as 2/year"
        )
    share = parse_number(cell, text)
    if not 0 < share <= 1:
        raise cell.error(
            f"{share!r} is not a share of the lifetime in (0, 1]; write events per year as n/year, e.g. 2/year"
        )
    return share, False


def parse_template_value(cell: Cell, type_name: str, text: str) -> Any:
    """Parse one value of a template-key column like ``--set`` and check its type."""
    try:
        value = parse_value(text)
    except ValueError as error:  # nested too deeply
        raise cell.error(str(error)) from None
    base_type = type_name.removesuffix(" (optional)")
    if base_type.startswith("list of "):
        element_type = base_type.removeprefix("list of ")
        if not isinstance(value, list):
            raise cell.error(f"{text!r} is not a list; write a {base_type} as [a, b, c] in quotes")
        return [_parse_template_scalar(cell, element_type, item, text) for item in value]
    if base_type in ("number", "integer", "true/false", "string"):
        return _parse_template_scalar(cell, base_type, value, text)
    try:
        json.dumps(value)
    except (TypeError, ValueError):
        raise cell.error(f"{text!r} is not a number, string, true/false, list or table") from None
    return value


def _parse_template_scalar(cell: Cell, type_name: str, value: Any, text: str) -> Any:
    """Check one parsed value against a scalar type name of the schema (number: float, integer: int)."""
    expected = f"expected a {type_name} for {cell.column}"
    if type_name == "number":
        if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
            raise cell.error(f"{text!r} is not a finite number; {expected}")
        return float(value)
    if type_name == "integer":
        if isinstance(value, float) and value.is_integer():
            return int(value)
        if isinstance(value, bool) or not isinstance(value, int):
            raise cell.error(f"{text!r} is not a whole number; {expected}")
        return value
    if type_name == "true/false":
        if not isinstance(value, bool):
            raise cell.error(f"{text!r} is not true or false; {expected}")
        return value
    if type_name == "string":
        if not isinstance(value, str):
            raise cell.error(f'{text!r} is not text; {expected} (quote it, e.g. "B")')
        return value
    return value
