"""File names that are not UTF-8 (a byte such as 0xff, kept by Python as a lone surrogate) work in every
command that writes or reads a named file, and are shown as ``\\xff`` (issue 23: UnicodeEncodeError)."""

import pandas as pd
import pytest
from click.testing import CliRunner

from dlcrunner.cli import main
from dlcrunner.io.paths import path_text

BYTE = b"\xff".decode("utf-8", "surrogateescape")  # what os.fsdecode gives for the byte 0xff


def dlc(*args):
    result = CliRunner().invoke(main, [str(a) for a in args])
    return result.exit_code, result.output


def test_path_text_writes_a_byte_that_is_not_utf8_as_its_escape():
    assert path_text(f"run{BYTE}.csv") == "run\\xff.csv"
    assert path_text("Lästen/ü.csv") == "Lästen/ü.csv"  # UTF-8 names unchanged


@pytest.mark.parametrize("suffix", [".parquet", ".csv", ".outb"])
def test_sim_and_stats_of_a_file_whose_name_is_not_utf8(tmp_path, suffix):
    series = tmp_path / f"{BYTE}{suffix}"
    code, output = dlc("sim", "--wind-speed", 8, "--duration", 2, "-o", series)
    assert code == 0, output
    channel = "RotSpeed" if suffix == ".outb" else "rotor_speed"  # .outb carries OpenFAST's names by default
    code, output = dlc("stats", series, "--channels", channel, "-o", tmp_path / "out")
    assert code == 0, output
    assert pd.read_parquet(tmp_path / "out" / "stats.parquet")["file"].tolist() == [path_text(series)]


def test_run_and_report_of_a_table_and_folder_whose_names_are_not_utf8(tmp_path):
    table = tmp_path / f"{BYTE}.csv"
    table.write_text("dlc,wind_speed,seeds,duration,analysis\n1.2,8,1,10,fatigue\n")
    outdir = tmp_path / f"out{BYTE}"
    code, output = dlc("run", table, "-o", outdir, "-j", 1)
    assert code == 0, output
    with open(outdir / "jobs.parquet", "rb") as stream:  # Arrow itself cannot open the name
        sources = pd.read_parquet(stream)["source"].tolist()
    assert sources == [f"{path_text(table)}:2"]
    code, output = dlc("report", outdir, "-o", outdir / f"report{BYTE}.html")
    assert code == 0, output
    assert "\\xff.csv" in (outdir / f"report{BYTE}.html").read_text(encoding="utf-8")
