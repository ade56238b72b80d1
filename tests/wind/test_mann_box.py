"""Mann boxes against the Mann model's own analytic one-point spectra, coherence and variances.

Reference: the tensor integrated over (k2, k3) by an independent polar quadrature
(:func:`dlcrunner.wind.mann.mann_one_point_spectra`, itself checked against the closed-form
von Kármán spectra at Γ = 0). Box: 1024 × 32 × 32 at 4 m (4096 m × 128 m × 128 m), L = 33.6 m
(IEC: 0.8 × 42 m), Γ = 3.9, σ_u = 2 m/s, 24 seeds (the lowest band, k1 L 0.25-0.36, holds two
FFT bins of a field correlated across the whole 128 m cross-section: over sets of 8 seeds its ratio
scatters 0.93-1.26). Tolerances: the box resolves k1 L from about
0.25 (lateral box 3.8 L) to 5 (a fifth of the grid's Nyquist wavenumber); outside that the
finite box is known to depart (Mann 1998, §3.2). Spectra within 12 % band by band, the
magnitude-squared coherence within 0.08.
"""

import math

import numpy as np
import pytest

from dlcrunner.wind.box import BoxGrid
from dlcrunner.wind.mann import (
    MannParameters,
    mann_box,
    mann_coherence,
    mann_one_point_spectra,
    mann_stencil,
    von_karman_one_point_spectra,
)

LENGTH, GAMMA, SIGMA = 33.6, 3.9, 2.0
GRID = BoxGrid(1024, 32, 32, 4.0, 4.0, 4.0)
SEEDS = range(1, 25)
SEPARATIONS = (1, 2, 4)  # [grid cells] of 4 m, lateral


@pytest.fixture(scope="module")
def statistics():
    stencil = mann_stencil(MannParameters(LENGTH, GAMMA), GRID)
    k1 = 2.0 * math.pi * np.fft.rfftfreq(GRID.nx, GRID.dx)[1:]
    density = GRID.dx / (2.0 * math.pi * GRID.nx)  # |FFT|² → two-sided spectral density per rad/m
    spectra = {name: np.zeros(k1.size) for name in ("uu", "vv", "ww", "uw")}
    cross = {s: np.zeros(k1.size, dtype=complex) for s in SEPARATIONS}
    power = {s: np.zeros((2, k1.size)) for s in SEPARATIONS}
    for seed in SEEDS:
        box = mann_box(stencil, SIGMA, seed, 10.0)
        u, v, w = (np.fft.rfft(c.astype(np.float64), axis=0)[1:] for c in (box.u, box.v, box.w))
        spectra["uu"] += np.mean(np.abs(u) ** 2, axis=(1, 2)) * density
        spectra["vv"] += np.mean(np.abs(v) ** 2, axis=(1, 2)) * density
        spectra["ww"] += np.mean(np.abs(w) ** 2, axis=(1, 2)) * density
        spectra["uw"] += np.mean((u * np.conj(w)).real, axis=(1, 2)) * density
        for s in SEPARATIONS:
            cross[s] += np.mean(u[:, :-s] * np.conj(u[:, s:]), axis=(1, 2))
            power[s] += [np.mean(np.abs(u[:, :-s]) ** 2, axis=(1, 2)), np.mean(np.abs(u[:, s:]) ** 2, axis=(1, 2))]
    edges = np.geomspace(0.25 / LENGTH, 5.0 / LENGTH, 9)
    centres = np.sqrt(edges[1:] * edges[:-1])
    bands = [(k1 >= a) & (k1 < b) for a, b in zip(edges[:-1], edges[1:], strict=True)]

    def banded(values):
        return np.array([values[band].mean() for band in bands])

    coherence = {s: banded(np.abs(cross[s]) ** 2 / (power[s][0] * power[s][1])) for s in SEPARATIONS}
    return {
        "stencil": stencil,
        "centres": centres,
        "spectra": {name: banded(values / len(SEEDS)) for name, values in spectra.items()},
        "coherence": coherence,
    }


def test_quadrature_reproduces_the_closed_form_von_karman_spectra():
    k1 = np.geomspace(1e-3, 1.0, 7)
    numeric = mann_one_point_spectra(k1, LENGTH, 0.0)
    exact = von_karman_one_point_spectra(k1, LENGTH)
    for name in ("uu", "vv", "ww"):
        np.testing.assert_allclose(numeric[name], exact[name], rtol=2e-4)


