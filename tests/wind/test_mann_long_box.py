"""Long Mann boxes in bounded memory: made one block of x-wavenumber planes at a time (issue 21).

Method (:func:`dlcrunner.wind.mann.mann_box`): the Mann tensor is stationary in x, so the Fourier
amplitudes of different k1 are independent (Mann 1998, §3) and the box is exactly the inverse FFT of
independently drawn blocks of k1 planes: per block the noise, the spectra and their (k2, k3)
transform, then one real FFT along x per component. There are no seams in x: the tests show that the
block-by-block box is the one inverse FFT of the whole spectrum (float32 rounding), that building the
stencil per block (a long box's) gives the stored stencil's box bit for bit, that the expected
spectrum is smooth across the block boundaries, and that the statistics of each half of a long box,
and across its periodic wrap (the only place the field could jump), are those of the whole.
"""

import math
import tracemalloc

import numpy as np
import pytest

from dlcrunner.wind import box as box_module
from dlcrunner.wind import generate, mann
from dlcrunner.wind.box import BoxGrid, box_grid, generation_bytes, rotor_effective_series
from dlcrunner.wind.mann import MannParameters, lazy_stencil, mann_box, mann_stencil, stencil_blocks

PARAMETERS = MannParameters(33.6, 3.9)
SMALL = BoxGrid(512, 8, 8, 4.0, 8.0, 8.0)


def test_a_stencil_built_per_block_gives_the_stored_stencils_box_bit_for_bit():
    stored = mann_box(mann_stencil(PARAMETERS, SMALL), 1.3, 7, 10.0)
    per_block = mann_box(lazy_stencil(PARAMETERS, SMALL), 1.3, 7, 10.0)
    for name in ("u", "v", "w"):
        assert np.array_equal(getattr(stored, name), getattr(per_block, name))
    assert stored.metadata == per_block.metadata


