"""IEC-style load-case tables: CSV files that expand into a matrix of simulation jobs.

A table is a comma-separated file with one header line and one row per load-case family.
Lines whose first non-blank character is ``#`` are comments and may appear anywhere; blank lines
(and rows whose cells are all empty, as spreadsheets write them) are ignored. Each line is one row:
a quoted cell may hold commas but not line breaks, so the line number of every row is the one a
user sees in an editor.

Columns (header names exact, any order):

================== ======== ====================================================================
column             default  meaning
================== ======== ====================================================================
dlc                required load-case family, e.g. ``1.2`` or ``1.2-FS`` (text)
wind_speed         required hub-height mean wind speeds [m/s]: ``4;6;8`` or ``start:step:stop``
seeds              required number of turbulence seeds per case (integer >= 1)
duration           required simulated time [s], transient included
analysis           required ``fatigue`` or ``ultimate``
description        ``""``   free text, not part of the job identity
turbulence_class   (none)   IEC 61400-1 NTM category ``A+``, ``A``, ``B`` or ``C``: ti = σ1(V)/V
ti                 (none)   explicit turbulence intensities [-] (list); not with turbulence_class
event_size         ``0``    generation lost [pu of the system base] (list)
event_time         ``60``   time of the generation loss [s], < duration when the row has an event
                            or gives it; a spread ``low..high`` (each seed draws its time, uniform)
                            or a list ``a;b;c`` (seed k takes the k-th, cycling): not an axis, the
                            event's phase against the turbulence
                            (:class:`~dlcrunner.campaign.jobs.EventTimeSpread`)
controller         baseline frequency-support controllers (list)
gearbox            ``2dof`` drivetrain models (list)
transient          ``0``    initial time discarded in post-processing [s], < duration and
                            < event_time when the row has an event
psf                ``1.0``  partial safety factor for loads [-], > 0
probability        ``1.0``  share of the lifetime in (0, 1], or events per year ``n/year``,
                            n × duration <= one year (365 d)
section.key        (none)   any dotted template key (``control.inertial.H_wt``, ``grid.M``): sets
                            that parameter for the row's jobs, parsed like ``--set`` (list);
                            of ``fatigue.*`` only ``fatigue.wohler_exponents.*`` (the lifetime
                            assumptions are one per campaign: ``--set``)
================== ======== ====================================================================

With neither ``ti`` nor ``turbulence_class`` the jobs get ``ti = None``: the runner then uses the
normal turbulence model of the template's own class. A list cell (``;``-separated; ``wind_speed``,
``ti`` and ``event_size`` also accept a range ``start:step:stop``, stop included within 1e-9)
expands as a Cartesian product, in this order: wind speed × seed index × ti × event size ×
controller × gearbox × each template-key column in header order. An empty cell means "the
default" (template-key columns: "not set").

A run (all tables together) gives at most :data:`MAX_JOBS` jobs unless the caller raises the limit;
the count is the product of each row's list lengths, taken before any job is built.

The seeds and the ids of the jobs are described in :mod:`dlcrunner.campaign.jobs`; cells are
parsed by :mod:`dlcrunner.campaign.table_cells`.
"""

from __future__ import annotations

import csv
import difflib
from collections.abc import Iterable, Mapping
from os import PathLike
from pathlib import Path
from typing import Any

