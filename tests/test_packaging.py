"""A wheel installed outside the source tree works: templates and the report page are package data.

The wheel is built from a copy of the package (``pyproject.toml``, ``README.md``, ``dlcrunner/``)
without build isolation, so no network is needed and nothing is written to the source tree. It is
installed with ``--no-deps`` into a fresh virtual environment in a temporary folder; a ``.pth``
file then makes the dependencies already installed for the tests (numpy, numba, ...) visible to
it. Only directories are added that way, never the ``.pth`` files inside them, so the editable
install of the source tree stays invisible and ``dlc`` runs the installed copy.
"""

from __future__ import annotations

import csv
import io
import os
import shutil
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest

REPOSITORY = Path(__file__).resolve().parents[1]
PACKAGE_DATA = [
    "dlcrunner/py.typed",
    "dlcrunner/templates/windpact_1.5mw.toml",
    "dlcrunner/templates/nrel_5mw.toml",
    "dlcrunner/templates/report.html",
    "dlcrunner/examples/smoke.csv",
    "dlcrunner/examples/demo.csv",
    "dlcrunner/examples/study.csv",
    "dlcrunner/examples/iec61400-1_dlc12.csv",
    "dlcrunner/examples/frequency_support.csv",
]
CAMPAIGN_TABLES = ["jobs", "stats", "ldd", "del", "kpi", "lifetime", "extremes", "comparison"]
TIMEOUT = 600  # [s] per command, far above the few seconds each takes

pytestmark = pytest.mark.slow


def clean_environment() -> dict[str, str]:
    """This process's environment without what would point Python at the source tree."""
    environment = {key: value for key, value in os.environ.items() if key not in ("PYTHONPATH", "PYTHONHOME")}
    environment["PIP_DISABLE_PIP_VERSION_CHECK"] = "1"
    return environment


def run(command: list[str | Path], cwd: Path) -> subprocess.CompletedProcess[str]:
    """Run ``command`` in ``cwd``; fail with its output unless it exits 0."""
    result = subprocess.run(
        [str(part) for part in command],
        cwd=cwd,
        env=clean_environment(),
        capture_output=True,
        text=True,
        timeout=TIMEOUT,
    )
    assert result.returncode == 0, (
        f"{' '.join(map(str, command))} exited {result.returncode}\n{result.stdout}\n{result.stderr}"
    )
    return result


def build_wheel(folder: Path) -> Path:
    """Build the wheel from a copy of the package, with the build backend of this environment."""
    source = folder / "source"
    source.mkdir()
    for name in ("pyproject.toml", "README.md"):
        shutil.copy2(REPOSITORY / name, source / name)
    shutil.copytree(REPOSITORY / "dlcrunner", source / "dlcrunner", ignore=shutil.ignore_patterns("__pycache__"))
    dist = folder / "dist"
    run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "--no-index", "-w", dist, source],
        folder,
    )
    (wheel,) = dist.glob("dlcrunner-*.whl")
    return wheel


def install_into_fresh_venv(wheel: Path, venv: Path) -> Path:
    """Create ``venv``, install ``wheel`` into it, show it our dependencies; return its ``bin/``."""
    run([sys.executable, "-m", "venv", "--without-pip", venv], venv.parent)
    python = venv / "bin" / "python"
    run([sys.executable, "-m", "pip", "--python", python, "install", "--no-deps", "--no-index", wheel], venv.parent)
    site_packages = run([python, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"], venv.parent)
    ours = dict.fromkeys(sysconfig.get_paths()[key] for key in ("purelib", "platlib"))
    (Path(site_packages.stdout.strip()) / "dlcrunner_test_dependencies.pth").write_text("\n".join(ours) + "\n")
    return venv / "bin"


@pytest.fixture(scope="module")
def installed(tmp_path_factory) -> dict[str, Path]:
    """The built wheel, the ``bin/`` of the fresh venv it is installed in, and an empty work folder."""
    folder = tmp_path_factory.mktemp("packaging")
    wheel = build_wheel(folder)
    venv_bin = install_into_fresh_venv(wheel, folder / "venv")
    work = folder / "work"
    work.mkdir()
    return {"wheel": wheel, "bin": venv_bin, "work": work}


@pytest.fixture(scope="module")
def campaign(installed) -> tuple[Path, str]:
    """``dlc examples -o ex && dlc run ex/smoke.csv -o out`` with the installed ``dlc``, in the work folder:
    the Quick start, from the tables the wheel carries."""
    run([installed["bin"] / "dlc", "examples", "-o", "ex"], installed["work"])
    result = run([installed["bin"] / "dlc", "run", "ex/smoke.csv", "-o", "out", "-j", "2"], installed["work"])
    return installed["work"] / "out", result.stdout + result.stderr


def test_wheel_carries_the_templates_the_example_tables_the_report_page_and_py_typed(installed):
    with zipfile.ZipFile(installed["wheel"]) as wheel:
        names = set(wheel.namelist())
        (metadata,) = [name for name in names if name.endswith(".dist-info/METADATA")]
        requirements = [line for line in wheel.read(metadata).decode().splitlines() if line.startswith("Requires-Dist")]
    assert set(PACKAGE_DATA) <= names
    assert not any(name.startswith(("templates/", "tests/", "tools/")) for name in names)
    assert "Requires-Dist: joblib>=1.4" in requirements


def test_dlc_of_the_fresh_venv_imports_the_installed_copy(installed):
    result = run([installed["bin"] / "python", "-c", "import dlcrunner; print(dlcrunner.__file__)"], installed["work"])
    location = Path(result.stdout.strip())
    assert location.is_relative_to(installed["bin"].parent), location
    assert not location.is_relative_to(REPOSITORY), location


def test_installed_dlc_steady_finds_the_bundled_templates(installed):
    for turbine in ("windpact_1.5mw", "nrel_5mw"):
        result = run([installed["bin"] / "dlc", "steady", "--turbine", turbine, "--format", "csv"], installed["work"])
        rows = list(csv.DictReader(io.StringIO(result.stdout)))
        assert len(rows) >= 20, result.stdout  # cut-in 3 m/s to cut-out 25 m/s in 1 m/s steps
        assert all(float(row["power [kW]"]) > 0.0 for row in rows), result.stdout


def test_installed_dlc_examples_writes_the_bundled_tables_as_in_the_source(installed, campaign):
    for name in ("smoke.csv", "demo.csv", "study.csv", "iec61400-1_dlc12.csv", "frequency_support.csv"):
        assert (installed["work"] / "ex" / name).read_bytes() == (REPOSITORY / "dlc_tables" / name).read_bytes(), name


def test_installed_dlc_run_writes_the_campaign_tables(campaign):
    outdir, output = campaign
    assert "7 done, 0 failed" in output, output
    for table in CAMPAIGN_TABLES:
        assert (outdir / f"{table}.parquet").stat().st_size > 0, table


def test_installed_dlc_report_reads_the_packaged_page_template(installed, campaign):
    outdir, _ = campaign
    run([installed["bin"] / "dlc", "report", "out", "--markdown", "summary.md"], installed["work"])
    html = (outdir / "report.html").read_text(encoding="utf-8")
    assert len(html) > 100_000 and html.lstrip().lower().startswith("<!doctype html")
    assert "$sections" not in html  # the page template was filled in
    assert (installed["work"] / "summary.md").stat().st_size > 0
