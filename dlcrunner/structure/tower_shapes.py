"""The tower's two generalised coordinates per direction: the beam's own modes or ElastoDyn's polynomials.

``tower.mode_shapes`` (:data:`.tower_shape_names.TOWER_MODE_SHAPES`) chooses the shape functions
``φ_1, φ_2`` of each direction, both with a unit top displacement; the tower room (:mod:`.tower`)
and the full-system model (:mod:`.system_modes`) take their generalised mass and stiffness from
here and add the rotor-nacelle assembly's rigid body on the top.

* ``beam``: the first two modes of the clamped beam with the top mass and gravity
  (:mod:`.tower_modes`). They are orthogonal, so ``M`` and ``K`` are diagonal, and together they
  hold the beam's static top flexibility ``∫(H − z)²/EI dz`` (0.02 % for the NREL 5 MW).
* ``polynomial``: ElastoDyn's assumed shapes ``φ(ξ) = Σ_{k=2}^{6} c_k ξ^k``, ``ξ = z/H``, the
  template's ``tower.fore_aft_shape_1`` … ``side_side_shape_2`` (``TwFAM1Sh(2..6)`` …). Fitted to
  another model, they are not orthogonal: ``M`` and ``K`` are full 2 × 2. A single fitted shape is
  a Rayleigh–Ritz upper bound: the NREL 5 MW's first fore-aft shape is 5.4 % stiffer at the top
  than the beam, as the tower is in OpenFAST.

Notes
-----
With ``μ(z)`` the mass per length, ``EI(z)`` the bending stiffness (both linear between the
stations), ``m_t`` the top mass and ``N(z) = g (m_t + ∫_z^H μ dz')`` the weight carried at
height ``z``, the assumed-mode method gives, for ``i, j`` of one direction,

* generalised mass ``M_ij = ∫_0^H μ φ_i φ_j dz + m_t φ_i(H) φ_j(H)``;
* generalised stiffness ``K_ij = ∫_0^H EI φ_i'' φ_j'' dz − ∫_0^H N(z) φ_i' φ_j' dz``: bending less
  the gravity softening, the potential of every mass above ``z`` lowered by the tower's axial
  shortening ``½ ∫_0^z φ_i' φ_j' dz' q_i q_j`` (ElastoDyn's ``KTFA`` and its ``AxRedTFA`` terms,
  which reach the equations of motion with the cross terms ``i ≠ j``);
* the top shape ``φ_j(H) = Σ c_k`` and slope ``φ_j'(H) = Σ k c_k / H``;
* the tower's own first moment ``S_j = ∫ μ z φ_j dz`` (base moment of its inertia per unit
  ``q̈_j``) and weight moment ``W_j = g ∫ μ φ_j dz`` (P-Δ of its weight per unit ``q_j``).

The integrals are Gauss–Legendre with 8 points on each interval between stations: exact to
rounding for the polynomial shapes and linear properties (degree ≤ 13; ``N`` is quadratic on an
interval). ElastoDyn sums the same integrands at ``TwrNodes`` element midpoints (20 for the
NREL 5 MW).

Structural damping (:func:`tower_dampers`), with ``ζ`` the template's ``tower.damping_ratio``:

* ``beam``: ``c_j = 2 ζ √(K_jj M_jj)``, the ratio ``ζ`` of each mode with the top mass and gravity;
* ``polynomial``: ElastoDyn's definition of ``TwrFADmp``/``TwrSSDmp``, the ratio of the tower alone
  (no top mass, no gravity), applied as a stiffness-proportional damper,
  ``c_j = 2 ζ K⁰_jj / ω⁰_j``, ``ω⁰_j = √(K⁰_jj / M⁰_jj)``, ``K⁰``, ``M⁰`` the bending stiffness and
  the tower's own mass (ElastoDyn's ``CTSS(I,L) = 0.01 TwrSSDmp(L) KTSS(I,L) / (π FreqTSS(L,1))``,
  ``Coeff`` in ``ElastoDyn.f90``; its off-diagonal terms are left out, 0.1 % of the 1st mode's
  dissipation). With the rotor-nacelle assembly on top the 1st mode's damping ratio is then about
  ``ζ f / f⁰``: 0.35 % for the NREL 5 MW (0.31 Hz with the top against 0.93 Hz alone), which a
  free decay in OpenFAST v5.0.0 shows (tests/simulation/test_tower_side_side_free_decay.py).

References
----------
.. [1] J. M. Jonkman, M. L. Buhl, *FAST User's Guide*, NREL/EL-500-38230, 2005 (the tower mode
   shapes ``TwFAM1Sh`` … ``TwSSM2Sh``, whose coefficients must sum to 1).
.. [2] J. M. Jonkman, *Dynamics Modeling and Loads Analysis of an Offshore Floating Wind Turbine*,
   NREL/TP-500-41958, 2007, §4 (ElastoDyn's assumed-mode tower: generalised mass, stiffness,
   gravity and axial reduction).
.. [3] L. Meirovitch, *Fundamentals of Vibrations*, McGraw-Hill, 2001, §8.5 (the assumed-modes
   method; Rayleigh–Ritz upper bounds).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from dlcrunner.structure.tower_modes import GRAVITY, tower_mode_pair
from dlcrunner.structure.tower_shape_names import SHAPE_KEYS

__all__ = [
    "TowerShapes",
    "beam_shapes",
    "polynomial_shape",
    "polynomial_tower_shapes",
    "tower_dampers",
    "tower_shapes",
]

_GAUSS_POINTS = 8


@dataclass(frozen=True)
class TowerShapes:
    """The two generalised coordinates of one direction, each with a unit top displacement."""

    mass: np.ndarray  # [kg] (2, 2) M_ij, the top mass included
    stiffness: np.ndarray  # [N/m] (2, 2) K_ij, bending less gravity
    top_shape: np.ndarray  # [-] φ_j(H)
    top_slope: np.ndarray  # [1/m] φ_j'(H)
    first_moment: np.ndarray  # [kg m] ∫ μ z φ_j dz of the tower alone
    weight_moment: np.ndarray  # [N] g ∫ μ φ_j dz of the tower alone
    frequency: np.ndarray  # [Hz] of (K, M), increasing


def polynomial_shape(coefficients, xi, derivative=0):
    """ElastoDyn's shape ``Σ_{k=2}^{6} c_k ξ^k`` or its ``derivative``-th derivative in ξ at ``xi``.

    Parameters
    ----------
    coefficients : sequence of float
        ``c_2 … c_6`` [-].
    xi : array_like
        Normalised height ``z/H`` [-].
    derivative : int
        0, 1 or 2 [-]; divide by ``H**derivative`` for the derivative in z [1/m^derivative].

    Returns
    -------
    numpy.ndarray
        The value at each ``xi`` [-].
    """
    xi = np.asarray(xi, dtype=float)
    value = np.zeros_like(xi)
    for power, c in enumerate(coefficients, start=2):
        factor = 1.0
        for k in range(derivative):
            factor *= power - k
        value = value + c * factor * xi ** (power - derivative)
    return value


def _quadrature(height, station_fraction):
    """Gauss–Legendre points [m] and weights [m] on each interval between the stations over 0 … H."""
    breaks = np.unique(np.clip(np.concatenate([[0.0, 1.0], np.asarray(station_fraction, dtype=float)]), 0.0, 1.0))
    nodes, weights = np.polynomial.legendre.leggauss(_GAUSS_POINTS)
    lower, upper = breaks[:-1, None] * height, breaks[1:, None] * height
    points = 0.5 * (lower + upper) + 0.5 * (upper - lower) * nodes[None, :]
    return points.ravel(), (0.5 * (upper - lower) * weights[None, :]).ravel(), breaks * height


def _weight_carried(points, breaks, station_height, mass_density, top_mass):
    """``m_t + ∫_z^H μ dz'`` at ``points`` [kg], μ linear between the ``breaks`` [m]."""
    mu_break = np.interp(breaks, station_height, mass_density)
    segment = 0.5 * (mu_break[1:] + mu_break[:-1]) * np.diff(breaks)
    above_upper = np.concatenate([np.cumsum(segment[::-1])[::-1][1:], [0.0]])  # above each interval's top
    index = np.clip(np.searchsorted(breaks, points, side="right") - 1, 0, len(segment) - 1)
    a, b = breaks[index], breaks[index + 1]
    mu_a, mu_b = mu_break[index], mu_break[index + 1]
    slope = (mu_b - mu_a) / (b - a)
    within = mu_a * (b - points) + 0.5 * slope * ((b - a) ** 2 - (points - a) ** 2)  # ∫_z^b μ
    return top_mass + above_upper[index] + within


