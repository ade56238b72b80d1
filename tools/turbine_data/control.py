"""The ``[control]`` table (torque law and pitch), its aerodynamic check, and the chosen defaults.

The WindPACT settings come from its ServoDyn file and ``pitch.ipt``, the NREL 5 MW ones from the
DISCON.F90 constants; the frequency-support, wind, grid, plant and solver tables are chosen values.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from dlcrunner.grid.presets import GRID_PRESETS
from dlcrunner.io.toml_text import fmt

from .aerodynamics import power_coefficient, power_coefficient_peak, rated_wind_speed, tracking_tip_speed_ratio
from .constants import (
    AIR_DENSITY,
    DFIG_2MW,
    DISCON_5MW,
    ELECTRICAL_SUBSTEPS,
    PITCH_DESIGN_DAMPING,
    PITCH_DESIGN_FREQUENCY,
    PITCH_SERVO_TIME_CONSTANT,
    RPM_TO_RAD_PER_S,
    SPEED_FILTER_FREQUENCY,
)
from .generator import synchronous_speed
from .part import TemplatePart
from .sources import TurbineSources

CUT_IN_WIND_SPEED = 3.0  # [m/s] chosen for both (Jonkman et al. 2009 for the 5 MW)


@dataclass(frozen=True)
class ControlSettings:
    """Torque-law and pitch values of one turbine, speeds in rpm (HSS), torques in N m (HSS)."""

    rated_generator_rpm: float
    rated_generator_torque: float
    region2_gain: float  # [N m/(rad/s)^2]
    region15_rpm: float
    region2_rpm: float
    max_torque_rate: float
    max_generator_torque: float
    min_pitch: float  # [deg]
    max_pitch: float  # [deg]
    max_pitch_rate: float  # [deg/s]
    constant_power: bool
    rated_rotor_rpm: float  # pitch set point (LSS)
    mechanical_power: float  # [W]
    pitch_reference_rpm: float | None  # None: = rated_generator_rpm


def windpact_settings(sources: TurbineSources) -> ControlSettings:
    """ServoDyn simple variable-speed law, ``pitch.ipt`` limits, 5 MW DISCON rates scaled by torque."""
    servodyn, pitch = sources.servodyn, sources.pitch_constants
    rated_generator_rpm = float(servodyn["VS_RtGnSp"])
    rated_generator_torque = float(servodyn["VS_RtTq"])
    torque_ratio = rated_generator_torque / DISCON_5MW["VS_RtTq"]
    return ControlSettings(
        rated_generator_rpm=rated_generator_rpm,
        rated_generator_torque=rated_generator_torque,
        region2_gain=float(servodyn["VS_Rgn2K"]) / RPM_TO_RAD_PER_S**2,
        region15_rpm=(1.0 - DFIG_2MW["max_slip"]) * synchronous_speed(sources),
        region2_rpm=1100.0,
        max_torque_rate=float(f"{DISCON_5MW['VS_MaxRat'] * torque_ratio:.6g}"),
        max_generator_torque=float(f"{rated_generator_torque * DISCON_5MW['VS_MaxTq'] / DISCON_5MW['VS_RtTq']:.6g}"),
        min_pitch=pitch[4],
        max_pitch=pitch[5],
        max_pitch_rate=8.0,
        constant_power=False,
        rated_rotor_rpm=pitch[2],
        mechanical_power=rated_generator_torque * rated_generator_rpm * RPM_TO_RAD_PER_S,
        pitch_reference_rpm=None,  # = rated_generator_speed (CNST(2) x GBRatio = 1800.03 rpm)
    )


def nrel_5mw_settings(sources: TurbineSources) -> ControlSettings:
    """The DISCON.F90 constants, converted to rpm and degrees."""
    d = DISCON_5MW
    return ControlSettings(
        rated_generator_rpm=d["VS_RtGnSp"] / RPM_TO_RAD_PER_S,
        rated_generator_torque=d["VS_RtTq"],
        region2_gain=d["VS_Rgn2K"],
        region15_rpm=d["VS_CtInSp"] / RPM_TO_RAD_PER_S,
        region2_rpm=d["VS_Rgn2Sp"] / RPM_TO_RAD_PER_S,
        max_torque_rate=d["VS_MaxRat"],
        max_generator_torque=d["VS_MaxTq"],
        min_pitch=math.degrees(d["PC_MinPit"]),
        max_pitch=round(math.degrees(d["PC_MaxPit"]), 3),
        max_pitch_rate=round(math.degrees(d["PC_MaxRat"]), 4),
        constant_power=True,
        rated_rotor_rpm=d["PC_RefSpd"] / RPM_TO_RAD_PER_S / float(sources.elastodyn["GBRatio"]),
        mechanical_power=d["VS_RtPwr"],
        pitch_reference_rpm=float(f"{d['PC_RefSpd'] / RPM_TO_RAD_PER_S:.7g}"),
    )


def control_settings(sources: TurbineSources) -> ControlSettings:
    """The settings of the turbine, speeds and the region-2 gain rounded to 7 significant digits."""
    settings = windpact_settings(sources) if sources.is_windpact else nrel_5mw_settings(sources)
    return replace(
        settings,
        region15_rpm=float(f"{settings.region15_rpm:.7g}"),
        region2_rpm=float(f"{settings.region2_rpm:.7g}"),
        rated_generator_rpm=float(f"{settings.rated_generator_rpm:.7g}"),
        region2_gain=float(f"{settings.region2_gain:.7g}"),
    )


@dataclass(frozen=True)
class OperatingCheck:
    """Steady-BEM figures of the rotor under the torque law, for the provenance text."""

    cp_max: float
    tsr_opt: float
    cp_max_zero: float  # at 0 deg pitch
    tsr_opt_zero: float
    cut_in_tsr: float
    cut_in_cp: float
    region2_tsr_wind: float  # wind speed of the optimal TSR at the region-2 speed [m/s]
    region2_torque: float  # k w^2 at the region-2 speed [N m]
    optimal_gain: float  # [N m/(rad/s)^2]
    tracking_tsr: float
    rated_wind: float  # the rated_wind_speed_hint [m/s]


def rated_wind_hint(sources: TurbineSources, blade, settings: ControlSettings) -> float:
    """WindPACT: from the BEM at the rated speed and power (0.1 m/s); 5 MW: Jonkman et al. 2009."""
    if not sources.is_windpact:
        return 11.4
    rotor_speed = settings.rated_rotor_rpm * RPM_TO_RAD_PER_S
    wind_speed = rated_wind_speed(
        blade, rotor_speed, math.radians(settings.min_pitch), settings.mechanical_power, AIR_DENSITY
    )
    return round(wind_speed, 1)


def operating_check(sources: TurbineSources, blade, settings: ControlSettings) -> OperatingCheck:
    gear_ratio = float(sources.elastodyn["GBRatio"])
    tip_radius = float(sources.elastodyn["TipRad"])
    min_pitch_rad = math.radians(settings.min_pitch)
    cp_max, tsr_opt = power_coefficient_peak(blade, min_pitch_rad)
    cp_max_zero, tsr_opt_zero = power_coefficient_peak(blade, 0.0)
    minimum_rotor_speed = settings.region15_rpm / gear_ratio * RPM_TO_RAD_PER_S
    cut_in_tsr = minimum_rotor_speed * tip_radius / CUT_IN_WIND_SPEED
    return OperatingCheck(
        cp_max=cp_max,
        tsr_opt=tsr_opt,
        cp_max_zero=cp_max_zero,
        tsr_opt_zero=tsr_opt_zero,
        cut_in_tsr=cut_in_tsr,
        cut_in_cp=power_coefficient(blade, cut_in_tsr, min_pitch_rad),
        region2_tsr_wind=settings.region2_rpm / gear_ratio * RPM_TO_RAD_PER_S * tip_radius / tsr_opt,
        region2_torque=settings.region2_gain * (settings.region2_rpm * RPM_TO_RAD_PER_S) ** 2,
        optimal_gain=0.5 * AIR_DENSITY * math.pi * tip_radius**5 * cp_max / tsr_opt**3 / gear_ratio**3,
        tracking_tsr=tracking_tip_speed_ratio(blade, settings.region2_gain, gear_ratio, min_pitch_rad, AIR_DENSITY),
        rated_wind=rated_wind_hint(sources, blade, settings),
    )


def control_table(settings: ControlSettings, check: OperatingCheck) -> dict[str, object]:
    table = {
        "cut_in_wind_speed": CUT_IN_WIND_SPEED,
        "cut_out_wind_speed": 25.0,
        "rated_wind_speed_hint": check.rated_wind,
        "region15_generator_speed": settings.region15_rpm,
        "region2_generator_speed": settings.region2_rpm,
        "rated_generator_speed": settings.rated_generator_rpm,
        "rated_generator_torque": settings.rated_generator_torque,
        "region2_gain": settings.region2_gain,
        "region25_slip": 10.0,
        "max_torque_rate": settings.max_torque_rate,
        "max_generator_torque": settings.max_generator_torque,
        "constant_power_region3": settings.constant_power,
        "min_pitch": float(settings.min_pitch),
        "max_pitch": float(settings.max_pitch),
        "max_pitch_rate": float(settings.max_pitch_rate),
        "pitch_servo_time_constant": PITCH_SERVO_TIME_CONSTANT,
        "pitch_design_frequency": PITCH_DESIGN_FREQUENCY,
        "pitch_design_damping": PITCH_DESIGN_DAMPING,
        "speed_filter_frequency": float(f"{SPEED_FILTER_FREQUENCY:.6g}"),
    }
    if settings.pitch_reference_rpm is not None:
        table["pitch_reference_generator_speed"] = settings.pitch_reference_rpm
    return table


def windpact_torque_text(sources: TurbineSources, settings: ControlSettings, check: OperatingCheck) -> list[str]:
    """Torque law of the WindPACT ServoDyn file and what was chosen around it."""
    servodyn, gain = sources.servodyn, settings.region2_gain
    reach_text = (
        "> 0, so the rotor can reach it" if check.cut_in_cp > 0 else "<= 0 (the rotor cannot reach it at cut-in)"
    )
    return [
        f"- torque law (ServoDyn simple VS, VSContrl = {int(servodyn['VSContrl'])}): "
        f"rated_generator_speed = VS_RtGnSp, rated_generator_torque = VS_RtTq, region2_gain "
        f"= VS_Rgn2K {servodyn['VS_Rgn2K']} N m/rpm^2 x (30/pi)^2 = {gain!r} "
        f"N m/(rad/s)^2 (k w^2 at 1800 rpm = "
        f"{fmt(gain * (1800 * RPM_TO_RAD_PER_S) ** 2, 6)} "
        f"N m ~ VS_RtTq). constant_power_region3 = false: the source's simple VS controller "
        f"holds VS_RtTq constant in region 3.",
        f"- region15_generator_speed = {settings.region15_rpm!r} rpm = (1 - max_slip) x 1500 rpm, the "
        f"lowest DFIG speed (the same rule gives the 5 MW VS_CtInSp = 670 rpm with 1000 rpm "
        f"synchronous). Consistency at cut-in: at {CUT_IN_WIND_SPEED} m/s the rotor at this speed runs at "
        f"TSR {fmt(check.cut_in_tsr, 4)} where Cp({fmt(settings.min_pitch)} deg) = {fmt(check.cut_in_cp, 3)} "
        f"{reach_text}. "
        f"region2_generator_speed = {settings.region2_rpm!r} rpm (chosen ~10 % above region 1.5, "
        f"region 2 then starts at k w^2 = {fmt(check.region2_torque, 5)} N m, the optimal-TSR "
        f"wind speed {fmt(check.region2_tsr_wind, 3)} m/s, well above cut-in). region25_slip = 10 % "
        f"(chosen as in DISCON; the source VS_SlPc = {servodyn['VS_SlPc']} %). Since k w^2 "
        f"meets VS_RtTq at 1800 rpm, region 2.5 is nearly degenerate.",
        f"- max_torque_rate = 15000 N m/s x VS_RtTq/43093.55 = {settings.max_torque_rate!r} N m/s and "
        f"max_generator_torque = 1.1 x VS_RtTq = {settings.max_generator_torque!r} N m: no source "
        f"values; scaled from the 5 MW DISCON (same fraction of rated torque).",
    ]


def windpact_pitch_text(sources: TurbineSources, settings: ControlSettings, check: OperatingCheck) -> list[str]:
    """Pitch limits of ``pitch.ipt``, the rated wind speed and the values the source lacks."""
    return [
        f"- pitch: min_pitch = CNST(4) = {settings.min_pitch} deg, max_pitch = CNST(5) = {settings.max_pitch} "
        f"deg ({sources.turbine.pitch_ipt}); max_pitch_rate = 8 deg/s chosen (the source has no pitch "
        f"rate limit: PitManRat 2 deg/s is the override manoeuvre rate, the actuator TF4 is "
        f"off), as the 5 MW.",
        f"- rated_wind_speed_hint = {check.rated_wind} m/s: derived with dlcrunner.aero steady BEM, "
        f"wind speed at which the rotor at the rated speed {settings.rated_rotor_rpm} rpm (CNST(2)) "
        f"and {settings.min_pitch} deg pitch gives VS_RtTq x VS_RtGnSp = {fmt(settings.mechanical_power, 7)} W "
        f"at rho = 1.225.",
        "- pitch_reference_generator_speed omitted: the pitch set point CNST(2) x "
        "GBRatio = 1800.03 rpm equals rated_generator_speed (VS_RtGnSp 1800 rpm).",
        "- cut_in_wind_speed 3 m/s, cut_out_wind_speed 25 m/s: not in the sources, chosen as for the 5 MW.",
        "- speed_filter_frequency = 0.25 Hz: the source pitch controller has no speed "
        "filter; the 5 MW DISCON corner (1.570796 rad/s) is used.",
    ]


def nrel_5mw_control_text(settings: ControlSettings) -> list[str]:
    """The DISCON.F90 constants behind the 5 MW control table."""
    return [
        "- torque law from the DISCON.F90 constants: region15_generator_speed = VS_CtInSp "
        "70.16224 rad/s, region2_generator_speed = VS_Rgn2Sp 91.21091 rad/s, "
        "rated_generator_speed = VS_RtGnSp 121.6805 rad/s (converted to rpm), "
        "pitch_reference_generator_speed = PC_RefSpd 122.9096 rad/s (pitch set point; "
        "rated torque x PC_RefSpd = VS_RtPwr 5296610 W), "
        "rated_generator_torque = VS_RtPwr/PC_RefSpd = 43093.55 N m, region2_gain = VS_Rgn2K, "
        "region25_slip = VS_SlPc, max_torque_rate = VS_MaxRat, max_generator_torque = "
        "VS_MaxTq, constant power in region 3.",
        f"- pitch: PC_MinPit 0, PC_MaxPit 1.570796 rad -> {settings.max_pitch} deg, PC_MaxRat "
        f"0.1396263 rad/s -> {settings.max_pitch_rate} deg/s.",
        "- rated_wind_speed_hint 11.4 m/s, cut-in 3 m/s, cut-out 25 m/s: Jonkman et al. "
        "2009, NREL/TP-500-38060, Table 1-1.",
        "- speed_filter_frequency = DISCON corner 1.570796 rad/s / 2 pi = 0.25 Hz.",
    ]


def check_text(sources: TurbineSources, settings: ControlSettings, check: OperatingCheck) -> list[str]:
    """The AERODYNAMIC CHECK lines: Cp peak and the region-2 gain against the optimal one."""
    return [
        f"- Cp,max = {check.cp_max:.4f} at TSR {check.tsr_opt:.2f}, pitch {fmt(settings.min_pitch)} deg; "
        f"at 0 deg pitch: Cp,max = {check.cp_max_zero:.4f} at TSR {check.tsr_opt_zero:.2f}"
        + (" (Jonkman et al. 2009: 0.482 at TSR 7.55, 0 deg)." if not sources.is_windpact else "."),
        f"- optimal region-2 gain 0.5 rho pi R^5 Cp,max/(TSR^3 N^3) = {fmt(check.optimal_gain, 5)} "
        f"N m/(rad/s)^2 vs region2_gain {fmt(settings.region2_gain, 5)}; with region2_gain the "
        f"steady region-2 operating point is TSR {check.tracking_tsr:.2f}.",
    ]


def region2_gain_note(blade, settings: ControlSettings, check: OperatingCheck) -> str:
    """WindPACT: its VS_Rgn2K is not the optimal-mode gain of its rotor."""
    tracking_cp = power_coefficient(blade, check.tracking_tsr, math.radians(settings.min_pitch))
    return (
        f"VS_Rgn2K is {fmt(settings.region2_gain / check.optimal_gain, 3)} x the optimal-mode gain of this "
        f"rotor: k w^2 is chosen to meet VS_RtTq at 1800 rpm (no region 2.5), so region 2 "
        f"tracks TSR {check.tracking_tsr:.2f} (Cp "
        f"{tracking_cp:.3f}) instead "
        f"of {check.tsr_opt:.2f}."
    )


def control_part(sources: TurbineSources, blade, settings: ControlSettings) -> tuple[TemplatePart, OperatingCheck]:
    """The ``[control]`` table and its provenance, and the operating check (it is reported)."""
    check = operating_check(sources, blade, settings)
    if sources.is_windpact:
        derived = windpact_torque_text(sources, settings, check) + windpact_pitch_text(sources, settings, check)
        notes = [region2_gain_note(blade, settings, check)]
    else:
        derived, notes = nrel_5mw_control_text(settings), []
    derived.append(
        "- pitch_servo_time_constant = 0.1 s (chosen, first-order actuator); "
        "pitch_design_frequency 0.6 rad/s and pitch_design_damping 0.7 from Jonkman et al. 2009, "
        "NREL/TP-500-38060, sec. 7.4 (gain-scheduled PI design values)."
    )
    part = TemplatePart(
        tables=[("control", control_table(settings, check))],
        derived=derived,
        checks=check_text(sources, settings, check),
        notes=notes,
    )
    return part, check


def frequency_support_part() -> TemplatePart:
    """Default parameters of the frequency-support controllers (chosen, the same for every turbine)."""
    inertial_natural_frequency = 2.0
    tables = [
        ("control.inertial", {"T_filter": 0.5}),
        (
            "control.inertial_comp",
            {"gain": inertial_natural_frequency**2, "damping": 0.7, "natural_frequency": inertial_natural_frequency},
        ),
        ("control.droop", {"k_dr": 20.0}),
        (
            "control.power_setpoint",
            {
                "K_df": 0.0,
                "K_pf": 20.0,
                "T_filter": 0.5,
                "P_min": 0.0,
                "P_max": 0.1,
                "rate_min": -0.05,
                "rate_max": 0.5,
            },
        ),
        ("control.deloaded", {"margin": 0.1, "k_dr": 20.0}),
    ]
    derived = (
        "- frequency support defaults (chosen): inertial T_filter 0.5 s, H_wt omitted (derived "
        "from Eq. 11 at load time); inertial_comp natural_frequency 2.0 rad/s, damping 0.7, "
        "gain = natural_frequency^2 = 4.0 1/s^2 (unity DC gain); droop k_dr 20; power_setpoint "
        "K_df 0, K_pf 20, T_filter 0.5 s, P_min 0, P_max 0.1, rate_min -0.05, rate_max 0.5 pu/s; "
        "deloaded margin 0.1, k_dr 20."
    )
    return TemplatePart(tables=tables, derived=[derived])


GRID_PRESET = "anderson_mirheydar"
"""The bundled templates' grid (dlcrunner.grid.presets)."""