# Job, jobs_frame, turbulence_seed and the constants below were defined here before the split;
# they stay importable from this module (runner, aggregate, cli and benchmarks import them).
from dlcrunner.campaign.jobs import JOB_ID_LENGTH as JOB_ID_LENGTH
from dlcrunner.campaign.jobs import MAX_JOBS as MAX_JOBS
from dlcrunner.campaign.jobs import SEED_LIMIT as SEED_LIMIT
from dlcrunner.campaign.jobs import (
    Job,
    LoadCaseRow,
    check_unique_ids,
    expand_row,
    jobs_frame,
    row_job_count,
    turbulence_seed,
)
from dlcrunner.campaign.table_cells import MAXIMUM_RANGE_VALUES as MAXIMUM_RANGE_VALUES
from dlcrunner.campaign.table_cells import RANGE_TOLERANCE as RANGE_TOLERANCE
from dlcrunner.campaign.table_cells import (
    Cell,
    check_case_bounds,
    check_distinct,
    parse_event_time_spread,
    parse_integer,
    parse_name_list,
    parse_number,
    parse_number_list,
    parse_probability,
    parse_template_value,
    single_value,
    split_items,
)
from dlcrunner.config.case import CONTROLLER_NAMES, GEARBOX_NAMES, case_default
from dlcrunner.config.fields import TABLE_OF, describe
from dlcrunner.config.turbine import Turbine
from dlcrunner.errors import InputError
from dlcrunner.io.paths import path_text as text_of_path
from dlcrunner.post.lifetime import SECONDS_PER_YEAR
from dlcrunner.wind import TURBULENCE_CLASSES

__all__ = [
    "ANALYSIS_TYPES",
    "OPTIONAL_COLUMNS",
    "REQUIRED_COLUMNS",
    "Job",
    "expand_tables",
    "jobs_frame",
    "read_table",
    "turbulence_seed",
]

REQUIRED_COLUMNS = ("dlc", "wind_speed", "seeds", "duration", "analysis")
"""Columns every table must have."""

OPTIONAL_COLUMNS = (
    "description",
    "turbulence_class",
    "ti",
    "event_size",
    "event_time",
    "controller",
    "gearbox",
    "transient",
    "psf",
    "probability",
)
"""Columns with a default; any dotted template key is allowed as well."""

MAX_TABLE_BYTES = 64 * 2**20
"""Largest table file read [B]: far above any table of :data:`MAX_JOBS` rows, far below a file that
would take minutes to split (a 2 GB file of zeros gave no answer in 120 s)."""

CAMPAIGN_WIDE_SECTION = "fatigue"
"""Template section of the lifetime assumptions: one per campaign (``--set``), not a table column."""

PER_ROW_FATIGUE_KEY = "fatigue.wohler_exponents"
"""The fatigue key a table may set per row: each job's DELs use its own exponents."""

ANALYSIS_TYPES = ("fatigue", "ultimate")
"""Allowed values of the ``analysis`` column."""

DEFAULT_EVENT_TIME = case_default("event_time")  # [s]
DEFAULT_CONTROLLER = case_default("controller")
DEFAULT_GEARBOX = case_default("gearbox")


def read_table(path: str | PathLike[str], *, max_jobs: int = MAX_JOBS) -> list[Job]:
    """Read one load-case table and expand it into jobs.

    Parameters
    ----------
    path : str or path-like
        The CSV table [-].
    max_jobs : int
        Jobs the table may give at the most (:data:`MAX_JOBS` by default) [-].

    Returns
    -------
    list of Job
        In row order, each row's jobs in the product order of the module documentation.

    Raises
    ------
    InputError
        For any bad table: the message starts with ``file:line:column`` (``file:line`` for an
        error of a whole row, such as too many cells), shows the bad value and says what is
        allowed. Two jobs with the same ``job_id`` are an error naming both rows; so is a row
        that takes the count of jobs above ``max_jobs`` (counted before any job is built).
    """
    return _expand_rows(_table_rows(path), max_jobs)


def expand_tables(paths: Iterable[str | PathLike[str]], *, max_jobs: int = MAX_JOBS) -> list[Job]:
    """Read several load-case tables into one job list.

    Parameters
    ----------
    paths : iterable of str or path-like
        The CSV tables [-].
    max_jobs : int
        Jobs all the tables together may give at the most (:data:`MAX_JOBS` by default) [-].

    Returns
    -------
    list of Job
        In file order, then row order.

    Raises
    ------
    InputError
        For a bad table (see :func:`read_table`), when two rows (of any files) give a job
        with the same ``job_id`` (the message names both rows), or when the jobs of all tables
        would be more than ``max_jobs`` (the message names the row that crosses the limit).
    """
    rows: list[LoadCaseRow] = []
    for path in paths:
        rows.extend(_table_rows(path))
    return _expand_rows(rows, max_jobs)


