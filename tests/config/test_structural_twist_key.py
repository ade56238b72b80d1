"""``blade.structural_twist``: ElastoDyn's ``StrcTwst`` in the templates, optional, its length checked in one line."""

from click.testing import CliRunner

from dlcrunner.cli import main
from dlcrunner.io.templates import load_turbine


def test_the_templates_carry_elastodyns_structural_twist():
    blade = load_turbine("nrel_5mw").blade
    assert len(blade.structural_twist) == len(blade.structure_fraction) == 49
    assert blade.structural_twist[0] == 13.308 and blade.structural_twist[-1] == 0.0  # StrcTwst, first and last row
    assert load_turbine("windpact_1.5mw").blade.structural_twist[0] == 11.1


def test_a_template_without_it_is_untwisted():
    assert load_turbine("nrel_5mw", [("blade.structural_twist", [])]).blade.structural_twist == ()


def test_a_wrong_length_is_refused_naming_the_key_the_count_and_exits_2():
    result = CliRunner().invoke(main, ["modes", "--turbine", "nrel_5mw", "--set", "blade.structural_twist=[1, 2]"])
    assert result.exit_code == 2
    lines = result.output.strip().splitlines()
    assert len(lines) == 1 and "blade.structural_twist" in lines[0] and "2 values" in lines[0]
    assert "49" in lines[0] and "Traceback" not in result.output
