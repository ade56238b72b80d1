"""IEC Kaimal turbulence box: Kaimal spectra of u, v, w and the IEC exponential coherence (Veers).

* :func:`kaimal_parameters` -- σ_k and L_k of the three components, IEC 61400-1 Table C.1.
* :func:`iec_coherence` -- the exponential coherence model, Annex C Eq. (C.4).
* :func:`kaimal_box` -- one seeded box on a :class:`dlcrunner.wind.box.BoxGrid` by the Veers
  (1988) method.

Notes
-----
Spectra (Annex C, Eq. (C.2)): S_k(f) = 4 σ_k² L_k/V / (1 + 6 f L_k/V)^(5/3) with
σ_2 = 0.8 σ_1, σ_3 = 0.5 σ_1 and L_1 = 8.1 Λ1, L_2 = 2.7 Λ1, L_3 = 0.66 Λ1 (Table C.1); no u–w
cross-correlation. Coherence between points r apart: Coh(r, f) = exp(−12 √((f r/V)² + (0.12 r/L_c)²)),
L_c = 8.1 Λ1 (Eq. (C.4)). The standard gives it for u; the same coherence is used for v and w
(one Cholesky factor per frequency serves all three components).

Veers method: for each frequency f_m = m/T (m = 1 .. n_x/2 − 1; T the box period) the coherence
matrix of the n_y n_z grid points is factored, Coh = H Hᵀ (Cholesky), and the point amplitudes
are X(f_m) = A_k(f_m) H e^{iφ} with independent uniform phases φ per point and the deterministic
amplitude A_k = σ_k √(2 S_k(f_m) Δf), Δf = 1/T (``scaling = "spectrum"``, the default, TurbSim's
choice: the box's spectrum is IEC's at every frequency it holds, and its variance is the part of
σ_k² above 1/T), or A_k = σ_k √(2 S_k Δf / Σ S_k Δf) (``"variance"``: the bin variances
normalised to σ_k², as :func:`dlcrunner.wind.turbulence.hub_point_wind_speed`, which folds the
variance below 1/T into the box's bins, about 1.2 × IEC in every band for a 600 s box at 10 m/s);
``irfft`` along time gives the time-ordered box (plane i at t = i T/n_x). The mean (f = 0) and
Nyquist bins are zero.
Cost: one n_p × n_p Cholesky per frequency (n_p = n_y n_z), about 20 s for 2048 × 32 × 32 on
one core; Mann boxes (FFT, stencil reused) take a fraction of a second.

References
----------
IEC 61400-1:2019, Annex C (Eqs. (C.2), (C.4), Table C.1).
P. S. Veers, Three-dimensional wind simulation, Sandia report SAND88-0152, 1988.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from dlcrunner.wind.box import BoxGrid, TurbulenceBox, centred_box, check_memory
from dlcrunner.wind.turbulence import (
    COHERENCE_DECAY,
    COHERENCE_LENGTH_SCALE_FACTOR,
    KAIMAL_LENGTH_SCALE_FACTOR,
    turbulence_length_scale,
)

__all__ = [
    "KAIMAL_SCALINGS",
    "KaimalParameters",
    "iec_coherence",
    "kaimal_box",
    "kaimal_component_spectrum",
    "kaimal_parameters",
]

KAIMAL_SCALINGS = ("spectrum", "variance")
"""How a Kaimal box's bin amplitudes are scaled (``wind.kaimal_scaling``; module notes) [-]."""

SIGMA_RATIOS = (1.0, 0.8, 0.5)
"""σ_k / σ_1 of u, v, w, IEC 61400-1:2019 Table C.1 [-]."""

LENGTH_FACTORS = (KAIMAL_LENGTH_SCALE_FACTOR, 2.7, 0.66)
"""L_k / Λ1 of u, v, w, IEC 61400-1:2019 Table C.1 [-]."""

_COHERENCE_OFFSET = 0.12  # [-] Annex C Eq. (C.4)


class KaimalParameters(NamedTuple):
    """Length scales of the three Kaimal spectra and the coherence scale."""

    length_scales: tuple[float, float, float]  # [m] L_1, L_2, L_3
    coherence_scale: float  # [m] L_c


def kaimal_parameters(hub_height: float) -> KaimalParameters:
    """IEC Table C.1 length scales at ``hub_height`` [m]."""
    scale = turbulence_length_scale(hub_height)
    return KaimalParameters(tuple(f * scale for f in LENGTH_FACTORS), COHERENCE_LENGTH_SCALE_FACTOR * scale)