def _table_rows(path: str | PathLike[str]) -> list[LoadCaseRow]:
    """The validated rows of one table, not yet expanded."""
    path_text = text_of_path(path)
    try:
        size = Path(path).stat().st_size
        if size > MAX_TABLE_BYTES:
            raise InputError(
                path_text,
                "",
                f"{size} bytes: a load-case table is at most {MAX_TABLE_BYTES} bytes "
                f"({MAX_TABLE_BYTES // 2**20} MiB, {MAX_JOBS} rows of 600 characters); is this a table?",
            )
        data = Path(path).read_bytes()
    except OSError as error:
        raise InputError(path_text, "", f"cannot read the table: {error.strerror or error}") from error
    nul = data.find(b"\x00")
    if nul >= 0:
        line = data.count(b"\n", 0, nul) + 1
        column = nul - (data.rfind(b"\n", 0, nul) + 1) + 1
        raise InputError(f"{path_text}:{line}", "", f"a NUL byte at character {column}: a binary file, not a CSV table")
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        line = data.count(b"\n", 0, error.start) + 1
        column = error.start - (data.rfind(b"\n", 0, error.start) + 1) + 1
        raise InputError(
            f"{path_text}:{line}",
            "",
            f"not UTF-8 text: byte 0x{data[error.start]:02x} at character {column} ({error.reason}); "
            "save the table as UTF-8 (a spreadsheet's 'CSV UTF-8')",
        ) from None
    header, header_line, rows = _split_lines(path_text, text)
    columns = _check_header(path_text, header_line, header)
    if not rows:
        raise InputError(f"{path_text}:{header_line}", "", "the table has a header but no load-case rows (empty table)")
    return [_parse_row(path_text, line_number, columns, cells) for line_number, cells in rows]


def _expand_rows(rows: list[LoadCaseRow], max_jobs: int) -> list[Job]:
    """The jobs of ``rows``, refused before any is built when there would be more than ``max_jobs``."""
    counted = 0
    for row in rows:
        count = row_job_count(row)
        counted += count
        if counted > max_jobs:
            before = f" ({counted} jobs with the rows before it)" if counted != count else ""
            raise InputError(
                row.source,
                "",
                f"the row expands to {count} jobs{before}; at most {max_jobs} jobs per run are allowed "
                "(the product of the row's list lengths: check its seeds and lists, or raise the limit "
                "with --max-jobs N)",
            )
    jobs: list[Job] = []
    for row in rows:
        jobs.extend(expand_row(row))
    check_unique_ids(jobs)
    return jobs


# --------------------------------------------------------------------------------------------
# Reading lines and the header


def _split_lines(path: str, text: str) -> tuple[list[str], int, list[tuple[int, list[str]]]]:
    """Header cells, header line number and ``(line number, cells)`` of every data row."""
    header: list[str] | None = None
    header_line = 0
    rows: list[tuple[int, list[str]]] = []
    last_line = 0
    for line_number, line in enumerate(text.splitlines(), start=1):
        last_line = line_number
        stripped = line.strip()
        if not stripped or stripped.startswith("#"):
            continue
        opened = unterminated_quote(line)
        if opened is not None:
            cell = opened + 1
            name = header[opened] if header is not None and opened < len(header) else f"cell {cell}"
            raise InputError(
                f"{path}:{line_number}:{name}",
                "",
                f"unterminated quote: the quoted cell {cell} is not closed on this line "
                '(a quoted cell may hold commas but no line break; a quote inside it is written "")',
            )
        try:
            cells = [cell.strip() for cell in next(csv.reader([line], skipinitialspace=True))]
        except csv.Error as error:
            raise InputError(f"{path}:{line_number}", "", f"cannot split the line into cells: {error}") from error
        if not any(cells):
            continue
        if header is None:
            header, header_line = cells, line_number
        else:
            rows.append((line_number, cells))
    if header is None:
        raise InputError(
            f"{path}:{max(last_line, 1)}",
            "",
            "empty table: no header line; expected a comma-separated header with at least "
            + ", ".join(REQUIRED_COLUMNS),
        )
    return header, header_line, rows


