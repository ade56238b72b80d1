"""``wind.kaimal_scaling`` scales a Kaimal box's amplitudes: set with a Mann box it changed nothing and was
silently ignored (issue 23); it is refused, naming the key, the value and the two ways out."""

import pytest
from click.testing import CliRunner

from dlcrunner.cli import main
from dlcrunner.errors import InputError
from dlcrunner.io.templates import load_turbine

MESSAGE = ("'variance' scales a Kaimal box's amplitudes, and wind.turbulence = 'mann' makes a Mann box: remove it, "
           "or use wind.turbulence = 'kaimal'")  # fmt: skip


def test_variance_scaling_with_a_mann_box_is_refused():
    with pytest.raises(InputError) as caught:
        load_turbine("windpact_1.5mw", [("wind.turbulence", "mann"), ("wind.kaimal_scaling", "variance")])
    assert (caught.value.key, caught.value.message) == ("wind.kaimal_scaling", MESSAGE)


def test_variance_scaling_with_a_kaimal_box_loads():
    turbine = load_turbine("windpact_1.5mw", [("wind.turbulence", "kaimal"), ("wind.kaimal_scaling", "variance")])
    assert turbine.wind.kaimal_scaling == "variance"


def test_dlc_wind_judges_the_scaling_by_the_box_it_makes(tmp_path):
    """``dlc wind --model`` names the box: with ``--model mann`` the scaling is refused, exit 2, nothing written."""
    arguments = ["wind", "--wind-speed", "8", "--set", "wind.kaimal_scaling=variance", "-o", str(tmp_path / "box")]
    result = CliRunner().invoke(main, [*arguments, "--model", "mann"])
    assert result.exit_code == 2 and result.output.strip() == f"error: --set: wind.kaimal_scaling: {MESSAGE}"
    assert not (tmp_path / "box").exists()
