"""blade.precurve: one value per aerodynamic station or none (a straight blade); a bad one is named."""

import pytest

from dlcrunner.errors import InputError
from dlcrunner.io.templates import load_turbine


def test_a_straight_template_has_no_precurve():
    assert load_turbine("nrel_5mw").blade.precurve == ()


def test_a_precurve_of_another_length_than_the_span_is_refused_with_both_lengths():
    with pytest.raises(InputError, match=r"blade\.precurve.*2 values; span has 30"):
        load_turbine("iea_3.4mw", [("blade.precurve", [0.0, -1.0])])


def test_a_precurve_beyond_20_m_is_refused():
    with pytest.raises(InputError, match=r"blade\.precurve\[29\]: -25.0 is out of range; must be >= -20 m"):
        load_turbine("iea_3.4mw", [("blade.precurve", [0.0] * 29 + [-25.0])])