def unterminated_quote(line: str) -> int | None:
    """Index of the cell whose opening quote is not closed on ``line`` (None when every quote closes).

    As :mod:`csv` reads: a quote opens a cell only at its start (after the separator and blanks),
    and ``""`` inside a quoted cell is a quote.
    """
    cell, quoted, start, position = 0, False, True, 0
    opened = None
    while position < len(line):
        char = line[position]
        if quoted:
            if char == '"':
                if line[position + 1 : position + 2] == '"':
                    position += 1
                else:
                    quoted = False
        elif char == ",":
            cell, start = cell + 1, True
        elif char == '"' and start:
            quoted, opened = True, cell
        elif not char.isspace():
            start = False
        position += 1
    return opened if quoted else None


def _template_keys() -> dict[str, str]:
    """Dotted template keys and their type names, from the turbine schema."""
    return {key: type_name for key, type_name, _unit, _text in describe(Turbine)}


def _check_header(path: str, line: int, header: list[str]) -> list[str]:
    """Validate the header cells; return them."""
    wrong_separators = (
        ("\t", "tabs", "tab-separated", "save it as CSV"),
        (";", "semicolons", "semicolon-separated",
         "';' separates the values of a list cell; save it as CSV with commas"),
    )  # fmt: skip
    for separator, cells, kind, hint in wrong_separators:
        if len(header) == 1 and separator in header[0]:
            names = ", ".join(header[0].split(separator)[:3])
            raise InputError(
                f"{path}:{line}",
                "",
                f"the header is one cell with {cells} in it ({names}, …): the table is {kind}, "
                f"but it must be comma-separated ({hint})",
            )
    keys = _template_keys()
    seen: set[str] = set()
    for position, column in enumerate(header, start=1):
        where = f"{path}:{line}:{column or f'column {position}'}"
        if not column:
            raise InputError(where, "", f"column {position} of the header is empty; every column needs a name")
        if column in seen:
            raise InputError(where, "", f"column {column!r} appears twice in the header")
        seen.add(column)
        if column in REQUIRED_COLUMNS or column in OPTIONAL_COLUMNS:
            continue
        if "." in column:
            if _template_key_type(column, keys) is None:
                raise InputError(where, "", _unknown_template_key_message(column, keys))
            if _is_campaign_wide(column):
                raise InputError(
                    where,
                    "",
                    f"{column!r} cannot vary per row: the lifetime uses one set of fatigue assumptions per "
                    f"campaign (a table value would be ignored); give it once with --set {column}=VALUE. "
                    f"Of the fatigue keys only {PER_ROW_FATIGUE_KEY}.* works per row (the DELs' exponents)",
                )
            continue
        hint = ""
        suggestions = difflib.get_close_matches(column, REQUIRED_COLUMNS + OPTIONAL_COLUMNS, n=1)
        if suggestions:
            hint += f" (did you mean {suggestions[0]!r}?)"
        sections = sorted({key.split(".")[0] for key in keys})
        raise InputError(
            where,
            "",
            f"unknown column {column!r}{hint}; allowed columns: "
            + ", ".join(REQUIRED_COLUMNS + OPTIONAL_COLUMNS)
            + ", or a dotted template key section.key of the sections "
            + ", ".join(sections),
        )
    for column in REQUIRED_COLUMNS:
        if column not in seen:
            raise InputError(
                f"{path}:{line}:{column}",
                "",
                f"missing required column {column!r}; required columns: {', '.join(REQUIRED_COLUMNS)}",
            )
    return list(header)


def _is_campaign_wide(column: str) -> bool:
    """Whether a template key holds a lifetime assumption, which the aggregation takes from the campaign."""
    if not column.startswith(CAMPAIGN_WIDE_SECTION + "."):
        return False
    return column != PER_ROW_FATIGUE_KEY and not column.startswith(PER_ROW_FATIGUE_KEY + ".")


