"""Skewed-wake correction of the axial induction (Glauert, Pitt & Peters): ``aero.skewed_wake``.

A rotor whose disk is not normal to the inflow (yaw, the shaft tilt, the tower top's tilt) sheds a
wake skewed by the angle χ to the disk normal; the induction is then larger on the disk's
downwind side of the skew than on its upwind side. The correction redistributes each element's
axial induced velocity over the azimuth,

``W_a(r, ψ) = W_a (1 + K (r/R) tan(χ/2) cos ψ_rel)``,

with ``ψ_rel`` the element's azimuth measured from the direction of the inflow's in-plane
component (the downwind side of the skew), ``K = 15π/32`` (Pitt & Peters' value, AeroDyn's
``SkewRedistrFactor`` default) and Coleman's wake skew angle from the inflow skew χ₀ and the axial
induction ``a``, ``χ = (1 + 0.6 a) χ₀`` (Burton et al. 2011, §4.4; the approximation AeroDyn uses).

* :func:`inflow_skew` -- χ₀ and the in-plane direction of the disk-averaged relative inflow.
* :func:`skew_gain` -- ``K tan(χ/2)``, limited at χ = 90° as AeroDyn does.
* :func:`redistribute_induction` -- the correction applied to every element of the per-blade
  rotor (:mod:`.blade_rotor`) in a step.

References
----------
.. [1] M. A. Pitt and D. A. Peters, "Theoretical prediction of dynamic-inflow derivatives",
   *Vertica* 5 (1981) 21–34.
.. [2] T. Burton, N. Jenkins, D. Sharpe, E. Bossanyi, *Wind Energy Handbook*, 2nd ed., Wiley,
   2011, §4.4 (the wake skew angle χ, Glauert's and Pitt & Peters' induction distribution).
.. [3] M. O. L. Hansen, *Aerodynamics of Wind Turbines*, 3rd ed., Routledge, 2015, §10.3 (yaw).
.. [4] J. Jonkman et al., *OpenFAST AeroDyn v15 user guide and theory manual*, NREL, 2023
   (``Skew_Mod``, ``SkewRedistr_Mod = 1``, the azimuth of the skew).
"""

from __future__ import annotations

import math

from numba import njit

__all__ = ["PITT_PETERS_FACTOR", "inflow_skew", "redistribute_induction", "skew_gain"]

PITT_PETERS_FACTOR = 15.0 * math.pi / 32.0
"""``K`` of the induction's first harmonic over the azimuth (Pitt & Peters 1981) [-]."""


@njit(cache=True, inline="always")
def inflow_skew(normal, lateral, up):
    """Skew angle χ₀ [rad] of the disk-averaged relative inflow and its in-plane direction ``(e_y, e_z)`` [-].

    Parameters
    ----------
    normal : float
        Inflow along the shaft axis, downwind [m/s].
    lateral, up : float
        Its components in the rotor plane: along y (the rotor's left seen from upwind) and along
        the plane's upward direction [m/s].

    Returns
    -------
    tuple of float
        ``χ₀ = atan2(|v_plane|, v_n)`` [rad] and the unit vector of the in-plane component in
        (y, z) of the plane (``(0, 0)`` when there is none) [-].

    Notes
    -----
    The downwind side of the skew is where the in-plane inflow points: an element at
    ``r (−sin ψ, cos ψ)`` has ``cos ψ_rel = −e_y sin ψ + e_z cos ψ``.
    """
    in_plane = math.sqrt(lateral * lateral + up * up)
    if in_plane < 1e-9:
        return 0.0, 0.0, 0.0
    return math.atan2(in_plane, normal), lateral / in_plane, up / in_plane


@njit(cache=True, inline="always")
def skew_gain(inflow_skew_angle, axial_induction):
    """``K tan(χ/2)`` with Coleman's ``χ = (1 + 0.6 a) χ₀`` [-].

    Parameters
    ----------
    inflow_skew_angle : float
        χ₀ [rad].
    axial_induction : float
        The rotor's axial induction factor ``a`` [-].

    Notes
    -----
    ``χ = (1 + 0.6 a) χ₀`` (Burton et al. 2011, §4.4, a fit of Coleman's vortex-cylinder
    result); beyond χ = 90° ``tan(χ/2)`` is held at 1, as AeroDyn does.
    """
    chi = (1.0 + 0.6 * axial_induction) * abs(inflow_skew_angle)
    if chi >= 0.5 * math.pi:
        return PITT_PETERS_FACTOR
    return PITT_PETERS_FACTOR * math.tan(0.5 * chi)


@njit(cache=True, inline="always")
def redistribute_induction(rotor, state, mean_index, first, stride, disk_wind, hub_velocity, normal_velocity,
                           blade_sin, blade_cos):  # fmt: skip
    """Subtract every element's skewed-wake share of its axial induced velocity from its ``v_n`` [m/s].

    Parameters
    ----------
    rotor : BladeRotor
        The per-blade rotor (:mod:`.blade_rotor`): geometry and ``radius_ratio`` r/R [-].
    state : ndarray
        Its state: the rotor-mean axial induction at ``mean_index`` [-] and the axial induced
        velocity of element ``e`` (blade-major) at ``first + e stride`` [m/s].
    mean_index, first, stride : int
        Positions in ``state`` [-].
    disk_wind : tuple of float
        The wind ``(u, v, w)`` averaged over the elements [m/s].
    hub_velocity : tuple of float
        The tower top's motion (:func:`dlcrunner.structure.tower.tower_top_velocity`) [m/s, rad/s, rad].
    normal_velocity : ndarray
        Each element's axial relative velocity ``v_n`` with the axisymmetric induction, reduced in place [m/s].
    blade_sin, blade_cos : ndarray
        ``sin ψ_b``, ``cos ψ_b`` of each blade's azimuth from up (first n_blades entries) [-].

    Notes
    -----
    ``W_a(r, ψ) = W_a (1 + K (r/R) tan(χ/2) cos ψ_rel)``; χ₀ from the element-averaged wind less
    the hub's velocity, decomposed on the disk tilted by the shaft tilt plus the tower top's tilt
    ``θ_y``; χ from the rotor-mean induction (AeroDyn: each element's own).
    """
    n = rotor.radius.shape[0]
    fa_velocity, ss_velocity, _, _, top_tilt = hub_velocity
    u, v, w = disk_wind
    u -= fa_velocity
    tilt = math.atan2(rotor.sin_tilt, rotor.cos_tilt) + top_tilt
    cos_tilt, sin_tilt = math.cos(tilt), math.sin(tilt)
    chi0, e_y, e_z = inflow_skew(u * cos_tilt - w * sin_tilt, v + ss_velocity, u * sin_tilt + w * cos_tilt)
    gain = skew_gain(chi0, state[mean_index])
    for b in range(rotor.n_blades):
        direction = e_z * blade_cos[b] - e_y * blade_sin[b]  # cos ψ_rel
        for i in range(n):
            e = b * n + i
            normal_velocity[e] -= gain * rotor.radius_ratio[i] * direction * state[first + e * stride]
