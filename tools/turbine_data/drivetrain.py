"""The ``[drivetrain]`` table: gearbox lumping and rescaling, LSS design and the modal check.

The torsional model and its modes are those of dlcrunner itself (:mod:`dlcrunner.drivetrain`, the
``4dof`` chain rotor - A - B - C - generator), so the provenance text states the modes the
simulation will have.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

from dlcrunner.drivetrain import DrivetrainParameters, Mode, build_drivetrain, modes, two_inertia_equivalents
from dlcrunner.io.toml_text import fmt

from .constants import (
    GEARBOX_5MW,
    GEARBOX_MODE_DAMPING,
    GEARBOX_REFERENCE_HSS_TORQUE,
    STAGE_RATIO_1,
    STAGE_RATIO_2,
    TARGET_DRIVETRAIN_FREQUENCY_WINDPACT,
)
from .part import TemplatePart
from .sources import TurbineSources


def exact_third_ratio(gear_ratio: float) -> float:
    """Third stage ratio so that STAGE_RATIO_1 * STAGE_RATIO_2 * eta3 == gear_ratio in floats."""
    third = gear_ratio / (STAGE_RATIO_1 * STAGE_RATIO_2)
    for _ in range(8):
        product = STAGE_RATIO_1 * STAGE_RATIO_2 * third
        if product == gear_ratio:
            return third
        third = math.nextafter(third, math.inf if product < gear_ratio else -math.inf)
    raise ArithmeticError("cannot make the stage-ratio product exact")


@dataclass
class Gearbox:
    stage_ratios: list[float]
    stage_inertias: list[float]  # each at its own shaft speed
    stage_shaft_stiffness: list[float]  # each on its own shaft
    carrier_radius: float
    planet_translation: float
    planet_spin: float


def gearbox_5mw_lumped(third_ratio: float) -> Gearbox:
    """Lump the 5 MW gearbox data set into the three stage inertias of the schema."""
    g = GEARBOX_5MW
    ring_gyration_radius = math.sqrt(g["ring_inertia"] / g["ring_mass"])
    carrier_radius = ring_gyration_radius * (g["sun_teeth"] + g["planet_teeth"]) / g["ring_teeth"]
    planet_speed_ratio = (g["sun_teeth"] + g["planet_teeth"]) / g["planet_teeth"]
    planet_translation = g["n_planets"] * g["planet_mass"] * carrier_radius**2
    planet_spin = g["n_planets"] * g["planet_inertia"] * planet_speed_ratio**2
    inertia_a = g["carrier_inertia"] + planet_translation + planet_spin
    inertia_b = g["sun_inertia"] + g["stage1_wheel_inertia"]
    inertia_c = g["stage1_pinion_inertia"] + g["stage2_wheel_inertia"] + g["stage2_pinion_inertia"] * third_ratio**2
    return Gearbox(
        stage_ratios=[STAGE_RATIO_1, STAGE_RATIO_2, third_ratio],
        stage_inertias=[inertia_a, inertia_b, inertia_c],
        stage_shaft_stiffness=[g["K2"], g["K3"], g["K4"]],
        carrier_radius=carrier_radius,
        planet_translation=planet_translation,
        planet_spin=planet_spin,
    )


def reference_5mw_gearbox() -> Gearbox:
    """The 5 MW gearbox data set lumped at its own total ratio 97."""
    return gearbox_5mw_lumped(GEARBOX_5MW["total_ratio"] / (STAGE_RATIO_1 * STAGE_RATIO_2))


def gearbox_scaled(lss_torque_ratio: float, hss_torque_ratio: float, third_ratio: float) -> Gearbox:
    """5 MW gearbox rescaled by constant-stress geometric similarity.

    Each part is scaled with the rated torque T of its own shaft: length ~ T^(1/3), so inertia
    (mass x length^2) ~ T^(5/3) and torsional stiffness (G J / l) ~ T. Stages A, B and C keep
    the 5 MW ratios eta1, eta2, so their torques scale with the LSS torque; the HSS pinion and
    the HSS shaft (s3) scale with the HSS (generator) torque.
    """
    reference = reference_5mw_gearbox()
    g = GEARBOX_5MW
    inertia_scale = lss_torque_ratio ** (5.0 / 3.0)
    hss_inertia_scale = hss_torque_ratio ** (5.0 / 3.0)
    inertia_c = (g["stage1_pinion_inertia"] + g["stage2_wheel_inertia"]) * inertia_scale + g[
        "stage2_pinion_inertia"
    ] * hss_inertia_scale * third_ratio**2
    return Gearbox(
        stage_ratios=[STAGE_RATIO_1, STAGE_RATIO_2, third_ratio],
        stage_inertias=[
            reference.stage_inertias[0] * inertia_scale,
            reference.stage_inertias[1] * inertia_scale,
            inertia_c,
        ],
        stage_shaft_stiffness=[g["K2"] * lss_torque_ratio, g["K3"] * lss_torque_ratio, g["K4"] * hss_torque_ratio],
        carrier_radius=reference.carrier_radius * lss_torque_ratio ** (1.0 / 3.0),
        planet_translation=reference.planet_translation * inertia_scale,
        planet_spin=reference.planet_spin * inertia_scale,
    )


def two_inertia_mode(rotor_inertia, generator_side_inertia, stiffness, damping=0.0):
    """Free-free frequency [Hz] and damping ratio [-] of rotor vs generator side (LSS).

    The closed form of two inertias on one shaft: the design rule of the WindPACT LSS and the
    quick estimates quoted next to the modes of the full chain.
    """
    equivalent = rotor_inertia * generator_side_inertia / (rotor_inertia + generator_side_inertia)
    frequency = math.sqrt(stiffness / equivalent) / (2.0 * math.pi)
    ratio = damping / (2.0 * math.sqrt(stiffness * equivalent))
    return frequency, ratio, equivalent


def reference_5mw_drivetrain(sources: TurbineSources) -> dict[str, float]:
    """Damping ratio and frequency of the 5 MW drivetrain mode (rotor vs GenIner, ElastoDyn)."""
    elastodyn = sources.reference_elastodyn
    generator_lss = elastodyn["GenIner"] * elastodyn["GBRatio"] ** 2
    frequency, ratio, equivalent = two_inertia_mode(
        sources.reference_summary["rotor_inertia"], generator_lss, elastodyn["DTTorSpr"], elastodyn["DTTorDmp"]
    )
    return {"frequency": frequency, "damping_ratio": ratio, "equivalent_inertia": equivalent}


@dataclass(frozen=True)
class GearboxChoice:
    """The gearbox of a template and, for a rescaled one, the rated-torque ratios used."""

    gearbox: Gearbox
    lss_torque_ratio: float | None = None
    hss_torque_ratio: float | None = None


def choose_gearbox(sources: TurbineSources) -> GearboxChoice:
    """The 5 MW gearbox data set as it is (NREL 5 MW) or rescaled to the rated torque (WindPACT)."""
    gear_ratio = float(sources.elastodyn["GBRatio"])
    third_ratio = exact_third_ratio(gear_ratio)
    if not sources.is_windpact:
        return GearboxChoice(gearbox_5mw_lumped(third_ratio))
    rated_hss_torque = float(sources.servodyn["VS_RtTq"])
    lss_torque_ratio = (rated_hss_torque * gear_ratio) / (GEARBOX_REFERENCE_HSS_TORQUE * GEARBOX_5MW["total_ratio"])
    hss_torque_ratio = rated_hss_torque / GEARBOX_REFERENCE_HSS_TORQUE
    return GearboxChoice(
        gearbox_scaled(lss_torque_ratio, hss_torque_ratio, third_ratio), lss_torque_ratio, hss_torque_ratio
    )


def rounded(values) -> list[float]:
    """Each value rounded to 6 significant digits, as written to the template."""
    return [float(f"{value:.6g}") for value in values]


def source_parameters(sources: TurbineSources, gearbox: Gearbox) -> DrivetrainParameters:
    """The drivetrain of the source files (DTTorSpr, DTTorDmp) with ``gearbox``, shafts s1..s3 undamped.

    The stage data are rounded as they are written to the template, so the modes reported are
    those of the template.
    """
    elastodyn = sources.elastodyn
    return DrivetrainParameters(
        rotor_inertia=sources.summary["rotor_inertia"],
        generator_inertia=float(elastodyn["GenIner"]),
        gear_ratio=float(elastodyn["GBRatio"]),
        lss_stiffness=float(elastodyn["DTTorSpr"]),
        lss_damping=float(elastodyn["DTTorDmp"]),
        stage_ratios=tuple(gearbox.stage_ratios),
        stage_inertias=tuple(rounded(gearbox.stage_inertias)),
        stage_shaft_stiffness=tuple(rounded(gearbox.stage_shaft_stiffness)),
        stage_shaft_damping=(0.0, 0.0, 0.0),
    )


def generator_side_inertia(parameters: DrivetrainParameters) -> float:
    """GenIner N^2 + J_A + J_B eta1^2 + J_C (eta1 eta2)^2: everything behind the LSS, at the LSS [kg m^2]."""
    generator_side, _, _ = two_inertia_equivalents(parameters)
    return generator_side * parameters.gear_ratio**2


def windpact_lss(parameters: DrivetrainParameters, damping_ratio: float) -> tuple[float, float, float]:
    """LSS stiffness for the target first mode and damping for ``damping_ratio``, and J_eq.

    k = J_eq (2 pi f)^2 and c = 2 zeta sqrt(k J_eq), both rounded to 6 significant digits, with
    J_eq the rotor in series with the generator side.
    """
    rotor = parameters.rotor_inertia
    generator_side = generator_side_inertia(parameters)
    equivalent = rotor * generator_side / (rotor + generator_side)
    omega = 2.0 * math.pi * TARGET_DRIVETRAIN_FREQUENCY_WINDPACT
    stiffness = float(f"{equivalent * omega**2:.6g}")
    critical = 2.0 * math.sqrt(stiffness * equivalent)
    damping = float(f"{damping_ratio * critical:.6g}")
    return stiffness, damping, equivalent


def stiffness_proportional_damping(parameters: DrivetrainParameters) -> tuple[float, list[float], list[float]]:
    """beta, the s1..s3 dampers c = beta k and the undamped natural frequencies of the chain [Hz].

    beta = 2 zeta / omega_2 gives the damping ratio GEARBOX_MODE_DAMPING at the lowest gearbox
    mode omega_2 of the undamped ``4dof`` chain.
    """
    undamped = dataclasses.replace(parameters, lss_damping=0.0, stage_shaft_damping=(0.0, 0.0, 0.0))
    frequencies = [mode.natural_frequency for mode in modes(build_drivetrain("4dof", undamped))]
    beta = float(f"{2.0 * GEARBOX_MODE_DAMPING / (2.0 * math.pi * frequencies[1]):.3g}")
    stage_damping = [float(f"{beta * k:.6g}") for k in parameters.stage_shaft_stiffness]
    return beta, stage_damping, frequencies


@dataclass(frozen=True)
class DrivetrainDesign:
    """The drivetrain of a template, how it was reached and what its modes are."""

    parameters: DrivetrainParameters  # the values written to the template
    choice: GearboxChoice
    reference: dict[str, float]  # the 5 MW drivetrain mode, see reference_5mw_drivetrain
    equivalent_inertia: float | None  # J_eq of the WindPACT LSS design
    beta: float
    undamped_frequencies: list[float]
    modes: list[Mode]
    shaft_only_modes: list[Mode]  # the LSS damper removed


def design_drivetrain(sources: TurbineSources) -> DrivetrainDesign:
    """Gearbox, LSS and stage-shaft damping of the template, with the modes of the result."""
    choice = choose_gearbox(sources)
    source = source_parameters(sources, choice.gearbox)
    reference = reference_5mw_drivetrain(sources)
    parameters, equivalent = source, None
    if sources.is_windpact:
        stiffness, damping, equivalent = windpact_lss(source, reference["damping_ratio"])
        parameters = dataclasses.replace(source, lss_stiffness=stiffness, lss_damping=damping)
    beta, stage_damping, frequencies = stiffness_proportional_damping(parameters)
    parameters = dataclasses.replace(parameters, stage_shaft_damping=tuple(stage_damping))
    return DrivetrainDesign(
        parameters=parameters,
        choice=choice,
        reference=reference,
        equivalent_inertia=equivalent,
        beta=beta,
        undamped_frequencies=frequencies,
        modes=modes(build_drivetrain("4dof", parameters)),
        shaft_only_modes=modes(build_drivetrain("4dof", dataclasses.replace(parameters, lss_damping=0.0))),
    )


def drivetrain_table(sources: TurbineSources, design: DrivetrainDesign) -> dict[str, object]:
    parameters = design.parameters
    return {
        "gear_ratio": parameters.gear_ratio,
        "gearbox_efficiency": float(sources.elastodyn["GBoxEff"]) / 100.0,
        "generator_inertia": parameters.generator_inertia,
        "lss_stiffness": parameters.lss_stiffness,
        "lss_damping": parameters.lss_damping,
        "stage_ratios": list(parameters.stage_ratios),
        "stage_inertias": list(parameters.stage_inertias),
        "stage_shaft_stiffness": list(parameters.stage_shaft_stiffness),
        "stage_shaft_damping": list(parameters.stage_shaft_damping),
    }


def windpact_lss_text(sources: TurbineSources, design: DrivetrainDesign) -> list[str]:
    """How the WindPACT LSS stiffness and damping and its rescaled gearbox were chosen."""
    elastodyn, parameters, reference = sources.elastodyn, design.parameters, design.reference
    source_frequency, _, _ = two_inertia_mode(
        parameters.rotor_inertia,
        parameters.generator_inertia * parameters.gear_ratio**2,
        float(elastodyn["DTTorSpr"]),
    )
    lumped_5mw = reference_5mw_gearbox()
    return [
        f"- lss_stiffness = {parameters.lss_stiffness!r} N m/rad (source DTTorSpr "
        f"{fmt(float(elastodyn['DTTorSpr']))} gives a drivetrain mode of "
        f"{fmt(source_frequency, 4)} Hz, unrealistically stiff): chosen for a first free-free "
        f"torsional mode of {TARGET_DRIVETRAIN_FREQUENCY_WINDPACT} Hz, "
        f"k = J_eq (2 pi f)^2 with "
        f"J_eq = J_r J_g/(J_r + J_g), J_r = rotor inertia {fmt(parameters.rotor_inertia, 10)} kg m^2, "
        f"J_g = generator side at the LSS = GenIner N^2 + J_A + J_B eta1^2 + "
        f"J_C (eta1 eta2)^2 = {fmt(generator_side_inertia(parameters), 7)} kg m^2 "
        f"(J_eq = {fmt(design.equivalent_inertia, 7)}).",
        f"- lss_damping = {parameters.lss_damping!r} N m s/rad: c = 2 zeta sqrt(k J_eq) with zeta = "
        f"{fmt(reference['damping_ratio'], 5)}, the damping ratio of the 5 MW drivetrain mode "
        f"(DTTorDmp 6.215e6 / (2 sqrt(DTTorSpr 8.67637e8 x J_eq,5MW "
        f"{fmt(reference['equivalent_inertia'], 6)}))), rotor vs GenIner x 97^2, "
        f"{fmt(reference['frequency'], 4)} Hz). Source DTTorDmp = "
        f"{fmt(float(elastodyn['DTTorDmp']))} not used.",
        f"- gearbox rescaled from the 5 MW data set by constant-stress geometric similarity: "
        f"every part scales with the rated torque T of its own shaft, length ~ T^(1/3), "
        f"inertia ~ T^(5/3), torsional stiffness ~ T. Rated LSS torque ratio = "
        f"(VS_RtTq x GBRatio)/(43093.55 x 97) = {fmt(design.choice.lss_torque_ratio, 6)} (stages A, B, C "
        f"and s1, s2, whose torques are T_LSS/eta1 and T_LSS/(eta1 eta2) with the same eta1, "
        f"eta2); HSS torque ratio = VS_RtTq/43093.55 = {fmt(design.choice.hss_torque_ratio, 6)} (HSS "
        f"pinion and s3). 5 MW lumped values as for the nrel_5mw template (J_A "
        f"{fmt(lumped_5mw.stage_inertias[0])}, J_B {fmt(lumped_5mw.stage_inertias[1])} "
        f"kg m^2, C parts 434 kg m^2 + HSS pinion 9.22 kg m^2 referred by eta3^2).",
    ]


def stage_inertias_text(sources: TurbineSources, table: dict[str, object]) -> str:
    """How the planetary and parallel stages were lumped into J_A, J_B, J_C."""
    g = GEARBOX_5MW
    lumped_5mw = reference_5mw_gearbox()
    alternative_radii = (
        math.sqrt(2 * g["planet_inertia"] / g["planet_mass"])
        * (g["sun_teeth"] + g["planet_teeth"])
        / g["planet_teeth"],
        math.sqrt(2 * g["sun_inertia"] / g["sun_mass"]) * (g["sun_teeth"] + g["planet_teeth"]) / g["sun_teeth"],
    )
    alternative_change = tuple(
        g["n_planets"] * g["planet_mass"] * (radius**2 - lumped_5mw.carrier_radius**2) / lumped_5mw.stage_inertias[0]
        for radius in alternative_radii
    )
    return (
        f"- stage_inertias = {table['stage_inertias']} kg m^2, each at its own shaft speed: "
        f"J_A (LSS speed) = carrier {g['carrier_inertia']} + planets, planets = 3 x m_p r_c^2 "
        f"(mass at the carrier radius) + 3 x I_p ((z_s+z_p)/z_p)^2 (planet spin, absolute planet "
        f"speed with the ring fixed = -(z_s+z_p)/z_p x carrier speed). Carrier radius r_c from "
        f"the teeth data: ring pitch radius taken as the ring's radius of gyration sqrt(I/m) = "
        f"sqrt(14685/7330) = 1.4154 m (thin-rim ring), r_c = r_ring (z_s+z_p)/z_r = "
        f"1.4154 x 60/99 = 0.8578 m for the 5 MW (planet and sun taken as solid discs, "
        f"r = sqrt(2 I/m), give r_c = {fmt(alternative_radii[0], 3)} m and "
        f"{fmt(alternative_radii[1], 3)} m; J_A would change by "
        f"{fmt(100 * alternative_change[0], 2)} % and {fmt(100 * alternative_change[1], 2)} %). "
        f"For the 5 MW: translation "
        f"3 x 1616 x {fmt(lumped_5mw.carrier_radius, 5)}^2 = {fmt(lumped_5mw.planet_translation)}, "
        f"spin 3 x 334.4 x (60/39)^2 = {fmt(lumped_5mw.planet_spin)} -> J_A = "
        f"{fmt(lumped_5mw.stage_inertias[0])}"
        f"{' (then scaled, see above)' if sources.is_windpact else ''}. "
        f"J_B (eta1 speed) = sun 64.9 + stage-1 wheel 3371. J_C (eta1 eta2 speed) = stage-1 "
        f"pinion 45 + stage-2 wheel 389 + HSS (stage-2) pinion referred by eta3^2; "
        f"generator_inertia stays GenIner (the pinion is not added to it). The ring is fixed "
        f"and omitted."
    )


def modes_text(design: DrivetrainDesign) -> str:
    """The modes of the 5-inertia chain, with the two-inertia estimates next to them."""
    parameters = design.parameters
    rotor, stiffness, damping = parameters.rotor_inertia, parameters.lss_stiffness, parameters.lss_damping
    two_mass_frequency, two_mass_damping, _ = two_inertia_mode(
        rotor, parameters.generator_inertia * parameters.gear_ratio**2, stiffness, damping
    )
    full_frequency, full_damping, _ = two_inertia_mode(rotor, generator_side_inertia(parameters), stiffness, damping)
    mode_text = ", ".join(
        f"{fmt(mode.natural_frequency, 4)} Hz / {fmt(100 * mode.damping_ratio, 3)} %" for mode in design.modes
    )
    return (
        "- resulting 5-inertia chain (rotor, A, B, C, generator; LSS-referred): undamped "
        "natural frequencies " + ", ".join(f"{fmt(f, 4)}" for f in design.undamped_frequencies) + " Hz; "
        f"damped modes, frequency / damping ratio: {mode_text}. First mode rotor vs GenIner "
        f"only: "
        f"{fmt(two_mass_frequency, 4)} Hz / {fmt(100 * two_mass_damping, 3)} %; rotor vs "
        f"generator + gearbox: {fmt(full_frequency, 4)} Hz / {fmt(100 * full_damping, 3)} %. "
        f"With the gearbox shaft dampers alone (LSS damper removed) the gearbox modes have "
        + ", ".join(f"{fmt(100 * mode.damping_ratio, 3)} %" for mode in design.shaft_only_modes[1:])
        + "; the LSS dashpot adds the rest because stage A (small inertia) moves against it."
    )


def drivetrain_derived_text(sources: TurbineSources, design: DrivetrainDesign, table: dict[str, object]) -> list[str]:
    gear_ratio = design.parameters.gear_ratio
    eta_text = ", ".join(repr(x) for x in design.parameters.stage_ratios)
    lines = [
        f"- stage_ratios = [{eta_text}]: eta1 = 5.714 (planetary, 1 + 99/21), eta2 = 3.565 "
        "(82/23) as prescribed, eta3 = gear_ratio/(eta1*eta2) adjusted in the last bit so "
        f"that the floating-point product equals gear_ratio = {gear_ratio!r} exactly."
    ]
    if sources.is_windpact:
        lines.extend(windpact_lss_text(sources, design))
    else:
        lines.append(
            f"- lss_stiffness = DTTorSpr, lss_damping = DTTorDmp ({sources.turbine.elastodyn}); "
            "= K1 of the gearbox data set."
        )
    lines.append(stage_inertias_text(sources, table))
    lines.append(
        f"- stage_shaft_stiffness = {table['stage_shaft_stiffness']} N m/rad = K2, K3, K4 of the data set "
        f"(s1, s2, s3 on their own shafts){' rescaled as above' if sources.is_windpact else ''}. Gear "
        f"mesh compliances are neglected (rigid meshes)."
    )
    lines.append(
        f"- stage_shaft_damping = {table['stage_shaft_damping']} N m s/rad: no data; stiffness-proportional "
        f"c = beta k with beta = 2 zeta / omega_2 = {design.beta!r} s, zeta = 1 % at the lowest gearbox "
        f"mode omega_2 = 2 pi {fmt(design.undamped_frequencies[1], 5)} Hz (higher modes are damped more, zeta "
        f"~ omega)."
    )
    lines.append(modes_text(design))
    return lines


def drivetrain_part(sources: TurbineSources) -> tuple[TemplatePart, DrivetrainDesign]:
    """The ``[drivetrain]`` table and its provenance, and the design (its modes are reported)."""
    design = design_drivetrain(sources)
    table = drivetrain_table(sources, design)
    taken = (
        f"- drivetrain: gear_ratio = GBRatio, gearbox_efficiency = GBoxEff/100, "
        f"generator_inertia = GenIner (HSS) from {sources.turbine.elastodyn}."
    )
    part = TemplatePart(
        tables=[("drivetrain", table)],
        taken=[taken],
        derived=drivetrain_derived_text(sources, design, table),
    )
    return part, design
