"""Bad load-case tables: every error names file:line:column, the value and what is allowed."""

import pytest

from dlcrunner.campaign import read_table
from dlcrunner.errors import InputError

COLUMNS = "dlc,wind_speed,seeds,duration,analysis,controller,gearbox,event_size,event_time,transient"
GOOD = {
    "dlc": "1.2",
    "wind_speed": "8",
    "seeds": "2",
    "duration": "600",
    "analysis": "ultimate",
    "controller": "baseline",
    "gearbox": "2dof",
    "event_size": "0.08",
    "event_time": "60",
    "transient": "10",
}


def table_error(tmp_path, header, row):
    """Message of the error of a table whose bad row is on line 4 (header on line 2)."""
    path = tmp_path / "bad.csv"
    path.write_text(f"# a bad table\n{header}\n1.2,8,1,600,ultimate" + "," * (header.count(",") - 4) + f"\n{row}\n")
    with pytest.raises(InputError) as error:
        read_table(path)
    return path, str(error.value)


def good_row(**changes):
    cells = {**GOOD, **changes}
    return ",".join(cells[column] for column in COLUMNS.split(","))


@pytest.mark.parametrize(
    ("column", "value", "allowed"),
    [
        ("wind_speed", "fast", "number"),
        ("wind_speed", "0", "> 0"),
        ("wind_speed", "-4", "> 0"),
        ("wind_speed", "4:0:10", "step"),
        ("wind_speed", "10:2:4", "below start"),
        ("wind_speed", "4:2", "start:step:stop"),
        ("wind_speed", "4;;8", "separated by ';'"),
        ("wind_speed", "4;6;4", "twice"),
        ("seeds", "0", ">= 1"),
        ("seeds", "two", "number"),
        ("seeds", "1.5", "whole number"),
        ("duration", "abc", "number"),
        ("duration", "-1", "> 0"),
        ("analysis", "extreme", "fatigue, ultimate"),
        ("controller", "pid", "inertial_comp"),
        ("gearbox", "5dof", "rigid, 2dof, 4dof"),
        ("event_size", "0.08;x", "number"),
        ("event_size", "2", "<= 1"),
        ("event_time", "600", "< duration"),
        ("event_time", "700", "< duration"),
        ("transient", "60", "< event_time"),
        ("transient", "-1", ">= 0"),
        ("dlc", "", "required"),
    ],
)
def test_bad_cell_names_file_line_column_and_value(tmp_path, column, value, allowed):
    path, message = table_error(tmp_path, COLUMNS, good_row(**{column: value}))
    assert f"{path}:4:{column}" in message and repr(value) in message and allowed in message


@pytest.mark.parametrize(
    ("column", "value", "allowed"),
    [
        ("psf", "0", "> 0"),
        ("psf", "high", "number"),
        ("probability", "2/month", "n/year"),
        ("probability", "1.5", "(0, 1]"),
        ("probability", "0/year", "> 0"),
        # issue 23: no upper bound; 1e300/year gave lifetime DELs of 1e100 kN. 52560 events of 600 s fill a year
        ("probability", "1e300/year", "at most 52560/year"),
        ("probability", "52561/year", "at most 52560/year"),
        ("turbulence_class", "D", "A+, A, B, C"),
        ("ti", "1.5", "<= 1"),
        ("grid.M", "fast", "number"),
        ("plant.n_turbines", "2.5", "whole number"),
        ("control.constant_power_region3", "yes", "true or false"),
        ("drivetrain.stage_ratios", "3", "list"),
    ],
)
def test_bad_optional_cell_names_file_line_column_and_value(tmp_path, column, value, allowed):
    path, message = table_error(
        tmp_path, f"dlc,wind_speed,seeds,duration,analysis,{column}", f"1.2,8,1,600,ultimate,{value}"
    )
    assert f"{path}:4:{column}" in message and repr(value) in message and allowed in message


