"""The turbine's gain-scheduled pitch controller, designed from its own steady operating curve.

The PI gains follow :func:`dlcrunner.control.pitch.design_pitch_gains` with the sensitivities
∂P/∂θ of the BEM tables along the region-3 operating curve (:mod:`.operating_curve`); the design
is cached per process by the turbine's content.
"""

from __future__ import annotations

import functools
import json
import math

import numpy as np

from dlcrunner.aero.rotor import rotor_model
from dlcrunner.config import Turbine
from dlcrunner.control.operating_curve import power_pitch_sensitivity, steady_point
from dlcrunner.control.pitch import PitchController, PitchGainDesign, design_pitch_gains
from dlcrunner.drivetrain.room import drivetrain_parameters

__all__ = ["pitch_controller", "pitch_design"]


@functools.lru_cache(maxsize=8)
def _pitch_design_cached(turbine_json: str) -> PitchGainDesign:
    turbine = Turbine.from_dict(json.loads(turbine_json), source="pitch design")
    return _pitch_design(turbine)


def _pitch_design(turbine: Turbine) -> PitchGainDesign:
    c = turbine.control
    rotor = rotor_model(turbine)
    points = []
    for v in np.arange(math.ceil(c.cut_in_wind_speed), c.cut_out_wind_speed + 1e-9, 0.5):
        try:
            point = steady_point(turbine, float(v))
        except ValueError:
            continue
        if point.region == "3" and point.pitch > math.radians(c.min_pitch + 0.5):
            points.append(point)
    if len(points) < 3:
        raise ValueError("fewer than 3 region-3 operating points: cannot design the pitch gains")
    sensitivities = [power_pitch_sensitivity(p, rotor) for p in points]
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
    """Gain-scheduled PI pitch gains of ``turbine`` designed from the BEM sensitivities (cached)."""
    return _pitch_design_cached(json.dumps(turbine.to_dict(), sort_keys=True))


def pitch_controller(turbine: Turbine) -> PitchController:
    """The kernel's pitch controller record of ``turbine``."""
    c = turbine.control
    design = pitch_design(turbine)
    return PitchController(
        proportional_numerator=design.proportional_numerator,
        integral_numerator=design.integral_numerator,
        schedule_pitch=np.ascontiguousarray(design.pitch),
        schedule_sensitivity=np.ascontiguousarray(design.sensitivity),
        reference_speed=turbine.pitch_reference_speed,
        min_pitch=math.radians(c.min_pitch),
        max_pitch=math.radians(c.max_pitch),
        max_rate=math.radians(c.max_pitch_rate),
        servo_time_constant=c.pitch_servo_time_constant,
    )
