"""The blades' loads on the hub beyond their modes' impulse: the bent blades' weight offset and their yaw moment.

The blade room (:mod:`.blades`) hands the tower its modes' d'Alembert loads through the implicit
interface (:mod:`.blade_tower`: along the shaft, the tilt, laterally) and the deflected blades'
centrifugal tilt moment (:func:`.blades.blade_centrifugal_tilt`). Two more reach the tower top
(ElastoDyn's ``YawBrMyp``, ``YawBrMxp``, issue 19):

* :func:`blade_weight_tilt`, the tilt moment of the blades' weight where their deflection has moved
  it (the rotor-nacelle body, :mod:`.rna`, holds it where the blades are at rest);
* :func:`blade_hub_yaw`, the yaw moment of the modes' inertia and of the deflection's centrifugal
  force about the hub's z axis, which the shaft tilt turns into the tower top's roll
  (:func:`dlcrunner.structure.tower.hub_roll_moment`).

Both are one-way: the blade modes do not feel the top's tilt turning the weight, nor the roll's yaw
component; the energy balance books their work (``tests/simulation/energy_bookkeeping.py``).

References
----------
.. [1] J. M. Jonkman, *Dynamics Modeling and Loads Analysis of an Offshore Floating Wind Turbine*,
   NREL/TP-500-41958, 2007, §4 (ElastoDyn's tower-top loads from every body's position and acceleration).
"""

from __future__ import annotations

from numba import njit

from dlcrunner.structure.blades import ACCELERATION, DISPLACEMENT, N_BLADE_MODES, _index, blade_axis_moment

__all__ = ["blade_hub_yaw", "blade_weight_tilt"]


@njit(cache=True, inline="always")
def blade_weight_tilt(state, blades):
    """The tilt moment of the blades' weight moved by their deflection [N m]: ``g cos τ cos β Σ_b Σ_j s_j q_bj``.

    The rotor-nacelle body (:mod:`.rna`) holds the blades' weight at rest, along their coned axes;
    a flap deflection moves each blade's mass along the shaft by ``Σ_j s_j q_bj cos β``
    (``s_j = ∫ μ a_x,j dx``), and the weight ``−g e_z`` at ``d e_s`` has the moment ``g d cos τ``
    about the hub's (and the top's) y axis: the bent blades' weight offset. At 8 m/s the NREL 5 MW's
    blades, bent 3.2 m at the tip, move the weight's moment on the tower top by +0.18 MN m (13 % of
    the rotor-nacelle weight's −1.39 MN m). The blades' side (the weight's flap component as the
    top tilts, ``g s_j θ_y``) is left out, as in :mod:`.blade_tower`: one-way, of the top's tilt
    (a few mrad) times the weight.

    Parameters
    ----------
    state : ndarray
        One instance's blade state (the room's layout) [m, m/s, m/s^2].
    blades : BladeModel
        The record [SI].

    Returns
    -------
    float
        The tilt moment on the hub [N m], the sign of the rotor's aerodynamic tilt moment
        (downwind deflection: positive, against the upwind rotor's weight offset).
    """
    total = 0.0
    if blades.flexible:
        for b in range(blades.n_blades):
            for j in range(N_BLADE_MODES):
                total += blades.mass_participation[j] * state[_index(b, j, DISPLACEMENT)]
    return blades.gravity_factor * blades.cone_cos * total


@njit(cache=True, inline="always")
def blade_hub_yaw(state, azimuth, rotor_speed, blades):
    """The blades' yaw moment on the hub from their modes' inertia and their deflection's centrifugal force [N m].

    ``−Σ_b sin ψ_b Σ_j S_j (q̈_bj + Ω² cos²β q_bj)``, the yaw counterparts (``sin ψ_b`` for
    ``cos ψ_b``) of the modes' d'Alembert tilt moment (:mod:`.blade_tower`) and of
    :func:`.blades.blade_centrifugal_tilt`. The tower has no yaw, but the shaft tilt turns a yaw moment
    about the hub's z axis into a roll moment on the tower top (``−M_z sin τ``,
    :func:`dlcrunner.structure.tower.hub_roll_moment`); there the blades' share is one-way (the
    flap modes do not feel the roll's yaw component, ``sin τ`` of it, second order in the tilt).

    Parameters
    ----------
    state, azimuth, rotor_speed, blades
        As :func:`.blades.blade_centrifugal_tilt`: one instance's blade state [m, m/s, m/s^2],
        blade 1's azimuth [rad] (or the step's table of its sines and cosines), Ω [rad/s], the record [SI].

    Returns
    -------
    float
        The yaw moment on the hub [N m], the sign of the rotor's aerodynamic yaw moment
        (``Σ p_n r sin ψ_b``, positive about the hub's z axis).
    """
    spin = rotor_speed * rotor_speed * blades.cone_cos * blades.cone_cos
    inertial = blade_axis_moment(state, azimuth, ACCELERATION, blades, 0)  # Σ_b sin ψ_b …: the tilt's, along z
    return -(inertial + spin * blade_axis_moment(state, azimuth, DISPLACEMENT, blades, 0))
