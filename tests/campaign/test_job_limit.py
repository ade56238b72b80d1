"""A Cartesian explosion is refused before any job is built: the row, its count and the limit are named."""

import time

import pytest
from click.testing import CliRunner

from dlcrunner.campaign import expand_tables, read_table
from dlcrunner.campaign.jobs import MAX_JOBS
from dlcrunner.cli import main
from dlcrunner.errors import InputError

HEADER = "dlc,wind_speed,seeds,duration,analysis,controller"


def write(tmp_path, rows, name="table.csv"):
    path = tmp_path / name
    path.write_text(f"# limits\n{HEADER}\n" + "\n".join(rows) + "\n")
    return path


def test_a_row_of_ten_million_seeds_is_refused_at_once(tmp_path):
    path = write(tmp_path, ["1.2,8,1,600,fatigue,baseline", "1.2,4;6,10000000,600,fatigue,baseline;inertial"])
    start = time.perf_counter()
    with pytest.raises(InputError) as error:
        read_table(path)
    assert time.perf_counter() - start < 1.0  # counted, not built
    message = str(error.value)
    assert f"{path}:4" in message and "40000000 jobs" in message
    assert f"at most {MAX_JOBS}" in message and "--max-jobs" in message


def test_the_default_limit_is_one_hundred_thousand_jobs_per_run(tmp_path):
    assert MAX_JOBS == 100_000
    with pytest.raises(InputError, match="100001 jobs"):
        read_table(write(tmp_path, ["1.2,8,100001,600,fatigue,baseline"]))


def test_the_limit_counts_every_row_of_every_table(tmp_path):
    first = write(tmp_path, ["1.2,4;6,2,600,fatigue,baseline"], "first.csv")  # 4 jobs
    second = write(tmp_path, ["1.3,8,2,600,fatigue,baseline"], "second.csv")  # 2 jobs
    assert len(expand_tables([first, second], max_jobs=6)) == 6
    with pytest.raises(InputError) as error:
        expand_tables([first, second], max_jobs=5)
    assert f"{second}:3" in str(error.value) and "6 jobs" in str(error.value)


def test_max_jobs_on_the_command_line(tmp_path):
    path = write(tmp_path, ["1.2,4;6;8,2,600,fatigue,baseline"])  # 6 jobs
    result = CliRunner().invoke(main, ["expand", str(path), "--max-jobs", "5"])
    assert result.exit_code == 2
    lines = result.output.strip().splitlines()
    assert len(lines) == 1 and f"{path}:3" in lines[0] and "6 jobs" in lines[0] and "at most 5" in lines[0]
    result = CliRunner().invoke(main, ["expand", str(path), "--max-jobs", "6", "--format", "csv"])
    assert result.exit_code == 0 and len(result.output.strip().splitlines()) == 1 + 6
    result = CliRunner().invoke(main, ["run", str(path), "-o", str(tmp_path / "out"), "--max-jobs", "5"])
    assert result.exit_code == 2 and "at most 5" in result.output and not (tmp_path / "out").exists()
    result = CliRunner().invoke(main, ["expand", str(path), "--max-jobs", "0"])
    assert result.exit_code == 2 and "--max-jobs" in result.output
