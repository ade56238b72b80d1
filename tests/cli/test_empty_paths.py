"""An empty path (``-o ""``, ``--wind-cache ""``) is refused, exit 2: ``Path("")`` is ``.``, so on main
``dlc run -o ""`` wrote a campaign into the current folder and ``--wind-cache ""`` its boxes there (issue 23 D8)."""

import pytest
from click.testing import CliRunner

from dlcrunner.cli import main
from dlcrunner.io.examples import EXAMPLE_DIR


@pytest.mark.parametrize(
    ("arguments", "option", "what"),
    [
        (["run", "TABLE", "-o", ""], "'-o' / '--outdir'", "folder"),
        (["run", "TABLE", "-o", "out", "--wind-cache", ""], "'--wind-cache'", "folder"),
        (["run", "TABLE", "-o", "out", "--wind-cache", "  "], "'--wind-cache'", "folder"),
        (["tune", "--controller", "inertial", "--wind-speed", "8", "-o", ""], "'-o' / '--output'", "folder"),
        (["sim", "--wind-speed", "8", "-o", ""], "'-o' / '--output'", "file"),
        (["wind", "--wind-speed", "8", "-o", ""], "'-o' / '--output'", "folder"),
        (["examples", "-o", ""], "'-o' / '--output'", "folder"),
    ],
)
def test_an_empty_path_is_one_line_exit_2_and_nothing_is_written(tmp_path, monkeypatch, arguments, option, what):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "t.csv").write_bytes((EXAMPLE_DIR / "smoke.csv").read_bytes())
    arguments = [str(tmp_path / "t.csv") if a == "TABLE" else a for a in arguments]
    result = CliRunner().invoke(main, arguments, prog_name="dlc")
    assert result.exit_code == 2, result.output
    value = next(argument for argument in arguments if not argument.strip())
    assert result.output.strip().splitlines() == [
        f"error: dlc {arguments[0]}: Invalid value for {option}: {value!r}: an empty path; name a {what}"
    ]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["t.csv"]