def test_block_by_block_box_is_the_one_inverse_fft_of_the_whole_spectrum(monkeypatch):
    # the same noise, drawn block after block, put into the whole (k1 ≥ 0, k2, k3) spectrum and
    # transformed at once in float64 by numpy (not scipy's per-block float32 transforms)
    monkeypatch.setattr(mann, "_BLOCK_WAVE_VECTORS", 40 * SMALL.ny * SMALL.nz)
    assert len(stencil_blocks(SMALL)) == 7
    stencil = mann_stencil(PARAMETERS, SMALL)
    generator = np.random.Generator(np.random.PCG64(3))
    spectra = np.zeros((3, SMALL.nx // 2 + 1, SMALL.ny, SMALL.nz), dtype=complex)
    for start, stop in stencil_blocks(SMALL):
        block = stencil.matrix[:, :, start:stop].astype(np.float64)
        noise = generator.standard_normal((2, 3, stop - start, SMALL.ny, SMALL.nz), dtype=np.float32)
        noise = (noise[0] + 1j * noise[1]) * np.float32(math.sqrt(0.5))
        spectra[:, start:stop] = np.einsum("ijbyz,jbyz->ibyz", block, noise)
    scale = 2.0 / math.sqrt(stencil.sums[0, 0])
    expected = [
        scale * np.fft.irfftn(s, s=(SMALL.ny, SMALL.nz, SMALL.nx), axes=(1, 2, 0), norm="forward") for s in spectra
    ]
    box = mann_box(stencil, 2.0, 3, 10.0)
    for field, reference in zip((box.u, box.v, box.w), expected, strict=True):
        np.testing.assert_allclose(field, reference, rtol=0, atol=2e-5 * np.abs(reference).max())


def test_the_expected_spectrum_is_smooth_across_the_block_boundaries(monkeypatch):
    # Σ over (k2, k3) of |C_1m|² per k1 plane: the jump from one plane to the next at a block
    # boundary (every 100 planes here) is no larger than between the planes either side of it
    grid = BoxGrid(4096, 8, 8, 2.0, 8.0, 8.0)
    monkeypatch.setattr(mann, "_BLOCK_WAVE_VECTORS", 100 * grid.ny * grid.nz)
    stencil = mann_stencil(PARAMETERS, grid)
    per_plane = np.einsum("mbyz,mbyz->b", stencil.matrix[0].astype(np.float64), stencil.matrix[0].astype(np.float64))
    steps = np.abs(np.diff(np.log(per_plane[1:-1])))  # planes 1 .. nx/2 − 1 (0 is zero, the last is Nyquist)
    assert len(stencil_blocks(grid)) == 21
    for start, _ in stencil_blocks(grid)[1:-1]:
        at = start - 2  # the step from plane start − 1 to plane start
        neighbours = np.concatenate([steps[at - 4 : at], steps[at + 1 : at + 5]])
        assert steps[at] <= 1.5 * neighbours.max()


def test_a_stencil_larger_than_the_limit_is_built_per_block_with_the_same_box(monkeypatch):
    generate._STENCILS.clear()
    whole = generate.cached_stencil(PARAMETERS, SMALL)
    monkeypatch.setattr(mann, "STORED_STENCIL_BYTES", 1.0)
    per_block = generate.cached_stencil(PARAMETERS, SMALL)
    assert whole.matrix is not None and per_block.matrix is None
    assert np.array_equal(mann_box(whole, 1.0, 2, 8.0).u, mann_box(per_block, 1.0, 2, 8.0).u)
    generate._STENCILS.clear()


def test_a_three_hour_box_of_the_5mw_rotor_is_within_the_memory_limit():
    grid = box_grid(63.0, 10800.0, 11.0)
    assert (grid.nx, grid.ny, grid.nz) == (32768, 32, 32)
    assert mann.stencil_bytes(grid) > mann.STORED_STENCIL_BYTES  # built per block, not kept
    assert generation_bytes(grid) < box_module.MEMORY_LIMIT
    box_module.check_memory(grid)


def test_traced_memory_of_a_long_box_stays_within_the_estimate():
    # numpy's allocations (tracemalloc): the per-block box holds about twice the box, not the stencil
    grid = BoxGrid(16384, 16, 16, 4.0, 8.0, 8.0)
    stencil = lazy_stencil(PARAMETERS, grid)
    tracemalloc.start()
    try:
        box = mann_box(stencil, 1.0, 1, 10.0)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    box_bytes = 3 * box.u.nbytes
    assert peak <= generation_bytes(grid)
    assert peak <= 2.2 * box_bytes + 0.1e9  # a stored stencil would add 1.5 × the box
    assert mann.stencil_bytes(grid) >= 1.5 * box_bytes


@pytest.fixture(scope="module")
def long_boxes():
    """12 seeds of a 32 km box (8192 planes at 4 m; 8 × 8 at 8 m), σ_u = 1 m/s, and its stencil."""
    grid = BoxGrid(8192, 8, 8, 4.0, 8.0, 8.0)
    stencil = mann_stencil(PARAMETERS, grid)
    return stencil, [mann_box(stencil, 1.0, seed, 10.0) for seed in range(1, 13)]


def _moments(boxes, planes):
    u = np.concatenate([b.u[planes].astype(np.float64).ravel() for b in boxes])
    w = np.concatenate([b.w[planes].astype(np.float64).ravel() for b in boxes])
    u -= u.mean()
    w -= w.mean()
    return np.array([np.mean(u * u), np.mean(w * w), np.mean(u * w)])


def test_each_half_of_a_long_box_has_the_variances_and_covariance_of_the_whole(long_boxes):
    # tolerances: var(u) 6 %, var(w) 4 %, <uw> 12 % of the stencil's expectation (12 seeds of 16 km
    # halves: about 480 integral scales of u each; seed-to-seed scatter about 5 % for var(u) of one half)
    stencil, boxes = long_boxes
    expected = np.array([1.0, stencil.variance_ratios[1], stencil.variance_ratios[2]])
    half = boxes[0].u.shape[0] // 2
    for planes in (slice(0, half), slice(half, None), slice(None)):
        moments = _moments(boxes, planes)
        assert moments[0] == pytest.approx(expected[0], rel=0.06)
        assert moments[1] == pytest.approx(expected[1], rel=0.04)
        assert moments[2] == pytest.approx(expected[2], rel=0.12)


def test_each_half_of_a_long_box_has_the_spectrum_of_the_whole(long_boxes):
    # u spectra of the halves by their own FFT (Hann window), banded in k1 L 0.3 .. 10, within 10 %
    _, boxes = long_boxes
    nx = boxes[0].u.shape[0]
    half = nx // 2
    window = np.hanning(half)[:, None, None]
    k1 = 2.0 * math.pi * np.fft.rfftfreq(half, 4.0)
    edges = np.geomspace(0.3, 10.0, 7) / PARAMETERS.length_scale
    bands = [(k1 >= a) & (k1 < b) for a, b in zip(edges[:-1], edges[1:], strict=True)]
    halves = []
    for planes in (slice(0, half), slice(half, None)):
        power = sum(np.mean(np.abs(np.fft.rfft(b.u[planes] * window, axis=0)) ** 2, axis=(1, 2)) for b in boxes)
        halves.append(np.array([power[band].mean() for band in bands]))
    np.testing.assert_allclose(halves[0] / halves[1], 1.0, atol=0.10)


def test_no_jump_in_value_or_slope_across_the_periodic_wrap(long_boxes):
    # the first and second differences of u and w across the wrap (plane nx − 1 to plane 0) against
    # the same differences everywhere inside the box: mean squares within 15 % (768 seam samples)
    _, boxes = long_boxes
    for name in ("u", "w"):
        fields = [getattr(b, name).astype(np.float64) for b in boxes]
        inside_1 = np.mean([np.mean(np.diff(f, axis=0) ** 2) for f in fields])
        inside_2 = np.mean([np.mean(np.diff(f, 2, axis=0) ** 2) for f in fields])
        seam_1 = np.mean([np.mean((f[0] - f[-1]) ** 2) for f in fields])
        seam_2 = np.mean(
            [np.mean(np.concatenate([f[0] - 2 * f[-1] + f[-2], f[1] - 2 * f[0] + f[-1]]) ** 2) for f in fields]
        )
        assert seam_1 == pytest.approx(inside_1, rel=0.15)
        assert seam_2 == pytest.approx(inside_2, rel=0.15)


def test_the_disk_average_of_a_long_box_is_taken_a_few_planes_at_a_time(monkeypatch):
    box = mann_box(mann_stencil(PARAMETERS, SMALL), 1.0, 4, 10.0)
    whole = rotor_effective_series(box, 20.0, 10.0, 0.05, 2000)
    monkeypatch.setattr(box_module, "_PLANES_AT_ONCE", 7)
    assert box_module._PLANES_AT_ONCE < box.u.shape[0]
    np.testing.assert_allclose(rotor_effective_series(box, 20.0, 10.0, 0.05, 2000), whole, rtol=0, atol=1e-12)
