"""``dlc examples -o DIR`` copies the bundled tables (package data) byte for byte, and never clobbers an edit."""

from pathlib import Path

from click.testing import CliRunner

from dlcrunner.campaign import read_table
from dlcrunner.cli import main
from dlcrunner.io.examples import available_examples, write_examples

SOURCE_TABLES = Path(__file__).resolve().parents[2] / "dlc_tables"
QUICK_START = {"smoke.csv", "demo.csv", "study.csv", "iec61400-1_dlc12.csv", "frequency_support.csv"}


def test_the_package_data_is_the_source_trees_dlc_tables():
    assert set(available_examples()) == {path.name for path in SOURCE_TABLES.glob("*.csv")}
    assert QUICK_START <= set(available_examples())


def test_examples_writes_every_table_byte_for_byte_and_they_expand(tmp_path):
    result = CliRunner().invoke(main, ["examples", "-o", str(tmp_path / "ex")])
    assert result.exit_code == 0, result.output
    for name in available_examples():
        assert (tmp_path / "ex" / name).read_bytes() == (SOURCE_TABLES / name).read_bytes(), name
    assert len(read_table(tmp_path / "ex" / "smoke.csv")) == 7


def test_examples_again_leaves_identical_files_alone(tmp_path):
    assert len(write_examples(tmp_path)) == len(available_examples())
    assert write_examples(tmp_path) == []


def test_an_edited_table_is_kept_exit_2_one_line_and_nothing_written(tmp_path):
    edited = tmp_path / "smoke.csv"
    edited.write_text("my edit\n")
    result = CliRunner().invoke(main, ["examples", "-o", str(tmp_path)])
    assert result.exit_code == 2
    assert result.output.strip() == f"error: {edited}: exists with other content; use --force to replace it"
    assert edited.read_text() == "my edit\n"
    assert list(tmp_path.iterdir()) == [edited]


def test_force_replaces_an_edited_table(tmp_path):
    (tmp_path / "smoke.csv").write_text("my edit\n")
    result = CliRunner().invoke(main, ["examples", "-o", str(tmp_path), "--force"])
    assert result.exit_code == 0, result.output
    assert (tmp_path / "smoke.csv").read_bytes() == (SOURCE_TABLES / "smoke.csv").read_bytes()


def examples(folder) -> tuple[int, list[str]]:
    result = CliRunner().invoke(main, ["examples", "-o", str(folder)])
    return result.exit_code, result.output.strip().splitlines()


def test_a_file_in_the_way_of_the_folder_is_one_line_exit_2(tmp_path):
    (tmp_path / "afile").write_text("mine")
    code, lines = examples(tmp_path / "afile" / "sub")  # on main: "Not a directory", exit 1
    folder = tmp_path / "afile" / "sub"
    assert code == 2 and lines == [f"error: {folder}: a file is in the way: give the name of a folder"]


def test_a_folder_in_the_way_of_a_table_is_one_line_exit_2_and_nothing_written(tmp_path):
    (tmp_path / "smoke.csv").mkdir()
    code, lines = examples(tmp_path)  # on main: "Is a directory", exit 1
    assert code == 2 and lines == [f"error: {tmp_path / 'smoke.csv'}: a folder or other non-file is in the way of "
                                   "the table; nothing written"]  # fmt: skip
    assert sorted(p.name for p in tmp_path.iterdir()) == ["smoke.csv"]


def test_a_folder_that_cannot_be_made_is_one_line_exit_2(tmp_path):
    code, lines = examples("/proc/dlcrunner-examples")  # /proc takes no new folder, even for root
    assert code == 2 and lines == ["error: /proc/dlcrunner-examples: cannot make the folder: No such file or directory"]
