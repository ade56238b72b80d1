"""Steady blade-element-momentum (BEM) model of a wind-turbine rotor.

The rotor is described by :class:`dlcrunner.aero.blade.BladeAerodynamics` (arrays only, so
that the numba solvers here use it directly). :func:`steady_bem` solves one operating point;
:mod:`dlcrunner.aero.coefficients` tabulates the power and thrust coefficients with the same
solvers, and :mod:`dlcrunner.aero.rotor` reads those tables in the time loop.

Model
-----
Classic steady BEM per blade element, solved with the one-equation residual in the inflow angle
of Ning (2014), which has a guaranteed bracketed root:

* Prandtl tip and hub loss factors;
* the empirical high-induction (Glauert) correction of Buhl (2005), written consistently with the
  loss factor;
* tangential (wake-rotation) induction;
* drag enters the blade-element forces, and by default not the induction factors
  (AeroDyn's defaults ``AIDrag = TIDrag = False``; switch with ``include_drag_in_induction``);
* rigid blades, no precone, no shaft tilt, no yaw, no skewed wake, uniform inflow (so precone
  and tilt of the templates are neglected);
* static airfoil polars interpolated linearly in the angle of attack.

References
----------
.. [1] Ning, S. A. (2014). A simple solution method for the blade element momentum equations
   with guaranteed convergence. *Wind Energy* 17(9), 1327-1345. doi:10.1002/we.1636
.. [2] Buhl, M. L. (2005). *A new empirical relationship between thrust coefficient and
   induction factor for the turbulent windmill state*. NREL/TP-500-36834.
.. [3] Jonkman, J., Butterfield, S., Musial, W., Scott, G. (2009). *Definition of a 5-MW
   reference wind turbine for offshore system development*. NREL/TP-500-38060.
.. [4] Hansen, M. O. L. (2015). *Aerodynamics of Wind Turbines*, 3rd ed., Routledge, ch. 6.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from dlcrunner.aero.airfoil import interpolate_polar
from dlcrunner.aero.blade import BladeAerodynamics
from dlcrunner.numerics.roots import BRENT_F_CURRENT, BRENT_STATE_SIZE, BRENT_X_CURRENT, brent_advance, brent_start

__all__ = ["BemSolution", "solve_blade", "solve_element", "steady_bem"]

#: Smallest inflow angle magnitude of the bracketing intervals of Ning's residual [rad].
_INFLOW_ANGLE_EPSILON = 1e-6
#: Absolute tolerance of the inflow-angle root [rad].
_INFLOW_ANGLE_TOLERANCE = 1e-10
#: Iteration limit of Brent's method [-].
_MAX_ITERATIONS = 100
#: Axial induction factor above which Buhl's empirical thrust relation replaces momentum
#: theory, expressed as the corresponding value of Ning's k = a / (1 - a) at a = 0.4 [-].
_HIGH_INDUCTION_K = 2.0 / 3.0


@dataclass(frozen=True, eq=False)
class BemSolution:
    """Steady BEM solution of a rotor at one tip-speed ratio and pitch angle.

    Element quantities are arrays over the blade elements. Forces are per unit span and divided
    by the free-stream dynamic pressure 0.5 * rho * V**2, hence in metres; use
    :meth:`forces_per_span` for newtons per metre. An element at the tip or hub radius, where
    the loss factor is zero, carries no load and reports a = a' = 0 and the geometric inflow.

    Attributes
    ----------
    tip_speed_ratio : float
        Tip-speed ratio, Omega * R / V [-].
    pitch : float
        Collective blade pitch, positive towards feather [rad].
    axial_induction : numpy.ndarray
        Axial induction factor a [-].
    tangential_induction : numpy.ndarray
        Tangential induction factor a' [-].
    inflow_angle : numpy.ndarray
        Inflow angle phi between the relative velocity and the rotor plane [rad].
    angle_of_attack : numpy.ndarray
        Angle of attack, phi - twist - pitch, wrapped to [-pi, pi) [rad].
    lift_coefficient : numpy.ndarray
        Lift coefficient at the angle of attack [-].
    drag_coefficient : numpy.ndarray
        Drag coefficient at the angle of attack [-].
    loss_factor : numpy.ndarray
        Product of Prandtl's tip and hub loss factors F [-].
    relative_speed_ratio : numpy.ndarray
        Relative flow speed over the free-stream speed, W / V [-].
    normal_force_per_span : numpy.ndarray
        Force per unit span normal to the rotor plane (thrust direction) of one blade, divided
        by 0.5 * rho * V**2 [m].
    tangential_force_per_span : numpy.ndarray
        Force per unit span in the rotor plane, in the direction of rotation (driving), of one
        blade, divided by 0.5 * rho * V**2 [m].
    converged : numpy.ndarray
        True where the residual root was bracketed and found (bool) [-].
    power_coefficient : float
        Rotor power coefficient Cp [-].
    thrust_coefficient : float
        Rotor thrust coefficient Ct [-].
    """

    tip_speed_ratio: float
    pitch: float
    axial_induction: np.ndarray
    tangential_induction: np.ndarray
    inflow_angle: np.ndarray
    angle_of_attack: np.ndarray
    lift_coefficient: np.ndarray
    drag_coefficient: np.ndarray
    loss_factor: np.ndarray
    relative_speed_ratio: np.ndarray
    normal_force_per_span: np.ndarray
    tangential_force_per_span: np.ndarray
    converged: np.ndarray
    power_coefficient: float
    thrust_coefficient: float

    @property
    def torque_coefficient(self) -> float:
        """Rotor torque coefficient Cq = Cp / tip-speed ratio [-]."""
        return self.power_coefficient / self.tip_speed_ratio

    def forces_per_span(self, air_density: float, wind_speed: float) -> tuple[np.ndarray, np.ndarray]:
        """Dimensional element forces of one blade.

        Parameters
        ----------
        air_density : float
            Air density [kg/m^3].
        wind_speed : float
            Free-stream wind speed [m/s].

        Returns
        -------
        normal : numpy.ndarray
            Force per unit span normal to the rotor plane [N/m].
        tangential : numpy.ndarray
            Force per unit span in the rotor plane, in the direction of rotation [N/m].
        """
        dynamic_pressure = 0.5 * air_density * wind_speed**2
        return (
            dynamic_pressure * self.normal_force_per_span,
            dynamic_pressure * self.tangential_force_per_span,
        )


@njit(cache=True)
def _loss_factor(radius, hub_radius, tip_radius, n_blades, sin_inflow, tip_loss, hub_loss):
    """Product of Prandtl's tip and hub loss factors (0 at and beyond the tip or hub)."""
    abs_sin = max(abs(sin_inflow), 1e-12)
    factor = 1.0
    if tip_loss:
        exponent = 0.5 * n_blades * (tip_radius - radius) / (radius * abs_sin)
        if exponent <= 0.0:
            return 0.0
        factor *= 2.0 / math.pi * math.acos(math.exp(-exponent))
    if hub_loss:
        exponent = 0.5 * n_blades * (radius - hub_radius) / (hub_radius * abs_sin)
        if exponent <= 0.0:
            return 0.0
        factor *= 2.0 / math.pi * math.acos(math.exp(-exponent))
    return factor


