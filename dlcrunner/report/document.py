"""The report as plain data: sections of readings, figures, tables and notes.

:mod:`dlcrunner.report.build` builds a :class:`Report` from the campaign results;
:mod:`dlcrunner.report.html` and :mod:`dlcrunner.report.markdown` render it. Nothing here knows
about HTML, Markdown or files.
"""

from __future__ import annotations

from dataclasses import dataclass, field

EXCEEDS = "exceeds"
"""Cell class of a relative change above the threshold (a load increase worth a look)."""
RELIEF = "relief"
"""Cell class of a relative change below minus the threshold (a load decrease)."""
FAILED = "failed"
"""Cell class of a failed job's reason or a figure without data."""
NUMBER = "number"
"""Cell class of a right-aligned number."""
NOWRAP = "nowrap"
"""Cell class of a short identifier kept on one line (DLC, case)."""


@dataclass(frozen=True)
class Cell:
    """One table cell.

    Parameters
    ----------
    text : str
        What the cell shows, already formatted [-].
    css_class : str
        Space-separated classes: :data:`NUMBER`, :data:`EXCEEDS`, :data:`RELIEF`, :data:`FAILED` [-].
    """

    text: str
    css_class: str = ""


@dataclass(frozen=True)
class Table:
    """A table with a caption.

    Parameters
    ----------
    caption : str
        What the table holds [-].
    header : tuple of str
        Column headings, with units in brackets [-].
    rows : tuple of tuple of Cell
        Body rows, each as long as ``header`` [-].
    note : str
        A line under the table (e.g. what was left out) [-].
    compact : bool
        As narrow as its content instead of the full text width (a list of items) [-].
    """

    caption: str
    header: tuple[str, ...]
    rows: tuple[tuple[Cell, ...], ...]
    note: str = ""
    compact: bool = False


@dataclass(frozen=True)
class Figure:
    """An embedded image.

    Parameters
    ----------
    png_base64 : str
        The PNG, base64-encoded [-].
    caption : str
        What the figure shows and how it was made [-].
    """

    png_base64: str
    caption: str


@dataclass(frozen=True)
class Note:
    """A line of text in a section (a remark, a "no data" explanation).

    Parameters
    ----------
    text : str
        The remark [-].
    css_class : str
        :data:`FAILED` for a missing result, else empty [-].
    """

    text: str
    css_class: str = ""


Block = Table | Figure | Note


@dataclass(frozen=True)
class Section:
    """One numbered section of the report.

    Parameters
    ----------
    anchor : str
        HTML id of the section [-].
    title : str
        Heading [-].
    reading : str
        One line saying what the section shows, computed from the data [-].
    blocks : tuple of Block
        Figures, tables and notes in order [-].
    """

    anchor: str
    title: str
    reading: str
    blocks: tuple[Block, ...] = ()


@dataclass(frozen=True)
class Summary:
    """The short version for a pull-request comment.

    Parameters
    ----------
    title : str
        Heading line [-].
    campaign_line : str
        Jobs, done/failed, turbine, tables, compute time, version [-].
    failed_jobs : Table or None
        The failed jobs with their reasons; None when none failed [-].
    worst_changes : Table or None
        The largest relative changes versus the baseline controller; None without a comparison [-].
    worst_changes_note : str
        What the worst-changes table covers (metrics, threshold, what was left out) [-].
    kpi_headline : Table or None
        Frequency-support figures per controller; None without event jobs [-].
    trade_off : Table or None
        Cost versus benefit per wind speed and support setting; None without paired support jobs [-].
    envelope_verdict : str or None
        The envelope check's one-line verdict; None without ``--baseline`` [-].
    envelope_offenders : Table or None
        The figures outside tolerance, worst first; None when all passed or no check [-].
    """

    title: str
    campaign_line: str
    failed_jobs: Table | None = None
    worst_changes: Table | None = None
    worst_changes_note: str = ""
    kpi_headline: Table | None = None
    trade_off: Table | None = None
    envelope_verdict: str | None = None
    envelope_offenders: Table | None = None


@dataclass(frozen=True)
class Report:
    """The whole report.

    Parameters
    ----------
    title : str
        Page title [-].
    subtitle : str
        Campaign folder, turbine and version line under the title [-].
    sections : tuple of Section
        Sections 1–7 in order [-].
    summary : Summary
        The Markdown summary's content [-].
    """

    title: str
    subtitle: str
    sections: tuple[Section, ...]
    summary: Summary = field(default_factory=lambda: Summary("", ""))
