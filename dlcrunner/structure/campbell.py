"""Campbell diagram: the full-system modes along the operating curve, with the rotor harmonics.

The rotor speed of each wind speed from cut-in to rated comes from the steady operating curve
(:func:`dlcrunner.control.operating_curve.steady_point`, the one ``dlc steady`` prints); at each
the full-system model of :mod:`.system_modes` is solved in multi-blade coordinates, so the
frequencies are those seen in the fixed frame (the asymmetric rotor modes split into their
regressive and progressive whirls, about ±1P from the rotating-frame frequency). Modes are
matched across speeds by name.

References
----------
.. [1] M. H. Hansen, "Aeroelastic instability problems for wind turbines", Wind Energy 10, 2007
   (Campbell diagrams of the multi-blade modes).
"""

from __future__ import annotations

import functools
import json
import math
from dataclasses import dataclass

import numpy as np

from dlcrunner._kernel_cache import cached_arrays, digest_of
from dlcrunner.results import CAMPBELL_HARMONICS
from dlcrunner.structure.blade_modes import blade_modes_of
from dlcrunner.structure.system_modes import modes_of, system_model

__all__ = ["HARMONICS", "CampbellDiagram", "baseline_campbell_diagram", "campbell_diagram", "operating_rotor_speeds"]

HARMONICS = CAMPBELL_HARMONICS
"""Rotor harmonics listed beside the modes (1P, 3P, 6P) [-]."""


@dataclass(frozen=True, eq=False)
class CampbellDiagram:
    """Frequencies of the named modes at each operating point."""

    wind_speed: np.ndarray  # [m/s] (n_points,)
    rotor_speed: np.ndarray  # [rad/s] (n_points,)
    names: tuple[str, ...]  # [-] modes, ordered by their mean frequency
    frequency: np.ndarray  # [Hz] undamped, (n_points, n_names); NaN where the mode is not found

    def harmonic(self, n: int) -> np.ndarray:
        """The rotor's ``n``P excitation at each point [Hz]."""
        return n * self.rotor_speed / (2.0 * math.pi)


def operating_rotor_speeds(turbine, controller: str = "baseline", wind_step: float = 1.0):
    """Wind speeds from cut-in to rated and their steady rotor speeds.

    Parameters
    ----------
    turbine : dlcrunner.config.turbine.Turbine
        Validated turbine.
    controller : str
        Controller of the operating curve (``deloaded`` shifts it) [-].
    wind_step : float
        Wind-speed step [m/s].

    Returns
    -------
    wind_speed, rotor_speed : numpy.ndarray
        [m/s], [rad/s]; the last point is the first in region 3 (rated rotor speed).

    Raises
    ------
    ValueError
        When ``wind_step`` is not positive or no steady point exists at a wind speed.
    """
    from dlcrunner.control.operating_curve import steady_point

    if not wind_step > 0:
        raise ValueError(f"wind step {wind_step!r} m/s must be > 0")
    c = turbine.control
    winds, speeds = [], []
    for v in np.arange(c.cut_in_wind_speed, c.cut_out_wind_speed + 1e-9, wind_step):
        point = steady_point(turbine, float(v), controller)
        winds.append(point.wind_speed)
        speeds.append(point.rotor_speed)
        if point.region == "3":
            break
    return np.array(winds), np.array(speeds)


def campbell_diagram(turbine, wind_speed, rotor_speed, *, gearbox="2dof", locked_generator=False) -> CampbellDiagram:
    """Full-system mode frequencies at the given operating points.

    Parameters
    ----------
    turbine : dlcrunner.config.turbine.Turbine
        Validated turbine.
    wind_speed : array_like
        Wind speed of each point (for the table) [m/s].
    rotor_speed : array_like
        Rotor speed of each point [rad/s].
    gearbox : str
        Drivetrain model [-].
    locked_generator : bool
        Hold the generator [-].

    Returns
    -------
    CampbellDiagram
    """
    model = system_model(turbine, gearbox=gearbox, locked_generator=locked_generator, blades=blade_modes_of(turbine))
    rows = [{m.name: m.frequency for m in modes_of(model.matrices(float(omega)))} for omega in rotor_speed]
    names = sorted({name for row in rows for name in row}, key=lambda n: np.nanmean([r.get(n, np.nan) for r in rows]))
    frequency = np.array([[row.get(name, np.nan) for name in names] for row in rows])
    return CampbellDiagram(np.asarray(wind_speed, dtype=float), np.asarray(rotor_speed, dtype=float), tuple(names),
                           frequency)  # fmt: skip


def baseline_campbell_diagram(turbine, gearbox: str = "2dof") -> CampbellDiagram:
    """The diagram along the baseline operating curve, cut-in to rated in 1 m/s steps; cached by content.

    What every campaign stores (``campbell.parquet``): :func:`campbell_diagram` at the points of
    :func:`operating_rotor_speeds`. It depends on the turbine and the gearbox model alone and takes
    about half a second per gearbox, so it is kept in memory and on disk
    (:func:`dlcrunner._kernel_cache.cached_arrays`, keyed by the turbine's content, the gearbox and,
    through the folder, the kernel's source), as the pitch design is.

    Parameters
    ----------
    turbine : dlcrunner.config.turbine.Turbine
        Validated turbine.
    gearbox : str
        Drivetrain model [-].

    Returns
    -------
    CampbellDiagram
        Wind speed [m/s], rotor speed [rad/s], mode names and frequencies [Hz] at each point.

    Raises
    ------
    ValueError
        Where :func:`operating_rotor_speeds` or the full-system model does not cover the turbine
        (nothing is stored).
    """
    return _baseline_diagram(turbine.content_text(), gearbox)


@functools.lru_cache(maxsize=8)
def _baseline_diagram(turbine_json: str, gearbox: str) -> CampbellDiagram:
    from dlcrunner.config import Turbine

    def compute() -> dict[str, np.ndarray]:
        turbine = Turbine.from_dict(json.loads(turbine_json), source="Campbell diagram")
        wind_speed, rotor_speed = operating_rotor_speeds(turbine)
        diagram = campbell_diagram(turbine, wind_speed, rotor_speed, gearbox=gearbox)
        names = np.array(diagram.names, dtype=str)
        return {"wind_speed": diagram.wind_speed, "rotor_speed": diagram.rotor_speed, "names": names,
                "frequency": diagram.frequency}  # fmt: skip

    arrays = cached_arrays(digest_of("campbell_diagram", turbine_json, gearbox), compute)
    names = tuple(str(name) for name in arrays["names"])
    return CampbellDiagram(arrays["wind_speed"], arrays["rotor_speed"], names, arrays["frequency"])
