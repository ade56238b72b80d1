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

from numba import njit

from dlcrunner.aero.bem import solve_element

__all__ = ["AZIMUTH_SECTORS", "RotorGeometry", "rotor_geometry", "solve_blade_coned"]

#: Azimuths the coned, tilted, sheared solution is averaged over (CCBlade's default ``nSector``) [-].
AZIMUTH_SECTORS = 8


class RotorGeometry(NamedTuple):
    """The rotor's orientation in the wind, as the compiled solver takes it."""

    cone: float  # [rad] precone, positive upwind (ElastoDyn's −PreCone)
    tilt: float  # [rad] shaft tilt, positive nose-up (ElastoDyn's −ShftTilt)
    shear_exponent: float  # [-] power-law exponent of the wind over height
    hub_height: float  # [m] height of the hub above the ground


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
    )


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
    geometry : RotorGeometry
        Cone [rad], tilt [rad], shear exponent [-], hub height [m].

    Returns
    -------
    power_coefficient, thrust_coefficient : float
        Cp = P / (½ ρ π R² V³) and Ct = T / (½ ρ π R² V²), T along the shaft [-].
    converged : bool
        True where every element at every azimuth converged [-].

    Notes
    -----
    A blade element at distance r from the hub centre along the blade, at azimuth ψ (0 up) of a rotor
    coned upwind by γ and tilted nose-up by δ, lies h = r (cos γ cos ψ cos δ + sin γ sin δ) above the
    hub, where the wind is V (1 + h/H)^α. Its components normal to the blade in the rotor's axial
    direction and in the direction of rotation are [2]_

    .. math::
        V_x = V (1 + h/H)^α (\\cos δ \\cos γ + \\sin δ \\cos ψ \\sin γ),\\qquad
        V_y = Ω r \\cos γ + V (1 + h/H)^α \\sin δ \\sin ψ .

    The element is solved by :func:`dlcrunner.aero.bem.solve_element` [1]_ at the
    local speed ratio :math:`V_y/V_x` (tip and hub loss with r along the blade), its loads per span
    scale with :math:`V_x^2`, and the rotor sums, with the trapezoidal weights Δr,

    .. math::
        T = \\frac{B}{N}\\sum_{k=1}^{N}\\sum_i f_n \\cos γ\\,Δr_i,\\qquad
        Q = \\frac{B}{N}\\sum_{k=1}^{N}\\sum_i f_t\\, r_i \\cos γ\\,Δr_i,

    over N = ``AZIMUTH_SECTORS`` equally spaced azimuths. With γ = δ = α = 0 this is the planar
    rotor of :func:`dlcrunner.aero.bem.solve_blade`.
    """
    radius, element_width, chord, twist, alpha_grid, lift, drag = blade
    n_blades, _, tip_radius = rotor
    cone, tilt, shear_exponent, hub_height = geometry
    sin_cone, cos_cone = math.sin(cone), math.cos(cone)
    sin_tilt, cos_tilt = math.sin(tilt), math.cos(tilt)
    torque_sum = 0.0
    thrust_sum = 0.0
    converged = True
    for sector in range(AZIMUTH_SECTORS):
        azimuth = 2.0 * math.pi * sector / AZIMUTH_SECTORS  # from up, in the direction of rotation
        cos_azimuth, sin_azimuth = math.cos(azimuth), math.sin(azimuth)
        for element in range(radius.size):
            r = radius[element]
            height = r * (cos_cone * cos_azimuth * cos_tilt + sin_cone * sin_tilt)  # above the hub
            speed = (1.0 + height / hub_height) ** shear_exponent if shear_exponent != 0.0 else 1.0
            axial = speed * (cos_tilt * cos_cone + sin_tilt * cos_azimuth * sin_cone)
            tangential = tip_speed_ratio * r * cos_cone / tip_radius + speed * sin_tilt * sin_azimuth
            # the element solution in its own inflow: local speed ratio tangential / axial, loads x axial^2
            local_tsr = tangential / axial * tip_radius / r
            result = solve_element(
                r, chord[element], twist[element], pitch, local_tsr, rotor, (alpha_grid, lift[element], drag[element]),
                options,
            )  # fmt: skip
            scale = axial * axial * element_width[element]
            thrust_sum += result[7] * scale * cos_cone
            torque_sum += result[8] * scale * r * cos_cone
            converged = converged and result[9]
    area = math.pi * tip_radius * tip_radius
    thrust_coefficient = n_blades * thrust_sum / (AZIMUTH_SECTORS * area)
    power_coefficient = n_blades * tip_speed_ratio * torque_sum / (AZIMUTH_SECTORS * area * tip_radius)
    return power_coefficient, thrust_coefficient, converged
