"""Bad input on the command line: one clear line naming the key, exit code 2, no traceback."""

import pytest
from click.testing import CliRunner

from dlcrunner.cli import main


def invoke(*args):
    result = CliRunner().invoke(main, list(args))
    return result.exit_code, result.output + (result.stderr if result.stderr_bytes is not None else "")


def assert_clean_error(code, text, *fragments):
    assert code == 2, text
    assert "Traceback" not in text
    for fragment in fragments:
        assert fragment in text, text


def test_unknown_set_key_is_named():
    code, text = invoke("steady", "--set", "grid.H=4")
    assert_clean_error(code, text, "--set", "grid.H", "unknown key", "tau_t")


def test_unknown_set_section_is_named():
    code, text = invoke("modes", "--set", "gird.M=4")
    assert_clean_error(code, text, "--set", "gird", "unknown key", "grid")


def test_bad_set_value_names_key_value_and_range():
    code, text = invoke("steady", "--set", "grid.M=-1")
    assert_clean_error(code, text, "grid.M", "-1", "must be > 0")


def test_set_without_equals_sign():
    code, text = invoke("steady", "--set", "grid.M")
    assert_clean_error(code, text, "section.key=value")


def test_unknown_template_lists_the_bundled_ones():
    code, text = invoke("modes", "--turbine", "vestas_v999")
    assert_clean_error(code, text, "vestas_v999", "windpact_1.5mw", "nrel_5mw")


def test_template_with_a_syntax_error_names_the_file_and_line(tmp_path):
    bad = tmp_path / "broken.toml"
    bad.write_text("[rotor]\nn_blades = = 3\n")
    code, text = invoke("steady", "--turbine", str(bad))
    assert_clean_error(code, text, str(bad), "line 2")


@pytest.mark.parametrize(
    "change, fragments",
    [
        (("[grid]", "[grid]\nH = 3.0"), ("grid.H", "unknown key")),
        (("[plant]\nn_turbines = ", "[plant]\nn_turbines = -"), ("plant.n_turbines", "must be >= 0")),
    ],
)
def test_template_with_a_bad_key_names_the_file_and_key(tmp_path, change, fragments):
    from dlcrunner.io.templates import resolve_template

    text = resolve_template("windpact_1.5mw").read_text()
    assert change[0] in text
    bad = tmp_path / "bad.toml"
    bad.write_text(text.replace(change[0], change[1], 1))
    code, output = invoke("modes", "--turbine", str(bad))
    assert_clean_error(code, output, str(bad), *fragments)


def test_bad_case_value_is_named():
    code, text = invoke("sim", "--wind-speed", "-3", "--duration", "10", "-o", "x.parquet")
    assert_clean_error(code, text, "wind_speed", "-3")


def test_version_and_help():
    from dlcrunner import __version__

    code, text = invoke("--version")
    assert code == 0 and __version__ in text
    for command in ("sim", "steady", "modes"):
        code, text = invoke(command, "--help")
        assert code == 0 and "[" in text  # units in brackets in the option help


def test_stats_of_a_file_that_is_not_parquet(tmp_path):
    bad = tmp_path / "bad.parquet"
    bad.write_text("hello")
    code, text = invoke("stats", str(bad))
    assert_clean_error(code, text, str(bad), "not a readable Parquet file")


@pytest.mark.parametrize(
    "args",
    [
        ("sim", "--wind-speed", "8", "--controller", "inertal"),
        ("report", "nodir"),
        ("envelope", "nodir", "-o", "e.parquet"),
        ("sim", "--wind-spee", "8"),
    ],
)
def test_usage_errors_are_one_line(args):
    # click's usage errors (bad choice, missing folder, unknown option) through the same one-line format
    code, text = invoke(*args)
    assert code == 2, text
    lines = {line for line in text.splitlines() if line.strip()}  # the runner echoes stderr into output too
    assert len(lines) == 1 and next(iter(lines)).startswith("error: "), text
    assert "Usage:" not in text and "Traceback" not in text
