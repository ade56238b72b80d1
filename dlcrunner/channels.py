"""The one glossary of output channels: name, unit, meaning and the factor from SI.

The kernel works in SI; written time series use the units below (the usual units of turbine load
reports). ``scale`` converts the SI value to the written unit: written = SI × scale.

The kernel addresses its output columns through :data:`CHANNEL_LAYOUT` by name, so adding a
channel is one line here plus the write in the owning room's ``write_*_channels`` function.
"""

from __future__ import annotations

import math
from collections import namedtuple
from dataclasses import dataclass


@dataclass(frozen=True)
class Channel:
    """One output channel."""

    name: str
    unit: str
    description: str
    scale: float = 1.0


RPM_PER_RAD_S = 30.0 / math.pi

CHANNELS: tuple[Channel, ...] = (
    Channel("time", "s", "simulation time"),
    Channel("wind_speed", "m/s", "rotor-effective longitudinal wind speed"),
    Channel("rotor_speed", "rpm", "rotor (low-speed shaft) speed", RPM_PER_RAD_S),
    Channel("generator_speed", "rpm", "generator (high-speed shaft) speed", RPM_PER_RAD_S),
    Channel("pitch", "deg", "collective blade pitch angle", 180.0 / math.pi),
    Channel("tip_speed_ratio", "-", "tip-speed ratio ω_r R / V"),
    Channel("aero_torque", "kNm", "aerodynamic torque on the rotor", 1e-3),
    Channel("aero_power", "kW", "aerodynamic power", 1e-3),
    Channel("lss_torque", "kNm", "low-speed shaft torsional moment", 1e-3),
    Channel("gen_torque", "kNm", "generator electromagnetic torque (HSS)", 1e-3),
    Channel("support_torque", "kNm", "torque added by the frequency-support controller (HSS)", 1e-3),
    Channel("power_electric", "kW", "electrical power of the turbine", 1e-3),
    Channel("thrust", "kN", "rotor thrust", 1e-3),
    Channel("tower_top_fa_displacement", "m", "tower-top fore-aft displacement (downwind positive)"),
    Channel("tower_top_ss_displacement", "m", "tower-top side-to-side displacement (positive with the roll moment)"),
    Channel("tower_top_roll_moment", "kNm", "tower-top side-to-side (roll) moment from the drivetrain", 1e-3),
    Channel("tower_base_fa_moment", "kNm", "tower-base fore-aft bending moment", 1e-3),
    Channel("tower_base_ss_moment", "kNm", "tower-base side-to-side bending moment", 1e-3),
    Channel("grid_frequency", "Hz", "power-system frequency"),
    Channel("plant_power", "MW", "electrical power of the wind power plant", 1e-6),
)

CHANNEL_BY_NAME = {channel.name: channel for channel in CHANNELS}
CHANNEL_NAMES = tuple(channel.name for channel in CHANNELS)
CHANNEL_INDEX = {name: index for index, name in enumerate(CHANNEL_NAMES)}
CHANNEL_UNITS = {channel.name: channel.unit for channel in CHANNELS}

ChannelLayout = namedtuple("ChannelLayout", CHANNEL_NAMES)
"""Column of each channel in the kernel's output array, addressed by name (``channels.lss_torque``)."""
CHANNEL_LAYOUT = ChannelLayout(*range(len(CHANNELS)))
"""The layout the kernel writes: each room writes its own channels at these columns."""
