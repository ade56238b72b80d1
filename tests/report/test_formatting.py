"""How the report writes values."""

from dlcrunner.report.formatting import format_change


def test_relative_changes_read_as_percentages():
    assert format_change(0.0712) == "+7.1 %"
    assert format_change(-0.00001) == "±0.0 %"
    assert format_change(float("inf")) == "n/a (zero baseline)"
