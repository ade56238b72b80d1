"""Bending modes of the tower from its distributed properties (finite elements, top mass, gravity).

The tower is a clamped Euler–Bernoulli beam with the mass and stiffness distributions of the
template's ``[tower]`` stations and the rotor-nacelle assembly as a point mass on top. Its modes
come from cubic-Hermite beam elements (consistent mass) with the geometric stiffness of the
tower's own weight and the top mass (gravity softening), so they are computed, not taken from the
ElastoDyn polynomials (which were fitted to another model).

Notes
-----
Per element of length ``l``, stiffness ``EI``, mass per length ``μ`` and axial compression ``P``:
``K_e = EI/l³ [[12, 6l, −12, 6l], …]``, ``M_e = μ l/420 [[156, 22l, 54, −13l], …]``,
``K_G = P/(30 l) [[36, 3l, −36, 3l], …]``; the modes solve ``(K − K_G) φ = ω² M φ`` with the base
clamped. The rotor-nacelle assembly's rotary inertia and its centre-of-mass offset are not modelled
(the templates carry neither), which raises the second mode most.

References
----------
.. [1] R. D. Cook, D. S. Malkus, M. E. Plesha, *Concepts and Applications of Finite Element
   Analysis*, 3rd ed., Wiley, 1989, §16 (beam mass and geometric stiffness matrices).
.. [2] J. Jonkman et al., *Definition of a 5-MW Reference Wind Turbine*, NREL/TP-500-38060, 2009,
   Table 9-1 (full-system natural frequencies).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

__all__ = ["GRAVITY", "TowerMode", "tower_mode", "tower_modes"]

GRAVITY = 9.80665
"""Standard gravity [m/s^2]."""


@dataclass(frozen=True)
class TowerMode:
    """One bending mode of the tower, normalised to a unit top displacement."""

    frequency: float  # [Hz] undamped natural frequency
    modal_mass: float  # [kg] φᵀ M φ (top mass included)
    modal_stiffness: float  # [N/m] φᵀ (K − K_G) φ
    top_slope: float  # [1/m] φ'(H): rotation of the top per unit top displacement
    first_moment: float  # [kg m] Σ m_i z_i φ_i: base moment of the inertial loads per unit modal acceleration
    weight_moment: float  # [N] g Σ m_i φ_i: base moment of the displaced weights per unit top displacement
    height: np.ndarray  # [m] node heights
    shape: np.ndarray  # [-] φ at the nodes, φ(H) = 1


def _element_matrices(length, stiffness, mass_per_length, compression):
    """Stiffness, consistent mass and geometric stiffness of one Hermite beam element (DOFs w, θ, w, θ)."""
    l = length
    ll = l * l
    k = (
        stiffness
        / l**3
        * np.array(
            [
                [12.0, 6 * l, -12.0, 6 * l],
                [6 * l, 4 * ll, -6 * l, 2 * ll],
                [-12.0, -6 * l, 12.0, -6 * l],
                [6 * l, 2 * ll, -6 * l, 4 * ll],
            ]
        )
    )
    m = (
        mass_per_length
        * l
        / 420.0
        * np.array(
            [
                [156.0, 22 * l, 54.0, -13 * l],
                [22 * l, 4 * ll, 13 * l, -3 * ll],
                [54.0, 13 * l, 156.0, -22 * l],
                [-13 * l, -3 * ll, -22 * l, 4 * ll],
            ]
        )
    )
    g = (
        compression
        / (30.0 * l)
        * np.array(
            [
                [36.0, 3 * l, -36.0, 3 * l],
                [3 * l, 4 * ll, -3 * l, -ll],
                [-36.0, -3 * l, 36.0, -3 * l],
                [3 * l, -ll, -3 * l, 4 * ll],
            ]
        )
    )
    return k, m, g


def tower_modes(height, station_fraction, mass_density, stiffness, top_mass, *, n_elements=40, gravity=True, n_modes=2):
    """The lowest bending modes of a clamped tower with a top mass.

    Parameters
    ----------
    height : float
        Tower height H [m].
    station_fraction : sequence of float
        Station heights as fractions of H, increasing from 0 to 1 [-].
    mass_density : sequence of float
        Mass per unit length at the stations [kg/m].
    stiffness : sequence of float
        Bending stiffness EI at the stations [N m^2].
    top_mass : float
        Point mass on the top (rotor-nacelle assembly) [kg].
    n_elements : int
        Beam elements, equal length [-].
    gravity : bool
        Include the softening of the tower's weight and the top mass [-].
    n_modes : int
        Modes returned [-].

    Returns
    -------
    list of TowerMode
        In increasing frequency.
    """
    z_station = np.asarray(station_fraction, dtype=float) * height
    mu_station = np.asarray(mass_density, dtype=float)
    ei_station = np.asarray(stiffness, dtype=float)
    z = np.linspace(0.0, height, n_elements + 1)
    centre = 0.5 * (z[:-1] + z[1:])
    mu = np.interp(centre, z_station, mu_station)
    ei = np.interp(centre, z_station, ei_station)
    length = height / n_elements
    element_mass = mu * length
    # axial compression at each element's centre: the weight above it
    above = np.concatenate([np.cumsum(element_mass[::-1])[::-1][1:], [0.0]])
    compression = GRAVITY * (top_mass + above + 0.5 * element_mass) if gravity else np.zeros(n_elements)
    n_dof = 2 * (n_elements + 1)
    k_global = np.zeros((n_dof, n_dof))
    m_global = np.zeros((n_dof, n_dof))
    for e in range(n_elements):
        k_e, m_e, g_e = _element_matrices(length, ei[e], mu[e], compression[e])
        span = slice(2 * e, 2 * e + 4)
        k_global[span, span] += k_e - g_e
        m_global[span, span] += m_e
    m_global[-2, -2] += top_mass
    free = slice(2, n_dof)  # clamped base
    values, vectors = scipy.linalg.eigh(k_global[free, free], m_global[free, free])
    modes = []
    for i in range(n_modes):
        vector = np.zeros(n_dof)
        vector[free] = vectors[:, i]
        vector /= vector[-2]  # unit top displacement
        shape = vector[0::2]
        nodal_mass = np.zeros(n_elements + 1)  # lumped, for the base-moment sums
        nodal_mass[:-1] += 0.5 * element_mass
        nodal_mass[1:] += 0.5 * element_mass
        nodal_mass[-1] += top_mass
        modes.append(
            TowerMode(
                frequency=float(np.sqrt(values[i]) / (2.0 * np.pi)),
                modal_mass=float(vector @ m_global @ vector),
                modal_stiffness=float(vector @ k_global @ vector),
                top_slope=float(vector[-1]),
                first_moment=float(np.sum(nodal_mass * z * shape)),
                weight_moment=float(GRAVITY * np.sum(nodal_mass * shape)) if gravity else 0.0,
                height=z,
                shape=shape,
            )
        )
    return modes


def tower_mode(tower, top_mass, direction):
    """First mode of a validated ``[tower]`` section in ``direction`` ("fore_aft" or "side_side")."""
    stiffness = tower.fore_aft_stiffness if direction == "fore_aft" else tower.side_side_stiffness
    return tower_modes(tower.height, tower.station_fraction, tower.mass_density, stiffness, top_mass, n_modes=1)[0]
