"""The rotor-nacelle assembly (RNA) as the rigid body on the tower top: mass, first moments, rotary inertias.

The tower room (:mod:`.tower`) needs the RNA's inertia under the tower top's translation *and*
rotation, its weight with the offsets of its centre of mass, and the point where the rotor's
loads act. They follow from the same bodies as the full-system model (:mod:`.system_modes`,
:func:`~.system_modes.rotor_nacelle`): the nacelle's centre of mass (a point mass, as ElastoDyn's
``NacMass`` at ``NacCMxn``, ``NacCMzn``), the hub at the rotor apex (``OverHang`` along the tilted
shaft) and the blades' mass along their coned axes, at rest, averaged over the three azimuths.

Tower-top frame: x downwind, y to the left looking downwind, z up, origin at the yaw bearing.

Notes
-----
For particles ``m_i`` at ``r_i = (x_i, y_i, z_i)`` from the tower top,

* mass ``m = Σ m_i`` (the template's ``tower.top_mass`` by construction), first moments
  ``S_x = Σ m_i x_i`` and ``S_z = Σ m_i z_i`` (the weight's moment about the top is ``g S_x``);
* tilt (pitch) inertia about the top's y axis ``I_y = Σ m_i (x_i² + z_i²)``: the blades' in-plane
  mass gives the rotor's ``J/2`` about its own horizontal axis;
* roll inertia about the top's x axis **without the rotor's spin**, ``I_x = Σ m_i (y_i² + z_i²) −
  Σ_rotor m_i ρ_i²`` (``ρ`` the distance from the shaft axis): the rotor's polar inertia turns
  relative to the nacelle and is the drivetrain's (:mod:`dlcrunner.drivetrain.room`), which passes
  its roll reaction to the tower top instead;
* of ``I_y``, the blades' own inertia about their common centre of mass (``≈ J/2``,
  ``blade_tilt_inertia``), which stays in the body: the flap modes are coupled to the top's tilt
  through the mass matrix (:mod:`.blade_tower`), so above the blades' flap frequency their mass
  lags the hub's rotation by itself. The NREL 5 MW's 2nd tower fore-aft mode is then 2.88 Hz
  against the full-system model's 2.90 Hz and Jonkman's 2.90 Hz (Table 9-1); with the rigid
  blades' tilt inertia and no coupling it would be 2.42 Hz.

References
----------
.. [1] J. M. Jonkman, M. L. Buhl, *FAST User's Guide*, NREL/EL-500-38230, 2005 (ElastoDyn's
   rotor-nacelle bodies: ``NacMass``, ``NacCMxn``, ``NacCMzn``, ``HubMass``, ``OverHang``, ``Twr2Shft``).
.. [2] J. Jonkman et al., *Definition of a 5-MW Reference Wind Turbine*, NREL/TP-500-38060, 2009,
   Table 5-1 (the tower-top mass centre −0.41 m upwind of the yaw axis).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from dlcrunner.structure.blade_modes import blade_modes_of
from dlcrunner.structure.system_modes import rotor_nacelle

__all__ = ["RotorNacelleBody", "rotor_nacelle_body"]


class RotorNacelleBody(NamedTuple):
    """The rotor-nacelle assembly as one rigid body about the tower top (tower-top frame, SI)."""

    mass: float  # [kg] m
    first_moment_x: float  # [kg m] S_x = Σ m x (negative: centre of mass upwind)
    first_moment_z: float  # [kg m] S_z = Σ m z
    tilt_inertia: float  # [kg m^2] I_y about the top's y axis
    roll_inertia: float  # [kg m^2] I_x about the top's x axis, the rotor's spin left out
    blade_tilt_inertia: float  # [kg m^2] of I_y, the blades' own about their common centre of mass (≈ J/2)
    apex: tuple[float, float]  # [m] (x, z) of the rotor apex, where the rotor's loads act
    shaft_tilt: float  # [rad] ElastoDyn's ShftTilt (negative: upwind end up)

    @property
    def centre_of_mass(self) -> tuple[float, float]:
        """``(x, z)`` of the centre of mass from the tower top [m]."""
        return self.first_moment_x / self.mass, self.first_moment_z / self.mass


def rotor_nacelle_body(turbine) -> RotorNacelleBody:
    """The rigid rotor-nacelle assembly of a validated ``turbine`` (see the module notes).

    Parameters
    ----------
    turbine : dlcrunner.config.turbine.Turbine
        Its ``[rotor]`` (mass, inertia, overhang, shaft tilt, precone, hub height), ``[tower]``
        (height, top mass, nacelle centre of mass) and ``[blade]`` mass distribution [-].

    Returns
    -------
    RotorNacelleBody
    """
    blades = blade_modes_of(turbine)
    rna = rotor_nacelle(turbine, blades)
    tilt = rna.shaft_tilt
    shaft = np.array([math.cos(tilt), 0.0, math.sin(tilt)])  # downwind along the shaft (down for tilt < 0)
    normal = np.array([-math.sin(tilt), 0.0, math.cos(tilt)])  # the hub frame's z axis
    apex = np.array([0.0, 0.0, rna.shaft_height]) + rna.overhang * shaft
    points, masses = blades.quadrature()
    span = blades.hub_radius + points
    cone = blades.precone
    n_blades = turbine.rotor.n_blades
    # the blades' particles at rest: along the coned axis, at n azimuths (hub frame → tower-top frame)
    positions, weights, radii = [], [], []
    for b in range(n_blades):
        psi = 2.0 * math.pi * b / n_blades
        along = span * math.sin(cone)
        lateral, up = -span * math.sin(psi) * math.cos(cone), span * math.cos(psi) * math.cos(cone)
        positions.append(apex + np.outer(along, shaft) + np.outer(lateral, [0.0, 1.0, 0.0]) + np.outer(up, normal))
        weights.append(masses)
        radii.append(np.hypot(lateral, up))
    blade_positions, blade_masses = np.concatenate(positions), np.concatenate(weights)
    blade_centre = blade_masses @ blade_positions / np.sum(blade_masses)
    offset = blade_positions - blade_centre
    spin = float(np.sum(blade_masses * np.concatenate(radii) ** 2))
    lumped = np.array([apex, [rna.nacelle_cm[0], 0.0, rna.nacelle_cm[1]]])
    lumped_masses = np.array([rna.hub_mass, rna.nacelle_mass])
    r = np.concatenate([blade_positions, lumped])
    m = np.concatenate([blade_masses, lumped_masses])
    return RotorNacelleBody(
        mass=float(np.sum(m)),
        first_moment_x=float(m @ r[:, 0]),
        first_moment_z=float(m @ r[:, 2]),
        tilt_inertia=float(m @ (r[:, 0] ** 2 + r[:, 2] ** 2)),
        roll_inertia=float(m @ (r[:, 1] ** 2 + r[:, 2] ** 2)) - spin,
        blade_tilt_inertia=float(blade_masses @ (offset[:, 0] ** 2 + offset[:, 2] ** 2)),
        apex=(float(apex[0]), float(apex[2])),
        shaft_tilt=float(tilt),
    )
