"""The documentation builds: README is a landing page whose links resolve, and the MkDocs site builds in
strict mode (a broken link or anchor fails), with the generated pages current."""

import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPOSITORY = Path(__file__).resolve().parents[1]
README = (REPOSITORY / "README.md").read_text(encoding="utf-8")
README_MAX_LINES = 200  # the "under ~200 lines": what it is, install, two commands, quick start, next


def test_readme_is_a_landing_page_with_the_sections_a_newcomer_needs():
    assert len(README.splitlines()) < README_MAX_LINES
    headings = re.findall(r"^## (.+)$", README, flags=re.M)
    assert headings == ["Installation", "Two commands", "Quick start", "The study's case", "Where to go next"]
    assert "make run" in README and "make test" in README and "dlc examples -o" in README


def test_every_relative_link_and_image_of_the_readme_exists():
    targets = re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", README)
    relative = [target for target in targets if "://" not in target]
    assert "docs/images/report-frequency-support.png" in relative
    missing = [target for target in relative if not (REPOSITORY / target).exists()]
    assert not missing, missing


def test_the_site_builds_in_strict_mode(tmp_path):
    pytest.importorskip("mkdocs", reason="mkdocs is in the docs extra (make docs)")
    pytest.importorskip("material", reason="mkdocs-material is in the docs extra (make docs)")
    mkdocs = shutil.which("mkdocs", path=str(Path(sys.executable).parent)) or "mkdocs"
    result = subprocess.run(
        [mkdocs, "build", "--strict", "--site-dir", str(tmp_path / "site")],
        cwd=REPOSITORY,
        capture_output=True,
        text=True,
        timeout=300,
        env={**__import__("os").environ, "NO_MKDOCS_2_WARNING": "1"},
    )
    assert result.returncode == 0, result.stdout + result.stderr
    assert (tmp_path / "site" / "channels" / "index.html").is_file()
    changelog = (tmp_path / "site" / "changelog" / "index.html").read_text(encoding="utf-8")
    assert "issue 9" in changelog  # CHANGELOG.md, shown through the snippet


def test_the_generated_pages_are_current():
    result = subprocess.run([sys.executable, str(REPOSITORY / "tools" / "generated_docs.py"), "--check"], check=False)
    assert result.returncode == 0, "run python tools/generated_docs.py"
