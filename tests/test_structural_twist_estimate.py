"""tools/structural_twist_estimate.py: the twisted blade shapes and the 1P lateral-force measurement it reports.

The shapes are checked by a limit (no twist: the untwisted modes back from their integrated curvature) and
by a closed form (a uniform twist turns the whole shape: components cos θ, sin θ); the 1P balance by the
edge mode's gravity response, against dlcrunner's own steady 8 m/s run (tip edge deflection 0.452 sin ψ m,
the last 60 s of 120 s, docs/openfast-reference.md).
"""

import math
import sys
from pathlib import Path

import numpy as np
import pytest

REPOSITORY = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPOSITORY))

from dlcrunner.io.templates import load_turbine  # noqa: E402
from dlcrunner.structure.blade_modes import blade_modes_of  # noqa: E402
from tools.structural_twist_estimate import blade_shapes, one_p_response  # noqa: E402

POINT_8 = (8.0, 9.1657 * math.pi / 30.0, 0.0)  # [m/s], [rad/s], [rad]: dlcrunner's steady 8 m/s


@pytest.fixture(scope="module")
def blade():
    turbine = load_turbine("nrel_5mw")
    return turbine, blade_modes_of(turbine)


def test_without_twist_the_integrated_curvature_gives_back_the_modes(blade):
    _, modes = blade
    out, inp, _ = blade_shapes(modes, [0.0, 1.0], np.zeros(2), twisted=True)
    plain_out, plain_in, _ = blade_shapes(modes, [0.0, 1.0], np.zeros(2), twisted=False)
    assert np.abs(out - plain_out).max() < 2e-4 and np.abs(inp - plain_in).max() < 2e-4


def test_a_uniform_twist_turns_each_whole_shape(blade):
    _, modes = blade
    theta = math.radians(10.0)
    out, inp, _ = blade_shapes(modes, [0.0, 1.0], np.full(2, theta), twisted=True)
    assert out[0, -1] == pytest.approx(math.cos(theta), abs=2e-4) and inp[0, -1] == pytest.approx(
        math.sin(theta), abs=2e-4
    )
    assert out[2, -1] == pytest.approx(-math.sin(theta), abs=2e-4) and inp[2, -1] == pytest.approx(
        math.cos(theta), abs=2e-4
    )


def test_the_untwisted_edge_response_to_the_weight_is_the_kernels(blade):
    turbine, modes = blade
    _, q_s, _ = one_p_response(turbine, modes, blade_shapes(modes, [0.0, 1.0], np.zeros(2), twisted=False), POINT_8)
    assert q_s[2] == pytest.approx(0.452, rel=0.03)  # dlcrunner's run: 0.452 m (this balance: 0.456 m)