def test_hub_sigma_over_seeds_meets_the_target():
    # a long, laterally coarse box (16 km, 8 × 8 at 16 m) and 32 seeds: the hub σ of one seed
    # scatters by about 8 % (the 10-minute σ is itself random), the mean of 32 by about 1.5 %
    grid = BoxGrid(4096, 8, 8, 4.0, 16.0, 16.0)
    stencil = mann_stencil(MannParameters(LENGTH, GAMMA), grid)
    hub = [float(np.std(mann_box(stencil, SIGMA, seed, 10.0).u[:, 4, 4])) for seed in range(1, 33)]
    assert np.mean(hub) == pytest.approx(SIGMA, rel=0.05)


def test_expected_variance_ratios_of_the_box_against_the_analytic_model(statistics):
    k1 = np.geomspace(1e-4, 1e2, 300)
    model = mann_one_point_spectra(k1, LENGTH, GAMMA)
    total = {name: np.trapezoid(values, k1) for name, values in model.items()}
    vv, ww, uw = statistics["stencil"].variance_ratios  # exact sums over the box's wave vectors
    # infinite-domain analytic: σv/σu 0.718, σw/σu 0.525, <uw>/σu² -0.244; the 128 m box: 0.744, 0.524, -0.273
    assert math.sqrt(vv) == pytest.approx(math.sqrt(total["vv"] / total["uu"]), rel=0.05)
    assert math.sqrt(ww) == pytest.approx(math.sqrt(total["ww"] / total["uu"]), rel=0.02)
    assert uw == pytest.approx(total["uw"] / total["uu"], rel=0.15)


def test_realised_variances_over_seeds_match_the_stencil_expectation():
    # 300 seeds of a small box: the sample means of var(u), var(v), var(w), <uw> for σ_u = 1
    # against the stencil's exact sums, within 3 standard errors
    stencil = mann_stencil(MannParameters(LENGTH, GAMMA), BoxGrid(64, 8, 8, 4.0, 4.0, 4.0))
    samples = np.array(
        [
            [np.var(box.u), np.var(box.v), np.var(box.w), np.mean(box.u * box.w)]
            for box in (mann_box(stencil, 1.0, seed, 10.0) for seed in range(300))
        ]
    )
    expected = np.array([1.0, *stencil.variance_ratios])
    error = samples.std(axis=0) / math.sqrt(len(samples))
    assert np.all(np.abs(samples.mean(axis=0) - expected) < 3.0 * error)


@pytest.mark.parametrize("name", ["uu", "vv", "ww", "uw"])
def test_one_point_spectra_against_the_analytic_model(statistics, name):
    alpha_epsilon = statistics["stencil"].alpha_epsilon * SIGMA**2
    centres = statistics["centres"]
    reference = mann_one_point_spectra(centres, LENGTH, GAMMA, alpha_epsilon)[name]
    resolved = centres * LENGTH >= (0.6 if name == "vv" else 0.25)  # v has the largest lateral scales
    ratio = statistics["spectra"][name][resolved] / reference[resolved]
    np.testing.assert_allclose(ratio, 1.0, atol=0.12)


@pytest.mark.parametrize("cells", SEPARATIONS)
def test_lateral_u_coherence_against_the_analytic_model(statistics, cells):
    centres = statistics["centres"]
    reference = mann_coherence(centres, cells * GRID.dy, 0.0, LENGTH, GAMMA)
    np.testing.assert_allclose(statistics["coherence"][cells], reference, atol=0.08)


def test_u_and_w_are_negatively_correlated_as_shear_requires(statistics):
    assert statistics["spectra"]["uw"].max() < 0.0


def test_same_seed_same_box_and_another_seed_another():
    stencil = mann_stencil(MannParameters(LENGTH, GAMMA), BoxGrid(64, 8, 8, 4.0, 4.0, 4.0))
    first, again, other = (mann_box(stencil, 1.0, seed, 10.0) for seed in (5, 5, 6))
    assert np.array_equal(first.u, again.u) and np.array_equal(first.w, again.w)
    assert not np.allclose(first.u, other.u)