@njit(cache=True)
def _buhl_axial_induction(k, loss_factor):
    """Axial induction from Buhl's empirical thrust relation written with Ning's k."""
    f = loss_factor
    g1 = 2.0 * f * k - (10.0 / 9.0 - f)
    g2 = 2.0 * f * k - f * (4.0 / 3.0 - f)
    g3 = 2.0 * f * k - (25.0 / 9.0 - 2.0 * f)
    if abs(g3) < 1e-6:
        return 1.0 - 1.0 / (2.0 * math.sqrt(g2))
    return (g1 - math.sqrt(g2)) / g3


@njit(cache=True)
def _residual(inflow, section, polar, options):
    """Ning's residual in the inflow angle and the induction state at that angle.

    ``section`` = (local speed ratio, solidity, section pitch [rad], radius [m], hub radius [m],
    tip radius [m], number of blades); ``polar`` = (angle-of-attack grid [rad], lift, drag);
    ``options`` = (tip loss, hub loss, tangential induction, drag in induction) flags.
    Returns (residual, a, a', F, cl, cd).
    """
    local_speed_ratio, solidity, section_pitch, radius, hub_radius, tip_radius, n_blades = section
    alpha_grid, lift, drag = polar
    tip_loss, hub_loss, tangential_induction, drag_in_induction = options
    sin_inflow = math.sin(inflow)
    cos_inflow = math.cos(inflow)
    cl, cd = interpolate_polar(alpha_grid, lift, drag, inflow - section_pitch)
    if drag_in_induction:
        normal = cl * cos_inflow + cd * sin_inflow
        tangential = cl * sin_inflow - cd * cos_inflow
    else:
        normal = cl * cos_inflow
        tangential = cl * sin_inflow
    loss = _loss_factor(radius, hub_radius, tip_radius, n_blades, sin_inflow, tip_loss, hub_loss)
    loss = max(loss, 1e-12)
    k = solidity * normal / (4.0 * loss * sin_inflow * sin_inflow)
    if tangential_induction:
        k_tangential = solidity * tangential / (4.0 * loss * sin_inflow * cos_inflow)
        if k_tangential == 1.0:
            a_tangential = 1e300
        else:
            a_tangential = k_tangential / (1.0 - k_tangential)
    else:
        k_tangential = 0.0
        a_tangential = 0.0
    tangential_term = cos_inflow * (1.0 - k_tangential) / local_speed_ratio
    if inflow > 0.0:
        if k <= _HIGH_INDUCTION_K:
            # momentum region: a = k / (1 + k), so sin(phi) / (1 - a) = sin(phi) (1 + k)
            residual = sin_inflow * (1.0 + k) - tangential_term
            a = k / (1.0 + k) if k != -1.0 else -1e300
        else:
            a = _buhl_axial_induction(k, loss)
            residual = sin_inflow / (1.0 - a) - tangential_term
    else:
        # propeller-brake region: a = k / (k - 1), so sin(phi) / (1 - a) = sin(phi) (1 - k)
        residual = sin_inflow * (1.0 - k) - tangential_term
        a = k / (k - 1.0) if k != 1.0 else 1e300
    return residual, a, a_tangential, loss, cl, cd


