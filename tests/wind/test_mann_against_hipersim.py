"""Mann boxes against an independent implementation: DTU's ``hipersim`` (skipped when it is not installed).

Same tensor parameters (L = 33.6 m, Γ = 3.9, αε^(2/3) = 1), same grid, periodic in every direction
(hipersim's ``double_xyz=(False, False, False)``), 16 seeds each (different generators, so the
comparison is statistical). hipersim follows Mann (1998) with its own low-wavenumber correction
(Eq. (47), a sinc-weighted integral over the cells where the tensor varies) where ours averages the
tensor over those cells; its compensation ``HighFreqComp=2`` takes the alias images isotropic where
ours keeps the shear (so its u–w co-spectrum gets nothing from them).

Measured (16 seeds, 1024 × 32 × 32 at 4 m, no compensation), ours over hipersim's: var u 0.93
(the two seed sets' standard error 7 %), var v 1.07 (3 %), var w 0.98 (1.6 %), <uw> 0.95 (6 %);
spectra in k1 L 0.9-10 within 4 % for u, v, w and u–w; in k1 L 0.5-0.9 v is 17 % higher in ours (the
two low-wavenumber corrections differ where the 128 m cross-section holds one or two v eddies).
"""

import math
import warnings

import numpy as np
import pytest

from dlcrunner.wind.box import BoxGrid
from dlcrunner.wind.mann import MannParameters, mann_box, mann_stencil

hipersim = pytest.importorskip("hipersim")

PARAMETERS = MannParameters(33.6, 3.9)
SEEDS = range(1, 17)


def statistics(grid: BoxGrid, fields, edges) -> tuple[np.ndarray, np.ndarray]:
    """One-point (var u, var v, var w, <uw>) [m²/s²] and banded spectra (4, bands) [m³/s²] of a box."""
    u, v, w = (np.asarray(c, dtype=np.float64) for c in fields)
    k1 = 2.0 * math.pi * np.fft.rfftfreq(grid.nx, grid.dx)[1:]
    density = grid.dx / (2.0 * math.pi * grid.nx)
    transforms = [np.fft.rfft(c, axis=0)[1:] for c in (u, v, w)]
    spectra = [np.mean(np.abs(x) ** 2, axis=(1, 2)) * density for x in transforms]
    spectra.append(np.mean((transforms[0] * np.conj(transforms[2])).real, axis=(1, 2)) * density)
    bands = [(k1 >= a) & (k1 < b) for a, b in zip(edges[:-1], edges[1:], strict=True)]
    moments = np.array([u.var(), v.var(), w.var(), np.mean((u - u.mean()) * (w - w.mean()))])
    return moments, np.array([[s[band].mean() for band in bands] for s in spectra])


def both(grid: BoxGrid, high_frequency: bool, seeds, edges):
    """Seed means of :func:`statistics` for our boxes and hipersim's, at αε^(2/3) = 1."""
    stencil = mann_stencil(PARAMETERS, grid, high_frequency)
    sigma = math.sqrt(stencil.sums[0, 0])  # the σ_u whose αε^(2/3) is 1
    ours = []
    for seed in seeds:
        box = mann_box(stencil, sigma, seed, 10.0)
        ours.append(statistics(grid, (box.u, box.v, box.w), edges))
    theirs = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for seed in seeds:
            field = hipersim.MannTurbulenceField.generate(
                alphaepsilon=1.0, L=PARAMETERS.length_scale, Gamma=PARAMETERS.gamma, Nxyz=(grid.nx, grid.ny, grid.nz),
                dxyz=(grid.dx, grid.dy, grid.dz), seed=seed, HighFreqComp=2 if high_frequency else 0,
                double_xyz=(False, False, False),
            )  # fmt: skip
            theirs.append(statistics(grid, field.uvw, edges))
    return [np.mean([s[i] for s in ours], axis=0) for i in (0, 1)], [
        np.mean([s[i] for s in theirs], axis=0) for i in (0, 1)
    ]


@pytest.fixture(scope="module")
def uncompensated():
    grid = BoxGrid(1024, 32, 32, 4.0, 4.0, 4.0)
    return both(grid, False, SEEDS, np.geomspace(0.9, 10.0, 5) / PARAMETERS.length_scale)


def test_one_point_variances_and_uw_covariance_agree(uncompensated):
    # tolerances: about 1.5 × the two seed sets' standard error for u and v (large scales), 4 % for w, 12 % for uw
    (ours, _), (theirs, _) = uncompensated
    ratio = ours / theirs
    assert ratio[0] == pytest.approx(1.0, abs=0.11)
    assert ratio[1] == pytest.approx(1.0, abs=0.10)
    assert ratio[2] == pytest.approx(1.0, abs=0.04)
    assert ratio[3] == pytest.approx(1.0, abs=0.12)


def test_spectra_and_uw_co_spectrum_agree_band_by_band(uncompensated):
    (_, ours), (_, theirs) = uncompensated
    np.testing.assert_allclose(ours / theirs, 1.0, atol=0.08)


def test_high_frequency_compensations_agree_on_u_v_w_where_they_act():
    # a laterally coarse grid (lateral Nyquist at k1 L = 13): the bands k1 L 2 .. 40, 4 seeds, within 8 %
    # (measured: u 0.99-1.03, v 1.01-1.06, w 0.99-1.01). Both fold the images |n| ≤ 2 only, so both lack
    # the same part beyond them (our expected v falls from 0.99 to 0.76 of the model over these bands);
    # hipersim takes the images isotropic, we evaluate the sheared tensor at them (Eq. (A.6) as written)
    grid = BoxGrid(512, 16, 16, 2.0, 8.0, 8.0)
    (_, ours), (_, theirs) = both(grid, True, range(1, 5), np.geomspace(2.0, 40.0, 5) / PARAMETERS.length_scale)
    np.testing.assert_allclose(ours[:3] / theirs[:3], 1.0, atol=0.08)
