"""What a deck lacks, from the bundled NREL 5 MW template: the documented defaults of ``dlc turbine import``.

The bundled ``nrel_5mw`` template is the reference: its ``[meta] provenance`` gives the source of every
value used here (the 2 MW DFIG per-unit set of Abad et al. 2011, the 5 MW three-stage gearbox data set,
the frequency-support, wind, grid and solver choices). A value taken from here is named in a warning.
"""

from __future__ import annotations

import math
from typing import Any

from dlcrunner.errors import InputError
from dlcrunner.io.templates import read_template, resolve_template

REFERENCE_TEMPLATE = "nrel_5mw"
"""The bundled template the defaults come from."""

GENERATOR_DEFAULT_KEYS = (
    "rated_voltage", "stator_resistance", "rotor_resistance", "stator_leakage_inductance",
    "rotor_leakage_inductance", "magnetizing_inductance", "turns_ratio", "max_slip",
    "converter_time_constant", "model", "rotor_current_limit", "reactive_power_reference",
)  # fmt: skip
"""``[generator]`` keys an OpenFAST deck has no value for (per unit: they carry over to any rating)."""

CONTROL_DEFAULT_KEYS = (
    "cut_in_wind_speed", "cut_out_wind_speed", "region25_slip", "pitch_servo_time_constant",
    "pitch_design_frequency", "pitch_design_damping",
)  # fmt: skip
"""``[control]`` keys a ROSCO ``DISCON.IN`` has no value for."""

SITE_TABLES = (
    "control.inertial", "control.inertial_comp", "control.droop", "control.power_setpoint",
    "control.deloaded", "wind", "grid", "plant", "solver",
)  # fmt: skip
"""Tables taken whole from the reference (frequency support, site, grid, plant, solver)."""

SUPER_SYNCHRONOUS_RATED_SLIP = 0.2
"""Rated generator speed about 20 % above synchronous: the rule behind the bundled pole pairs [-]."""

PLANT_SHARE = 0.25
"""Wind share of the grid's ``S_base`` (50 x 5 MW of 1000 MW in the reference) [-]."""

REGION15_BAND = 0.05
"""Width of the region-1.5 ramp below ROSCO's minimum generator speed, as a fraction of it [-]."""


def reference_template() -> dict[str, Any]:
    """The bundled reference template as parsed TOML."""
    return read_template(resolve_template(REFERENCE_TEMPLATE))


def table(data: dict[str, Any], dotted: str) -> dict[str, Any]:
    """The table ``dotted`` (``control.droop``) of a parsed template."""
    for part in dotted.split("."):
        data = data[part]
    return data


def pole_pairs(rated_generator_rpm: float, grid_frequency: float) -> int:
    """Pole pairs putting the rated generator speed about 20 % above synchronous.

    Notes
    -----
    ``p = round(60 f0 (1 + s_r) / n_rated)`` with ``s_r`` = :data:`SUPER_SYNCHRONOUS_RATED_SLIP`; the
    rule gives the bundled templates' 3 (5 MW, 1173.7 rpm) and 2 (WindPACT, 1800 rpm).

    Parameters
    ----------
    rated_generator_rpm : float
        Rated generator speed [rpm].
    grid_frequency : float
        Grid frequency f0 [Hz].
    """
    return max(1, round(60.0 * grid_frequency * (1.0 + SUPER_SYNCHRONOUS_RATED_SLIP) / rated_generator_rpm))


def scaled_gearbox(reference: dict[str, Any], gear_ratio: float, lss_torque: float, hss_torque: float) -> dict:
    """The reference three-stage gearbox rescaled to a turbine's rated torques (constant-stress similarity).

    Notes
    -----
    Every part scales with the rated torque ``T`` of its own shaft: length ~ T^(1/3), so inertia
    ~ T^(5/3) and torsional stiffness ~ T; the stiffness-proportional damping keeps its ``beta``, so
    it scales as the stiffness. Stages A, B, C and shafts s1, s2 follow the LSS torque, shaft s3 the
    HSS torque. The first two stage ratios are kept and the third closes the total ratio; a total
    below their product is split into three equal stages. The same rule made the bundled WindPACT
    gearbox from the 5 MW data set (its provenance).

    Parameters
    ----------
    reference : dict
        Parsed reference template [-].
    gear_ratio : float
        Total gearbox ratio of the turbine [-].
    lss_torque, hss_torque : float
        Rated low- and high-speed shaft torques of the turbine [N m].
    """
    drivetrain = reference["drivetrain"]
    control = reference["control"]
    reference_hss = float(control["rated_generator_torque"])
    lss_ratio = lss_torque / (reference_hss * float(drivetrain["gear_ratio"]))
    hss_ratio = hss_torque / reference_hss
    first, second = (float(r) for r in drivetrain["stage_ratios"][:2])
    if gear_ratio >= first * second:
        ratios = [first, second, gear_ratio / (first * second)]
    else:
        ratios = [gear_ratio ** (1.0 / 3.0)] * 3
    if not math.isclose(math.prod(ratios), gear_ratio, rel_tol=1e-12):
        raise InputError("gearbox default", "drivetrain.stage_ratios", f"{ratios} do not multiply to {gear_ratio}")
    scale = [lss_ratio, lss_ratio, hss_ratio]
    stiffness = zip(drivetrain["stage_shaft_stiffness"], scale, strict=True)
    damping = zip(drivetrain["stage_shaft_damping"], scale, strict=True)
    return {
        "stage_ratios": ratios,
        "stage_inertias": [float(f"{j * lss_ratio ** (5 / 3):.6g}") for j in drivetrain["stage_inertias"]],
        "stage_shaft_stiffness": [float(f"{k * s:.6g}") for k, s in stiffness],
        "stage_shaft_damping": [float(f"{c * s:.6g}") for c, s in damping],
        "lss_torque_ratio": lss_ratio,
        "hss_torque_ratio": hss_ratio,
    }
