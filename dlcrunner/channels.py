"""The one glossary of output channels: name, unit, meaning and the factor from SI.

The kernel works in SI; written time series use the units below (the usual units of turbine load
reports). ``scale`` converts the SI value to the written unit: written = SI × scale.

Each channel with an OpenFAST counterpart also names it (``openfast``: the ElastoDyn, ServoDyn or
AeroDyn OutList name), its OpenFAST unit as OpenFAST spells it (``openfast_unit``) and the factor
from the written unit to it, sign included (``openfast_scale``: OpenFAST value = written value ×
openfast_scale). The sign conventions agree (torques and power positive when the rotor drives the
generator, thrust and fore-aft displacement positive downwind, pitch positive towards feather,
tower moments right-handed about ElastoDyn's x downwind and z up) except the tower-top
side-to-side displacement and acceleration, positive with the roll moment, i.e. towards −y_t, and
the blade tip's in-plane deflection, positive in the direction of rotation (ElastoDyn's ``IPDefl``
is along ``y_c``, against it): their factor is −1. Blade root moments are in the coned, unpitched
blade frame (``RootMxc``/``RootMyc``).
A channel without a counterpart has a ``short`` name instead, at most :data:`SHORT_NAME_LENGTH`
characters in OpenFAST's style (``GridFreq``), for the files whose names have OpenFAST's ten
characters (``.outb``): under ``--names openfast`` every channel then has a unique name that fits.

The kernel addresses its output columns through :data:`CHANNEL_LAYOUT` by name, so adding a
channel is one line here plus the write in the owning room's ``write_*_channels`` function.
"""

from __future__ import annotations

import math
from collections import namedtuple
from dataclasses import dataclass, replace


@dataclass(frozen=True)
class Channel:
    """One output channel."""

    name: str
    unit: str
    description: str
    scale: float = 1.0
    openfast: str | None = None
    openfast_unit: str | None = None
    openfast_scale: float = 1.0
    label: str = ""  # short reader's name for axis labels and tables ("LSS torque"); "" = the description
    short: str = ""  # OpenFAST-style name of a channel without an OpenFAST counterpart (≤ 10 characters)


SHORT_NAME_LENGTH = 10
"""Characters of an OpenFAST channel name (``ChanLen``; the names of ``.outb`` FileFmtID 1–3)."""


RPM_PER_RAD_S = 30.0 / math.pi

