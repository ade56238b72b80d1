"""The Mann (1994) uniform-shear spectral tensor and its analytic one-point spectra and coherence.

* :func:`eddy_lifetime` and :func:`distortion_matrix` -- the matrix C(k) with Φ(k) = C(k) C(k)ᵀ
  (Mann 1998, Eq. (46)); the equations are in :mod:`dlcrunner.wind.mann`'s notes.
* :func:`mann_one_point_spectra` and :func:`mann_coherence` -- the model's one-point spectra
  F_11, F_22, F_33, F_13 and two-point u-coherence, by quadrature of the tensor over (k2, k3),
  independent of any box's FFT grid (the tests' reference).
* :func:`von_karman_one_point_spectra` -- the closed-form isotropic (Γ = 0) spectra.

References
----------
J. Mann, The spatial structure of neutral atmospheric surface-layer turbulence, J. Fluid Mech.
273, 141-168, 1994.
J. Mann, Wind field simulation, Probabilistic Engineering Mechanics 13(4), 269-282, 1998.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

__all__ = [
    "distortion_matrix",
    "eddy_lifetime",
    "mann_coherence",
    "mann_one_point_spectra",
    "von_karman_one_point_spectra",
]


# --------------------------------------------------------------------------------------------
# The tensor
# --------------------------------------------------------------------------------------------
@lru_cache(maxsize=1)
def _lifetime_table() -> tuple[np.ndarray, np.ndarray]:
    """(ln kL, ln τ) on a fine grid: β/Γ interpolated in log-log (error < 1e-7 relative)."""
    log_kl = np.linspace(math.log(1e-6), math.log(1e6), 6001)
    kl = np.exp(log_kl)
    from scipy import special  # here, not at import: a run whose box is cached never needs it
    lifetime = kl ** (-2.0 / 3.0) / np.sqrt(special.hyp2f1(1.0 / 3.0, 17.0 / 6.0, 4.0 / 3.0, -(kl**-2)))
    return log_kl, np.log(lifetime)


def eddy_lifetime(kl) -> np.ndarray:
    """Non-dimensional eddy lifetime β/Γ = (kL)^(-2/3) [₂F₁(1/3, 17/6; 4/3; −(kL)^−2)]^(-1/2) [-].

    Parameters
    ----------
    kl : array_like
        Wavenumber magnitude times the length scale, k L > 0 [-].

    Notes
    -----
    Mann 1994, Eq. (17). Interpolated linearly in ln–ln on 6001 nodes over kL = 1e-6 .. 1e6
    from scipy's hypergeometric function (relative error < 1e-7: the function is smooth in
    ln–ln); beyond the table its power-law asymptotes (kL)^-1 (small kL) and (kL)^(-2/3)
    (large kL) are continued.
    """
    log_kl, log_tau = _lifetime_table()
    x = np.log(np.asarray(kl, dtype=np.float64))
    slope_low = (log_tau[1] - log_tau[0]) / (log_kl[1] - log_kl[0])
    slope_high = (log_tau[-1] - log_tau[-2]) / (log_kl[-1] - log_kl[-2])
    y = np.interp(x, log_kl, log_tau)
    y = np.where(x < log_kl[0], log_tau[0] + slope_low * (x - log_kl[0]), y)
    y = np.where(x > log_kl[-1], log_tau[-1] + slope_high * (x - log_kl[-1]), y)
    return np.exp(y)


def distortion_matrix(k1, k2, k3, length_scale: float, gamma: float, alpha_epsilon: float = 1.0) -> np.ndarray:
    """The matrix C(k) of the sheared tensor, Φ_ij(k) = Σ_m C_im C_jm, for arrays of wave vectors.

    Parameters
    ----------
    k1, k2, k3 : array_like
        Wave-vector components (broadcast together), k ≠ 0 [rad/m].
    length_scale : float
        Mann length scale L [m].
    gamma : float
        Shear distortion Γ [-].
    alpha_epsilon : float
        αε^(2/3) [m^(4/3)/s²].

    Returns
    -------
    numpy.ndarray
        C with shape ``(3, 3, *broadcast_shape)`` [m^(5/2)/s], so that Φ = C Cᵀ [m⁵/s²].

    Notes
    -----
    Mann 1998, Eq. (46), with the arctan difference of the module notes. Where k1 = 0 the
    distortion vanishes (β k1 = 0) and ζ1 = ζ2 = 0 is taken (their limits multiply k1 there).
    """
    k1, k2, k3 = np.broadcast_arrays(*(np.asarray(v, dtype=np.float64) for v in (k1, k2, k3)))
    k_sq = k1 * k1 + k2 * k2 + k3 * k3
    with np.errstate(divide="ignore", invalid="ignore"):
        k = np.sqrt(k_sq)
        beta = gamma * eddy_lifetime(np.where(k > 0, k * length_scale, 1.0))
        k30 = k3 + beta * k1
        k0_sq = k1 * k1 + k2 * k2 + k30 * k30
        s_sq = k1 * k1 + k2 * k2
        s = np.sqrt(s_sq)
        c1 = beta * k1 * k1 * (k0_sq - 2.0 * k30 * k30 + beta * k1 * k30) / (k_sq * s_sq)
        c2 = k2 * k0_sq / (s_sq * s) * (np.arctan(k30 / s) - np.arctan(k3 / s))
        ratio = k2 / k1
        zeta1 = np.where(k1 != 0.0, c1 - ratio * c2, 0.0)
        zeta2 = np.where(k1 != 0.0, ratio * c1 + c2, 0.0)
        k0l_sq = k0_sq * length_scale**2
        energy = alpha_epsilon * length_scale ** (5.0 / 3.0) * k0l_sq**2 / (1.0 + k0l_sq) ** (17.0 / 6.0)
        factor = np.sqrt(energy / (4.0 * math.pi)) / k0_sq
        matrix = np.zeros((3, 3, *k1.shape))
        matrix[0, 0] = zeta1 * k2
        matrix[0, 1] = k30 - zeta1 * k1
        matrix[0, 2] = -k2
        matrix[1, 0] = zeta2 * k2 - k30
        matrix[1, 1] = -zeta2 * k1
        matrix[1, 2] = k1
        matrix[2, 0] = k0_sq * k2 / k_sq
        matrix[2, 1] = -k0_sq * k1 / k_sq
        matrix *= factor
    matrix[:, :, k_sq == 0.0] = 0.0
    return np.nan_to_num(matrix, nan=0.0, posinf=0.0, neginf=0.0)


# --------------------------------------------------------------------------------------------
# Analytic one-point spectra and coherence (quadrature over the k2-k3 plane)
# --------------------------------------------------------------------------------------------
def _cross_plane_rule(length_scale: float, n_radius: int = 240, n_angle: int = 128):
    """Polar rule over the (k2, k3) plane: nodes and weights of ∫∫ f dk2 dk3 [rad²/m²].

    ln ρ uniform on [ln(1e-4/L), ln(1e4/L)] (trapezoid; ρ² dlnρ), θ uniform (periodic
    trapezoid, spectrally accurate). Φ decays as ρ^(-17/3), so the truncation is < 1e-9.
    """
    log_rho = np.linspace(math.log(1e-4 / length_scale), math.log(1e4 / length_scale), n_radius)
    rho = np.exp(log_rho)
    d_log = log_rho[1] - log_rho[0]
    radial = rho * rho * d_log
    radial[[0, -1]] *= 0.5
    theta = np.arange(n_angle) * (2.0 * math.pi / n_angle)
    k2 = rho[:, None] * np.cos(theta)[None, :]
    k3 = rho[:, None] * np.sin(theta)[None, :]
    weight = radial[:, None] * np.full(n_angle, 2.0 * math.pi / n_angle)[None, :]
    return k2, k3, weight


def mann_one_point_spectra(k1, length_scale: float, gamma: float, alpha_epsilon: float = 1.0) -> dict:
    """One-point spectra F_11, F_22, F_33, F_13 of the Mann model at wavenumbers ``k1``.

    Parameters
    ----------
    k1 : array_like
        Longitudinal wavenumbers > 0 [rad/m].
    length_scale, gamma, alpha_epsilon : float
        L [m], Γ [-], αε^(2/3) [m^(4/3)/s²].

    Returns
    -------
    dict
        ``"uu"``, ``"vv"``, ``"ww"``, ``"uw"``: two-sided spectra F(k1) [m³/s²] with
        ∫_{−∞}^{∞} F_11 dk1 = σ_u² (multiply by 2 for the one-sided k1 > 0 spectrum).

    Notes
    -----
    F_ij(k1) = ∫∫ Φ_ij(k1, k2, k3) dk2 dk3 (Mann 1994, Eq. (3)), by the polar rule of
    ``_cross_plane_rule``; for Γ = 0 it reproduces :func:`von_karman_one_point_spectra`.
    """
    k1 = np.atleast_1d(np.asarray(k1, dtype=np.float64))
    k2, k3, weight = _cross_plane_rule(length_scale)
    spectra = {name: np.empty(k1.shape) for name in ("uu", "vv", "ww", "uw")}
    for i, value in enumerate(k1):
        c = distortion_matrix(value, k2, k3, length_scale, gamma, alpha_epsilon)
        spectra["uu"][i] = np.sum(weight * np.sum(c[0] * c[0], axis=0))
        spectra["vv"][i] = np.sum(weight * np.sum(c[1] * c[1], axis=0))
        spectra["ww"][i] = np.sum(weight * np.sum(c[2] * c[2], axis=0))
        spectra["uw"][i] = np.sum(weight * np.sum(c[0] * c[2], axis=0))
    return spectra


def mann_coherence(k1, separation_y: float, separation_z: float, length_scale: float, gamma: float) -> np.ndarray:
    """Magnitude-squared u-coherence of two points ``(Δy, Δz)`` apart at wavenumbers ``k1`` [-].

    Notes
    -----
    coh(k1, Δ) = |χ_11(k1, Δ)|² / F_11(k1)², χ_11 = ∫∫ Φ_11 e^{i(k2 Δy + k3 Δz)} dk2 dk3
    (Mann 1994, Eq. (20)), by the quadrature of :func:`mann_one_point_spectra`.
    """
    k1 = np.atleast_1d(np.asarray(k1, dtype=np.float64))
    k2, k3, weight = _cross_plane_rule(length_scale, n_radius=320, n_angle=256)
    phase = np.exp(1j * (k2 * separation_y + k3 * separation_z))
    coherence = np.empty(k1.shape)
    for i, value in enumerate(k1):
        c = distortion_matrix(value, k2, k3, length_scale, gamma)
        phi = np.sum(c[0] * c[0], axis=0)
        coherence[i] = np.abs(np.sum(weight * phi * phase)) ** 2 / np.sum(weight * phi) ** 2
    return coherence


def von_karman_one_point_spectra(k1, length_scale: float, alpha_epsilon: float = 1.0) -> dict:
    """Closed-form isotropic (Γ = 0) one-point spectra, two-sided [m³/s²].

    Notes
    -----
    F_11 = (9/55) αε^(2/3) / (L^-2 + k1²)^(5/6),
    F_22 = F_33 = (3/110) αε^(2/3) (3 L^-2 + 8 k1²) / (L^-2 + k1²)^(11/6) (Mann 1994, Eq. (18)).
    """
    k1 = np.asarray(k1, dtype=np.float64)
    inverse_sq = length_scale**-2
    uu = 9.0 / 55.0 * alpha_epsilon / (inverse_sq + k1 * k1) ** (5.0 / 6.0)
    vv = 3.0 / 110.0 * alpha_epsilon * (3.0 * inverse_sq + 8.0 * k1 * k1) / (inverse_sq + k1 * k1) ** (11.0 / 6.0)
    return {"uu": uu, "vv": vv, "ww": vv.copy(), "uw": np.zeros_like(uu)}
