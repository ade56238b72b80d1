"""Steady BEM of a coned, tilted rotor in sheared wind, averaged over the azimuth.

The planar steady BEM of :mod:`.bem` puts the rotor plane normal to a uniform wind. A real rotor
is coned (precone), its shaft is tilted, and the wind grows with height. :func:`solve_blade_coned`
solves every blade element with :func:`dlcrunner.aero.bem.solve_element` (the element solution of
:func:`dlcrunner.aero.bem.steady_bem`, unchanged) in the local inflow of a blade at
``AZIMUTH_SECTORS`` azimuths and averages the rotor's thrust and torque over them, as CCBlade does
(Ning 2014; WISDEM's rotor performance tables); :func:`dlcrunner.aero.coefficients.coefficient_table`
tabulates it. It is selected per template by ``aero.steady_rotor = "coned"``
(:data:`dlcrunner.config.turbine.STEADY_ROTOR_NAMES`); the default ``"planar"`` keeps the planar tables.

References
----------
.. [1] Ning, S. A. (2014). A simple solution method for the blade element momentum equations
   with guaranteed convergence. *Wind Energy* 17(9), 1327-1345. doi:10.1002/we.1636
.. [2] Ning, S. A. (2013). *CCBlade documentation*, NREL: the blade-aligned wind components of a
   coned, tilted, yawed rotor in power-law shear.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from dlcrunner.aero.bem import solve_element

__all__ = [
    "AZIMUTH_SECTORS",
    "RotorGeometry",
    "blade_curvature",
    "compiled_geometry",
    "rotor_geometry",
    "solve_blade_coned",
]

#: Azimuths the coned, tilted, sheared solution is averaged over (CCBlade's default ``nSector``) [-].
AZIMUTH_SECTORS = 8


class RotorGeometry(NamedTuple):
    """The rotor's orientation in the wind and the blade's prebend, as the compiled solver takes them."""

    cone: float  # [rad] precone, positive upwind (ElastoDyn's −PreCone)
    tilt: float  # [rad] shaft tilt, positive nose-up (ElastoDyn's −ShftTilt)
    shear_exponent: float  # [-] power-law exponent of the wind over height
    hub_height: float  # [m] height of the hub above the ground
    precurve: tuple = ()  # [m] blade axis offset at each BEM element, positive downwind (AeroDyn BlCrvAC); (): straight


def compiled_geometry(geometry: RotorGeometry) -> tuple:
    """``geometry`` as the compiled solvers take it: four floats and the precurve as a float array."""
    return (
        float(geometry.cone),
        float(geometry.tilt),
        float(geometry.shear_exponent),
        float(geometry.hub_height),
        np.asarray(geometry.precurve, dtype=np.float64),
    )


def rotor_geometry(turbine) -> RotorGeometry | None:
    """The geometry of ``turbine``'s steady tables: None for ``aero.steady_rotor = "planar"``.

    Parameters
    ----------
    turbine : Turbine
        Validated turbine (``rotor.precone``, ``rotor.shaft_tilt`` [deg], ``rotor.hub_height`` [m],
        ``wind.shear_exponent`` [-], ``aero.steady_rotor``) [-].
    """
    if turbine.aero.steady_rotor == "planar":
        return None
    rotor = turbine.rotor
    return RotorGeometry(
        cone=math.radians(-rotor.precone),
        tilt=math.radians(-rotor.shaft_tilt),
        shear_exponent=float(turbine.wind.shear_exponent),
        hub_height=float(rotor.hub_height),
        precurve=tuple(float(c) for c in turbine.blade.precurve),
    )


@njit(cache=True)
def blade_curvature(radius, element_width, cone, precurve):
    """Where the coned, prebent blade's elements are, their local cone and their weights along the blade.

    Parameters
    ----------
    radius : numpy.ndarray
        Element positions along the straight blade axis from the rotor centre, root to tip [m].
    element_width : numpy.ndarray
        Trapezoidal weights of ``radius`` (:func:`dlcrunner.aero.blade.blade_aerodynamics`) [m].
    cone : float
        Precone, positive upwind [rad].
    precurve : numpy.ndarray
        Offset of the blade axis at each element, positive downwind; empty: a straight blade [m].

    Returns
    -------
    downwind, radial : numpy.ndarray
        The element's position in the coned frame: downwind of the rotor centre x and distance from
        the shaft z [m].
    sin_cone, cos_cone : numpy.ndarray
        Sine and cosine of the local cone angle γ_i [-].
    weight : numpy.ndarray
        Trapezoidal weights of the arc length s along the blade [m].

    Notes
    -----
    CCBlade's curvature [2]_: x_i = −r_i sin γ + c_i cos γ, z_i = r_i cos γ + c_i sin γ; the local
    cone is the mean of the slopes −Δx/Δz of the two neighbouring segments (one segment at the root
    and tip), s_i = s_{i−1} + √(Δr² + Δc²) and the weights (s_{i+1} − s_{i−1})/2, (s_1 − s_0)/2,
    (s_N − s_{N−1})/2. A straight blade is γ_i = γ and the weights of ``radius``.
    """
    n = radius.size
    sin_cone = np.full(n, math.sin(cone))
    cos_cone = np.full(n, math.cos(cone))
    if precurve.size == 0:
        return -radius * sin_cone, radius * cos_cone, sin_cone, cos_cone, element_width.copy()
    downwind = -radius * sin_cone + precurve * cos_cone
    radial = radius * cos_cone + precurve * sin_cone
    slope = np.empty(n - 1)
    arc = np.zeros(n)
    for i in range(n - 1):
        slope[i] = math.atan2(-(downwind[i + 1] - downwind[i]), radial[i + 1] - radial[i])
        arc[i + 1] = arc[i] + math.hypot(radius[i + 1] - radius[i], precurve[i + 1] - precurve[i])
    local = np.empty(n)
    local[0] = slope[0]
    local[-1] = slope[-1]
    local[1:-1] = 0.5 * (slope[:-1] + slope[1:])
    weight = np.empty(n)
    weight[0] = 0.5 * (arc[1] - arc[0])
    weight[-1] = 0.5 * (arc[-1] - arc[-2])
    weight[1:-1] = 0.5 * (arc[2:] - arc[:-2])
    return downwind, radial, np.sin(local), np.cos(local), weight


@njit(cache=True)
def solve_blade_coned(blade, rotor, tip_speed_ratio, pitch, options, geometry):
    """Azimuth-averaged Cp and Ct of the coned, tilted rotor in sheared wind.

    Parameters
    ----------
    blade, rotor, options : tuple
        The blade's arrays, the rotor and the BEM switches, as :func:`dlcrunner.aero.bem.solve_blade`
        takes them [-].
    tip_speed_ratio : float
        Omega R / V, R the tip radius along the blade, V the hub-height wind [-].
    pitch : float
        Collective pitch [rad].
    geometry : tuple
        Cone [rad], tilt [rad], shear exponent [-], hub height [m] and the precurve at each element
        (array, empty for a straight blade) [m] of :func:`compiled_geometry`.

    Returns
    -------
    power_coefficient, thrust_coefficient : float
        Cp = P / (½ ρ π R² V³) and Ct = T / (½ ρ π R² V²), T along the shaft [-].
    converged : bool
        True where every element at every azimuth converged [-].

    Notes
    -----
    A blade element at distance r from the hub centre along the straight blade axis, prebent by c
    (positive downwind), of a rotor coned upwind by γ and tilted nose-up by δ, is at x_i downwind of
    the rotor centre and z_i from the shaft, with the local cone γ_i (:func:`blade_curvature`; a
    straight blade: x = −r sin γ, z = r cos γ, γ_i = γ). At azimuth ψ (0 up) it lies
    h = z cos ψ cos δ − x sin δ above the hub, where the wind is V (1 + h/H)^α. Its components normal
    to the blade in the rotor's axial direction and in the direction of rotation are [2]_

    .. math::
        V_x = V (1 + h/H)^α (\\cos δ \\cos γ_i + \\sin δ \\cos ψ \\sin γ_i),\\qquad
        V_y = Ω z + V (1 + h/H)^α \\sin δ \\sin ψ .

    The element is solved by :func:`dlcrunner.aero.bem.solve_element` [1]_ at the
    local speed ratio :math:`V_y/V_x` (tip and hub loss with r along the blade), its loads per span
    scale with :math:`V_x^2`, and the rotor sums, with the trapezoidal weights Δs of the arc length,

    .. math::
        T = \\frac{B}{N}\\sum_{k=1}^{N}\\sum_i f_n \\cos γ_i\\,Δs_i,\\qquad
        Q = \\frac{B}{N}\\sum_{k=1}^{N}\\sum_i f_t\\, z_i\\,Δs_i,

    over N = ``AZIMUTH_SECTORS`` equally spaced azimuths (CCBlade's ``thrusttorque``). With
    γ = δ = α = 0 and no prebend this is the planar rotor of :func:`dlcrunner.aero.bem.solve_blade`.
    """
    radius, element_width, chord, twist, alpha_grid, lift, drag = blade
    n_blades, _, tip_radius = rotor
    cone, tilt, shear_exponent, hub_height, precurve = geometry
    downwind, radial, sin_cone, cos_cone, weight = blade_curvature(radius, element_width, cone, precurve)
    sin_tilt, cos_tilt = math.sin(tilt), math.cos(tilt)
    torque_sum = 0.0
    thrust_sum = 0.0
    converged = True
    for sector in range(AZIMUTH_SECTORS):
        azimuth = 2.0 * math.pi * sector / AZIMUTH_SECTORS  # from up, in the direction of rotation
        cos_azimuth, sin_azimuth = math.cos(azimuth), math.sin(azimuth)
        for element in range(radius.size):
            r = radius[element]
            height = radial[element] * cos_azimuth * cos_tilt - downwind[element] * sin_tilt  # above the hub
            speed = (1.0 + height / hub_height) ** shear_exponent if shear_exponent != 0.0 else 1.0
            axial = speed * (cos_tilt * cos_cone[element] + sin_tilt * cos_azimuth * sin_cone[element])
            tangential = tip_speed_ratio * radial[element] / tip_radius + speed * sin_tilt * sin_azimuth
            # the element solution in its own inflow: local speed ratio tangential / axial, loads x axial^2
            local_tsr = tangential / axial * tip_radius / r
            result = solve_element(
                r, chord[element], twist[element], pitch, local_tsr, rotor, (alpha_grid, lift[element], drag[element]),
                options,
            )  # fmt: skip
            scale = axial * axial * weight[element]
            thrust_sum += result[7] * scale * cos_cone[element]
            torque_sum += result[8] * scale * radial[element]
            converged = converged and result[9]
    area = math.pi * tip_radius * tip_radius
    thrust_coefficient = n_blades * thrust_sum / (AZIMUTH_SECTORS * area)
    power_coefficient = n_blades * tip_speed_ratio * torque_sum / (AZIMUTH_SECTORS * area * tip_radius)
    return power_coefficient, thrust_coefficient, converged
