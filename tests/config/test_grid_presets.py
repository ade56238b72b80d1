"""Named grid sets: applied first by --set or a table column, then overridable (the grid becomes custom)."""

import pytest

from dlcrunner.errors import InputError
from dlcrunner.grid.presets import GRID_PRESETS
from dlcrunner.io.templates import load_turbine


@pytest.mark.parametrize("name", list(GRID_PRESETS))
def test_a_preset_sets_all_its_keys(name):
    grid = load_turbine("windpact_1.5mw", [("grid.preset", name)]).grid
    assert grid.preset == name
    for key, value in GRID_PRESETS[name].values.items():
        assert getattr(grid, key) == value


def test_an_override_after_the_preset_wins_and_marks_the_grid_custom():
    # the preset is applied first whatever its position in the overrides
    grid = load_turbine("windpact_1.5mw", [("grid.M", 12.0), ("grid.preset", "island")]).grid
    assert grid.M == 12.0
    assert grid.preset == "custom"
    assert grid.T_R == GRID_PRESETS["island"].values["T_R"]


def test_the_old_grid_is_reachable():
    grid = load_turbine("windpact_1.5mw", [("grid.preset", "fast_first_order")]).grid
    assert (grid.prime_mover, grid.Ki, grid.tau_t, grid.K_m) == ("first_order", 2.0, 0.5, 1.0)


def test_unknown_preset_names_the_key_and_lists_the_presets():
    with pytest.raises(InputError, match=r"grid\.preset.*'nope'.*allowed: 'custom', 'anderson_mirheydar'"):
        load_turbine("windpact_1.5mw", [("grid.preset", "nope")])


def test_a_template_whose_values_contradict_its_preset_is_refused(tmp_path):
    text = (load_turbine.__globals__["resolve_template"]("windpact_1.5mw")).read_text()
    bad = tmp_path / "bad.toml"
    bad.write_text(text.replace('[grid]\nprime_mover = "reheat"\nM = 8.0', '[grid]\nprime_mover = "reheat"\nM = 9.0'))
    with pytest.raises(InputError, match=r"grid\.M.*9\.0.*differs from grid\.preset 'anderson_mirheydar'"):
        load_turbine(str(bad))


def test_a_preset_that_is_not_a_name_is_bad_input():
    with pytest.raises(InputError, match=r"grid\.preset.*\[1\].*is not a grid preset"):
        load_turbine("windpact_1.5mw", [("grid.preset", [1])])
