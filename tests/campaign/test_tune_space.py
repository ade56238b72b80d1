"""The search spaces of ``dlc tune``: ``--param`` changes, fixes and refusals, and the docs' table of them."""

from pathlib import Path

import pytest

from dlcrunner.campaign.tune import SEARCH_SPACES, TuneParameter, search_space
from dlcrunner.config.fields import describe
from dlcrunner.config.turbine import Turbine
from dlcrunner.errors import InputError

KEYS = {key: type_name for key, type_name, _, _ in describe(Turbine)}
UNITS = {key: unit for key, _, unit, _ in describe(Turbine)}
DOC = Path(__file__).resolve().parents[2] / "docs" / "tune.md"


def test_bounds_replace_fixing_removes_and_a_new_key_is_added():
    parameters, fixed = search_space(
        "inertial",
        [("control.inertial.H_wt", "2:6"), ("control.support.max_power", "1.1"), ("control.droop.k_dr", "5:9")],
        KEYS,
    )
    assert parameters == (
        TuneParameter("control.inertial.H_wt", 2.0, 6.0),
        TuneParameter("control.inertial.T_filter", 0.05, 1.0, log=True),
        TuneParameter("control.droop.k_dr", 5.0, 9.0),
    )
    assert fixed == (("control.support.max_power", 1.1),)


@pytest.mark.parametrize(
    ("controller", "bounds", "words"),
    [
        ("baseline", [], "has nothing to tune"),
        ("droop", [("control.droop.k_dr", "1"), ("control.support.max_power", "1")], "nothing left to search"),
        ("droop", [("control.droop.k_dr", "a:b")], "give LOW:HIGH or one VALUE"),
        ("droop", [("control.droop.k_dr", "1:2:3")], "give LOW:HIGH with LOW < HIGH"),
        ("droop", [("generator.model", "1:2")], "not a numeric template key"),
    ],
)
def test_refusals(controller, bounds, words):
    with pytest.raises(InputError, match=words):
        search_space(controller, bounds, KEYS)


def test_every_default_is_a_numeric_template_key_and_in_the_docs():
    doc = DOC.read_text(encoding="utf-8").splitlines()
    for parameters in SEARCH_SPACES.values():
        for p in parameters:
            assert KEYS[p.key].startswith("number")
            rows = [line for line in doc if line.split("|")[2:3] and f"`{p.key}`" in line.split("|")[2]]
            assert rows, p.key
            bounds = f"{p.low:g} … {p.high:g} {UNITS[p.key]}".rstrip()
            assert all(bounds in row and ("log" if p.log else "linear") in row for row in rows), (p.key, bounds)


@pytest.mark.parametrize(
    "constraints, message",
    [
        (["max_torque=100", "max_torque=50"], "given twice"),
        (["max_torque=nan"], "finite number"),
        (["min_rotor_speed=inf"], "finite number"),
        (["max_torque=-5"], "number >= 0"),
    ],
)
def test_a_constraint_given_twice_or_not_a_finite_limit_is_refused_before_any_trial(tmp_path, constraints, message):
    from click.testing import CliRunner

    from dlcrunner.cli import main

    args = ["tune", "--controller", "inertial", "--wind-speed", "7.5", "--trials", "1", "-o", str(tmp_path / "t")]
    for constraint in constraints:
        args += ["--constraint", constraint]
    result = CliRunner().invoke(main, args)
    assert result.exit_code == 2, result.output
    assert message in result.output and "Traceback" not in result.output
    assert not (tmp_path / "t").exists()  # nothing written: the study would keep the bad settings