def kaimal_component_spectrum(frequency, wind_speed: float, sigma: float, length_scale: float) -> np.ndarray:
    """One-sided Kaimal spectrum S_k(f) [m²/s²/Hz] of a component with σ_k [m/s] and L_k [m] (Eq. (C.2))."""
    frequency = np.asarray(frequency, dtype=float)
    time_scale = length_scale / wind_speed
    return 4.0 * sigma**2 * time_scale / (1.0 + 6.0 * frequency * time_scale) ** (5.0 / 3.0)


def iec_coherence(distance, frequency, wind_speed: float, coherence_scale: float) -> np.ndarray:
    """IEC exponential coherence exp(−12 √((f r/V)² + (0.12 r/L_c)²)) [-] (Annex C Eq. (C.4)).

    Parameters
    ----------
    distance : array_like
        Separation r [m].
    frequency : array_like
        f [Hz].
    wind_speed : float
        V [m/s].
    coherence_scale : float
        L_c [m].
    """
    distance = np.asarray(distance, dtype=float)
    frequency = np.asarray(frequency, dtype=float)
    return np.exp(
        -COHERENCE_DECAY * np.hypot(frequency * distance / wind_speed, _COHERENCE_OFFSET * distance / coherence_scale)
    )


def kaimal_box(
    grid: BoxGrid, parameters: KaimalParameters, wind_speed: float, sigma: float, seed: int, scaling: str = "spectrum"
) -> TurbulenceBox:
    """One seeded IEC Kaimal box on ``grid`` (module notes).

    Parameters
    ----------
    grid : BoxGrid
        Points and spacings; the period is T = n_x Δx / V [m].
    parameters : KaimalParameters
        Length scales [m].
    wind_speed : float
        V [m/s].
    sigma : float
        σ_1 [m/s].
    seed : int
        Seed of the phases, ``numpy.random.PCG64(seed)`` (point, then component, per frequency) [-].
    scaling : str
        ``"spectrum"`` (IEC's S_k(f) Δf in every bin) or ``"variance"`` (bins normalised to σ_k²) [-].
    """
    if scaling not in KAIMAL_SCALINGS:
        raise ValueError(f"unknown Kaimal scaling {scaling!r}; allowed: {', '.join(map(repr, KAIMAL_SCALINGS))}")
    check_memory(grid)
    n_time = grid.nx
    time_step = grid.dx / wind_speed
    period = n_time * time_step
    frequency = np.arange(1, n_time // 2) / period
    torus_y, torus_z = 2 * grid.ny, 2 * grid.nz
    lag_y = np.minimum(np.arange(torus_y), torus_y - np.arange(torus_y)) * grid.dy
    lag_z = np.minimum(np.arange(torus_z), torus_z - np.arange(torus_z)) * grid.dz
    distance = np.hypot(lag_y[:, None], lag_z[None, :])

    amplitudes = []
    for ratio, length_scale in zip(SIGMA_RATIOS, parameters.length_scales, strict=True):
        variance = kaimal_component_spectrum(frequency, wind_speed, 1.0, length_scale) / period  # S Δf [1]
        if scaling == "variance":
            variance /= variance.sum()
        amplitudes.append(ratio * sigma * np.sqrt(2.0 * variance))
    amplitudes = np.array(amplitudes)  # (3, n_frequencies)

    generator = np.random.Generator(np.random.PCG64(seed))
    spectra = np.zeros((3, n_time // 2 + 1, grid.ny, grid.nz), dtype=np.complex64)
    for m, f in enumerate(frequency):
        eigenvalues = np.maximum(
            np.fft.fft2(iec_coherence(distance, f, wind_speed, parameters.coherence_scale)).real, 0
        )
        root = np.sqrt(eigenvalues / eigenvalues.sum())  # unit variance at every point (clipped λ renormalised)
        noise = generator.standard_normal((2, 3, torus_y, torus_z))
        field = np.fft.fft2(root * (noise[0] + 1j * noise[1]) * math.sqrt(0.5))[:, : grid.ny, : grid.nz]
        spectra[:, m + 1] = field * (0.5 * n_time * amplitudes[:, m, None, None])
    components = []
    for k in range(3):
        field = np.fft.irfft(spectra[k], n=n_time, axis=0)
        components.append(np.ascontiguousarray(field, dtype=np.float32))
    return centred_box(
        grid,
        components,
        time_step,
        {
            "model": "kaimal",
            "length_scales": list(parameters.length_scales),
            "coherence_scale": parameters.coherence_scale,
            "sigma_u": sigma,
            "scaling": scaling,
            "seed": seed,
            "mean_wind_speed": wind_speed,
            "grid": grid._asdict(),
        },
    )