def _template_key_type(column: str, keys: Mapping[str, str]) -> str | None:
    """Type name of a template-key column, ``""`` for an entry of a table-valued key, else None."""
    if column in keys:
        return keys[column]
    prefix, _, name = column.rpartition(".")
    if name and prefix in keys and keys[prefix].startswith(TABLE_OF):
        return ""  # one entry of a mapping, e.g. fatigue.wohler_exponents.lss_torque
    return None


def _unknown_template_key_message(column: str, keys: Mapping[str, str]) -> str:
    """Say which dotted keys exist next to a misspelt one."""
    parts = column.split(".")
    for depth in range(len(parts) - 1, 0, -1):
        prefix = ".".join(parts[:depth]) + "."
        siblings = sorted({key[len(prefix) :].split(".")[0] for key in keys if key.startswith(prefix)})
        if siblings:
            return f"unknown template key {column!r}; keys in section {prefix[:-1]!r}: " + ", ".join(siblings)
    sections = sorted({key.split(".")[0] for key in keys})
    return f"unknown template key {column!r}; template sections: " + ", ".join(sections)


# --------------------------------------------------------------------------------------------
# Rows


def _parse_row(path: str, line: int, columns: list[str], cells: list[str]) -> LoadCaseRow:
    """Validate the cells of one table row into the values its jobs are expanded from."""
    source = f"{path}:{line}"
    if len(cells) > len(columns):
        extra = cells[len(columns) :]
        if any(extra):
            raise InputError(
                source,
                "",
                f"the row has {len(cells)} cells but the header has {len(columns)} columns; "
                f"extra cells: {', '.join(repr(cell) for cell in extra if cell)}",
            )
    if len(cells) < len(columns):
        missing = columns[len(cells) :]
        raise InputError(
            source,
            "",
            f"the row has {len(cells)} cells but the header has {len(columns)} columns (no cell for "
            f"{', '.join(missing)}); write an empty cell as two commas",
        )
    for column, text in zip(columns, cells, strict=False):
        control = next((char for char in text if ord(char) < 32 or ord(char) == 127), None)
        if control is not None:
            raise InputError(
                f"{source}:{column}",
                "",
                f"{text!r}: the cell holds the control character {control!r} (U+{ord(control):04X}); "
                "cells are printable text",
            )
    values = dict(zip(columns, cells, strict=False))  # empty cells past the header's end are dropped

    def cell(column: str) -> Cell:
        return Cell(path, line, column, values.get(column, ""))

    def required(column: str) -> Cell:
        found = cell(column)
        if not found.text:
            raise found.error(f"empty cell; column {column!r} is required")
        return found

    dlc = single_value(required("dlc"))
    description = values.get("description", "")

    wind_cell = required("wind_speed")
    wind_speeds = parse_number_list(wind_cell, allow_range=True)
    for wind_speed in wind_speeds:
        check_case_bounds(wind_cell, "wind_speed", wind_speed)

    seeds_cell = required("seeds")
    seeds = parse_integer(seeds_cell)
    if seeds < 1:
        raise seeds_cell.error(f"{seeds} seeds; seeds must be an integer >= 1")

    duration_cell = required("duration")
    duration = parse_number(duration_cell, single_value(duration_cell))
    check_case_bounds(duration_cell, "duration", duration)

    analysis_cell = required("analysis")
    analysis = single_value(analysis_cell)
    if analysis not in ANALYSIS_TYPES:
        raise analysis_cell.error(f"unknown analysis; allowed: {', '.join(ANALYSIS_TYPES)}")

    class_cell, ti_cell = cell("turbulence_class"), cell("ti")
    turbulence_class: str | None = None
    if class_cell.text and ti_cell.text:
        raise ti_cell.error(
            f"the row gives both ti and turbulence_class {class_cell.text!r}; give one of them "
            "(or neither for the template's class)"
        )
    if class_cell.text:
        turbulence_class = single_value(class_cell)
        if turbulence_class not in TURBULENCE_CLASSES:
            raise class_cell.error(f"unknown IEC turbulence class; allowed: {', '.join(TURBULENCE_CLASSES)}")
    explicit_ti: list[float] | None = None
    if ti_cell.text:
        explicit_ti = parse_number_list(ti_cell, allow_range=True)
        for ti in explicit_ti:
            check_case_bounds(ti_cell, "ti", ti)

    event_size_cell = cell("event_size")
    event_sizes = parse_number_list(event_size_cell, allow_range=True) if event_size_cell.text else [0.0]
    for event_size in event_sizes:
        check_case_bounds(event_size_cell, "event_size", event_size)
    has_event = any(event_size != 0 for event_size in event_sizes)

    event_time_cell = cell("event_time")
    event_time_spread = parse_event_time_spread(event_time_cell) if event_time_cell.text else None
    if event_time_spread is not None:
        event_time = event_time_spread.low
        latest = event_time_spread.high
    else:
        event_time = (
            parse_number(event_time_cell, single_value(event_time_cell)) if event_time_cell.text else DEFAULT_EVENT_TIME
        )
        latest = event_time
    for value in (event_time, latest):
        check_case_bounds(event_time_cell, "event_time", value)
    if (has_event or event_time_cell.text) and latest >= duration:  # the default needs no event
        default_text = "" if event_time_cell.text else " (the default; give an event_time)"
        raise InputError(
            event_time_cell.where,
            "",
            f"{event_time_cell.text or DEFAULT_EVENT_TIME!r}: event_time {latest!r} s{default_text} "
            f"must be < duration {duration!r} s",
        )

    controllers = (
        parse_name_list(cell("controller"), CONTROLLER_NAMES) if cell("controller").text else [DEFAULT_CONTROLLER]
    )
    gearboxes = parse_name_list(cell("gearbox"), GEARBOX_NAMES) if cell("gearbox").text else [DEFAULT_GEARBOX]

    transient_cell = cell("transient")
    transient = parse_number(transient_cell, single_value(transient_cell)) if transient_cell.text else 0.0
    if transient < 0:
        raise transient_cell.error(f"{transient!r} s; transient must be >= 0 s")
    if transient >= duration:
        raise transient_cell.error(f"transient {transient!r} s must be < duration {duration!r} s")
    if has_event and transient >= event_time:
        raise transient_cell.error(
            f"transient {transient!r} s must be < event_time {event_time!r} s (the event would be discarded)"
        )

    psf_cell = cell("psf")
    psf = parse_number(psf_cell, single_value(psf_cell)) if psf_cell.text else 1.0
    if psf <= 0:
        raise psf_cell.error(f"{psf!r}; the partial safety factor must be > 0")

    probability, events_per_year = parse_probability(cell("probability")) if cell("probability").text else (1.0, False)
    if events_per_year and probability * duration > SECONDS_PER_YEAR:
        raise cell("probability").error(
            f"{probability:g} events per year of {duration:g} s each take {probability * duration:.4g} s, more than "
            f"a year ({SECONDS_PER_YEAR:g} s); allowed: at most {SECONDS_PER_YEAR / duration:.6g}/year"
        )

    keys = _template_keys()
    template_columns: list[tuple[str, list[Any]]] = []
    for column in columns:
        if column in REQUIRED_COLUMNS or column in OPTIONAL_COLUMNS or not values.get(column, ""):
            continue
        key_cell = cell(column)
        type_name = _template_key_type(column, keys) or ""
        parsed = [parse_template_value(key_cell, type_name, item) for item in split_items(key_cell)]
        check_distinct(key_cell, parsed)
        template_columns.append((column, parsed))

    return LoadCaseRow(
        dlc=dlc,
        description=description,
        source=source,
        wind_speeds=wind_speeds,
        seeds=seeds,
        explicit_ti=explicit_ti,
        turbulence_class=turbulence_class,
        event_sizes=event_sizes,
        event_time=event_time,
        duration=duration,
        controllers=controllers,
        gearboxes=gearboxes,
        transient=transient,
        analysis=analysis,
        psf=psf,
        probability=probability,
        events_per_year=events_per_year,
        template_columns=template_columns,
        event_time_spread=event_time_spread,
    )
