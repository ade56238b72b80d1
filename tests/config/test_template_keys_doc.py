"""docs/template-keys.md is what the field definitions give (regenerate with tools/generated_docs.py)."""

import subprocess
import sys
from pathlib import Path

from dlcrunner.config.schema_markdown import schema_markdown

REPOSITORY = Path(__file__).resolve().parents[2]


def test_the_committed_key_reference_is_current():
    committed = (REPOSITORY / "docs" / "template-keys.md").read_text(encoding="utf-8")
    assert committed == schema_markdown(), "run python tools/generated_docs.py"


def test_every_field_is_in_the_reference():
    from dlcrunner.config.fields import field_rows
    from dlcrunner.config.turbine import Turbine

    text = schema_markdown()
    assert all(f"| `{row['key']}` |" in text for row in field_rows(Turbine))
    assert "| `fatigue.sn_curves.<channel>.m2` | number (optional) | - | none | [1 .. 20] |" in text


def test_the_tool_checks_the_file():
    result = subprocess.run([sys.executable, str(REPOSITORY / "tools" / "generated_docs.py"), "--check"], check=False)
    assert result.returncode == 0
