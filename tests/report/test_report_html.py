"""The HTML report of the smoke campaign: parses, has every section, every plot and table is filled, no network."""

import base64
import re

from report_test_helpers import parse_report

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
SECTION_TITLES = (
    "Campaign",
    "Frequency support",
    "Cost versus benefit",
    "Time series around the event",
    "Load-duration distributions",
    "Extremes and fatigue",
    "Fatigue loads against wind speed",
    "Extreme events and concurrent values",
    "Structural modes (Campbell diagram)",
    "Envelope check",
)


def test_html_parses_with_every_section_heading(smoke_report):
    structure = parse_report(smoke_report["html"])
    assert structure.headings == [f"{number}. {title}" for number, title in enumerate(SECTION_TITLES, start=1)]


def test_every_section_has_a_reading_line(smoke_report):
    readings = re.findall(r'<p class="reading">([^<]*)</p>', smoke_report["html"])
    assert len(readings) == len(SECTION_TITLES)
    assert all(len(reading) > 20 for reading in readings), readings


def test_every_image_is_a_non_empty_png(smoke_report):
    structure = parse_report(smoke_report["html"])
    assert structure.image_sources, "the smoke report has plots"
    for source in structure.image_sources:
        prefix = "data:image/png;base64,"
        assert source.startswith(prefix)
        image = base64.b64decode(source[len(prefix) :], validate=True)
        assert image.startswith(PNG_SIGNATURE) and len(image) > 5_000
    assert all(count > 0 for count in structure.svg_path_counts)


def test_every_table_has_rows(smoke_report):
    structure = parse_report(smoke_report["html"])
    assert len(structure.table_body_rows) >= 6
    assert all(rows > 0 for rows in structure.table_body_rows), structure.table_body_rows


def test_nothing_is_fetched_from_the_network(smoke_report):
    structure = parse_report(smoke_report["html"])
    external = [ref for ref in structure.resource_references if not ref.startswith(("data:", "#"))]
    assert external == []
    assert not re.search(r"https?://", smoke_report["html"])
    assert "@import" not in "".join(structure.styles)


def test_page_is_printable_on_a4(smoke_report):
    styles = "".join(parse_report(smoke_report["html"]).styles)
    assert "@media print" in styles and "size: A4" in styles and "max-width: 180mm" in styles


def test_inertial_response_is_compared_with_the_baseline(smoke_report):
    frequency_reading = re.findall(r'<p class="reading">([^<]*)</p>', smoke_report["html"])[1]
    assert "nadir" in frequency_reading and "Hz" in frequency_reading and "nertial" in frequency_reading


def test_changes_above_the_threshold_are_highlighted(smoke_report):
    assert re.search(r'<td class="number exceeds">\+\d+\.\d %</td>', smoke_report["html"])


def test_the_tower_top_side_moment_is_reported_now_that_the_tower_exists(smoke_report):
    # the campaign's series carry the tower channel: no "arrives with the tower model" note
    assert "arrives with the tower model" not in smoke_report["html"]
    assert "tower-top side-to-side moment" in smoke_report["html"]


def test_command_says_what_it_wrote(smoke_report):
    assert "report.html" in smoke_report["output"] and "summary.md" in smoke_report["output"]
    assert "envelope check: passed" in smoke_report["output"]


def test_the_cost_versus_benefit_section_has_its_figures_and_table(smoke_report):
    html = smoke_report["html"]
    section = html.split('<section id="cost-benefit">')[1].split("</section>")[0]
    assert section.count("<img ") == 2 and "<table" in section  # nadir and energy trade-offs, then the table
    assert "7.5 m/s" in section and "15 m/s" in section


def test_a_wide_table_keeps_its_caption_in_the_text_column():
    from dlcrunner.report.document import Cell, Table
    from dlcrunner.report.html import _table_html

    header = tuple(f"column {i} with a long header" for i in range(14))
    table = Table("A caption that must wrap in the 180 mm column", header, ((Cell("x"),) * 14,), "a note")
    html = _table_html(table, "3.2")
    # the caption and the note sit outside the horizontally scrolled wrapper, so they wrap in the column
    caption_at, wrap_at, note_at = html.index("table-caption"), html.index("table-wrap"), html.index("table-note")
    assert caption_at < wrap_at < html.index("</table></div>") < note_at
    assert '<table class="wide" aria-labelledby="table-3.2">' in html and 'id="table-3.2"' in html
    narrow = _table_html(Table("c", ("a", "b"), ((Cell("1"), Cell("2")),)), "1.1")
    assert 'class="wide"' not in narrow