def polynomial_tower_shapes(height, station_fraction, mass_density, stiffness, top_mass, coefficients, *,
                            gravity=True):  # fmt: skip
    """Generalised mass and stiffness of polynomial shapes of one direction by the assumed-mode method.

    Parameters
    ----------
    height, station_fraction, mass_density, stiffness, top_mass
        The tower and its top mass as :func:`.tower_modes.tower_modes`' [m], [-], [kg/m], [N m^2], [kg].
    coefficients : sequence of sequence of float
        ``c_2 … c_6`` of each shape (1 or 2 shapes) [-].
    gravity : bool
        Include the softening of the tower's weight and the top mass [-].

    Returns
    -------
    TowerShapes

    Notes
    -----
    ``M_ij = ∫ μ φ_i φ_j dz + m_t φ_i(H) φ_j(H)``,
    ``K_ij = ∫ EI φ_i'' φ_j'' dz − g ∫ (m_t + ∫_z^H μ) φ_i' φ_j' dz`` (module notes; Jonkman 2007, §4).
    """
    station_height = np.asarray(station_fraction, dtype=float) * height
    z, w, breaks = _quadrature(height, station_fraction)
    mu = np.interp(z, station_height, np.asarray(mass_density, dtype=float))
    ei = np.interp(z, station_height, np.asarray(stiffness, dtype=float))
    xi = z / height
    phi = np.array([polynomial_shape(c, xi) for c in coefficients])
    slope = np.array([polynomial_shape(c, xi, 1) for c in coefficients]) / height
    curvature = np.array([polynomial_shape(c, xi, 2) for c in coefficients]) / height**2
    top = np.array([polynomial_shape(c, 1.0) for c in coefficients])
    mass = np.einsum("p,ip,jp->ij", w * mu, phi, phi) + top_mass * np.outer(top, top)
    k = np.einsum("p,ip,jp->ij", w * ei, curvature, curvature)
    if gravity:
        carried = GRAVITY * _weight_carried(z, breaks, station_height, np.asarray(mass_density, float), top_mass)
        k = k - np.einsum("p,ip,jp->ij", w * carried, slope, slope)
    values = scipy.linalg.eigh(k, mass, eigvals_only=True)
    return TowerShapes(
        mass=mass,
        stiffness=k,
        top_shape=top,
        top_slope=np.array([polynomial_shape(c, 1.0, 1) for c in coefficients]) / height,
        first_moment=phi @ (w * mu * z),
        weight_moment=(GRAVITY * phi @ (w * mu)) if gravity else np.zeros(len(coefficients)),
        frequency=np.sqrt(values) / (2.0 * np.pi),
    )


