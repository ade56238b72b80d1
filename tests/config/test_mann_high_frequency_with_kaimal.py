"""``wind.mann_high_frequency = false`` turns off a Mann box's compensation: set with a Kaimal box it would
change nothing, so it is refused as ``wind.kaimal_scaling`` with a Mann box is, naming the key and the ways out."""

import pytest

from dlcrunner.errors import InputError
from dlcrunner.io.templates import load_turbine

MESSAGE = ("false turns off a Mann box's high-frequency compensation, and wind.turbulence = 'kaimal' makes a "
           "Kaimal box: remove it, or use wind.turbulence = 'mann'")  # fmt: skip


def test_no_compensation_with_a_kaimal_box_is_refused():
    with pytest.raises(InputError) as caught:
        load_turbine("nrel_5mw", [("wind.turbulence", "kaimal"), ("wind.mann_high_frequency", False)])
    assert (caught.value.key, caught.value.message) == ("wind.mann_high_frequency", MESSAGE)


def test_no_compensation_with_a_mann_box_loads():
    turbine = load_turbine("nrel_5mw", [("wind.turbulence", "mann"), ("wind.mann_high_frequency", False)])
    assert turbine.wind.mann_high_frequency is False
