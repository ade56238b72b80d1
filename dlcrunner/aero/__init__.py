"""Steady rotor aerodynamics: airfoil polars and a blade-element-momentum (BEM) rotor model.

Public API
----------
:class:`BladeAerodynamics`, :func:`blade_aerodynamics`
    Blade description (arrays only) built from template data.
:class:`BemSolution`, :func:`steady_bem`
    Steady BEM solution at one tip-speed ratio and pitch angle.
:class:`RotorCoefficients`, :func:`rotor_coefficients`
    Power and thrust coefficients on uniform tip-speed-ratio and pitch grids.
:func:`pitch_sensitivity`
    dCp/dpitch and dCt/dpitch, frozen-wake (as FAST linearisation) or equilibrium.
:func:`interpolate_coefficients`, :func:`bilinear_lookup`
    Clamped bilinear table lookup; ``bilinear_lookup`` is a numba function for the kernels.
"""

from dlcrunner.aero.airfoil import AirfoilPolar, airfoil_polar, common_angle_of_attack_grid
from dlcrunner.aero.bem import BemSolution, steady_bem
from dlcrunner.aero.blade import BladeAerodynamics, blade_aerodynamics
from dlcrunner.aero.coefficients import (
    RotorCoefficients,
    bilinear_lookup,
    interpolate_coefficients,
    pitch_sensitivity,
    rotor_coefficients,
)

__all__ = [
    "AirfoilPolar",
    "BemSolution",
    "BladeAerodynamics",
    "RotorCoefficients",
    "airfoil_polar",
    "bilinear_lookup",
    "blade_aerodynamics",
    "common_angle_of_attack_grid",
    "interpolate_coefficients",
    "pitch_sensitivity",
    "rotor_coefficients",
    "steady_bem",
]
