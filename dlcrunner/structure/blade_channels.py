"""The blade room's outputs: root moments, blade 1's tip deflections, and the room's status.

Numba functions of the time loop over the blade room's state (the layout of :mod:`.blades`):
:func:`write_blade_channels` (the root moments by force summation, module notes of :mod:`.blades`)
and :func:`blade_status` (a diverged or absurd deflection fails the run with its reason).

References
----------
.. [1] J. M. Jonkman, M. L. Buhl, *FAST User's Guide*, NREL/EL-500-38230, 2005 (ElastoDyn blade
   root load outputs).
"""

from __future__ import annotations

import math

from numba import njit

from dlcrunner import status
from dlcrunner.aero.blade_rotor import BLADE_EDGE, BLADE_FLAP, blade_load_index
from dlcrunner.structure.blade_angles import _blade_azimuth
from dlcrunner.structure.blades import (
    ACCELERATION,
    DEFLECTION_LIMIT,
    DISPLACEMENT,
    EDGE,
    N_BLADE_MODES,
    _flap_gravity,
    _index,
    _interface_row,
)

__all__ = ["blade_status", "write_blade_channels"]


@njit(cache=True, inline="always")
def _tip_deflection(state, blade, collective_deflection, blades):
    """``blade``'s tip deflection out of and in the rotor plane [m]: ``Σ_j a_j(L) q_j``."""
    flap = edge = 0.0
    for j in range(N_BLADE_MODES):
        q = state[_index(blade, j, DISPLACEMENT)] + (collective_deflection if j == EDGE else 0.0)
        flap += blades.tip_out_of_plane[j] * q
        edge += blades.tip_in_plane[j] * q
    return flap, edge


@njit(cache=True, inline="always")
def blade_status(state, collective_deflection, blades):
    """``status.OK``, or ``NOT_FINITE`` / ``BLADE_DEFLECTION`` when a blade's modal state is absurd."""
    if not blades.flexible:
        return status.OK
    limit = DEFLECTION_LIMIT * blades.length
    for b in range(blades.n_blades):
        flap, edge = _tip_deflection(state, b, collective_deflection, blades)
        if not (math.isfinite(flap) and math.isfinite(edge)):
            return status.NOT_FINITE
        if abs(flap) > limit or abs(edge) > limit:
            return status.BLADE_DEFLECTION
    return status.OK


@njit(cache=True, inline="always")
def _modal_acceleration(state, blade, mode, azimuth, interface_acceleration, blades):
    """``q̈_bj = R/m − g_bj · ÿ / m_j`` [m/s^2]: the mode's own acceleration less the tower's share."""
    g_s, g_t, g_l, g_r = _interface_row(blade, mode, azimuth, blades)
    y_s, y_t, y_l, y_r = interface_acceleration
    own = state[_index(blade, mode, ACCELERATION)]
    return own - (g_s * y_s + g_t * y_t + g_l * y_l + g_r * y_r) / blades.modal_mass[mode]


@njit(cache=True, inline="always")
def write_blade_channels(row, channels, state, loads, azimuth, collective, rotor_motion, hub_acceleration,
                         blades):  # fmt: skip
    """Write the blade root moments [N m] and blade 1's tip deflections [m] into one output ``row``.

    ``collective`` = (q_c [m], q̈_c [m/s^2]) of the drivetrain, ``rotor_motion`` = (Ω [rad/s],
    Ω̇ [rad/s^2]), ``hub_acceleration`` the interface accelerations ``ÿ`` (the hub's along the
    shaft [m/s^2], the top's tilt [rad/s^2], the hub's lateral towards −y [m/s^2], the rotor's
    the blade modes see [rad/s^2]) at the sample;
    each mode's acceleration is its own less the tower's share, ``q̈ = R/m − g · ÿ / m``.

    Notes
    -----
    The out-of-plane moment at the root (ElastoDyn's ``RootMyc``, coned frame) is the aerodynamic
    moment less the modal and the hub's d'Alembert terms, plus what the rotation and the weight
    give a coned blade on a tilted shaft (precone β, tilt τ, flap direction ``n = cos β x_shaft −
    sin β e_r``):

    * centrifugal ``−Ω² cos β (sin β ∫ μ x r dx + cos β Σ_j q_j ∫ μ r φ_j dx)``: the precone's
      (positive for a blade coned upwind) and the deflected blade's, which pulls it back;
    * weight ``∫ μ x dx · g (−sin τ cos β + cos τ sin β cos ψ)``: along the tilted shaft (downwind
      for an upwind end up) and, through the cone, once per revolution.
    """
    q_c, collective_acceleration = collective
    rotor_speed, rotor_acceleration = rotor_motion
    shaft_acceleration, tilt_acceleration, lateral_acceleration, _ = hub_acceleration
    n = blades.n_blades
    spin = rotor_speed * rotor_speed * blades.cone_cos
    for b in range(3):
        flap = 0.0
        edge = 0.0
        if b < n and blades.root_loads:
            psi = _blade_azimuth(azimuth, b, blades)
            modal_out = modal_in = deflection = 0.0
            for j in range(N_BLADE_MODES):
                acceleration = _modal_acceleration(state, b, j, azimuth, hub_acceleration, blades)
                q = state[_index(b, j, DISPLACEMENT)]
                if j == EDGE:
                    acceleration += collective_acceleration
                    q += q_c
                modal_out += blades.root_participation[j] * acceleration
                modal_in += blades.in_plane_root[j] * acceleration
                deflection += blades.axis_participation[j] * q
            flap = (
                loads[blade_load_index(b, BLADE_FLAP)]
                - modal_out
                - blades.first_moment * shaft_acceleration
                - blades.axis_moment * math.cos(psi) * tilt_acceleration
                - spin * (blades.cone_sin * blades.axis_moment + blades.cone_cos * deflection)
                + blades.first_moment * _flap_gravity(azimuth, b, blades)
            )
            edge = (
                loads[blade_load_index(b, BLADE_EDGE)]
                + blades.gravity_factor * blades.first_moment * math.sin(psi)
                - modal_in
                - blades.axis_moment * rotor_acceleration
                - blades.first_moment * lateral_acceleration * math.cos(psi)
            )
        if b == 0:
            row[channels.blade1_root_flap_moment] = flap
            row[channels.blade1_root_edge_moment] = edge
        elif b == 1:
            row[channels.blade2_root_flap_moment] = flap
            row[channels.blade2_root_edge_moment] = edge
        else:
            row[channels.blade3_root_flap_moment] = flap
            row[channels.blade3_root_edge_moment] = edge
    row[channels.blade1_tip_flap_deflection], row[channels.blade1_tip_edge_deflection] = _tip_deflection(
        state, 0, q_c, blades
    )