def site_part(sources: TurbineSources) -> TemplatePart:
    """Wind, grid, plant and solver tables (chosen)."""
    turbulence_class, n_turbines = ("A", 170) if sources.is_windpact else ("B", 50)
    tables = [
        (
            "wind",
            {"turbulence_class": turbulence_class, "air_density": AIR_DENSITY, "shear_exponent": 0.2,
             "turbulence": "mann"},
        ),  # fmt: skip
        ("grid", {**GRID_PRESETS[GRID_PRESET].values, "f0": 50.0, "S_base": 1000.0, "preset": GRID_PRESET}),
        ("plant", {"n_turbines": n_turbines}),
        ("solver", {"time_step": 0.01, "electrical_substeps": ELECTRICAL_SUBSTEPS, "output_step": 0.05}),
    ]
    plant_text = (
        "170 x 1.5 MW = 255 MW, 25 % of the 1000 MW system"
        if sources.is_windpact
        else "50 x 5 MW = 250 MW, 25 % of the 1000 MW system"
    )
    derived = [
        f'- wind: turbulence_class "{turbulence_class}" (chosen: A for the WindPACT, B for '
        f"the 5 MW), air_density 1.225 kg/m^3, shear_exponent 0.2 (IEC 61400-1 normal wind "
        f"profile); turbulence mann: a Mann box sampled by every blade element, as the study's "
        f"HAWC2 runs (rotor_effective is the 1-D series of the table rotor).",
        f"- grid: preset {GRID_PRESET!r}: {GRID_PRESETS[GRID_PRESET].source} f0 50 Hz, S_base 1000 MW "
        f"(chosen). The grid before dlcrunner 0.2 is the preset 'fast_first_order' "
        f"(--set grid.preset=fast_first_order).",
        f"- plant n_turbines = {n_turbines} ({plant_text}); solver time_step 0.01 s, "
        f"electrical_substeps {ELECTRICAL_SUBSTEPS} (an electrical step of 1 ms: the DFIG's current loops "
        f"at 1/converter_time_constant = 50 rad/s are then sampled at 0.05 rad per step), output_step "
        f"0.05 s (chosen).",
    ]
    return TemplatePart(tables=tables, derived=derived)
