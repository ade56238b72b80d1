"""``tower.mode_shapes`` and the polynomial shapes' keys: one clear line naming the key, exit 2 from the CLI."""

import pytest
from click.testing import CliRunner

from dlcrunner.cli import main
from dlcrunner.errors import InputError
from dlcrunner.io.templates import load_turbine


def refusal(overrides):
    with pytest.raises(InputError) as caught:
        load_turbine("nrel_5mw", overrides)
    return caught.value


def test_the_default_is_the_beam_and_the_template_carries_elastodyns_coefficients():
    tower = load_turbine("nrel_5mw").tower
    assert tower.mode_shapes == "beam"
    assert tower.fore_aft_shape_1 == (0.7004, 2.1963, -5.6202, 6.2275, -2.504)  # TwFAM1Sh(2..6)
    assert tower.side_side_shape_2 == (-121.21, 184.415, -224.904, 298.536, -135.838)  # TwSSM2Sh(2..6)


def test_coefficients_that_do_not_sum_to_one_are_refused_naming_the_key_and_the_sum():
    error = refusal([("tower.fore_aft_shape_2", [1.0, 1.0, 0.0, 0.0, 0.0])])
    assert error.key == "tower.fore_aft_shape_2"
    assert "sums to 2" in error.message and "within 0.0015" in error.message


def test_elastodyns_tolerance_of_0_0015_on_the_sum_is_kept():
    # the NREL 5 MW's TwSSM2Sh sums to 0.999: ElastoDyn accepts it, so must this
    assert load_turbine("nrel_5mw", [("tower.side_side_shape_1", [1.0014, 0.0, 0.0, 0.0, 0.0])])
    assert refusal([("tower.side_side_shape_1", [1.0016, 0.0, 0.0, 0.0, 0.0])]).key == "tower.side_side_shape_1"


def test_polynomial_without_a_shape_names_the_missing_key():
    error = refusal([("tower.mode_shapes", "polynomial"), ("tower.side_side_shape_1", None)])
    assert error.key == "tower.side_side_shape_1" and "polynomial" in error.message


def test_a_shape_needs_five_coefficients():
    assert "5 values" in refusal([("tower.fore_aft_shape_1", [0.5, 0.5])]).message


def test_an_unknown_choice_lists_the_allowed_ones():
    message = refusal([("tower.mode_shapes", "elastodyn")]).message
    assert "'beam'" in message and "'polynomial'" in message


def test_the_command_line_prints_one_line_and_exits_2():
    result = CliRunner().invoke(
        main, ["modes", "--turbine", "nrel_5mw", "--set", "tower.fore_aft_shape_1=[1, 1, 1, 1, 1]"]
    )
    assert result.exit_code == 2
    lines = result.output.strip().splitlines()
    assert len(lines) == 1 and "tower.fore_aft_shape_1" in lines[0] and "Traceback" not in result.output
