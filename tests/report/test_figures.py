"""Line styles of the report's figures."""

import numpy as np

from dlcrunner.config import CONTROLLER_NAMES
from dlcrunner.report.figures import controller_colour


def test_every_controller_has_its_own_colour():
    colours = [controller_colour(name) for name in CONTROLLER_NAMES]
    assert len(set(colours)) == len(colours)


def test_campbell_figure_renders_modes_and_harmonics_to_a_png():
    import base64

    from dlcrunner.report.figures import campbell_figure

    png = campbell_figure(
        [7.0, 9.0, 12.1],
        {"tower 1st fore-aft": [0.31, 0.31, 0.31], "blade 1st flap (collective)": [0.71, 0.72, 0.75]},
        {"1P": [0.117, 0.15, 0.2017], "3P": [0.35, 0.45, 0.605]},
        title="NREL 5 MW",
    )
    assert base64.b64decode(png).startswith(b"\x89PNG")


def test_a_curve_under_another_is_named_in_the_legend():
    from dlcrunner.report.figures import LineStyle, Panel, PlotLine, hidden_lines

    x = np.linspace(0.0, 10.0, 50)
    style = LineStyle("#1f77b4", "-")
    two = PlotLine("inertial, 2dof", style, x, np.sin(x))
    four = PlotLine("inertial, 4dof", style, x, np.sin(x) + 1e-4)  # the same curve, drawn on top
    rigid = PlotLine("inertial, rigid", style, x, 1.5 * np.sin(x))
    assert hidden_lines([[Panel("7.5 m/s", (two, four, rigid))]]) == {"inertial, 2dof": "inertial, 4dof"}
    # visible in one panel: not hidden
    apart = PlotLine("inertial, 2dof", style, x, np.cos(x))
    grid = [[Panel("7.5 m/s", (two, four)), Panel("15 m/s", (apart, four))]]
    assert hidden_lines(grid) == {}


def test_gearbox_modes_far_above_the_harmonics_get_their_own_panel():
    import base64
    import struct

    from dlcrunner.report.figures import campbell_figure

    def height(png):  # the PNG's IHDR: width and height after the 16-byte signature and chunk header
        return struct.unpack(">II", base64.b64decode(png)[16:24])[1]

    rpm, harmonics = [7.0, 12.0], {"1P": [0.117, 0.2], "6P": [0.7, 1.2]}
    low = {"tower 1st fore-aft": [0.31, 0.31], "drivetrain 1st torsion": [2.1, 2.1]}
    one = campbell_figure(rpm, low, harmonics)
    two = campbell_figure(rpm, {**low, "drivetrain 4th torsion": [1400.0, 1400.0]}, harmonics)
    # a linear axis to 1400 Hz would flatten the tower at 0.3 Hz onto 1P: the 1400 Hz mode is drawn below
    assert height(two) > 1.4 * height(one)
