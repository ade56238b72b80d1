"""The tower's structural damping as ElastoDyn defines it, with its polynomial shapes (issue 19).

ElastoDyn's ``TwrSSDmp``/``TwrFADmp`` (1 % for the NREL 5 MW) is the damping ratio of the tower
alone, without its top mass or gravity, applied as a stiffness-proportional damper
``c = 2 ζ K⁰ / ω⁰`` (``Coeff`` in ElastoDyn.f90). With the rotor-nacelle assembly on top, the 1st
mode's ratio is then about ``ζ f / f⁰``: OpenFAST v5.0.0's free decay of the parked turbine in
vacuum gives 0.352 % in both directions (tests/data/openfast_reference/tower_free_decay.csv).
dlcrunner damped each coordinate with ``2 ζ √(K M)`` of the loaded tower, 1.0 %: 2.9 times
OpenFAST's, which held down TwrBsMxt's 1st side-to-side band in the same-box run.
"""

import math
import pathlib

import numpy as np
import pandas as pd
import pytest

from dlcrunner.io.templates import load_turbine
from dlcrunner.structure.system_modes import system_modes
from dlcrunner.structure.tower_shape_names import SHAPE_KEYS
from dlcrunner.structure.tower_shapes import polynomial_tower_shapes, tower_dampers, tower_shapes

DECAY = pd.read_csv(pathlib.Path(__file__).parents[1] / "data" / "openfast_reference" / "tower_free_decay.csv",
                    comment="#").set_index("channel")  # fmt: skip
MODE = {"side_side": ("tower 1st side-to-side", "TTDspSS"), "fore_aft": ("tower 1st fore-aft", "TTDspFA")}


@pytest.fixture(scope="module")
def polynomial():
    return load_turbine("nrel_5mw", [("tower.mode_shapes", "polynomial")])


@pytest.mark.parametrize("direction", list(MODE))
def test_one_shape_with_a_top_mass_and_no_gravity_has_the_ratio_times_the_frequency_drop(polynomial, direction):
    """Closed form: one coordinate, ``K = K⁰``, ``M = M⁰ + m_t φ(H)²``: ``c / (2 √(K M)) = ζ √(M⁰ / M) = ζ ω / ω⁰``."""
    tower = polynomial.tower
    stiffness = tower.fore_aft_stiffness if direction == "fore_aft" else tower.side_side_stiffness
    coefficients = [getattr(tower, key) for key in SHAPE_KEYS[direction]]
    alone = polynomial_tower_shapes(tower.height, tower.station_fraction, tower.mass_density, stiffness, 0.0,
                                    coefficients, gravity=False)  # fmt: skip
    loaded = tower_shapes(tower, tower.top_mass, direction)
    c = tower_dampers(tower, direction, loaded)[0]
    k, m0 = alone.stiffness[0, 0], alone.mass[0, 0]
    m = m0 + tower.top_mass * loaded.top_shape[0] ** 2  # the fitted coefficients sum to 1 within 1e-4
    assert loaded.mass[0, 0] == pytest.approx(m, rel=1e-12)
    assert c / (2.0 * math.sqrt(k * m)) == pytest.approx(tower.damping_ratio * math.sqrt(m0 / m), rel=1e-12)
    assert math.sqrt(m0 / m) < 0.4  # the top mass is 7.5 times the shape's share of the tower's own


@pytest.mark.parametrize("direction", list(MODE))
def test_the_first_tower_modes_damping_is_openfasts_free_decay(polynomial, direction):
    name, channel = MODE[direction]
    modes = {m.name: m for m in system_modes(polynomial, locked_generator=True, gearbox="2dof")}
    reference = DECAY.loc[channel]
    assert modes[name].damped_frequency == pytest.approx(reference["frequency_hz"], rel=0.005)
    assert modes[name].damping_ratio == pytest.approx(reference["damping_ratio"], rel=0.02)


def test_the_beams_modes_keep_the_ratio_on_the_loaded_tower():
    """``tower.mode_shapes = beam`` (the default) damps each loaded mode with the template's ratio."""
    turbine = load_turbine("nrel_5mw")
    shapes = tower_shapes(turbine.tower, turbine.tower.top_mass, "side_side")
    c = tower_dampers(turbine.tower, "side_side", shapes)
    expected = 2.0 * turbine.tower.damping_ratio * np.sqrt(np.diag(shapes.stiffness) * np.diag(shapes.mass))
    np.testing.assert_allclose(c, expected, rtol=1e-12)