def beam_shapes(modes, top_mass, height):
    """The beam's modes (:class:`.tower_modes.TowerMode`, top mass ``top_mass`` [kg] on ``height`` [m]) as diagonal
    generalised matrices, the top mass's share of the first and weight moments taken out."""
    top = np.array([m.shape[-1] for m in modes])
    return TowerShapes(
        mass=np.diag([m.modal_mass for m in modes]),
        stiffness=np.diag([m.modal_stiffness for m in modes]),
        top_shape=top,
        top_slope=np.array([m.top_slope for m in modes]),
        first_moment=np.array([m.first_moment - top_mass * height * m.shape[-1] for m in modes]),
        weight_moment=np.array([m.weight_moment - GRAVITY * top_mass * m.shape[-1] for m in modes]),
        frequency=np.array([m.frequency for m in modes]),
    )


def tower_shapes(tower, top_mass, direction):
    """The generalised coordinates of a validated ``[tower]`` in ``direction`` with its ``mode_shapes``.

    Parameters
    ----------
    tower, top_mass, direction
        As :func:`.tower_modes.tower_mode` [-], [kg], [-]: the validated tower, the point mass on its
        top and ``"fore_aft"`` or ``"side_side"``.

    Returns
    -------
    TowerShapes
    """
    if tower.mode_shapes == "beam":
        return beam_shapes(tower_mode_pair(tower, top_mass, direction), top_mass, tower.height)
    stiffness = tower.fore_aft_stiffness if direction == "fore_aft" else tower.side_side_stiffness
    coefficients = [getattr(tower, key) for key in SHAPE_KEYS[direction]]
    return polynomial_tower_shapes(
        tower.height, tower.station_fraction, tower.mass_density, stiffness, top_mass, coefficients
    )


def tower_dampers(tower, direction, shapes):
    """Structural damper ``c_j`` of each coordinate of ``shapes`` [N s/m].

    Parameters
    ----------
    tower, direction
        The validated ``[tower]`` [-] and ``"fore_aft"`` or ``"side_side"`` [-].
    shapes : TowerShapes
        Its coordinates in that direction with the top mass (:func:`tower_shapes`; the beam's may
        hold more than two modes) [-].

    Returns
    -------
    numpy.ndarray
        ``c_j`` [N s/m], one per coordinate of ``shapes``.

    Notes
    -----
    ``beam``: ``c_j = 2 ζ √(K_jj M_jj)`` of the modes with the top mass and gravity;
    ``polynomial``: ElastoDyn's ``c_j = 2 ζ K⁰_jj / ω⁰_j``, ``ω⁰_j = √(K⁰_jj / M⁰_jj)`` of the tower
    alone, without top mass or gravity (module notes; ``Coeff`` of ElastoDyn.f90, OpenFAST v5.0.0).
    """
    if tower.mode_shapes == "beam":
        return 2.0 * tower.damping_ratio * np.sqrt(np.diag(shapes.stiffness) * np.diag(shapes.mass))
    stiffness = tower.fore_aft_stiffness if direction == "fore_aft" else tower.side_side_stiffness
    coefficients = [getattr(tower, key) for key in SHAPE_KEYS[direction]]
    alone = polynomial_tower_shapes(tower.height, tower.station_fraction, tower.mass_density, stiffness, 0.0,
                                    coefficients, gravity=False)  # fmt: skip
    bending = np.diag(alone.stiffness)
    n = shapes.mass.shape[0]
    return (2.0 * tower.damping_ratio * bending / np.sqrt(bending / np.diag(alone.mass)))[:n]
