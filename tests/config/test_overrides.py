"""``--set section.key=value`` parsing and application."""

import pytest

from dlcrunner.config import apply_overrides, parse_override
from dlcrunner.errors import InputError


def test_values_are_parsed_as_toml_literals():
    assert parse_override("grid.M=10") == ("grid.M", 10)
    assert parse_override("control.constant_power_region3=false") == ("control.constant_power_region3", False)
    assert parse_override("drivetrain.stage_ratios=[1, 2, 3.5]") == ("drivetrain.stage_ratios", [1, 2, 3.5])
    assert parse_override("wind.turbulence_class=B") == ("wind.turbulence_class", "B")


def test_missing_equals_sign_is_an_input_error():
    with pytest.raises(InputError, match="section.key=value"):
        parse_override("grid.M")


def test_key_without_section_is_an_input_error():
    with pytest.raises(InputError, match="dotted key"):
        parse_override("M=3")


def test_value_is_not_a_section():
    with pytest.raises(InputError, match=r"'grid.M' is a value, not a section"):
        apply_overrides({"grid": {"M": 8}}, [("grid.M.x", 3)])


def test_override_does_not_touch_the_original():
    data = {"grid": {"M": 8}}
    changed = apply_overrides(data, [("grid.M", 3)])
    assert changed["grid"]["M"] == 3 and data["grid"]["M"] == 8


def test_optional_table_may_be_created():
    changed = apply_overrides({"control": {}}, [("control.inertial.H_wt", 6.0)])
    assert changed["control"]["inertial"]["H_wt"] == 6.0


def test_a_value_nested_too_deeply_is_an_input_error_naming_the_key():
    """On main ``--set rotor.tip_radius=[[[…]]]`` (50000 deep) was tomllib's RecursionError traceback."""
    with pytest.raises(InputError) as caught:
        parse_override("rotor.tip_radius=" + "[" * 50_000 + "]" * 50_000)
    assert (caught.value.source, caught.value.key) == ("--set", "rotor.tip_radius")
    assert caught.value.message == "arrays or tables nested too deeply for a value"
