"""Mann (1994, 1998) uniform-shear turbulence: the spectral tensor, its stencil on a box, the box.

* :func:`mann_parameters` -- IEC 61400-1 Annex C parameters: L = 0.8 Λ1, Γ = 3.9.
* :func:`distortion_matrix` -- the matrix C(k) with Φ(k) = C(k) C(k)ᵀ (Mann 1998, Eq. (46)).
* :func:`mann_stencil` -- C(k) √(Δk³) on a box's wavenumber grid at αε^(2/3) = 1; depends only
  on (L, Γ, grid, compensation), so it is computed once and reused across seeds (in memory here, on
  disk through :mod:`dlcrunner.io.wind_cache`); :func:`lazy_stencil` for a long box, whose stencil
  is built block by block as the box is made instead of kept.
* :func:`mann_box` -- one seeded box: complex white noise × stencil, one block of x-wavenumber
  planes at a time, inverse FFT (float32).
* :func:`mann_one_point_spectra` and :func:`mann_coherence` (from :mod:`dlcrunner.wind.mann_tensor`)
  -- the model's analytic one-point spectra F_11, F_22, F_33, F_13 and two-point u-coherence, by
  quadrature of the tensor over (k2, k3), independent of the box's FFT grid (the tests' reference).

Notes
-----
Rapid-distortion tensor of uniform shear dU/dz (Mann 1994, Eqs. (12)-(17)): with the eddy
lifetime β(k) = Γ (kL)^(-2/3) [₂F₁(1/3, 17/6; 4/3; -(kL)^-2)]^(-1/2), the undistorted wave
vector k0 = (k1, k2, k30), k30 = k3 + β k1, the von Kármán energy spectrum
E(k0) = αε^(2/3) L^(5/3) (k0 L)^4 / (1 + (k0 L)^2)^(17/6) and

    C1 = β k1² (k0² − 2 k30² + β k1 k30) / (k² (k1² + k2²)),
    C2 = k2 k0² (k1² + k2²)^(-3/2) [atan(k30/s) − atan(k3/s)],   s = √(k1² + k2²),
    ζ1 = C1 − (k2/k1) C2,   ζ2 = (k2/k1) C1 + C2,

the velocity's Fourier amplitude is dZ(k) = C(k) dW(k) with (Mann 1998, Eq. (46))

    C = √(E(k0) / 4π) / k0² · [[ζ1 k2,        k30 − ζ1 k1,   −k2],
                                 [ζ2 k2 − k30,  −ζ2 k1,        k1 ],
                                 [k0² k2 / k², −k0² k1 / k²,  0  ]].

The arctan difference is Mann's ``atan(β k1 s / (k0² − k30 k1 β))`` without its branch jump
(the two agree wherever that denominator is positive; it is the integral along the distortion,
Mann 1994 Eq. (16)). Γ = 0 gives the isotropic von Kármán tensor.

Discretisation (Mann 1998, §3): u(x) = Σ_k C(k) √(Δk1 Δk2 Δk3) n(k) e^{ik·x} on the box's
periodic wavenumber grid, n complex standard Gaussian. Storage is the half spectrum along x (k1 ≥ 0,
every k2, k3; ``irfft`` along x): a plane 0 < k1 < Nyquist carries itself and its implicit
conjugate; the Nyquist plane, of which ``irfft`` takes the real part, is multiplied by √2 so that
it carries its full variance; and the k1 = 0 plane is zero: it would be constant in time at every
point, so each point's time mean over the box period is exactly the mean wind and its expected
variance over the period is exactly σ_u². αε^(2/3) is set from the discrete sum so that this
expected hub-point σ_u equals the target (the box's own variance, not the infinite-domain one, so
the finite lateral box and the unresolved small scales do not lower it). The box is time-ordered:
plane ``i`` passes the rotor at ``t = i Δx / V`` (Taylor), i.e. the physical position x = −i Δx
upstream, which the stencil builds in by evaluating C at −k1.

High-frequency compensation (``high_frequency``, Mann 1998 Eq. (A.6)): a grid point holds the
lateral wavenumbers up to π/Δy, π/Δz only; the images beyond, Φ(k1, k2 + 2π n2/Δy, k3 + 2π n3/Δz)
with |n2|, |n3| ≤ :data:`HIGH_FREQUENCY_ORDER`, are added to each resolved wave vector's tensor and
the stencil is its Cholesky factor, so the grid points carry the model's one-point spectra up to
the box's Nyquist (with order 2, 0.88 of u's expected spectrum at 1.1 × the lateral Nyquist and 0.83
at 1.4 ×, against 0.20 and 0.11 without: tests/wind/test_mann_high_frequency.py).

References
----------
J. Mann, The spatial structure of neutral atmospheric surface-layer turbulence, J. Fluid Mech.
273, 141-168, 1994.
J. Mann, Wind field simulation, Probabilistic Engineering Mechanics 13(4), 269-282, 1998.
IEC 61400-1:2019, Annex C.3 (Mann uniform shear turbulence model).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from dlcrunner.wind.box import BoxGrid, TurbulenceBox, centred_box, check_memory
from dlcrunner.wind.mann_tensor import (
    distortion_matrix,
    eddy_lifetime,
    mann_coherence,
    mann_one_point_spectra,
    von_karman_one_point_spectra,
)
from dlcrunner.wind.turbulence import turbulence_length_scale

__all__ = [
    "HIGH_FREQUENCY_ORDER",
    "MANN_GAMMA",
    "MANN_LENGTH_FACTOR",
    "MannParameters",
    "MannStencil",
    "distortion_matrix",
    "eddy_lifetime",
    "lazy_stencil",
    "mann_box",
    "mann_coherence",
    "mann_one_point_spectra",
    "mann_parameters",
    "mann_stencil",
    "stencil_blocks",
    "stencil_bytes",
    "von_karman_one_point_spectra",
]

MANN_LENGTH_FACTOR = 0.8
"""IEC 61400-1:2019 Annex C.3: the Mann length scale L = 0.8 Λ1 [-]."""

MANN_GAMMA = 3.9
"""IEC 61400-1:2019 Annex C.3: the shear distortion parameter Γ [-]."""

_STENCIL_VERSION = 2  # bump when the stencil's definition changes: the disk cache is keyed by it


class MannParameters(NamedTuple):
    """Length scale and shear distortion of the Mann tensor."""

    length_scale: float  # [m] L
    gamma: float  # [-] Γ


def mann_parameters(hub_height: float) -> MannParameters:
    """IEC 61400-1 Annex C.3 parameters at ``hub_height`` [m]: L = 0.8 Λ1, Γ = 3.9."""
    return MannParameters(MANN_LENGTH_FACTOR * turbulence_length_scale(hub_height), MANN_GAMMA)


# --------------------------------------------------------------------------------------------
# The stencil on a box and the box
# --------------------------------------------------------------------------------------------
class MannStencil(NamedTuple):
    """C(−k1, k2, k3) √(Δk³) on a box's half spectrum along x, at αε^(2/3) = 1 (module notes)."""

    matrix: np.ndarray | None  # [m/s per unit noise] float32 (3, 3, nx//2 + 1, ny, nz); None: built block by block
    grid: BoxGrid
    parameters: MannParameters
    high_frequency: bool  # [-] the lateral alias images are in (Mann 1998 Eq. (A.6))
    sums: np.ndarray | None  # [m²/s²] (3, 3) expected one-point covariance of the box at αε^(2/3) = 1

    @property
    def alpha_epsilon(self) -> float:
        """αε^(2/3) giving an expected hub-point σ_u of 1 m/s on this grid [m^(4/3)/s²]."""
        return 1.0 / float(self.sums[0, 0])

    @property
    def variance_ratios(self) -> tuple[float, float, float]:
        """Expected σ_v²/σ_u², σ_w²/σ_u², <uw>/σ_u² of the box [-]."""
        s = self.sums
        return (float(s[1, 1] / s[0, 0]), float(s[2, 2] / s[0, 0]), float(s[0, 2] / s[0, 0]))