@njit(cache=True)
def solve_element(radius, chord, twist, pitch, tip_speed_ratio, rotor, polar, options):
    """Solve one blade element of the planar rotor in uniform inflow (the element of :func:`steady_bem`).

    The planar blade (:func:`solve_blade`) and the coned, tilted rotor in shear
    (:func:`dlcrunner.aero.coned_bem.solve_blade_coned`, which passes the element's local speed
    ratio as ``tip_speed_ratio`` R / r) both solve their elements here.

    Parameters
    ----------
    radius : float
        Distance of the element from the rotor centre along the blade [m].
    chord : float
        Chord [m].
    twist : float
        Twist, positive towards feather [rad].
    pitch : float
        Collective pitch, positive towards feather [rad].
    tip_speed_ratio : float
        Tip-speed ratio Omega R / V the element sees; its local speed ratio is this times r / R [-].
    rotor : tuple
        (number of blades [-], hub radius [m], tip radius [m]) of :func:`rotor_tuple` [-].
    polar : tuple
        (angle-of-attack grid [rad], this element's lift [-], drag [-]) [-].
    options : tuple
        (tip loss, hub loss, tangential induction, drag in induction) flags of :func:`options_tuple` [-].

    Returns
    -------
    tuple
        (inflow angle [rad], a [-], a' [-], F [-], cl [-], cd [-], W/V [-], normal force [m],
        tangential force [m], converged [bool]); the forces are per unit span over the free-stream
        dynamic pressure ½ρV².

    Notes
    -----
    Ning's residual in the inflow angle, bracketed and solved by Brent's method; the equations are
    in :func:`steady_bem`'s Notes [1]_.
    """
    n_blades, hub_radius, tip_radius = rotor
    alpha_grid, lift, drag = polar
    tip_loss, hub_loss, _, _ = options
    local_speed_ratio = max(tip_speed_ratio * radius / tip_radius, 1e-9)
    solidity = n_blades * chord / (2.0 * math.pi * radius)
    section_pitch = twist + pitch
    geometric_inflow = math.atan2(1.0, local_speed_ratio)
    section = (local_speed_ratio, solidity, section_pitch, radius, hub_radius, tip_radius, n_blades)

    no_loss = (tip_loss and radius >= tip_radius) or (hub_loss and radius <= hub_radius)
    if no_loss:
        # Prandtl's loss factor vanishes: the element carries no load.
        cl, cd = interpolate_polar(alpha_grid, lift, drag, geometric_inflow - section_pitch)
        speed_ratio = math.sqrt(1.0 + local_speed_ratio * local_speed_ratio)
        return geometric_inflow, 0.0, 0.0, 0.0, cl, cd, speed_ratio, 0.0, 0.0, True

    epsilon = _INFLOW_ANGLE_EPSILON
    lower = epsilon
    upper = 0.5 * math.pi
    f_lower = _residual(lower, section, polar, options)[0]
    f_upper = _residual(upper, section, polar, options)[0]
    bracketed = f_lower * f_upper <= 0.0
    if not bracketed:
        # propeller-brake region
        f_a = _residual(-0.25 * math.pi, section, polar, options)[0]
        f_b = _residual(-epsilon, section, polar, options)[0]
        if f_a < 0.0 and f_b > 0.0:
            lower, upper, f_lower, f_upper = -0.25 * math.pi, -epsilon, f_a, f_b
            bracketed = True
        else:
            # reversed tangential flow
            f_c = _residual(math.pi - epsilon, section, polar, options)[0]
            if f_upper * f_c <= 0.0:
                lower, upper, f_lower = 0.5 * math.pi, math.pi - epsilon, f_upper
                f_upper = f_c
                bracketed = True

    if bracketed:
        solver = np.empty(BRENT_STATE_SIZE)
        brent_start(lower, upper, f_lower, f_upper, solver)
        for _ in range(_MAX_ITERATIONS):
            done, trial = brent_advance(solver, _INFLOW_ANGLE_TOLERANCE)
            if done:
                break
            solver[BRENT_F_CURRENT] = _residual(trial, section, polar, options)[0]
        inflow = solver[BRENT_X_CURRENT]
        _, a, a_tangential, loss, cl, cd = _residual(inflow, section, polar, options)
    else:
        # no bracket found (not expected): fall back to the undisturbed inflow
        inflow = geometric_inflow
        a = 0.0
        a_tangential = 0.0
        loss = _loss_factor(radius, hub_radius, tip_radius, n_blades, math.sin(inflow), tip_loss, hub_loss)
        cl, cd = interpolate_polar(alpha_grid, lift, drag, inflow - section_pitch)

    sin_inflow = math.sin(inflow)
    cos_inflow = math.cos(inflow)
    axial_speed = 1.0 - a
    tangential_speed = local_speed_ratio * (1.0 + a_tangential)
    speed_ratio_squared = axial_speed * axial_speed + tangential_speed * tangential_speed
    normal_coefficient = cl * cos_inflow + cd * sin_inflow
    tangential_coefficient = cl * sin_inflow - cd * cos_inflow
    normal_force = speed_ratio_squared * chord * normal_coefficient
    tangential_force = speed_ratio_squared * chord * tangential_coefficient
    return (
        inflow,
        a,
        a_tangential,
        loss,
        cl,
        cd,
        math.sqrt(speed_ratio_squared),
        normal_force,
        tangential_force,
        bracketed,
    )