def test_both_ti_and_turbulence_class_is_an_error(tmp_path):
    path, message = table_error(
        tmp_path, "dlc,wind_speed,seeds,duration,analysis,ti,turbulence_class", "1.2,8,1,600,fatigue,0.1,A"
    )
    assert f"{path}:4:ti" in message and "'0.1'" in message and "turbulence_class" in message


def test_default_event_time_after_the_end_of_a_row_with_an_event_is_an_error(tmp_path):
    header, row = "dlc,wind_speed,seeds,duration,analysis,event_size", "1.2,8,1,30,fatigue,0.05"
    path, message = table_error(tmp_path, header, row)
    assert f"{path}:4:event_time" in message and "60" in message and "< duration" in message


@pytest.mark.parametrize(
    ("columns", "cells"), [("", ""), (",event_size", ",0"), (",event_size,event_time", ",0,")]
)  # no event column, a zero event, an empty event time: the default 60 s past the end is not used
def test_a_row_without_an_event_needs_no_event_time_before_its_end(tmp_path, columns, cells):
    path = tmp_path / "short.csv"
    path.write_text(f"dlc,wind_speed,seeds,duration,analysis{columns}\n1.2,8,1,30,fatigue{cells}\n")
    (job,) = read_table(path)
    assert job.case["duration"] == 30.0 and job.case["event_size"] == 0.0


@pytest.mark.parametrize("event_size", ["0", ""])
def test_an_event_time_given_past_the_end_of_a_row_without_an_event_is_an_error(tmp_path, event_size):
    # issue 23: a 70 s event time in a 60 s row without an event ran without a word
    path = tmp_path / "short.csv"
    path.write_text(
        f"dlc,wind_speed,seeds,duration,analysis,event_size,event_time\n1.2,8,1,60,fatigue,{event_size},70\n"
    )
    with pytest.raises(InputError) as error:
        read_table(path)
    assert (
        f"{path}:2:event_time" in str(error.value)
        and "'70'" in str(error.value)
        and "< duration 60.0" in str(error.value)
    )


def test_unknown_column_lists_the_allowed_ones(tmp_path):
    path, message = table_error(tmp_path, "dlc,wind,seeds,duration,analysis", "1.2,8,1,600,fatigue")
    assert f"{path}:2:wind" in message and "'wind'" in message
    assert "wind_speed" in message and "turbulence_class" in message and "control" in message


def test_unknown_template_key_lists_its_section(tmp_path):
    path, message = table_error(tmp_path, "dlc,wind_speed,seeds,duration,analysis,grid.MM", "1.2,8,1,600,fatigue,8")
    assert f"{path}:2:grid.MM" in message and "'grid.MM'" in message and "Kp" in message


def test_unknown_template_section_lists_the_sections(tmp_path):
    path, message = table_error(tmp_path, "dlc,wind_speed,seeds,duration,analysis,gird.M", "1.2,8,1,600,fatigue,8")
    assert f"{path}:2:gird.M" in message and "grid" in message and "control" in message


def test_duplicate_column_is_an_error(tmp_path):
    path, message = table_error(tmp_path, "dlc,wind_speed,seeds,duration,analysis,seeds", "1.2,8,1,600,fatigue,2")
    assert f"{path}:2:seeds" in message and "twice" in message


def test_missing_required_column_is_named(tmp_path):
    path = tmp_path / "bad.csv"
    path.write_text("# no seeds\ndlc,wind_speed,duration,analysis\n1.2,8,600,fatigue\n")
    with pytest.raises(InputError) as error:
        read_table(path)
    assert f"{path}:2:seeds" in str(error.value) and "required" in str(error.value)


def test_table_without_rows_is_an_error(tmp_path):
    path = tmp_path / "bad.csv"
    path.write_text("# only a header\ndlc,wind_speed,seeds,duration,analysis\n# nothing else\n")
    with pytest.raises(InputError) as error:
        read_table(path)
    assert f"{path}:2" in str(error.value) and "empty table" in str(error.value)