CELL_AVERAGED_INDICES = 3
"""Cells with |n2|, |n3| ≤ this and |k1| ≤ this × the lateral Δk use the cell-averaged tensor [-]."""

HIGH_FREQUENCY_ORDER = 2
"""Lateral alias images |n2|, |n3| ≤ this of the high-frequency compensation (Mann 1998 Eq. (A.6); HAWC2's) [-]."""

STORED_STENCIL_BYTES = 3.0e8
"""Largest stencil kept whole (in memory and the cache) [B]; a longer box's is built block by block as it is made."""

_SUB_POINTS = 16  # [-] midpoint sub-grid per axis of a cell-averaged cell
_CELLS_AT_ONCE = 256  # [-] cells averaged at once (256 × 16² sub-points: float64 temporaries ~ 20 MB)
_BLOCK_WAVE_VECTORS = 2**16  # [-] wave vectors of one stencil block (float64 temporaries ~ 25 MB)


def stencil_bytes(grid: BoxGrid) -> float:
    """Size of a whole stored stencil of ``grid`` [B]: 9 float32 per stored wave vector."""
    return 36.0 * (grid.nx // 2 + 1) * grid.ny * grid.nz


def stencil_blocks(grid: BoxGrid) -> list[tuple[int, int]]:
    """The fixed partition ``[(start, stop), ...]`` of the stored k1 indices 0 .. nx//2 into blocks [-].

    Both the stored and the block-by-block stencil use it, so their floats (and their sums) are the same.
    """
    planes = grid.nx // 2 + 1
    size = max(1, _BLOCK_WAVE_VECTORS // (grid.ny * grid.nz))
    return [(start, min(planes, start + size)) for start in range(0, planes, size)]


def _plane_weights(grid: BoxGrid, start: int, stop: int) -> tuple[np.ndarray, np.ndarray]:
    """Amplitude factor and variance weight of the stored k1 planes ``start .. stop − 1`` [-].

    A plane 0 < i < nx/2 carries itself and its implicit conjugate (weight 2); the k1 = 0 plane is
    zero (weight 0); the Nyquist plane i = nx/2 (even nx) enters ``irfft`` by its real part only, so
    it is multiplied by √2 and weighs ½ (per unit of the amplified |C|²).
    """
    index = np.arange(start, stop)
    nyquist = (grid.nx % 2 == 0) & (index == grid.nx // 2)
    weight = np.where(index == 0, 0.0, np.where(nyquist, 0.5, 2.0))
    return np.where(nyquist, math.sqrt(2.0), 1.0), weight


def _cholesky3(phi: np.ndarray) -> np.ndarray:
    """Lower Cholesky factors (3, 3, ...) of symmetric positive semi-definite 3 × 3 matrices ``phi`` (3, 3, ...).

    A relative 1e-12 of the trace is added to the diagonal (a single-wave-vector tensor is of rank 2:
    incompressibility); zero matrices give zero factors.
    """
    jitter = 1e-12 * (phi[0, 0] + phi[1, 1] + phi[2, 2])
    a = phi + jitter * np.eye(3).reshape(3, 3, *([1] * (phi.ndim - 2)))
    factor = np.zeros_like(phi)
    with np.errstate(divide="ignore", invalid="ignore"):
        factor[0, 0] = np.sqrt(np.maximum(a[0, 0], 0.0))
        factor[1, 0] = a[1, 0] / factor[0, 0]
        factor[2, 0] = a[2, 0] / factor[0, 0]
        factor[1, 1] = np.sqrt(np.maximum(a[1, 1] - factor[1, 0] ** 2, 0.0))
        factor[2, 1] = (a[2, 1] - factor[2, 0] * factor[1, 0]) / factor[1, 1]
        factor[2, 2] = np.sqrt(np.maximum(a[2, 2] - factor[2, 0] ** 2 - factor[2, 1] ** 2, 0.0))
    return np.nan_to_num(factor, nan=0.0, posinf=0.0, neginf=0.0)


def _tensor(c: np.ndarray) -> np.ndarray:
    """Φ = C Cᵀ of matrices C (3, 3, ...)."""
    return np.einsum("im...,jm...->ij...", c, c)


def _cell_averaged(k1, k2, k3, dk2, dk3, length_scale, gamma) -> np.ndarray:
    """The tensor (3, 3, n) averaged over the (k2, k3) cells around each node.

    Near the k1 axis the tensor varies within one lateral cell (it grows as 1/k² where
    k2, k3 ≪ k1 small), so the node value misrepresents the cell's variance, most of all for w
    (Mann 1998, §3.2). The average over the cell (a midpoint sub-grid) keeps Σ_cells Φ̄ Δk² equal
    to the integral ∫∫ Φ dk2 dk3, i.e. the one-point spectra.
    """
    offsets = (np.arange(_SUB_POINTS) + 0.5) / _SUB_POINTS - 0.5
    phi = np.empty((3, 3, k1.size))
    for start in range(0, k1.size, _CELLS_AT_ONCE):  # a long box has thousands of planes near the axis
        cells = slice(start, start + _CELLS_AT_ONCE)
        sub2 = k2[cells, None, None] + dk2 * offsets[None, :, None]
        sub3 = k3[cells, None, None] + dk3 * offsets[None, None, :]
        c = distortion_matrix(k1[cells, None, None], sub2, sub3, length_scale, gamma)
        phi[:, :, cells] = np.einsum("imnab,jmnab->ijn", c, c) / _SUB_POINTS**2
    return phi


def _alias_images(k1, k2, k3, grid: BoxGrid, length_scale: float, gamma: float) -> np.ndarray:
    """Σ over the lateral images n ≠ 0 of Φ(k1, k2 + 2π n2/Δy, k3 + 2π n3/Δz), |n2|, |n3| ≤ the order (3, 3, ...).

    The box holds the field at its grid points only: the variance of the lateral wavenumbers beyond
    the grid's Nyquist (π/Δy, π/Δz) appears there folded onto the resolved ones (aliasing). Adding the
    images to each resolved wave vector's tensor gives the grid points the one-point spectra, the
    u–w cross-spectrum and the lateral covariances of the continuous field (Mann 1998 Eq. (A.6),
    the images taken in (k2, k3) only, as HAWC2 and hipersim do; here with the sheared tensor).
    """
    phi = 0.0
    order = HIGH_FREQUENCY_ORDER
    for n2 in range(-order, order + 1):
        for n3 in range(-order, order + 1):
            if n2 == 0 and n3 == 0:
                continue
            shifted = distortion_matrix(
                k1, k2 + 2.0 * math.pi * n2 / grid.dy, k3 + 2.0 * math.pi * n3 / grid.dz, length_scale, gamma
            )
            phi = phi + _tensor(shifted)
    return phi


def _stencil_block(parameters: MannParameters, grid: BoxGrid, start: int, stop: int, high_frequency: bool):
    """The stencil of the stored k1 planes ``start .. stop − 1`` (float32 (3, 3, b, ny, nz)) and its sums (3, 3).

    Built in float64 (module notes): C at −k1 (the time-ordered box); the cells next to the k1 axis
    (:data:`CELL_AVERAGED_INDICES`) take the Cholesky factor of the cell-averaged tensor; with
    ``high_frequency`` every wave vector takes the Cholesky factor of its tensor plus its lateral
    alias images (:func:`_alias_images`). The sums are Σ w(k1) C_im C_jm over the block.
    """
    length_scale, gamma = parameters
    dk1, dk2, dk3 = (2.0 * math.pi / (n * d) for n, d in ((grid.nx, grid.dx), (grid.ny, grid.dy), (grid.nz, grid.dz)))
    k1 = -dk1 * np.arange(start, stop)  # −k1: the time-ordered box (module notes)
    k2 = 2.0 * math.pi * np.fft.fftfreq(grid.ny, grid.dy)
    k3 = 2.0 * math.pi * np.fft.fftfreq(grid.nz, grid.dz)
    big1, big2, big3 = k1[:, None, None], k2[None, :, None], k3[None, None, :]
    c = distortion_matrix(big1, big2, big3, length_scale, gamma)
    near = CELL_AVERAGED_INDICES
    lateral = np.abs(np.fft.fftfreq(grid.ny, 1.0 / grid.ny)) <= near
    vertical = np.abs(np.fft.fftfreq(grid.nz, 1.0 / grid.nz)) <= near
    rows = np.flatnonzero((np.abs(k1) <= near * max(dk2, dk3)) & (k1 != 0.0))
    near_cells = np.meshgrid(rows, np.flatnonzero(lateral), np.flatnonzero(vertical), indexing="ij")
    i1, i2, i3 = (a.ravel() for a in near_cells)
    if high_frequency:
        phi = _tensor(c) + _alias_images(big1, big2, big3, grid, length_scale, gamma)
        if rows.size:
            phi[:, :, i1, i2, i3] = _cell_averaged(k1[i1], k2[i2], k3[i3], dk2, dk3, length_scale, gamma) + (
                phi[:, :, i1, i2, i3] - _tensor(c[:, :, i1, i2, i3])
            )
        c = _cholesky3(phi)
    elif rows.size:
        c[:, :, i1, i2, i3] = _cholesky3(_cell_averaged(k1[i1], k2[i2], k3[i3], dk2, dk3, length_scale, gamma))
    amplitude, weight = _plane_weights(grid, start, stop)
    c *= math.sqrt(dk1 * dk2 * dk3) * amplitude[None, None, :, None, None]
    c[:, :, weight == 0.0] = 0.0  # the k1 = 0 plane
    sums = np.einsum("b,ijb->ij", weight, np.einsum("imbyz,jmbyz->ijb", c, c))
    return c.astype(np.float32), sums


def mann_stencil(parameters: MannParameters, grid: BoxGrid, high_frequency: bool = True) -> MannStencil:
    """Build the whole stencil of ``parameters`` on ``grid`` (no cache here; see :mod:`dlcrunner.wind.generate`).

    Parameters
    ----------
    parameters : MannParameters
        L [m] and Γ [-].
    grid : BoxGrid
        The box's points and spacings [m].
    high_frequency : bool
        Add the lateral alias images (the high-frequency compensation, ``wind.mann_high_frequency``) [-].

    Notes
    -----
    The blocks of :func:`stencil_blocks`, each by ``_stencil_block``, stored as float32 at
    αε^(2/3) = 1; the expected one-point covariance Σ w(k1) C Cᵀ is kept beside it, and a box for σ_u
    is scaled by σ_u / √Σ_11 (:func:`mann_box`). :func:`lazy_stencil` builds the same blocks while a
    box is generated instead of keeping them.
    """
    check_memory(grid, stored_stencil=True)
    matrix = np.empty((3, 3, grid.nx // 2 + 1, grid.ny, grid.nz), dtype=np.float32)
    sums = np.zeros((3, 3))
    for start, stop in stencil_blocks(grid):
        matrix[:, :, start:stop], block_sums = _stencil_block(parameters, grid, start, stop, high_frequency)
        sums += block_sums
    return MannStencil(matrix, grid, MannParameters(*parameters), bool(high_frequency), sums)


def lazy_stencil(parameters: MannParameters, grid: BoxGrid, high_frequency: bool = True) -> MannStencil:
    """A stencil whose blocks :func:`mann_box` builds as it needs them (the same floats as :func:`mann_stencil`'s).

    For a long box, whose whole stencil would be larger than the box (:data:`STORED_STENCIL_BYTES`):
    each box then pays the stencil's build, but holds only one block of it at a time.
    """
    return MannStencil(None, grid, MannParameters(*parameters), bool(high_frequency), None)


def stencil_key_fields(parameters: MannParameters, grid: BoxGrid, high_frequency: bool = True) -> dict:
    """What the stencil depends on (its disk cache key)."""
    return {
        "stencil": "mann",
        "version": _STENCIL_VERSION,
        "length_scale": float(parameters.length_scale),
        "gamma": float(parameters.gamma),
        "grid": grid._asdict(),
        "high_frequency": bool(high_frequency),
    }


def mann_box(stencil: MannStencil, sigma: float, seed: int, mean_wind_speed: float) -> TurbulenceBox:
    """One seeded Mann box of fluctuations with expected hub-point σ_u = ``sigma`` [m/s].

    Parameters
    ----------
    stencil : MannStencil
        From :func:`mann_stencil` or :func:`lazy_stencil` [-].
    sigma : float
        Target σ_1 [m/s].
    seed : int
        Seed of the complex white noise, ``numpy.random.PCG64(seed)`` [-].
    mean_wind_speed : float
        V [m/s]: plane ``i`` passes the rotor at ``i Δx / V``.

    Notes
    -----
    The Mann tensor is stationary in x, so the box is made one block of k1 planes at a time (Mann
    1998, §3: the wave vectors are independent): for each block (:func:`stencil_blocks`) the noise
    n = (a + i b)/√2 (a, b standard normal float32, drawn block after block in (component, k1, k2, k3)
    order), the spectra û_i = Σ_j C_ij n_j (complex64) and their inverse FFT over (k2, k3)
    (``scipy.fft.ifft2``, ``norm="forward"``); then each component's inverse real FFT along x
    (``irfft``, float32) and the scale σ / √Σ_11. Peak memory: the three (k1, y, z) spectra
    (complex64, nx/2 + 1 planes) and the components (float32), one block's float64 stencil
    temporaries and, if stored, the stencil (:func:`dlcrunner.wind.box.generation_bytes`). The
    result is the same whether the stencil is stored or built per block (same blocks, same floats).
    """
    from scipy import fft as sp_fft  # here, not at import: a run whose box is cached never needs it

    grid = stencil.grid
    generator = np.random.Generator(np.random.PCG64(seed))
    spectra = [np.empty((grid.nx // 2 + 1, grid.ny, grid.nz), dtype=np.complex64) for _ in range(3)]
    sums = np.zeros((3, 3))
    for start, stop in stencil_blocks(grid):
        if stencil.matrix is None:
            block, block_sums = _stencil_block(stencil.parameters, grid, start, stop, stencil.high_frequency)
            sums += block_sums
        else:
            block = stencil.matrix[:, :, start:stop]
        noise = generator.standard_normal((2, 3, *block.shape[2:]), dtype=np.float32)
        noise *= np.float32(math.sqrt(0.5))
        for i in range(3):
            spectrum = np.zeros(block.shape[2:], dtype=np.complex64)
            for j in range(3):
                spectrum.real += block[i, j] * noise[0, j]
                spectrum.imag += block[i, j] * noise[1, j]
            spectra[i][start:stop] = sp_fft.ifft2(spectrum, axes=(1, 2), norm="forward", workers=1)
        del block, noise
    if stencil.matrix is not None:
        sums = stencil.sums
    factor = np.float32(sigma / math.sqrt(sums[0, 0]))
    components = []
    for i in range(3):
        field = sp_fft.irfft(spectra[i], n=grid.nx, axis=0, norm="forward", workers=1)
        spectra[i] = None
        field = np.ascontiguousarray(field, dtype=np.float32)
        field *= factor
        components.append(field)
    return centred_box(
        grid,
        components,
        grid.dx / mean_wind_speed,
        {
            "model": "mann",
            "length_scale": stencil.parameters.length_scale,
            "gamma": stencil.parameters.gamma,
            "alpha_epsilon": sigma**2 / float(sums[0, 0]),
            "high_frequency": stencil.high_frequency,
            "sigma_u": sigma,
            "seed": seed,
            "mean_wind_speed": mean_wind_speed,
            "grid": grid._asdict(),
        },
    )
