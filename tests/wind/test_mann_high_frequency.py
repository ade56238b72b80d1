"""Mann high-frequency compensation (``wind.mann_high_frequency``, issue 19): the lateral alias images.

Reference: the model's one-point spectra by quadrature of the tensor over the whole (k2, k3) plane
(:func:`dlcrunner.wind.mann.mann_one_point_spectra`), against the box's expected spectrum at a grid
point, Σ_(k2, k3) C Cᵀ / Δk1 per k1 plane of the stencil (exact: no seeds; that a box realises its
stencil's spectrum is :mod:`tests.wind.test_mann_box`'s). A grid point holds only the lateral
wavenumbers up to the grid's Nyquist π/Δ; Mann (1998) Eq. (A.6) folds the images |n| ≤ 2 beyond it
onto them. Grid with the default's aspect: 2048 × 16 × 16 at 3.2 m × 4.5 m × 4.5 m (lateral Nyquist
k1 L = 23.5, along x 33), L = 33.6 m, Γ = 3.9.

Measured, compensated / plain, at k1 L = 6.4, 12.9, 19.3, 25.8, 33 (x Nyquist): u 0.98 / 0.82,
0.96 / 0.55, 0.93 / 0.33, 0.88 / 0.20, 0.83 / 0.11; v and w ≥ 0.93 / ≥ 0.37; u–w ≥ 0.82 / ≥ 0.16.
"""

import math

import numpy as np
import pytest

from dlcrunner.config import SimulationCase
from dlcrunner.io.templates import load_turbine
from dlcrunner.wind.box import BoxGrid
from dlcrunner.wind.generate import box_key_fields, generated_box
from dlcrunner.wind.mann import MannParameters, mann_one_point_spectra, mann_stencil

PARAMETERS = MannParameters(33.6, 3.9)
GRID = BoxGrid(2048, 16, 16, 3.2, 4.5, 4.5)
PLANES = np.array([200, 400, 600, 700, 800, 1023])  # k1 L 6.4, 12.9, 19.3, 22.5 (lateral Nyquist 23.5), 25.8, 33


def expected_over_model(high_frequency: bool) -> dict:
    """The stencil's expected one-point spectra over the model's at :data:`PLANES`, for uu, vv, ww, uw."""
    stencil = mann_stencil(PARAMETERS, GRID, high_frequency)
    dk1 = 2.0 * math.pi / (GRID.nx * GRID.dx)
    c = stencil.matrix[:, :, PLANES].astype(np.float64)
    phi = np.einsum("imbyz,jmbyz->ijb", c, c) / dk1  # two-sided spectral density per rad/m at αε = 1
    model = mann_one_point_spectra(PLANES * dk1, *PARAMETERS, 1.0)
    return {
        name: phi[i, j] / model[name]
        for name, (i, j) in {"uu": (0, 0), "vv": (1, 1), "ww": (2, 2), "uw": (0, 2)}.items()
    }


@pytest.fixture(scope="module")
def compensated():
    return expected_over_model(True)


def test_compensated_u_spectrum_within_10_percent_up_to_the_lateral_nyquist_and_18_at_the_x_nyquist(compensated):
    assert np.all(np.abs(compensated["uu"][:4] - 1.0) < 0.10)
    assert np.all(np.abs(compensated["uu"] - 1.0) < 0.18)


@pytest.mark.parametrize("name", ["vv", "ww"])
def test_compensated_v_and_w_spectra_within_8_percent_up_to_the_x_nyquist(compensated, name):
    np.testing.assert_allclose(compensated[name], 1.0, atol=0.08)


def test_compensated_uw_co_spectrum_within_10_percent_up_to_the_lateral_nyquist(compensated):
    np.testing.assert_allclose(compensated["uw"][:4], 1.0, atol=0.10)


def test_without_compensation_the_grid_point_lacks_half_of_u_at_half_the_lateral_nyquist(compensated):
    plain = expected_over_model(False)
    assert plain["uu"][1] < 0.6 and plain["uu"][-1] < 0.15
    assert np.all(compensated["uu"] - plain["uu"] > 0.15)


def test_the_template_key_is_on_by_default_and_reaches_the_box():
    case = SimulationCase.from_dict({"wind_speed": 10.0, "ti": 0.1, "seed": 4, "duration": 20.0})
    default = load_turbine("nrel_5mw", [("wind.turbulence", "mann")])
    plain = load_turbine("nrel_5mw", [("wind.turbulence", "mann"), ("wind.mann_high_frequency", False)])
    assert default.wind.mann_high_frequency is True and plain.wind.mann_high_frequency is False
    on, off = generated_box("mann", default, case), generated_box("mann", plain, case)
    assert on.metadata["high_frequency"] is True and off.metadata["high_frequency"] is False
    assert not np.allclose(on.u, off.u)
    fields = (GRID, 10.0, 1.0, 4, 90.0)
    assert box_key_fields("mann", *fields) != box_key_fields("mann", *fields, mann_high_frequency=False)
