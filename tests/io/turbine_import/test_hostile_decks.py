"""``dlc turbine import`` on hostile decks: one line naming the file, the key and the value, exit 2.

Each case copies the NREL 5 MW ROSCO deck (tests/data/PROVENANCE.md) and spoils one value or file:
a NaN or infinite value went through to the TOML writer (a ``ValueError`` traceback), a node count
of 10^12 allocated terabytes, an empty file gave weio's ``NameError`` text and a link loop pathlib's
``RuntimeError`` traceback (issue 23, D4 and D7).
"""

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("weio")

from dlcrunner.errors import InputError  # noqa: E402
from dlcrunner.io.turbine_import import import_turbine  # noqa: E402

DECK = Path(__file__).parents[2] / "data" / "openfast_decks" / "nrel_5mw_rosco"
FST = "NREL-5MW.fst"
ED = "NRELOffshrBsline5MW_Onshore_ElastoDyn.dat"
BLADE = "NRELOffshrBsline5MW_Blade.dat"


def copy(tmp_path) -> Path:
    folder = tmp_path / "deck"
    shutil.copytree(DECK, folder)
    return folder


def set_label(path: Path, key: str, value: str) -> None:
    """Replace the value before ``key`` on its line (``value   KEY - text``)."""
    text = path.read_text(encoding="latin-1")
    text, count = re.subn(rf"^(\s*)\S+(\s+{re.escape(key)}\b)", rf"\g<1>{value}\g<2>", text, count=1, flags=re.M)
    assert count == 1
    path.write_text(text, encoding="latin-1")


def set_discon(path: Path, key: str, value: str) -> None:
    text = path.read_text(encoding="latin-1")
    text, count = re.subn(rf"^\S+(\s+!\s*{key}\b)", rf"{value}\g<1>", text, count=1, flags=re.M)
    assert count == 1
    path.write_text(text, encoding="latin-1")


def set_blade_cell(path: Path, row: int, column: int, value: str) -> None:
    """Cell (row, column), 0-based, of the distributed blade properties (two header lines after ``BlFract``)."""
    lines = path.read_text(encoding="latin-1").splitlines()
    start = next(i for i, line in enumerate(lines) if line.split()[:1] == ["BlFract"]) + 2
    cells = lines[start + row].split()
    cells[column] = value
    lines[start + row] = "  ".join(cells)
    path.write_text("\n".join(lines) + "\n", encoding="latin-1")


def refusal(fst: Path) -> InputError:
    with pytest.raises(InputError) as caught:
        import_turbine(fst)
    return caught.value


@pytest.mark.parametrize("value", ["nan", "inf", "-inf", "1e400"])
def test_a_non_finite_value_names_the_file_the_key_and_the_value(tmp_path, value):
    folder = copy(tmp_path)
    set_label(folder / ED, "TipRad", value)
    error = refusal(folder / FST)
    assert (error.source, error.key) == (str(folder / ED), "TipRad")
    assert "finite number" in error.message and ("inf" if value == "1e400" else value) in error.message


def test_a_non_finite_discon_value_names_it(tmp_path):
    folder = copy(tmp_path)
    set_discon(folder / "DISCON.IN", "VS_RtTq", "nan")
    error = refusal(folder / FST)
    assert (error.source, error.key) == (str(folder / "DISCON.IN"), "VS_RtTq") and "nan" in error.message


@pytest.mark.parametrize("value", ["nan", "inf"])
def test_a_non_finite_table_cell_names_its_row_and_column(tmp_path, value):
    folder = copy(tmp_path)
    set_blade_cell(folder / BLADE, 3, 3, value)  # BMassDen of the fourth station
    error = refusal(folder / FST)
    assert (error.source, error.key) == (str(folder / BLADE), "BldProp")
    assert f"{value} at row 4 of the table, column 4" in error.message


@pytest.mark.parametrize("value", ["1000000000000", "0", "17.5"])
def test_a_node_count_outside_1_to_10000_or_not_whole_is_refused_before_allocating(tmp_path, value):
    folder = copy(tmp_path)
    set_label(folder / ED, "BldNodes", value)
    error = refusal(folder / FST)
    assert error.key == "BldNodes" and "a whole number from 1 to 10000" in error.message


def test_an_empty_main_file_says_it_is_empty(tmp_path):
    folder = copy(tmp_path)
    (folder / FST).write_bytes(b"")
    error = refusal(folder / FST)
    assert error.source == str(folder / FST) and "the file is empty" in error.message


def test_a_main_file_without_the_needed_keys_names_the_first_missing_one(tmp_path):
    fst = tmp_path / "few.fst"
    lines = [line for line in (DECK / FST).read_text().splitlines() if "EDFile" not in line]
    fst.write_text("\n".join(lines) + "\n")
    error = refusal(fst)
    assert (error.source, error.key) == (str(fst), "EDFile") and "missing" in error.message


def test_a_file_of_the_deck_that_is_a_link_loop_or_a_directory_says_so(tmp_path):
    folder = copy(tmp_path)
    (folder / ED).unlink()
    os.symlink(ED, folder / ED)
    assert "a symbolic link loop" in refusal(folder / FST).message
    (folder / ED).unlink()
    (folder / ED).mkdir()
    assert "a directory, not a file" in refusal(folder / FST).message


def test_the_command_prints_one_line_and_exits_2(tmp_path):
    folder = copy(tmp_path)
    set_label(folder / ED, "TowerHt", "NaN")
    command = [sys.executable, "-m", "dlcrunner.cli", "turbine", "import", str(folder / FST), "-o",
               str(tmp_path / "out.toml")]  # fmt: skip
    result = subprocess.run(command, capture_output=True, text=True, check=False)
    errors = [line for line in result.stderr.splitlines() if not line.startswith("warning:")]
    assert result.returncode == 2 and "Traceback" not in result.stderr, result.stderr
    assert errors == [f"error: {folder / ED}: TowerHt: nan: a finite number is needed"]
    assert not (tmp_path / "out.toml").exists()
