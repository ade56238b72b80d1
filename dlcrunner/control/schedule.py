"""The turbine's gain-scheduled pitch controller, designed from its own steady operating curve.

The PI gains follow :func:`dlcrunner.control.pitch.design_pitch_gains` with the frozen-wake
sensitivities ∂P/∂θ of the steady BEM along the region-3 operating curve
(:func:`.operating_curve.power_pitch_sensitivity`, as Jonkman et al. 2009 §7.4 from FAST's
linearisation). The design
(46 steady points, about 0.5–1 s) is a function of the turbine alone, so it is cached per process
and on disk (:func:`dlcrunner._kernel_cache.cached_arrays`, keyed by the turbine's content and the
kernel's source): a fresh ``dlc`` process or campaign worker reads it instead of designing again.
"""

from __future__ import annotations

import dataclasses
import functools
import json
import math

import numpy as np

from dlcrunner._kernel_cache import cached_arrays, digest_of
from dlcrunner.aero.blade_rotor import turbine_blade_aerodynamics
from dlcrunner.config import Turbine
from dlcrunner.control.operating_curve import min_pitch_torques, power_pitch_sensitivity, solve_steady_point
from dlcrunner.control.pitch import PitchController, PitchGainDesign, design_pitch_gains
from dlcrunner.drivetrain.room import drivetrain_parameters

__all__ = ["pitch_controller", "pitch_design"]


_DESIGN_FIELDS = tuple(f.name for f in dataclasses.fields(PitchGainDesign))


@functools.lru_cache(maxsize=8)
def _pitch_design_cached(turbine_json: str) -> PitchGainDesign:
    def design() -> dict[str, np.ndarray]:
        result = _pitch_design(Turbine.from_dict(json.loads(turbine_json), source="pitch design"))
        return {name: np.asarray(getattr(result, name), dtype=np.float64) for name in _DESIGN_FIELDS}

    arrays = cached_arrays(digest_of("pitch_design", turbine_json), design)  # a failed design raises, stores nothing
    values = {name: arrays[name] if arrays[name].ndim else float(arrays[name]) for name in _DESIGN_FIELDS}
    return PitchGainDesign(**values)


def _pitch_design(turbine: Turbine) -> PitchGainDesign:
    c = turbine.control
    points = []
    for v in np.arange(math.ceil(c.cut_in_wind_speed), c.cut_out_wind_speed + 1e-9, 0.5):
        try:
            point = solve_steady_point(turbine, float(v))  # not cached one by one: the design is
        except ValueError:
            continue
        if point.region == "3" and point.pitch > math.radians(c.min_pitch + 0.5):
            points.append(point)
    if len(points) < 3:
        raise ValueError("fewer than 3 region-3 operating points: cannot design the pitch gains")
    blade = turbine_blade_aerodynamics(turbine)
    sensitivities = [power_pitch_sensitivity(p, blade, turbine.wind.air_density) for p in points]
    return design_pitch_gains(
        [p.wind_speed for p in points],
        [p.pitch for p in points],
        sensitivities,
        drivetrain_parameters(turbine).rigid_inertia,
        turbine.pitch_reference_speed / turbine.drivetrain.gear_ratio,
        turbine.drivetrain.gear_ratio,
        c.pitch_design_frequency,
        c.pitch_design_damping,
    )


def pitch_design(turbine: Turbine) -> PitchGainDesign:
    """Gain-scheduled PI pitch gains of ``turbine`` designed from the BEM sensitivities (cached in memory, on disk)."""
    return _pitch_design_cached(turbine.content_text())


def pitch_controller(turbine: Turbine) -> PitchController:
    """The kernel's pitch controller record of ``turbine``."""
    c = turbine.control
    design = pitch_design(turbine)
    torques, pitches = min_pitch_torques(turbine)
    return PitchController(
        proportional_numerator=design.proportional_numerator,
        integral_numerator=design.integral_numerator,
        schedule_pitch=np.ascontiguousarray(design.pitch),
        schedule_sensitivity=np.ascontiguousarray(design.sensitivity),
        reference_speed=turbine.pitch_reference_speed,
        min_pitch=math.radians(c.min_pitch),
        min_pitch_torque=np.ascontiguousarray(torques),
        min_pitch_values=np.ascontiguousarray(pitches),
        max_pitch=math.radians(c.max_pitch),
        max_rate=math.radians(c.max_pitch_rate),
        servo_time_constant=c.pitch_servo_time_constant,
    )
