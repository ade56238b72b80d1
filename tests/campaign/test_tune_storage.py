"""``dlc tune`` on a ``study.db`` that SQLite cannot read: one line naming the file and what to do, exit 2."""

import subprocess
import sys

import optuna
import pytest

CASE = ["--controller", "inertial", "--wind-speed", "7.5", "--seeds", "1", "--duration", "30", "--event-time",
        "10", "--trials", "1", "--batch", "1", "-j", "1"]  # fmt: skip


def garbage(path):
    path.write_bytes(bytes(range(256)) * 20)


def truncated(path):
    """A real study of 30 told trials, cut to half its size (a full disk, a copy that stopped)."""
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    study = optuna.create_study(storage=f"sqlite:///{path}", study_name="dlc-tune", directions=["maximize"])
    for _ in range(30):
        trial = study.ask({"x": optuna.distributions.FloatDistribution(0.0, 1.0)})
        study.tell(trial, 1.0)
    del study
    size = path.stat().st_size
    with open(path, "r+b") as file:
        file.truncate(size // 2)


@pytest.mark.parametrize("spoil", [garbage, truncated], ids=["garbage", "truncated"])
def test_an_unreadable_study_database_is_one_line_exit_2(tmp_path, spoil):
    spoil(tmp_path / "study.db")
    command = [sys.executable, "-m", "dlcrunner.cli", "tune", *CASE, "-o", str(tmp_path)]
    result = subprocess.run(command, capture_output=True, text=True, check=False)
    assert result.returncode == 2, result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in result.stderr, result.stderr
    assert str(tmp_path / "study.db") in lines[0]
    assert "not a readable Optuna study database" in lines[0] and "move it away" in lines[0]
    assert not (tmp_path / "campaign").exists()  # refused before any job ran
