"""Helpers of the report tests: run the command line, and what the tests look at in the HTML."""

from html.parser import HTMLParser

from click.testing import CliRunner

from dlcrunner.cli import main
from dlcrunner.io.report import read_campaign_results

TABLE_HEADER = "dlc,wind_speed,seeds,duration,transient,event_time,event_size,controller,gearbox,analysis,probability"
"""Columns of the small load-case tables the report tests run."""

RESOURCE_ATTRIBUTES = ("src", "href", "srcset", "data", "poster", "action")


def dlc(*args):
    """Run the ``dlc`` command line; returns (exit code, stdout and stderr)."""
    result = CliRunner().invoke(main, [str(a) for a in args])
    return result.exit_code, result.output + (result.stderr if result.stderr_bytes is not None else "")


def run_table(folder, text):
    """Run a load-case table given as text in ``folder`` and read its campaign results."""
    table = folder / "table.csv"
    table.write_text(text)
    code, output = dlc("run", table, "-o", folder / "campaign", "-j", 1)
    assert code == 0, output
    return read_campaign_results(folder / "campaign")


def sections_by_title(report):
    """The sections of a built report by title."""
    return {section.title: section for section in report.sections}


class ReportStructure(HTMLParser):
    """Collects section headings, image sources, inline svg, table rows and resource references."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.headings: list[str] = []
        self.image_sources: list[str] = []
        self.svg_path_counts: list[int] = []
        self.table_body_rows: list[int] = []
        self.resource_references: list[str] = []
        self.styles: list[str] = []
        self._in_heading = False
        self._in_style = False
        self._in_tbody = False
        self._heading_text = ""

    def handle_starttag(self, tag, attrs):
        attributes = dict(attrs)
        for name in RESOURCE_ATTRIBUTES:
            if attributes.get(name):
                self.resource_references.append(attributes[name])
        if tag == "h2":
            self._in_heading, self._heading_text = True, ""
        elif tag == "img":
            self.image_sources.append(attributes.get("src") or "")
        elif tag == "svg":
            self.svg_path_counts.append(0)
        elif tag == "path" and self.svg_path_counts:
            self.svg_path_counts[-1] += 1
        elif tag == "table":
            self.table_body_rows.append(0)
        elif tag == "tbody":
            self._in_tbody = True
        elif tag == "tr" and self._in_tbody:
            self.table_body_rows[-1] += 1
        elif tag == "style":
            self._in_style = True

    def handle_endtag(self, tag):
        if tag == "h2":
            self._in_heading = False
            self.headings.append(self._heading_text.strip())
        elif tag == "tbody":
            self._in_tbody = False
        elif tag == "style":
            self._in_style = False

    def handle_data(self, data):
        if self._in_heading:
            self._heading_text += data
        if self._in_style:
            self.styles.append(data)


def parse_report(html: str) -> ReportStructure:
    """Parse ``html`` with the standard library's parser."""
    parser = ReportStructure()
    parser.feed(html)
    parser.close()
    return parser
