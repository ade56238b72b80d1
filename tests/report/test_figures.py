"""Line styles of the report's figures."""

from dlcrunner.config import CONTROLLER_NAMES
from dlcrunner.report.figures import controller_colour


def test_every_controller_has_its_own_colour():
    colours = [controller_colour(name) for name in CONTROLLER_NAMES]
    assert len(set(colours)) == len(colours)
