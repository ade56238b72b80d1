"""Blade description for the BEM rotor: geometry and airfoil polars as arrays.

:class:`BladeAerodynamics` holds arrays only, so that the numba BEM solvers of :mod:`.bem` use it
directly; :func:`blade_aerodynamics` builds it from template data (stations, chord, twist,
airfoil per station and the airfoil tables), resampling the polars on one common
angle-of-attack grid.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from dlcrunner.aero.airfoil import airfoil_polar, common_angle_of_attack_grid, resample_polar

__all__ = ["BladeAerodynamics", "blade_aerodynamics"]


@dataclass(frozen=True, eq=False)
class BladeAerodynamics:
    """Aerodynamic description of one blade (all blades identical), arrays only.

    Attributes
    ----------
    radius : numpy.ndarray
        Element radius from the rotor centre, hub_radius + span, node-centred elements [m].
    element_width : numpy.ndarray
        Radial width of each element [m]; the widths are the trapezoidal-rule weights of the
        nodes, so that a sum over elements is the trapezoidal integral along the span.
    chord : numpy.ndarray
        Chord length [m].
    twist : numpy.ndarray
        Aerodynamic twist, positive towards feather [rad].
    alpha : numpy.ndarray
        Common angle-of-attack grid, strictly increasing from -pi to pi, non-uniform [rad].
    lift : numpy.ndarray
        Lift coefficient of each element's airfoil on ``alpha``, shape (n_element, n_alpha) [-].
    drag : numpy.ndarray
        Drag coefficient of each element's airfoil on ``alpha``, shape (n_element, n_alpha) [-].
    n_blades : int
        Number of blades [-].
    tip_radius : float
        Rotor radius [m].
    hub_radius : float
        Hub radius (blade root) [m].
    """

    radius: np.ndarray
    element_width: np.ndarray
    chord: np.ndarray
    twist: np.ndarray
    alpha: np.ndarray
    lift: np.ndarray
    drag: np.ndarray
    n_blades: int
    tip_radius: float
    hub_radius: float

    def __post_init__(self) -> None:
        n_element = self.radius.shape[0]
        for name in ("element_width", "chord", "twist"):
            if getattr(self, name).shape != (n_element,):
                raise ValueError(f"{name} must have shape ({n_element},)")
        if self.lift.shape != (n_element, self.alpha.size) or self.drag.shape != self.lift.shape:
            raise ValueError("lift and drag must have shape (n_element, n_alpha)")
        if self.n_blades < 1:
            raise ValueError("n_blades must be at least 1")
        if not 0.0 < self.hub_radius < self.tip_radius:
            raise ValueError("need 0 < hub_radius < tip_radius")


def blade_aerodynamics(
    span: Sequence[float],
    chord: Sequence[float],
    twist_deg: Sequence[float],
    airfoil_names: Sequence[str],
    airfoils: Mapping[str, Mapping[str, object]],
    n_blades: int,
    tip_radius: float,
    hub_radius: float,
) -> BladeAerodynamics:
    """Build the blade description from template data.

    Parameters
    ----------
    span : Sequence[float]
        Blade stations measured along the blade from the root, strictly increasing
        (AeroDyn ``BlSpn``) [m].
    chord : Sequence[float]
        Chord at each station [m].
    twist_deg : Sequence[float]
        Aerodynamic twist at each station, positive towards feather [deg].
    airfoil_names : Sequence[str]
        Airfoil of each station, keys of ``airfoils`` [-].
    airfoils : Mapping[str, Mapping[str, object]]
        ``{name: {"alpha": [deg], "cl": [-], "cd": [-], ...}}`` exactly as the template's
        ``[airfoils.NAME]`` tables [-].
    n_blades : int
        Number of blades [-].
    tip_radius : float
        Rotor radius [m].
    hub_radius : float
        Hub radius [m].

    Returns
    -------
    BladeAerodynamics
        One element per station (node-centred), with the polars of the airfoils in use
        resampled on their common angle-of-attack grid.

    Raises
    ------
    ValueError
        On inconsistent lengths, non-increasing stations, stations beyond the tip or unknown
        airfoil names.

    Notes
    -----
    Element i is centred on station i and extends half-way to its neighbours, so the widths are

    .. math:: \\Delta r_0 = (s_1 - s_0)/2,\\quad
              \\Delta r_i = (s_{i+1} - s_{i-1})/2,\\quad
              \\Delta r_{N} = (s_N - s_{N-1})/2,

    which are the trapezoidal-rule weights: sums over elements integrate nodal loads with the
    trapezoidal rule, as AeroDyn v15 does with its nodal loads.
    """
    span_array = np.asarray(span, dtype=np.float64)
    chord_array = np.asarray(chord, dtype=np.float64)
    twist_array = np.deg2rad(np.asarray(twist_deg, dtype=np.float64))
    names = list(airfoil_names)
    n_station = span_array.size
    if n_station < 2:
        raise ValueError("need at least two blade stations")
    if chord_array.shape != (n_station,) or twist_array.shape != (n_station,) or len(names) != n_station:
        raise ValueError("span, chord, twist_deg and airfoil_names must have equal lengths")
    if np.any(np.diff(span_array) <= 0.0):
        raise ValueError("span must be strictly increasing")
    if span_array[0] < 0.0 or hub_radius + span_array[-1] > tip_radius * (1.0 + 1e-9):
        raise ValueError("blade stations must lie between the hub and the tip radius")
    if np.any(chord_array <= 0.0):
        raise ValueError("chord must be positive")
    unknown = sorted(set(names) - set(airfoils))
    if unknown:
        raise ValueError(f"unknown airfoils: {unknown}")

    polars = {name: airfoil_polar(name, airfoils[name]) for name in dict.fromkeys(names)}
    grid = common_angle_of_attack_grid(polars.values())
    resampled = {name: resample_polar(polar, grid) for name, polar in polars.items()}
    lift = np.array([resampled[name][0] for name in names])
    drag = np.array([resampled[name][1] for name in names])

    width = np.empty(n_station)
    width[0] = 0.5 * (span_array[1] - span_array[0])
    width[-1] = 0.5 * (span_array[-1] - span_array[-2])
    width[1:-1] = 0.5 * (span_array[2:] - span_array[:-2])

    return BladeAerodynamics(
        radius=hub_radius + span_array,
        element_width=width,
        chord=chord_array,
        twist=twist_array,
        alpha=grid,
        lift=np.ascontiguousarray(lift),
        drag=np.ascontiguousarray(drag),
        n_blades=int(n_blades),
        tip_radius=float(tip_radius),
        hub_radius=float(hub_radius),
    )


# --------------------------------------------------------------------------------------------
# numba kernels
# --------------------------------------------------------------------------------------------