def blade_arrays(blade):
    """The blade's arrays as the tuple the compiled solvers take."""
    return (blade.radius, blade.element_width, blade.chord, blade.twist, blade.alpha, blade.lift, blade.drag)


def rotor_tuple(blade):
    """(number of blades, hub radius [m], tip radius [m])."""
    return (int(blade.n_blades), float(blade.hub_radius), float(blade.tip_radius))


def options_tuple(tip_loss, hub_loss, tangential_induction, drag_in_induction):
    """The BEM model switches as the tuple the compiled solvers take."""
    return (bool(tip_loss), bool(hub_loss), bool(tangential_induction), bool(drag_in_induction))


@njit(cache=True)
def solve_blade(blade, rotor, tip_speed_ratio, pitch, options, element_results, converged):
    """Cp and Ct of the planar rotor in uniform wind; fills each element's solution.

    Parameters
    ----------
    blade : tuple
        (radius [m], element width [m], chord [m], twist [rad], angle-of-attack grid [rad], lift [-],
        drag [-]) arrays of :func:`blade_arrays` [-].
    rotor, options : tuple
        As in :func:`solve_element` [-].
    tip_speed_ratio : float
        Omega R / V [-].
    pitch : float
        Collective pitch [rad].
    element_results : numpy.ndarray
        Work array (n_element, 9), filled with :func:`solve_element`'s first nine results [-].
    converged : numpy.ndarray
        Work array (n_element,), filled with each element's convergence flag (bool) [-].

    Returns
    -------
    power_coefficient, thrust_coefficient : float
        Cp = P / (½ ρ π R² V³) and Ct = T / (½ ρ π R² V²) [-].

    Notes
    -----
    The trapezoidal sums of :func:`steady_bem`'s Notes [1]_.
    """
    radius, element_width, chord, twist, alpha_grid, lift, drag = blade
    n_blades, _, tip_radius = rotor
    torque_sum = 0.0
    thrust_sum = 0.0
    for element in range(radius.size):
        (inflow, a, a_tangential, loss, cl, cd, speed_ratio, normal_force, tangential_force, element_converged) = (
            solve_element(
                radius[element],
                chord[element],
                twist[element],
                pitch,
                tip_speed_ratio,
                rotor,
                (alpha_grid, lift[element], drag[element]),
                options,
            )
        )
        element_results[element, 0] = inflow
        element_results[element, 1] = a
        element_results[element, 2] = a_tangential
        element_results[element, 3] = loss
        element_results[element, 4] = cl
        element_results[element, 5] = cd
        element_results[element, 6] = speed_ratio
        element_results[element, 7] = normal_force
        element_results[element, 8] = tangential_force
        converged[element] = element_converged
        thrust_sum += normal_force * element_width[element]
        torque_sum += tangential_force * radius[element] * element_width[element]
    area = math.pi * tip_radius * tip_radius
    thrust_coefficient = n_blades * thrust_sum / area
    power_coefficient = n_blades * tip_speed_ratio * torque_sum / (area * tip_radius)
    return power_coefficient, thrust_coefficient


