"""The generated verification pages are what tools/verification_tables.py gives from the tests' data and dlcrunner:
docs/iea-3.4mw-performance.md (dlc steady) and docs/openfast-steady-generated.md (four fresh 120 s runs)."""

import sys
from pathlib import Path

REPOSITORY = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPOSITORY))

from tools.verification_tables import openfast_markdown, performance_markdown  # noqa: E402


def test_the_committed_performance_page_is_current():
    committed = (REPOSITORY / "docs" / "iea-3.4mw-performance.md").read_text(encoding="utf-8")
    assert committed == performance_markdown(), "run python tools/generated_docs.py"


def test_the_page_has_every_row_from_cut_in_to_twenty_metres_per_second():
    rows = [line for line in performance_markdown().splitlines() if line.startswith("| ") and line[2].isdigit()]
    assert len(rows) == 44
    assert rows[0].startswith("| 3.00 |") and rows[-1].startswith("| 20.13 |")


def test_the_committed_openfast_page_is_current():
    committed = (REPOSITORY / "docs" / "openfast-steady-generated.md").read_text(encoding="utf-8")
    assert committed == openfast_markdown(), "run python tools/generated_docs.py"
