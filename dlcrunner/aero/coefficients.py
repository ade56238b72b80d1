"""Tabulated rotor power and thrust coefficients, and the numba lookup the time loop uses.

:func:`rotor_coefficients` solves the steady BEM (:mod:`.bem`) on uniform tip-speed-ratio and
pitch grids; :func:`bilinear_lookup` (numba, inlined) and :func:`interpolate_coefficients` read
the tables; :func:`pitch_sensitivity` gives their derivatives in pitch (frozen-wake or
equilibrium).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from dlcrunner.aero.airfoil import interpolate_polar
from dlcrunner.aero.bem import blade_arrays, options_tuple, rotor_tuple, solve_blade, steady_bem
from dlcrunner.aero.blade import BladeAerodynamics
from dlcrunner.aero.coned_bem import RotorGeometry, compiled_geometry, solve_blade_coned

__all__ = [
    "RotorCoefficients",
    "bilinear_lookup",
    "coefficient_table",
    "interpolate_coefficients",
    "pitch_sensitivity",
    "rotor_coefficients",
]


@dataclass(frozen=True, eq=False)
class RotorCoefficients:
    """Power and thrust coefficients tabulated on uniform grids.

    Attributes
    ----------
    tip_speed_ratio : numpy.ndarray
        Uniform, increasing tip-speed-ratio grid [-].
    pitch : numpy.ndarray
        Uniform, increasing collective-pitch grid [rad].
    power : numpy.ndarray
        Power coefficient Cp, shape (n_tsr, n_pitch) [-].
    thrust : numpy.ndarray
        Thrust coefficient Ct, shape (n_tsr, n_pitch) [-].
    converged : numpy.ndarray or None
        True where every element's BEM residual converged, shape (n_tsr, n_pitch) (bool) [-].
    """

    tip_speed_ratio: np.ndarray
    pitch: np.ndarray
    power: np.ndarray
    thrust: np.ndarray
    converged: np.ndarray | None = None

    def __post_init__(self) -> None:
        shape = (self.tip_speed_ratio.size, self.pitch.size)
        if self.power.shape != shape or self.thrust.shape != shape:
            raise ValueError(f"power and thrust must have shape {shape}")
        _uniform_step(self.tip_speed_ratio, "tip_speed_ratio")
        _uniform_step(self.pitch, "pitch")

    @property
    def torque(self) -> np.ndarray:
        """Torque coefficient Cq = Cp / tip-speed ratio, shape (n_tsr, n_pitch) [-]."""
        return self.power / self.tip_speed_ratio[:, np.newaxis]

    @property
    def tip_speed_ratio_start(self) -> float:
        """First tip-speed ratio of the grid [-]."""
        return float(self.tip_speed_ratio[0])

    @property
    def tip_speed_ratio_step(self) -> float:
        """Tip-speed-ratio grid spacing [-]."""
        return _uniform_step(self.tip_speed_ratio, "tip_speed_ratio")

    @property
    def pitch_start(self) -> float:
        """First pitch angle of the grid [rad]."""
        return float(self.pitch[0])

    @property
    def pitch_step(self) -> float:
        """Pitch grid spacing [rad]."""
        return _uniform_step(self.pitch, "pitch")


def _uniform_step(grid: np.ndarray, name: str) -> float:
    """Spacing of a uniform increasing grid; raise ValueError if it is not uniform."""
    grid = np.asarray(grid, dtype=np.float64)
    if grid.ndim != 1 or grid.size < 2:
        raise ValueError(f"{name} grid needs at least two points")
    step = (grid[-1] - grid[0]) / (grid.size - 1)
    if step <= 0.0 or not np.allclose(np.diff(grid), step, rtol=1e-6, atol=1e-12):
        raise ValueError(f"{name} grid must be uniform and increasing")
    return float(step)


def rotor_coefficients(
    blade: BladeAerodynamics,
    tip_speed_ratio_grid: np.ndarray,
    pitch_grid: np.ndarray,
    *,
    tip_loss: bool = True,
    hub_loss: bool = True,
    tangential_induction: bool = True,
    include_drag_in_induction: bool = False,
    geometry: RotorGeometry | None = None,
) -> RotorCoefficients:
    """Tabulate the power and thrust coefficients on uniform grids.

    Parameters
    ----------
    blade : BladeAerodynamics
        Blade description [-].
    tip_speed_ratio_grid : numpy.ndarray
        Uniform, increasing, positive tip-speed ratios, e.g. 0.5 to 18 [-].
    pitch_grid : numpy.ndarray
        Uniform, increasing collective pitch angles, e.g. -5 to 90 deg in radians [rad].
    tip_loss, hub_loss, tangential_induction, include_drag_in_induction : bool, optional
        Model switches as in :func:`steady_bem` [-].
    geometry : RotorGeometry, optional
        Cone [rad], tilt [rad], shear exponent [-], hub height [m] and blade precurve [m] of the rotor
        (:func:`dlcrunner.aero.coned_bem.rotor_geometry`): the azimuth-averaged solution of
        :func:`dlcrunner.aero.coned_bem.solve_blade_coned`; None (default): the planar rotor
        in uniform wind [-].

    Returns
    -------
    RotorCoefficients
        Cp and Ct of shape (n_tsr, n_pitch) and the convergence flags.

    Raises
    ------
    ValueError
        If a grid is not uniform and increasing, or a tip-speed ratio is not positive.

    Notes
    -----
    Every grid point is an independent :func:`steady_bem` solution (see its Notes). The grids
    must be uniform so that :func:`bilinear_lookup` can index them in constant time. The tables
    are cached on disk (:func:`dlcrunner._kernel_cache.cached_arrays`) under a digest of every
    input (blade arrays, rotor, grids, switches) and the kernel's source, so each new process
    reads them instead of solving them again (about 1 s per process).
    """
    tsr = np.ascontiguousarray(tip_speed_ratio_grid, dtype=np.float64)
    pitch = np.ascontiguousarray(pitch_grid, dtype=np.float64)
    _uniform_step(tsr, "tip_speed_ratio")
    _uniform_step(pitch, "pitch")
    if tsr[0] <= 0.0:
        raise ValueError("tip-speed ratios must be positive")
    from dlcrunner._kernel_cache import cached_arrays, digest_of

    arrays = blade_arrays(blade)
    rotor = rotor_tuple(blade)
    options = options_tuple(tip_loss, hub_loss, tangential_induction, include_drag_in_induction)

    def solve():
        power, thrust, converged = coefficient_table(
            arrays, rotor, tsr, pitch, options, None if geometry is None else compiled_geometry(geometry)
        )
        return {"power": power, "thrust": thrust, "converged": converged}

    parts = (options,) if geometry is None else (options, "coned", *compiled_geometry(geometry))
    table = cached_arrays(digest_of("rotor_coefficients", *arrays, rotor, tsr, pitch, *parts), solve)
    return RotorCoefficients(
        tip_speed_ratio=tsr, pitch=pitch, power=table["power"], thrust=table["thrust"], converged=table["converged"]
    )


@njit(cache=True)
def coefficient_table(blade, rotor, tip_speed_ratio_grid, pitch_grid, options, geometry):
    """Cp, Ct and convergence flags on the tensor grid of tip-speed ratio and pitch.

    Parameters
    ----------
    blade, rotor, options : tuple
        The blade's arrays (:func:`dlcrunner.aero.bem.blade_arrays`), the rotor
        (:func:`dlcrunner.aero.bem.rotor_tuple`) and the BEM switches
        (:func:`dlcrunner.aero.bem.options_tuple`) [-].
    tip_speed_ratio_grid : numpy.ndarray
        Tip-speed ratios Omega R / V [-].
    pitch_grid : numpy.ndarray
        Collective pitch angles [rad].
    geometry : tuple or None
        None: the planar rotor in uniform wind (:func:`dlcrunner.aero.bem.solve_blade`); (cone [rad],
        tilt [rad], shear exponent [-], hub height [m], precurve [m] array) of
        :func:`dlcrunner.aero.coned_bem.compiled_geometry`: the coned, tilted, prebent rotor in shear,
        averaged over the azimuth (:func:`dlcrunner.aero.coned_bem.solve_blade_coned`) [-].

    Returns
    -------
    power, thrust : numpy.ndarray
        Cp = P / (½ ρ π R² V³) and Ct = T / (½ ρ π R² V²), shape (n_tsr, n_pitch) [-].
    converged : numpy.ndarray
        True where every element (at every azimuth) converged (bool) [-].

    Notes
    -----
    Every grid point (λ_i, θ_j) is an independent steady solution of the blade solver (the equations
    are in :func:`dlcrunner.aero.bem.steady_bem` and :func:`dlcrunner.aero.coned_bem.solve_blade_coned`;
    Ning 2014). ``geometry is None`` is decided when numba compiles, so each rotor has its own
    machine code and no branch per point.
    """
    n_tsr = tip_speed_ratio_grid.size
    n_pitch = pitch_grid.size
    power = np.empty((n_tsr, n_pitch))
    thrust = np.empty((n_tsr, n_pitch))
    all_converged = np.empty((n_tsr, n_pitch), dtype=np.bool_)
    n_element = blade[0].size
    element_results = np.empty((n_element, 9))
    converged = np.empty(n_element, dtype=np.bool_)
    for i in range(n_tsr):
        for j in range(n_pitch):
            if geometry is None:
                cp, ct = solve_blade(
                    blade, rotor, tip_speed_ratio_grid[i], pitch_grid[j], options, element_results, converged
                )
                ok = np.all(converged)
            else:
                cp, ct, ok = solve_blade_coned(blade, rotor, tip_speed_ratio_grid[i], pitch_grid[j], options, geometry)
            power[i, j] = cp
            thrust[i, j] = ct
            all_converged[i, j] = ok
    return power, thrust, all_converged


@njit(cache=True, inline="always")
def bilinear_lookup(x0: float, dx: float, y0: float, dy: float, table: np.ndarray, x: float, y: float) -> float:
    """Bilinear interpolation in a table on uniform grids, clamped at the edges.

    Parameters
    ----------
    x0 : float
        First value of the grid along axis 0 (e.g. tip-speed ratio) [-].
    dx : float
        Positive spacing of the grid along axis 0 [-].
    y0 : float
        First value of the grid along axis 1 (e.g. pitch) [rad].
    dy : float
        Positive spacing of the grid along axis 1 [rad].
    table : numpy.ndarray
        Tabulated values, shape (n_x, n_y) with n_x, n_y >= 2 [-].
    x : float
        Query along axis 0, clamped to the grid [-].
    y : float
        Query along axis 1, clamped to the grid [rad].

    Returns
    -------
    float
        Interpolated value [-].

    Notes
    -----
    With :math:`u = (x - x_0)/\\Delta x` clamped to :math:`[0, n_x - 1]`, :math:`i =
    \\min(\\lfloor u\\rfloor, n_x - 2)`, :math:`s = u - i` (and likewise :math:`v, j, t` along
    axis 1),

    .. math::
        f = (1-s)(1-t)f_{i,j} + s(1-t)f_{i+1,j} + (1-s)t f_{i,j+1} + s t f_{i+1,j+1}.
    """
    n_x = table.shape[0]
    n_y = table.shape[1]
    u = (x - x0) / dx
    if u < 0.0:
        u = 0.0
    elif u > n_x - 1:
        u = n_x - 1.0
    v = (y - y0) / dy
    if v < 0.0:
        v = 0.0
    elif v > n_y - 1:
        v = n_y - 1.0
    i = min(int(u), n_x - 2)
    j = min(int(v), n_y - 2)
    s = u - i
    t = v - j
    return (
        (1.0 - s) * (1.0 - t) * table[i, j]
        + s * (1.0 - t) * table[i + 1, j]
        + (1.0 - s) * t * table[i, j + 1]
        + s * t * table[i + 1, j + 1]
    )


def interpolate_coefficients(
    coefficients: RotorCoefficients, tip_speed_ratio: float, pitch: float
) -> tuple[float, float]:
    """Power and thrust coefficients at one operating point from the tables.

    Parameters
    ----------
    coefficients : RotorCoefficients
        Tabulated coefficients [-].
    tip_speed_ratio : float
        Tip-speed ratio, clamped to the grid [-].
    pitch : float
        Collective pitch, clamped to the grid [rad].

    Returns
    -------
    power_coefficient : float
        Cp by bilinear interpolation [-].
    thrust_coefficient : float
        Ct by bilinear interpolation [-].

    Notes
    -----
    A thin wrapper around the numba function :func:`bilinear_lookup`, which time-domain
    kernels call directly with ``coefficients.tip_speed_ratio_start``,
    ``coefficients.tip_speed_ratio_step``, ``coefficients.pitch_start``,
    ``coefficients.pitch_step`` and the ``power`` and ``thrust`` arrays.
    """
    x0 = coefficients.tip_speed_ratio_start
    dx = coefficients.tip_speed_ratio_step
    y0 = coefficients.pitch_start
    dy = coefficients.pitch_step
    cp = bilinear_lookup(x0, dx, y0, dy, coefficients.power, float(tip_speed_ratio), float(pitch))
    ct = bilinear_lookup(x0, dx, y0, dy, coefficients.thrust, float(tip_speed_ratio), float(pitch))
    return float(cp), float(ct)


def pitch_sensitivity(
    blade: BladeAerodynamics,
    tip_speed_ratio: float,
    pitch: float,
    *,
    frozen_wake: bool = True,
    pitch_step: float = 1e-4,
    tip_loss: bool = True,
    hub_loss: bool = True,
    tangential_induction: bool = True,
    include_drag_in_induction: bool = False,
) -> tuple[float, float]:
    """Derivatives of the power and thrust coefficients with respect to the pitch angle.

    Parameters
    ----------
    blade : BladeAerodynamics
        Blade description [-].
    tip_speed_ratio : float
        Tip-speed ratio, positive [-].
    pitch : float
        Collective blade pitch at which to differentiate [rad].
    frozen_wake : bool, optional
        Hold the induction factors (hence inflow angles and relative speeds) of the operating
        point fixed, as FAST/AeroDyn linearisation does (default True); if False, the steady
        BEM equilibrium is re-solved at each perturbed pitch [-].
    pitch_step : float, optional
        Half-width of the central difference (default 1e-4) [rad].
    tip_loss, hub_loss, tangential_induction, include_drag_in_induction : bool, optional
        Model switches as in :func:`steady_bem` [-].

    Returns
    -------
    power_derivative : float
        dCp/dpitch [1/rad].
    thrust_derivative : float
        dCt/dpitch [1/rad].

    Notes
    -----
    With a frozen wake only the angle of attack changes with the pitch,
    :math:`\\alpha = \\phi - \\theta_{twist} - \\theta`, so by central differences

    .. math::
        \\frac{\\partial C_P}{\\partial\\theta} = \\frac{B\\lambda}{\\pi R^3}\\sum_i r_i
        \\frac{W_i^2}{V^2} c_i \\frac{\\partial}{\\partial\\theta}
        (c_l\\sin\\phi_i - c_d\\cos\\phi_i)\\,\\Delta r_i,\\qquad
        \\frac{\\partial C_T}{\\partial\\theta} = \\frac{B}{\\pi R^2}\\sum_i
        \\frac{W_i^2}{V^2} c_i \\frac{\\partial}{\\partial\\theta}
        (c_l\\cos\\phi_i + c_d\\sin\\phi_i)\\,\\Delta r_i.

    The frozen-wake derivative is the short-time (faster than the wake) response that
    Jonkman et al. (2009, NREL/TP-500-38060, sec. 7.4) used for the gain-scheduled pitch
    controller of the NREL 5 MW; the equilibrium derivative of the steady tables is smaller in
    magnitude, much smaller near rated wind speed.
    """
    switches = {
        "tip_loss": tip_loss,
        "hub_loss": hub_loss,
        "tangential_induction": tangential_induction,
        "include_drag_in_induction": include_drag_in_induction,
    }
    if not frozen_wake:
        upper = steady_bem(blade, tip_speed_ratio, pitch + pitch_step, **switches)
        lower = steady_bem(blade, tip_speed_ratio, pitch - pitch_step, **switches)
        return (
            (upper.power_coefficient - lower.power_coefficient) / (2.0 * pitch_step),
            (upper.thrust_coefficient - lower.thrust_coefficient) / (2.0 * pitch_step),
        )
    solution = steady_bem(blade, tip_speed_ratio, pitch, **switches)
    loaded = solution.loss_factor > 0.0
    sin_inflow = np.sin(solution.inflow_angle)
    cos_inflow = np.cos(solution.inflow_angle)
    scale = solution.relative_speed_ratio**2 * blade.chord * blade.element_width * loaded
    derivatives = []
    for sign in (1.0, -1.0):
        tangential = 0.0
        normal = 0.0
        for element in range(blade.radius.size):
            cl, cd = interpolate_polar(
                blade.alpha,
                blade.lift[element],
                blade.drag[element],
                solution.angle_of_attack[element] - sign * pitch_step,
            )
            tangential += scale[element] * blade.radius[element] * (cl * sin_inflow[element] - cd * cos_inflow[element])
            normal += scale[element] * (cl * cos_inflow[element] + cd * sin_inflow[element])
        derivatives.append((tangential, normal))
    area = math.pi * blade.tip_radius**2
    power_derivative = (
        blade.n_blades
        * tip_speed_ratio
        / (area * blade.tip_radius)
        * (derivatives[0][0] - derivatives[1][0])
        / (2.0 * pitch_step)
    )
    thrust_derivative = blade.n_blades / area * (derivatives[0][1] - derivatives[1][1]) / (2.0 * pitch_step)
    return float(power_derivative), float(thrust_derivative)
