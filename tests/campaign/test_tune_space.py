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


def tune_refusal(tmp_path, *extra) -> list[str]:
    from click.testing import CliRunner

    from dlcrunner.cli import main

    args = ["tune", "--controller", "inertial", "--wind-speed", "7.5", "--trials", "1", "-o", str(tmp_path / "t")]
    result = CliRunner().invoke(main, [*args, *extra])
    assert result.exit_code == 2, result.output
    assert not (tmp_path / "t").exists()  # refused before the study exists
    return result.output.strip().splitlines()


def test_a_param_given_twice_is_refused_naming_it(tmp_path):
    """On main the last of ``--param H_wt=2:3 --param H_wt=4:5`` silently won."""
    lines = tune_refusal(tmp_path, "--param", "control.inertial.H_wt=2:3", "--param", "control.inertial.H_wt=4:5")
    assert lines == ["error: --param: control.inertial.H_wt: '4:5': given twice; give each key once"]


def test_a_set_of_a_searched_key_is_refused_with_the_param_that_fixes_it(tmp_path):
    """On main a warning spoke of a 'table column' and the --set had no effect: every trial sets the key."""
    lines = tune_refusal(tmp_path, "--set", "control.inertial.H_wt=3")
    assert lines == [
        "error: --set: control.inertial.H_wt: 3: this key is searched (1 to 8 s); fix it with --param "
        "control.inertial.H_wt=3, or search other bounds with --param control.inertial.H_wt=LOW:HIGH"
    ]


def test_a_set_of_a_key_a_param_fixes_is_refused(tmp_path):
    """On main the --param value silently replaced the --set one (it came later in the overrides)."""
    lines = tune_refusal(tmp_path, "--param", "control.inertial.T_filter=0.1", "--set", "control.inertial.T_filter=0.2")
    message = "also fixed by --param control.inertial.T_filter=0.1; give it once"
    assert lines == [f"error: --set: control.inertial.T_filter: 0.2: {message}"]


@pytest.mark.parametrize("duration", ["-5", "0"])
def test_a_duration_not_after_the_transient_names_duration(tmp_path, duration):
    """On main the message named --event-time."""
    lines = tune_refusal(tmp_path, "--duration", duration)
    assert lines == [f"error: --duration: {float(duration)!r}: must be more than the transient, 0 s"]


def test_the_sampler_with_constraints_prints_no_optuna_warning():
    """Optuna 5 deprecates ``constraints_func`` (FutureWarning) and Optuna 4 calls it experimental: silenced
    where dlc tune makes its sampler, and only there (a warning of ours or of another call still shows)."""
    import warnings

    from dlcrunner.campaign.tune import TuneSpec, _sampler

    spec = TuneSpec("inertial", SEARCH_SPACES["inertial"], 7.5, 1, 30.0, 10.0, 0.08, constraints=(("max_torque", 1.0),))
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        _sampler(spec, 0)
        warnings.warn("another", FutureWarning, stacklevel=1)
    assert [str(w.message) for w in caught] == ["another"]


def test_a_fixed_param_out_of_range_or_not_finite_names_its_own_key(tmp_path):
    """On main ``--param control.inertial.H_wt=1000`` (or ``=inf``) was named as a bound of T_filter."""
    lines = tune_refusal(tmp_path, "--param", "control.inertial.H_wt=1000")
    assert lines == ["error: --param: control.inertial.H_wt: 1000.0 is out of range; must be <= 100 s"]
    lines = tune_refusal(tmp_path, "--param", "control.inertial.H_wt=inf")
    assert lines == ["error: --param: control.inertial.H_wt: 'inf': a fixed value is a finite number"]


def test_a_batch_of_more_jobs_than_a_campaign_takes_is_refused(tmp_path):
    """On main ``--batch 1000000000`` asked a billion trials into study.db before any job ran (it hung)."""
    lines = tune_refusal(tmp_path, "--trials", "1000000000", "--batch", "1000000000")
    assert lines == ["error: command line: --batch 1000000000 x --seeds 2: more than 100000 jobs at once; use a "
                     "smaller batch or fewer seeds (the trials run batch after batch)"]  # fmt: skip
