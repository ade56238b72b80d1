"""Bending modes of the tower from its distributed properties (finite elements, top mass, gravity).

The tower is a clamped Euler–Bernoulli beam with the mass and stiffness distributions of the
template's ``[tower]`` stations and the rotor-nacelle assembly as a point mass on top. Its modes
come from cubic-Hermite beam elements (consistent mass) with the geometric stiffness of the
tower's own weight and the top mass (gravity softening), so they are computed, not taken from the
ElastoDyn polynomials (which were fitted to another model); those are the option
``tower.mode_shapes = "polynomial"`` of :mod:`.tower_shapes`.

Notes
-----
The elements are :mod:`.beam`'s (cubic Hermite, consistent mass); the axial compression ``P`` of
each element (the weight above its centre plus the top mass) enters as the negative tension of
the geometric stiffness, so the modes solve ``(K − K_G(P)) φ = ω² M φ`` with the base clamped.
The first and second modes of each direction are returned (``tower_mode(..., order=2)``). The
rotor-nacelle assembly is a point mass here: its rotary inertia and centre-of-mass offset are not
in the templates' ``[tower]`` (the full-system model :mod:`.system_modes` adds the rotor, hub and
nacelle as bodies), which raises the second mode most.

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

from dlcrunner.structure.beam import clamped_beam, clamped_modes

__all__ = ["GRAVITY", "TowerMode", "tower_mode", "tower_mode_pair", "tower_modes"]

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


def tower_modes(
    height,
    station_fraction,
    mass_density,
    stiffness,
    top_mass,
    *,
    n_elements=40,
    gravity=True,
    n_modes=2,
    top_inertia=0.0,
):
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
    top_inertia : float
        Rotary inertia on the top's rotation (tilt or roll) [kg m^2]; 0, a point mass, by default:
        the templates give no rotary inertia of the rotor-nacelle assembly (the full-system model
        :mod:`.system_modes` builds it from the nacelle's offset, the hub and the blades).

    Returns
    -------
    list of TowerMode
        In increasing frequency.
    """
    mu_station = np.asarray(mass_density, dtype=float)
    length = height / n_elements

    def tension(centre):  # compression by the weight above each element's centre, as a negative tension
        mu = np.interp(centre, np.asarray(station_fraction, dtype=float) * height, mu_station)
        element_mass = mu * length
        above = np.concatenate([np.cumsum(element_mass[::-1])[::-1][1:], [0.0]])
        return -GRAVITY * (top_mass + above + 0.5 * element_mass) if gravity else np.zeros_like(centre)

    beam = clamped_beam(
        height,
        station_fraction,
        mass_density,
        stiffness,
        n_elements,
        tension,
        tip_mass=top_mass,
        tip_inertia=top_inertia,
    )
    k_global = beam.stiffness + beam.geometric
    m_global = beam.mass
    values, vectors = clamped_modes(k_global, m_global, n_modes)
    z = beam.nodes
    element_mass = beam.element_mass_per_length * length
    nodal_mass = np.zeros(n_elements + 1)  # lumped, for the base-moment sums
    nodal_mass[:-1] += 0.5 * element_mass
    nodal_mass[1:] += 0.5 * element_mass
    nodal_mass[-1] += top_mass
    modes = []
    for i in range(n_modes):
        vector = vectors[:, i]
        shape = vector[0::2]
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


def tower_mode_pair(tower, top_mass, direction):
    """The first and second modes of a validated ``[tower]`` section in ``direction``, from one solve.

    Parameters
    ----------
    tower, top_mass, direction
        As :func:`tower_mode` [-], [kg], [-].

    Returns
    -------
    tuple of TowerMode
        (1st, 2nd), as :func:`tower_mode` with ``order`` 1 and 2.
    """
    stiffness = tower.fore_aft_stiffness if direction == "fore_aft" else tower.side_side_stiffness
    modes = tower_modes(tower.height, tower.station_fraction, tower.mass_density, stiffness, top_mass, n_modes=2)
    return modes[0], modes[1]


def tower_mode(tower, top_mass, direction, order=1):
    """Mode ``order`` (1 or 2) of a validated ``[tower]`` section in ``direction`` ("fore_aft" or "side_side").

    Parameters
    ----------
    tower : dlcrunner.config.turbine.Tower
        The template's tower [-].
    top_mass : float
        Point mass on the top [kg].
    direction : str
        ``"fore_aft"`` or ``"side_side"`` (which stiffness distribution) [-].
    order : int
        1 for the first bending mode, 2 for the second [-].

    Returns
    -------
    TowerMode
    """
    if order not in (1, 2):
        raise ValueError(f"tower mode order {order!r}: 1 or 2")
    return tower_mode_pair(tower, top_mass, direction)[order - 1]