# --------------------------------------------------------------------------------------------
# public solvers
# --------------------------------------------------------------------------------------------


def steady_bem(
    blade: BladeAerodynamics,
    tip_speed_ratio: float,
    pitch: float,
    *,
    tip_loss: bool = True,
    hub_loss: bool = True,
    tangential_induction: bool = True,
    include_drag_in_induction: bool = False,
) -> BemSolution:
    """Steady BEM solution of the rotor at one operating point.

    Parameters
    ----------
    blade : BladeAerodynamics
        Blade description [-].
    tip_speed_ratio : float
        Tip-speed ratio Omega * R / V, positive [-].
    pitch : float
        Collective blade pitch, positive towards feather [rad].
    tip_loss : bool, optional
        Apply Prandtl's tip loss factor (default True) [-].
    hub_loss : bool, optional
        Apply Prandtl's hub loss factor (default True) [-].
    tangential_induction : bool, optional
        Include the tangential induction a' (default True) [-].
    include_drag_in_induction : bool, optional
        Include drag in the force coefficients that drive the induction (AeroDyn ``AIDrag`` and
        ``TIDrag``; default False as in AeroDyn). Drag is always included in the forces [-].

    Returns
    -------
    BemSolution
        Element states, forces and the rotor power and thrust coefficients.

    Raises
    ------
    ValueError
        If the tip-speed ratio is not positive.

    Notes
    -----
    For each element at radius r with chord c, solidity :math:`\\sigma' = Bc/(2\\pi r)`, local
    speed ratio :math:`\\lambda_r = \\lambda r/R` and section pitch
    :math:`\\theta = \\theta_{twist} + \\theta_{pitch}`, the inflow angle :math:`\\phi` is the root
    of Ning's residual [1]_

    .. math::
        R(\\phi) = \\frac{\\sin\\phi}{1-a(\\phi)}
                  - \\frac{\\cos\\phi}{\\lambda_r}\\,(1-\\kappa'(\\phi))

    (in the propeller-brake region :math:`\\phi < 0`: :math:`\\sin\\phi\\,(1-\\kappa)` replaces the
    first term) with

    .. math::
        \\kappa = \\frac{\\sigma' c_n}{4F\\sin^2\\phi},\\qquad
        \\kappa' = \\frac{\\sigma' c_t}{4F\\sin\\phi\\cos\\phi},\\qquad
        a' = \\frac{\\kappa'}{1-\\kappa'},

    :math:`c_n = c_l\\cos\\phi\\,(+ c_d\\sin\\phi)`, :math:`c_t = c_l\\sin\\phi\\,(- c_d\\cos\\phi)`
    (drag terms only with ``include_drag_in_induction``), :math:`\\alpha = \\phi - \\theta` and
    the Prandtl factors

    .. math::
        F = \\frac{2}{\\pi}\\arccos e^{-\\frac{B}{2}\\frac{R-r}{r|\\sin\\phi|}}\\cdot
            \\frac{2}{\\pi}\\arccos e^{-\\frac{B}{2}\\frac{r-R_h}{R_h|\\sin\\phi|}}.

    The axial induction is :math:`a = \\kappa/(1+\\kappa)` (momentum theory,
    :math:`C_T = 4aF(1-a)`) for :math:`\\kappa \\le 2/3` (:math:`a \\le 0.4`); above it Buhl's
    relation [2]_ :math:`C_T = 8/9 + (4F - 40/9)a + (50/9 - 4F)a^2`, tangent to the momentum
    curve at a = 0.4, gives

    .. math::
        a = \\frac{\\gamma_1 - \\sqrt{\\gamma_2}}{\\gamma_3},\\quad
        \\gamma_1 = 2F\\kappa - (10/9 - F),\\;
        \\gamma_2 = 2F\\kappa - F(4/3 - F),\\;
        \\gamma_3 = 2F\\kappa - (25/9 - 2F).

    The root is bracketed in :math:`(\\epsilon, \\pi/2)`, else in :math:`(-\\pi/4, -\\epsilon)`,
    else in :math:`(\\pi/2, \\pi - \\epsilon)` [1]_, and found with Brent's method. Element loads
    per unit span (over :math:`\\tfrac12\\rho V^2`) use the drag always:

    .. math::
        \\frac{f_n}{\\tfrac12\\rho V^2}
            = \\frac{W^2}{V^2}\\,c\\,(c_l\\cos\\phi + c_d\\sin\\phi),\\quad
        \\frac{f_t}{\\tfrac12\\rho V^2}
            = \\frac{W^2}{V^2}\\,c\\,(c_l\\sin\\phi - c_d\\cos\\phi),\\quad
        \\frac{W^2}{V^2} = (1-a)^2 + \\lambda_r^2(1+a')^2,

    and the rotor coefficients follow by the trapezoidal sums

    .. math::
        C_T = \\frac{B}{\\pi R^2}\\sum_i \\frac{f_{n,i}}{\\tfrac12\\rho V^2}\\Delta r_i,\\qquad
        C_P = \\frac{B\\lambda}{\\pi R^3}\\sum_i r_i\\frac{f_{t,i}}{\\tfrac12\\rho V^2}\\Delta r_i.

    An element at or beyond the tip (or at or inside the hub radius) has F = 0 and carries no
    load. Precone, tilt, yaw and skewed-wake effects are neglected.

    References
    ----------
    .. [1] Ning, S. A. (2014), Wind Energy 17:1327-1345.
    .. [2] Buhl, M. L. (2005), NREL/TP-500-36834.
    """
    if not tip_speed_ratio > 0.0:
        raise ValueError("tip_speed_ratio must be positive")
    n_element = blade.radius.size
    element_results = np.empty((n_element, 9))
    converged = np.empty(n_element, dtype=np.bool_)
    power_coefficient, thrust_coefficient = solve_blade(
        blade_arrays(blade),
        rotor_tuple(blade),
        float(tip_speed_ratio),
        float(pitch),
        options_tuple(tip_loss, hub_loss, tangential_induction, include_drag_in_induction),
        element_results,
        converged,
    )
    inflow = element_results[:, 0]
    angle_of_attack = (inflow - blade.twist - pitch + math.pi) % (2.0 * math.pi) - math.pi
    return BemSolution(
        tip_speed_ratio=float(tip_speed_ratio),
        pitch=float(pitch),
        axial_induction=element_results[:, 1].copy(),
        tangential_induction=element_results[:, 2].copy(),
        inflow_angle=inflow.copy(),
        angle_of_attack=angle_of_attack,
        lift_coefficient=element_results[:, 4].copy(),
        drag_coefficient=element_results[:, 5].copy(),
        loss_factor=element_results[:, 3].copy(),
        relative_speed_ratio=element_results[:, 6].copy(),
        normal_force_per_span=element_results[:, 7].copy(),
        tangential_force_per_span=element_results[:, 8].copy(),
        converged=converged,
        power_coefficient=float(power_coefficient),
        thrust_coefficient=float(thrust_coefficient),
    )