CHANNELS: tuple[Channel, ...] = (
    Channel("time", "s", "simulation time", openfast="Time", openfast_unit="s"),
    Channel(
        "wind_speed",
        "m/s",
        "rotor-effective longitudinal wind speed",
        openfast="RtVAvgxh",  # AeroDyn's rotor-disk average; Wind1VelX is one point at the hub
        openfast_unit="m/s",
    ),
    Channel("rotor_speed", "rpm", "rotor (low-speed shaft) speed", RPM_PER_RAD_S, "RotSpeed", "rpm"),
    Channel("generator_speed", "rpm", "generator (high-speed shaft) speed", RPM_PER_RAD_S, "GenSpeed", "rpm"),
    Channel("pitch", "deg", "collective blade pitch angle", 180.0 / math.pi, "BldPitch1", "deg"),
    Channel("tip_speed_ratio", "-", "tip-speed ratio ω_r R / V", 1.0, "RtTSR", "-"),
    Channel("aero_torque", "kNm", "aerodynamic torque on the rotor", 1e-3, "RtAeroMxh", "N-m", 1e3),
    Channel("aero_power", "kW", "aerodynamic power", 1e-3, "RtAeroPwr", "W", 1e3),
    Channel("lss_torque", "kNm", "low-speed shaft torsional moment", 1e-3, "LSShftTq", "kN-m"),
    Channel("gen_torque", "kNm", "generator electromagnetic torque (HSS)", 1e-3, "GenTq", "kN-m"),
    Channel("support_torque", "kNm", "torque added by the frequency-support controller (HSS)", 1e-3),
    Channel(
        "power_electric",
        "kW",
        "electrical power the turbine delivers to the grid (DFIG: stator plus rotor power less other losses)",
        1e-3,
        "GenPwr",
        "kW",
    ),
    Channel("stator_power", "kW", "active power out of the DFIG stator (torque lag: all of it)", 1e-3),
    Channel(
        "rotor_power",
        "kW",
        "active power out of the DFIG rotor, through the converter to the grid (negative below synchronous speed)",
        1e-3,
    ),
    Channel("reactive_power", "kvar", "reactive power the DFIG stator delivers to the grid", 1e-3),
    Channel("slip", "-", "generator slip (ω_s − p ω_g)/ω_s at the grid frequency"),
    Channel("rotor_current_d", "A", "DFIG rotor current, d axis (stator-referred, peak-value dq; mostly magnetising)"),
    Channel("rotor_current_q", "A", "DFIG rotor current, q axis (torque-producing; stator-referred, peak-value dq)"),
    Channel("stator_current", "A", "DFIG stator current (rms phase value)"),
    Channel(
        "rotor_voltage",
        "V",
        "DFIG rotor voltage magnitude (stator-referred, peak-value dq; the rotor side's is this / turns_ratio)",
    ),
    Channel("copper_loss", "kW", "DFIG stator and rotor copper losses", 1e-3),
    Channel("thrust", "kN", "rotor thrust", 1e-3, "RtAeroFxh", "N", 1e3),
    Channel("rotor_tilt_moment", "kNm", "aerodynamic tilt moment on the rotor (about the hub's y)", 1e-3,
            "RtAeroMyh", "N-m", 1e3),  # fmt: skip
    Channel("azimuth", "deg", "rotor azimuth of blade 1 (0: up)", 180.0 / math.pi, "Azimuth", "deg"),
    *(
        Channel(f"blade{b}_root_{kind}_moment", "kNm",
                f"blade {b} root {plane} moment (coned blade frame; {sign})", 1e-3, f"RootM{axis}c{b}", "kN-m")
        for b in (1, 2, 3)
        for kind, plane, axis, sign in (
            ("flap", "out-of-plane", "y", "positive bending the tip downwind"),
            ("edge", "in-plane", "x", "positive with the driving force"),
        )
    ),  # fmt: skip
    Channel("blade1_tip_flap_deflection", "m", "blade 1 tip out-of-plane deflection (downwind positive)", 1.0,
            "OoPDefl1", "m"),  # fmt: skip
    Channel("blade1_tip_edge_deflection", "m", "blade 1 tip in-plane deflection (in the direction of rotation)",
            1.0, "IPDefl1", "m", -1.0),  # fmt: skip  ElastoDyn's IPDefl1 is along y_c, against the rotation
    Channel(
        "tower_top_fa_displacement", "m", "tower-top fore-aft displacement (downwind positive)", 1.0, "TTDspFA", "m"
    ),
    Channel(
        "tower_top_ss_displacement",
        "m",
        "tower-top side-to-side displacement (positive with the roll moment)",
        1.0,
        "TTDspSS",  # along ElastoDyn's y_t; a positive roll moment M_x bends the top towards −y_t
        "m",
        -1.0,
    ),
    Channel(
        "tower_top_side_moment",
        "kNm",
        "tower-top side-to-side (roll) moment of the rotor-nacelle assembly: drivetrain reaction, the rotor's yaw "
        "moment through the shaft tilt, lateral force, weight and inertia",
        1e-3,
        "YawBrMxp",
        "kN-m",
    ),
    Channel("tower_top_fa_moment", "kNm", "tower-top fore-aft (tilt) moment of the rotor-nacelle assembly: rotor "
            "loads, weight offset (the bent blades' included) and inertia", 1e-3, "YawBrMyp", "kN-m"),  # fmt: skip
    Channel("tower_top_fa_force", "kN", "tower-top fore-aft shear force of the rotor-nacelle assembly (downwind "
            "positive)", 1e-3, "YawBrFxp", "kN"),  # fmt: skip
    Channel("tower_top_ss_force", "kN", "tower-top side-to-side shear force of the rotor-nacelle assembly (+y)",
            1e-3, "YawBrFyp", "kN"),  # fmt: skip
    Channel("tower_top_axial_force", "kN", "tower-top axial force of the rotor-nacelle assembly (up positive: "
            "about minus its weight)", 1e-3, "YawBrFzp", "kN"),  # fmt: skip
    Channel("tower_top_fa_acceleration", "m/s^2", "tower-top fore-aft acceleration (downwind positive)",
            1.0, "YawBrTAxp", "m/s^2"),  # fmt: skip
    Channel("tower_top_ss_acceleration", "m/s^2", "tower-top side-to-side acceleration (positive with the roll "
            "moment)", 1.0, "YawBrTAyp", "m/s^2", -1.0),  # fmt: skip
    Channel("tower_base_fa_moment", "kNm", "tower-base fore-aft bending moment", 1e-3, "TwrBsMyt", "kN-m"),
    Channel("tower_base_ss_moment", "kNm", "tower-base side-to-side bending moment", 1e-3, "TwrBsMxt", "kN-m"),
    Channel("grid_frequency", "Hz", "power-system frequency"),
    Channel("plant_power", "MW", "electrical power of the wind power plant", 1e-6),
)

