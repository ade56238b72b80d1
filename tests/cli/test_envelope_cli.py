"""The CI gate on the shipped smoke table: its own envelope passes, a changed controller gain fails."""

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from click.testing import CliRunner

from dlcrunner.cli import main

SMOKE = Path(__file__).resolve().parents[2] / "dlc_tables" / "smoke.csv"


def dlc(*args):
    result = CliRunner().invoke(main, [str(a) for a in args])
    return result.exit_code, result.output


@pytest.fixture(scope="module")
def smoke(tmp_path_factory):
    folder = tmp_path_factory.mktemp("smoke")
    code, output = dlc("run", SMOKE, "-o", folder / "out", "-j", 2)
    assert code == 0, output
    code, output = dlc("envelope", folder / "out", "-o", folder / "envelope.parquet")
    assert code == 0, output
    return folder


def test_envelope_holds_extremes_and_lifetime_dels(smoke):
    envelope = pd.read_parquet(smoke / "envelope.parquet")
    assert set(envelope["kind"]) == {"extreme_max", "extreme_min", "lifetime_del"}
    assert envelope["value"].notna().all()
    assert (envelope.loc[envelope["channel"] == "lss_torque", "unit"] == "kNm").all()


def test_check_against_its_own_envelope_passes(smoke):
    code, output = dlc("check", smoke / "out", "--baseline", smoke / "envelope.parquet", "--junit", smoke / "ok.xml")
    assert code == 0, output
    assert "0 fail" in output and "passed" in output
    suite = ET.parse(smoke / "ok.xml").getroot()
    assert int(suite.get("tests")) > 50 and suite.get("failures") == "0"


def test_changed_controller_gain_fails_the_check(smoke):
    changed = smoke / "changed"
    code, output = dlc("run", SMOKE, "-o", changed, "-j", 2, "--set", "control.inertial.T_filter=0.1")
    assert code == 0, output
    code, output = dlc("check", changed, "--baseline", smoke / "envelope.parquet", "--junit", smoke / "bad.xml")
    assert code == 1, output
    # the support torque is the filter's own output; other channels move by what the seeds' wind allows
    assert "FAILED" in output and "support_torque" in output
    suite = ET.parse(smoke / "bad.xml").getroot()
    failures = [case for case in suite.iter("testcase") if case.find("failure") is not None]
    assert failures and any("support_torque" in case.get("classname") for case in failures)
    # baseline-controller figures do not depend on the inertial filter: they still pass
    passed = [case for case in suite.iter("testcase") if case.find("failure") is None]
    assert any("controller=baseline" in case.get("name") for case in passed)


def test_check_rejects_a_file_that_is_not_an_envelope(smoke):
    code, output = dlc("check", smoke / "out", "--baseline", smoke / "out" / "stats.parquet")
    assert code == 2 and "not an envelope" in output


def test_stats_of_a_time_series_file(smoke, tmp_path):
    series = next((smoke / "out" / "representative").glob("*.parquet"))
    code, output = dlc("stats", series, "--channels", "lss_torque,gen_torque", "--m", "4,10", "-o", tmp_path)
    assert code == 0, output
    dels = pd.read_parquet(tmp_path / "del.parquet")
    assert set(dels["m"]) == {4.0, 10.0} and set(dels["channel"]) == {"lss_torque", "gen_torque"}
    assert (dels["job_id"] == series.stem).all()
    # n_eq is the record length t_last − t_first, as for campaign jobs (del.parquet)
    time = pd.read_parquet(series, columns=["time"])["time"]
    assert np.allclose(dels["n_eq"], time.iloc[-1] - time.iloc[0])
    stats = pd.read_parquet(tmp_path / "stats.parquet")
    assert (stats.loc[stats["channel"] == "lss_torque", "unit"] == "kNm").all()


def test_stats_names_an_unknown_channel(smoke):
    series = next((smoke / "out" / "representative").glob("*.parquet"))
    code, output = dlc("stats", series, "--channels", "lss_torq")
    assert code == 2 and "lss_torq" in output and "lss_torque" in output


def test_expand_prints_the_job_matrix(tmp_path):
    code, output = dlc("expand", SMOKE, "--format", "csv")
    assert code == 0
    header = output.splitlines()[0].split(",")
    for column in (
        "job_id",
        "name",
        "dlc",
        "wind_speed",
        "seed",
        "ti",
        "event_size",
        "event_time",
        "controller",
        "gearbox",
        "duration",
    ):
        assert column in header
    assert len(output.strip().splitlines()) == 1 + 7
    code, output = dlc("expand", SMOKE, "--format", "parquet", "-o", tmp_path / "jobs.parquet")
    assert code == 0 and len(pd.read_parquet(tmp_path / "jobs.parquet")) == 7


def test_check_prints_only_the_failures_by_default(smoke, tmp_path):
    code, output = dlc("check", smoke / "out", "--baseline", smoke / "envelope.parquet")
    assert code == 0 and "no figure outside tolerance" in output
    assert "lss_torque" not in output  # no table of passing figures
    code, output = dlc("check", smoke / "out", "--baseline", smoke / "envelope.parquet", "--all", "--show", 3)
    assert code == 0 and len([line for line in output.splitlines() if "pass" in line.split()]) == 3
    frozen = pd.read_parquet(smoke / "envelope.parquet")
    moved = frozen.copy()
    target = moved.index[(moved["kind"] == "extreme_max") & (moved["channel"] == "lss_torque")][0]
    moved.loc[target, "value"] *= 0.9  # the campaign's figure is now 11 % above this envelope
    moved.to_parquet(tmp_path / "moved.parquet")
    code, output = dlc("check", smoke / "out", "--baseline", tmp_path / "moved.parquet")
    assert code == 1 and "1 fail" in output
    rows = [line for line in output.splitlines() if line.split()[:1] == ["extreme_max"]]
    assert len(rows) == 1 and "lss_torque" in rows[0] and "fail" in rows[0]


def test_check_names_a_bad_absolute_floor(smoke):
    code, output = dlc("check", smoke / "out", "--baseline", smoke / "envelope.parquet", "--atol", "lss_torq=5")
    assert code == 2 and "--atol" in output and "lss_torq=5" in output and "unknown channel" in output
    code, output = dlc("check", smoke / "out", "--baseline", smoke / "envelope.parquet", "--atol", "lss_torque=-1")
    assert code == 2 and "number >= 0" in output


def test_check_against_an_empty_envelope_fails(smoke, tmp_path):
    # an envelope with no figures checks nothing: it must not pass the CI gate
    empty = pd.read_parquet(smoke / "envelope.parquet").iloc[:0]
    empty.to_parquet(tmp_path / "empty.parquet")
    code, output = dlc("check", smoke / "out", "--baseline", tmp_path / "empty.parquet")
    assert code == 1, output
    assert "no figures" in output and "empty.parquet" in output
