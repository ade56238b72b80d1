"""Render a :class:`~dlcrunner.report.document.Report` as one self-contained HTML page.

The page template (``dlcrunner/templates/report.html``, read by :mod:`dlcrunner.io.report`) is a
``string.Template`` with the placeholders ``$title``, ``$subtitle``, ``$contents``, ``$sections``
and ``$generator``. Figures are embedded as base64 PNG data URIs; nothing refers to a network
resource or another file.
"""

from __future__ import annotations

from html import escape
from string import Template

from dlcrunner import __version__
from dlcrunner.report.document import Block, Figure, Note, Report, Section, Table


def _table_html(table: Table, number: str) -> str:
    head = "".join(f"<th>{escape(heading)}</th>" for heading in table.header)
    body = []
    for row in table.rows:
        cells = "".join(
            f'<td class="{escape(cell.css_class)}">{escape(cell.text)}</td>'
            if cell.css_class
            else f"<td>{escape(cell.text)}</td>"
            for cell in row
        )
        body.append(f"<tr>{cells}</tr>")
    note = f'<p class="table-note">{escape(table.note)}</p>' if table.note else ""
    label = f"table-{escape(number, quote=True)}"
    classes = [name for name, wanted in (("compact", table.compact), ("wide", len(table.header) > WIDE_TABLE_COLUMNS))
               if wanted]  # fmt: skip
    css = f' class="{" ".join(classes)}"' if classes else ""
    opening = f'<table{css} aria-labelledby="{label}">'
    # the caption and the note outside the scrolled table: they wrap in the text column however wide the table is
    return (
        f'<div class="table"><p class="table-caption" id="{label}">Table {number}. {escape(table.caption)}</p>'
        f'<div class="table-wrap">{opening}'
        f"<thead><tr>{head}</tr></thead><tbody>{''.join(body)}</tbody></table></div>{note}</div>"
    )


WIDE_TABLE_COLUMNS = 10
"""A table of more columns is set smaller, its headers wrapping, so it fits the 180 mm column in print."""


def _figure_html(figure: Figure, number: str) -> str:
    alt = escape(figure.caption, quote=True)
    return (
        f'<figure><img src="data:image/png;base64,{figure.png_base64}" alt="{alt}">'
        f"<figcaption>Figure {number}. {escape(figure.caption)}</figcaption></figure>"
    )


def _note_html(note: Note) -> str:
    classes = " ".join(["note", note.css_class]).strip()
    return f'<p class="{classes}">{escape(note.text)}</p>'


def _block_html(block: Block, section_number: int, counters: dict[str, int]) -> str:
    if isinstance(block, Table):
        counters["table"] += 1
        return _table_html(block, f"{section_number}.{counters['table']}")
    if isinstance(block, Figure):
        counters["figure"] += 1
        return _figure_html(block, f"{section_number}.{counters['figure']}")
    return _note_html(block)


def section_html(section: Section, number: int) -> str:
    """One ``<section>`` with its numbered heading, reading line and blocks."""
    counters = {"table": 0, "figure": 0}
    blocks = "\n".join(_block_html(block, number, counters) for block in section.blocks)
    return (
        f'<section id="{escape(section.anchor)}">\n<h2>{number}. {escape(section.title)}</h2>\n'
        f'<p class="reading">{escape(section.reading)}</p>\n{blocks}\n</section>'
    )


def render_html(report: Report, page_template: str) -> str:
    """The whole page.

    Parameters
    ----------
    report : Report
        Sections and titles [-].
    page_template : str
        Text of ``dlcrunner/templates/report.html`` [-].

    Returns
    -------
    str
        Self-contained HTML [-].
    """
    contents = (
        "<ol>"
        + "".join(
            f'<li><a href="#{escape(section.anchor)}">{escape(section.title)}</a></li>' for section in report.sections
        )
        + "</ol>"
    )
    sections = "\n".join(section_html(section, number) for number, section in enumerate(report.sections, start=1))
    return Template(page_template).substitute(
        title=escape(report.title),
        subtitle=escape(report.subtitle),
        contents=contents,
        sections=sections,
        generator=escape(f"dlcrunner {__version__} (dlc report)"),
    )