_LABELS = {
    "time": "time",
    "wind_speed": "wind speed",
    "rotor_speed": "rotor speed",
    "generator_speed": "generator speed",
    "pitch": "pitch angle",
    "tip_speed_ratio": "tip-speed ratio",
    "aero_torque": "aerodynamic torque",
    "aero_power": "aerodynamic power",
    "lss_torque": "LSS torque",
    "gen_torque": "generator torque (HSS)",
    "support_torque": "support torque (HSS)",
    "power_electric": "electrical power",
    "stator_power": "stator power",
    "rotor_power": "rotor power",
    "reactive_power": "reactive power",
    "slip": "slip",
    "rotor_current_d": "rotor current (d)",
    "rotor_current_q": "rotor current (q)",
    "stator_current": "stator current",
    "rotor_voltage": "rotor voltage",
    "copper_loss": "copper losses",
    "thrust": "rotor thrust",
    "rotor_tilt_moment": "rotor tilt moment",
    "azimuth": "azimuth",
    **{f"blade{b}_root_{k}_moment": f"blade {b} root {k} moment" for b in (1, 2, 3) for k in ("flap", "edge")},
    "blade1_tip_flap_deflection": "blade 1 tip flap deflection",
    "blade1_tip_edge_deflection": "blade 1 tip edge deflection",
    "tower_top_fa_moment": "tower-top fore-aft moment",
    "tower_top_fa_acceleration": "tower-top fore-aft acceleration",
    "tower_top_ss_acceleration": "tower-top side-to-side acceleration",
    "tower_top_fa_displacement": "tower-top fore-aft displacement",
    "tower_top_ss_displacement": "tower-top side-to-side displacement",
    "tower_top_side_moment": "tower-top side-to-side moment",
    "tower_top_fa_force": "tower-top fore-aft force",
    "tower_top_ss_force": "tower-top side-to-side force",
    "tower_top_axial_force": "tower-top axial force",
    "tower_base_fa_moment": "tower-base fore-aft moment",
    "tower_base_ss_moment": "tower-base side-to-side moment",
    "grid_frequency": "grid frequency",
    "plant_power": "plant power",
}
_SHORT_NAMES = {
    "support_torque": "SupportTq",
    "stator_power": "GenStPwr",
    "rotor_power": "GenRtrPwr",
    "reactive_power": "GenReacPwr",
    "slip": "GenSlip",
    "rotor_current_d": "GenIrd",
    "rotor_current_q": "GenIrq",
    "stator_current": "GenIs",
    "rotor_voltage": "GenVr",
    "copper_loss": "GenCuLoss",
    "grid_frequency": "GridFreq",
    "plant_power": "PlantPwr",
}
CHANNELS = tuple(
    replace(channel, label=_LABELS.get(channel.name, channel.description), short=_SHORT_NAMES.get(channel.name, ""))
    for channel in CHANNELS
)

CHANNEL_BY_NAME = {channel.name: channel for channel in CHANNELS}
CHANNEL_NAMES = tuple(channel.name for channel in CHANNELS)
CHANNEL_INDEX = {name: index for index, name in enumerate(CHANNEL_NAMES)}
CHANNEL_UNITS = {channel.name: channel.unit for channel in CHANNELS}

ChannelLayout = namedtuple("ChannelLayout", CHANNEL_NAMES)
"""Column of each channel in the kernel's output array, addressed by name (``channels.lss_torque``)."""
CHANNEL_LAYOUT = ChannelLayout(*range(len(CHANNELS)))
"""The layout the kernel writes: each room writes its own channels at these columns."""