def test_table_without_header_is_an_error(tmp_path):
    path = tmp_path / "bad.csv"
    path.write_text("# only comments\n\n")
    with pytest.raises(InputError) as error:
        read_table(path)
    assert str(path) in str(error.value) and "empty table" in str(error.value)


def test_row_with_more_cells_than_columns_is_an_error(tmp_path):
    path, message = table_error(tmp_path, "dlc,wind_speed,seeds,duration,analysis", "1.2,8,1,600,fatigue,extra")
    assert f"{path}:4" in message and "'extra'" in message


def test_row_with_fewer_cells_than_columns_is_an_error(tmp_path):
    # issue 23: a short row was accepted, its missing cells taken as the defaults
    header = "dlc,wind_speed,seeds,duration,analysis,event_size,event_time"
    path, message = table_error(tmp_path, header, "1.2,8,1,600,ultimate,0.08")
    assert f"{path}:4" in message and "6 cells" in message and "7 columns" in message and "event_time" in message


@pytest.mark.parametrize("control", ["\x1b", "\t", "\x7f"])
def test_a_control_character_in_a_cell_is_an_error(tmp_path, control):
    # issue 23: NUL bytes in cells were accepted (and carried into the description and the job name); a
    # NUL is refused from the bytes (test_input_edge_cases), the other control characters from the cell
    header = "dlc,wind_speed,seeds,duration,analysis,description"
    path, message = table_error(tmp_path, header, f"1.2,8,1,600,ultimate,gust{control}front")
    assert f"{path}:4:description" in message and repr(control) in message


@pytest.mark.parametrize("extra", ["", ";description;control.inertial.H_wt"])
def test_semicolon_separated_file_gets_a_hint(tmp_path, extra):
    # issue 23: with a dotted key in the header the message was "unknown template key 'dlc;description;…'"
    path = tmp_path / "bad.csv"
    path.write_text(f"dlc;wind_speed;seeds;duration;analysis{extra}\n1.2;8;1;600;fatigue{';;' if extra else ''}\n")
    with pytest.raises(InputError) as error:
        read_table(path)
    assert f"{path}:1" in str(error.value) and "semicolon-separated" in str(error.value)
    assert "comma-separated" in str(error.value) and "template key" not in str(error.value)


def test_missing_file_is_an_input_error(tmp_path):
    with pytest.raises(InputError, match="cannot read"):
        read_table(tmp_path / "absent.csv")


@pytest.mark.parametrize(
    ("column", "value"),
    [("fatigue.lifetime_years", "40"), ("fatigue.wind_class", "I"), ("fatigue.lifetime_equivalent_cycles", "2e7")],
)
def test_a_lifetime_assumption_column_is_refused_with_a_pointer_to_set(tmp_path, column, value):
    # the lifetime aggregation takes one set of assumptions per campaign: a per-row value was ignored
    path, message = table_error(
        tmp_path, f"dlc,wind_speed,seeds,duration,analysis,{column}", f"1.2,8,1,600,fatigue,{value}"
    )
    assert f"{path}:2:{column}" in message and "per campaign" in message and f"--set {column}=" in message
    assert "fatigue.wohler_exponents" in message


def test_wohler_exponent_columns_are_allowed_per_row(tmp_path):
    path = tmp_path / "ok.csv"
    path.write_text(
        "dlc,wind_speed,seeds,duration,analysis,fatigue.wohler_exponents.lss_torque\n1.2,8,1,600,fatigue,[4]\n"
    )
    (job,) = read_table(path)
    assert dict(job.overrides) == {"fatigue.wohler_exponents.lss_torque": [4.0]}


def test_a_template_cell_nested_too_deeply_names_its_line_and_column(tmp_path):
    """On main a cell of 50000 nested brackets was tomllib's RecursionError traceback."""
    deep = "[" * 50_000 + "]" * 50_000
    path, message = table_error(tmp_path, COLUMNS + ",rotor.tip_radius", good_row() + f',"{deep}"')
    assert message.startswith(f"{path}:4:rotor.tip_radius: ")
    assert message.endswith("arrays or tables nested too deeply for a value")
