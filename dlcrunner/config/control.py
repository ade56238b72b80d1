"""The ``[control]`` section of a turbine template: torque-speed law, pitch limits and their schedule, pitch design.

Its frequency-support sub-tables live in :mod:`dlcrunner.config.support`; :mod:`dlcrunner.config.turbine`
re-exports :class:`Control` with the other sections.
"""

from __future__ import annotations

from dataclasses import dataclass

from dlcrunner.config import support as laws
from dlcrunner.config.fields import parameter

__all__ = ["REGION15_CONTROL_NAMES", "Control"]

REGION15_CONTROL_NAMES = ("ramp", "pi")
"""Region-1½ torque control (``control.region15_control``): Jonkman's linear ramp, or ROSCO's minimum-speed PI
(:mod:`dlcrunner.control.min_speed`)."""


@dataclass(frozen=True)
class Control:
    """Torque–speed law, pitch control and frequency-support gains."""

    cut_in_wind_speed: float = parameter("m/s", "cut-in wind speed", minimum=0, exclusive_minimum=True)
    cut_out_wind_speed: float = parameter("m/s", "cut-out wind speed", minimum=0, exclusive_minimum=True)
    region15_generator_speed: float = parameter("rpm", "generator speed where region 1½ starts", minimum=0)
    region2_generator_speed: float = parameter("rpm", "generator speed where region 2 starts", minimum=0)
    rated_generator_speed: float = parameter("rpm", "rated generator speed", minimum=0, exclusive_minimum=True)
    rated_generator_torque: float = parameter("N m", "rated generator torque", minimum=0, exclusive_minimum=True)
    region2_gain: float = parameter(
        "N m/(rad/s)^2", "optimal-mode gain k of T = k ω_g²", minimum=0, exclusive_minimum=True
    )
    region25_slip: float = parameter(
        "%", "slip of the region 2½ line (Jonkman VS_SlPc)", minimum=0, maximum=50, exclusive_minimum=True
    )
    max_torque_rate: float = parameter("N m/s", "generator torque rate limit", minimum=0, exclusive_minimum=True)
    max_generator_torque: float = parameter("N m", "generator torque limit", minimum=0, exclusive_minimum=True)
    constant_power_region3: bool = parameter("-", "constant power (true) or constant torque (false) above rated")
    min_pitch: float = parameter("deg", "lowest blade pitch", minimum=-10, maximum=90)
    max_pitch: float = parameter("deg", "highest blade pitch", minimum=-10, maximum=95)
    max_pitch_rate: float = parameter("deg/s", "pitch rate limit", minimum=0, exclusive_minimum=True)
    pitch_servo_time_constant: float = parameter(
        "s", "first-order pitch servo time constant", minimum=0, exclusive_minimum=True
    )
    pitch_design_frequency: float = parameter(
        "rad/s", "natural frequency of the speed loop (gain design)", minimum=0, exclusive_minimum=True
    )
    pitch_design_damping: float = parameter(
        "-", "damping ratio of the speed loop (gain design)", minimum=0, exclusive_minimum=True
    )
    speed_filter_frequency: float = parameter(
        "Hz", "corner of the generator-speed low-pass filter", minimum=0, exclusive_minimum=True
    )
    min_pitch_wind_speeds: tuple[float, ...] = parameter(
        "m/s", "wind speeds of the below-rated minimum-pitch schedule (ROSCO PS_WindSpeeds); empty: none",
        default=(), minimum=0, exclusive_minimum=True,
    )  # fmt: skip
    min_pitch_schedule: tuple[float, ...] = parameter(
        "deg", "minimum pitch at min_pitch_wind_speeds (ROSCO PS_BldPitchMin), at least min_pitch; held at its "
        "end values outside them", default=(), minimum=-10, maximum=90,
    )  # fmt: skip
    pitch_reference_generator_speed: float | None = parameter(
        "rpm",
        "generator speed held by the pitch controller, defining region-3 power "
        "(omit: rated_generator_speed; Jonkman's PC_RefSpd)",
        default=None,
        minimum=0,
        exclusive_minimum=True,
    )
    rated_wind_speed_hint: float = parameter("m/s", "published rated wind speed (informative)", default=0.0, minimum=0)
    region15_control: str = parameter(
        "-", "region 1½: ramp (Jonkman's linear torque from region15 to region2_generator_speed) or pi (ROSCO's "
        "VS_MinOMSpd: a PI on the generator speed holds region2_generator_speed, up to k ω_2²)", default="ramp",
        choices=REGION15_CONTROL_NAMES,
    )  # fmt: skip
    min_speed_frequency: float = parameter(
        "rad/s", "natural frequency of the region-1½ PI loop (ROSCO omega_vs)", default=0.2, minimum=0,
        exclusive_minimum=True,
    )  # fmt: skip
    min_speed_damping: float = parameter(
        "-", "damping ratio of the region-1½ PI loop (ROSCO zeta_vs)", default=0.7, minimum=0, exclusive_minimum=True
    )
    inertial: laws.InertialControl = parameter("-", "inertial response", default=laws.InertialControl())
    inertial_comp: laws.InertialCompensationControl = parameter(
        "-", "inertial response, compensation element", default=laws.InertialCompensationControl()
    )
    droop: laws.DroopControl = parameter("-", "droop", default=laws.DroopControl())
    power_setpoint: laws.PowerSetpointControl = parameter(
        "-", "power set-point law", default=laws.PowerSetpointControl()
    )
    deloaded: laws.DeloadedControl = parameter("-", "de-loaded operation", default=laws.DeloadedControl())
    support: laws.SupportActuation = parameter("-", "limits of the support torque", default=laws.SupportActuation())

    def validate(self):
        if self.cut_out_wind_speed <= self.cut_in_wind_speed:
            yield (
                "cut_out_wind_speed",
                f"{self.cut_out_wind_speed!r} must exceed cut_in_wind_speed {self.cut_in_wind_speed!r} m/s",
            )
        if not self.region15_generator_speed <= self.region2_generator_speed < self.rated_generator_speed:
            yield (
                "region2_generator_speed",
                (
                    "generator speeds must satisfy region15 <= region2 < rated; got "
                    f"{self.region15_generator_speed!r}, {self.region2_generator_speed!r}, "
                    f"{self.rated_generator_speed!r} rpm"
                ),
            )
        if self.max_pitch <= self.min_pitch:
            yield "max_pitch", f"{self.max_pitch!r} must exceed min_pitch {self.min_pitch!r} deg"
        yield from self.validate_min_pitch_schedule()
        reference = self.pitch_reference_generator_speed
        if reference is not None and reference < self.rated_generator_speed:
            yield (
                "pitch_reference_generator_speed",
                f"{reference!r} rpm is below rated_generator_speed {self.rated_generator_speed!r} rpm",
            )
        if self.max_generator_torque < self.rated_generator_torque:
            yield (
                "max_generator_torque",
                f"{self.max_generator_torque!r} is below rated_generator_torque {self.rated_generator_torque!r} N m",
            )

    def validate_min_pitch_schedule(self):
        speeds, pitches = self.min_pitch_wind_speeds, self.min_pitch_schedule
        if len(speeds) != len(pitches):
            yield "min_pitch_schedule", f"{len(pitches)} values for {len(speeds)} min_pitch_wind_speeds: give one each"
        elif any(b <= a for a, b in zip(speeds, speeds[1:], strict=False)):
            yield "min_pitch_wind_speeds", f"{list(speeds)!r} must increase strictly"
        elif any(p < self.min_pitch for p in pitches):
            yield "min_pitch_schedule", f"{list(pitches)!r} must be at least min_pitch {self.min_pitch!r} deg"
        elif any(p >= self.max_pitch for p in pitches):
            yield "min_pitch_schedule", f"{list(pitches)!r} must stay below max_pitch {self.max_pitch!r} deg"
        elif speeds and speeds[-1] >= self.cut_out_wind_speed:
            limit = self.cut_out_wind_speed
            yield "min_pitch_wind_speeds", f"{speeds[-1]!r} must be below cut_out_wind_speed {limit!r} m/s"
