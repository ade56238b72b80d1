"""An OpenFAST deck as a dlcrunner template: the tables, what each value came from, and the defaults used.

Taken from the deck: rotor, blade aerodynamic stations and polars (AeroDyn 15), blade and tower
structure (ElastoDyn), drivetrain stiffness, damping, ratio and generator inertia (ElastoDyn),
generator efficiency (ServoDyn), the torque law and pitch limits (ROSCO ``DISCON.IN``). The pitch
PI gains are not taken: dlcrunner designs them from the imported rotor at load time, as for the
bundled templates (``pitch_design_frequency``, ``pitch_design_damping``). The rest comes from
:mod:`dlcrunner.io.turbine_import.defaults` and is named in a warning.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from dlcrunner.errors import InputError
from dlcrunner.structure.tower_shape_names import ELASTODYN_SHAPE_NAMES

from . import defaults
from .fast_deck import MAX_NODES, Deck, FastFile

RAD_PER_S_TO_RPM = 30.0 / math.pi

BEM_OPTIONS = {"TipLoss": True, "HubLoss": True, "TanInd": True, "AIDrag": False, "TIDrag": False}
"""AeroDyn 15 BEM switches and the values dlcrunner.aero's BEM works with."""


class Record:
    """The template being built: its tables and the provenance lines (taken, defaulted, derived)."""

    def __init__(self) -> None:
        self.tables: dict[str, dict[str, Any]] = {}
        self.taken: list[str] = []
        self.derived: list[str] = []
        self.warnings: list[str] = []

    def put(self, dotted: str, key: str, value: Any) -> None:
        self.tables.setdefault(dotted, {})[key] = value

    def update(self, dotted: str, values: dict[str, Any]) -> None:
        self.tables.setdefault(dotted, {}).update(values)

    def default(self, dotted: str, keys: tuple[str, ...] | list[str], reference: dict[str, Any], why: str) -> None:
        source = defaults.table(reference, dotted)
        for key in keys:
            if key in source:
                self.put(dotted, key, source[key])
        self.warnings.append(f"[{dotted}] {', '.join(k for k in keys if k in source)}: {why}")


def element_midpoints(length: float, count: int) -> tuple[np.ndarray, float]:
    """ElastoDyn's discretisation: ``count`` equal elements, properties at their midpoints [m], and their length."""
    width = length / count
    return (np.arange(count) + 0.5) * width, width


def elastodyn_mass(fraction: np.ndarray, density: np.ndarray, length: float, count: int, offset: float = 0.0,
                   cosine: float = 1.0) -> tuple[float, float]:  # fmt: skip
    """Mass [kg] and inertia about an axis at ``offset`` before the root [kg m^2] as ElastoDyn sums them.

    Notes
    -----
    ``m = sum_i mu(x_i) dx`` and ``J = sum_i mu(x_i) dx ((offset + x_i) cosine)^2`` over the element
    midpoints ``x_i`` (``mu`` interpolated linearly in the input stations), as ElastoDyn's summary
    file (the 5 MW blade mass 17536.614 kg and rotor inertia 38677040.613 kg m^2 are reproduced).
    """
    x, width = element_midpoints(length, count)
    mu = np.interp(x / length, fraction, density)
    return float(np.sum(mu) * width), float(np.sum(mu * width * ((offset + x) * cosine) ** 2))


def rotor_and_blade(deck: Deck, record: Record) -> dict[str, float]:
    """``[rotor]``, ``[blade]`` and ``[airfoils]``; returns the figures later parts need."""
    ed, bl, adb = deck.elastodyn, deck.blade, deck.aerodyn_blade
    tip, hub, precone, tilt = ed.number("TipRad"), ed.number("HubRad"), ed.number("PreCone(1)"), ed.number("ShftTilt")
    overhang = ed.number("OverHang")
    props = bl.table("BldProp", 6)
    fraction = props[:, 0]
    length = tip - hub
    mass_density = props[:, 3] * bl.number("AdjBlMs")
    nodes = ed.count("BldNodes", 1, MAX_NODES)
    blade_mass, blade_inertia = elastodyn_mass(fraction, mass_density, length, nodes, hub,
                                               math.cos(math.radians(precone)))  # fmt: skip
    n_blades = ed.count("NumBl", 1, 10)
    rotor_mass = n_blades * blade_mass + ed.number("HubMass")
    rotor_inertia = ed.number("HubIner") + n_blades * blade_inertia
    hub_height = ed.number("TowerHt") + ed.number("Twr2Shft") + overhang * math.sin(math.radians(tilt))
    rotor = {"n_blades": n_blades, "tip_radius": tip, "hub_radius": hub, "hub_height": round(hub_height, 4),
             "precone": precone, "shaft_tilt": tilt, "inertia": round(rotor_inertia, 3), "mass": round(rotor_mass, 3),
             "model": "bem", "overhang": -overhang}  # fmt: skip
    record.update("rotor", rotor)
    record.taken.append(
        f"- rotor: NumBl, TipRad, HubRad, PreCone(1), ShftTilt, overhang = -OverHang from {ed.path.name}; "
        f"hub_height = TowerHt + Twr2Shft + OverHang sin(ShftTilt) = {hub_height:.4f} m; mass = NumBl x blade mass "
        f"+ HubMass = {rotor_mass:.9g} kg; inertia = HubIner + NumBl x sum m_i dr (r_i cos PreCone)^2 on ElastoDyn's "
        f"BldNodes = {nodes} elements = {rotor_inertia:.9g} kg m^2. model = bem (per-blade unsteady BEM)."
    )
    stations = adb.table("BldAeroNodes", 7)
    names = list(deck.airfoils)
    ids = stations[:, 6].astype(int)
    if ids.min() < 1 or ids.max() > len(names):
        raise InputError(str(adb.path), "BlAFID", f"{ids.min()}..{ids.max()}: must be 1..NumAFfiles = {len(names)}")
    blade = {"span": stations[:, 0].tolist(), "chord": stations[:, 5].tolist(), "twist": stations[:, 4].tolist(),
             "airfoil": [names[i - 1] for i in ids], "mass": round(blade_mass, 3),
             "structure_fraction": fraction.tolist(), "mass_density": mass_density.tolist(),
             "flap_stiffness": (props[:, 4] * bl.number("AdjFlSt")).tolist(),
             "edge_stiffness": (props[:, 5] * bl.number("AdjEdSt")).tolist(),
             "structural_twist": props[:, 2].tolist(),
             "damping_ratio": bl.number("BldFlDmp(1)") / 100.0, "flexible": True}  # fmt: skip
    prebent = bool(np.any(stations[:, 1] != 0.0))
    if prebent:  # the prebend of the steady tables (aero.steady_rotor = coned); a straight blade has no key
        blade["precurve"] = stations[:, 1].tolist()
    record.update("blade", blade)
    record.taken.append(
        f"- blade aerodynamics: BlSpn, BlChord, BlTwist, BlAFID{', BlCrvAC (precurve)' if prebent else ''} of "
        f"{adb.path.name} (BlAFID in the AFNames order of "
        f"{deck.aerodyn.path.name}); structure: BlFract, BMassDen x AdjBlMs, FlpStff x AdjFlSt, EdgStff x AdjEdSt, "
        f"structural_twist = StrcTwst "
        f"of {bl.path.name}; damping_ratio = BldFlDmp(1)/100; mass = sum of mass_density on the BldNodes "
        f"elements = {blade_mass:.9g} kg."
    )
    for name, polar in deck.airfoils.items():
        record.tables[f"airfoils.{name}"] = airfoil_table(polar)
    record.taken.append(
        f"- airfoils: the first table of each AeroDyn 15 polar file (alpha, Cl, Cd, Cm; Cm zeros where absent), "
        f"reynolds = Re x 1e6; names: {', '.join(f'{n} = {p.path.name}' for n, p in deck.airfoils.items())}."
    )
    return {"rotor_mass": rotor_mass, "tip_radius": tip}


def airfoil_table(polar: FastFile) -> dict[str, Any]:
    if polar.count("NumTabs", 1, 1000) != 1:
        raise InputError(str(polar.path), "NumTabs", f"{polar['NumTabs']}: only single-table polar files are imported")
    coefficients = polar.table("AFCoeff", 3)
    moment = coefficients[:, 3] if coefficients.shape[1] >= 4 else np.zeros(len(coefficients))
    table: dict[str, Any] = {"alpha": coefficients[:, 0].tolist(), "cl": coefficients[:, 1].tolist(),
                             "cd": coefficients[:, 2].tolist(), "cm": moment.tolist()}  # fmt: skip
    label = "Re" if polar.get("Re") is not None else "re"
    if polar.get(label) is not None:
        table["reynolds"] = polar.number(label) * 1e6
    return table


def tower(deck: Deck, record: Record, rotor_mass: float) -> None:
    ed, tw = deck.elastodyn, deck.tower
    props = tw.table("TowProp", 4)
    height = ed.number("TowerHt") - ed.number("TowerBsHt", 0.0)
    mass_density = props[:, 1] * tw.number("AdjTwMa")
    nacelle = ed.number("NacMass")
    yaw_bearing = ed.number("YawBrMass", 0.0)
    tower_mass, _ = elastodyn_mass(props[:, 0], mass_density, height, ed.count("TwrNodes", 1, MAX_NODES))
    values = {"height": height, "mass": round(tower_mass, 3),
              "top_mass": round(rotor_mass + nacelle + yaw_bearing, 3), "nacelle_mass": nacelle,
              "nacelle_cm_downwind": ed.number("NacCMxn"), "nacelle_cm_height": ed.number("NacCMzn"),
              "station_fraction": props[:, 0].tolist(), "mass_density": mass_density.tolist(),
              "fore_aft_stiffness": (props[:, 2] * tw.number("AdjFASt")).tolist(),
              "side_side_stiffness": (props[:, 3] * tw.number("AdjSSSt")).tolist(),
              "damping_ratio": tw.number("TwrFADmp(1)") / 100.0}  # fmt: skip
    for key, name in ELASTODYN_SHAPE_NAMES.items():  # ElastoDyn's shapes, for tower.mode_shapes = "polynomial"
        values[key] = [tw.number(f"{name}({power})") for power in range(2, 7)]
    shadow = deck.aerodyn.get("TowProp")
    if shadow is not None and np.asarray(shadow).ndim == 2:
        shadow = deck.aerodyn.table("TowProp", 2)
        values["base_diameter"], values["top_diameter"] = float(shadow[0, 1]), float(shadow[-1, 1])
    record.update("tower", values)
    record.taken.append(
        f"- tower: height = TowerHt - TowerBsHt, NacMass, NacCMxn, NacCMzn of {ed.path.name}; HtFract, TMassDen x "
        f"AdjTwMa, TwFAStif x AdjFASt, TwSSStif x AdjSSSt, damping_ratio = TwrFADmp(1)/100 of {tw.path.name}; "
        f"fore_aft_shape_1, fore_aft_shape_2, side_side_shape_1, side_side_shape_2 = TwFAM1Sh, TwFAM2Sh, TwSSM1Sh, "
        f"TwSSM2Sh (2..6) (used with tower.mode_shapes = 'polynomial'); "
        f"mass = sum of mass_density on the TwrNodes elements; top_mass = rotor mass + NacMass + YawBrMass; "
        f"base and top diameter = first and last TwrDiam of {deck.aerodyn.path.name}."
    )


def discon_value(deck: Deck, key: str) -> float:
    value = deck.discon.get(key) if deck.discon else None
    if not isinstance(value, float) or not math.isfinite(value):
        raise InputError(str(deck.discon_path), key, f"{value!r}: missing or not one finite number in the DISCON input")
    return value


def control(deck: Deck, record: Record, reference: dict[str, Any]) -> dict[str, float]:
    """``[control]`` from a ROSCO ``DISCON.IN``, the torques referred to the rotor side of a lossless gearbox."""
    if deck.discon is None:
        servo = deck.servodyn
        where = str(servo.path) if servo else str(deck.fst.path)
        raise InputError(where, "DLL_InFile", "no ROSCO DISCON input found (ServoDyn VSContrl = 5 with DLL_InFile): "
                         "the torque law and pitch limits are imported from it")  # fmt: skip
    eta_gearbox = deck.elastodyn.number("GBoxEff") / 100.0
    rated_speed = discon_value(deck, "VS_RefSpd") * RAD_PER_S_TO_RPM
    pitch_speed = discon_value(deck, "PC_RefSpd") * RAD_PER_S_TO_RPM
    minimum_speed = discon_value(deck, "VS_MinOMSpd") * RAD_PER_S_TO_RPM
    if "VS_ConstPower" in deck.discon:
        constant_power = int(discon_value(deck, "VS_ConstPower")) == 1
    else:
        constant_power = int(discon_value(deck, "VS_ControlMode")) in (1, 3)
    values = {
        "region15_generator_speed": round(minimum_speed * (1.0 - defaults.REGION15_BAND), 4),
        "region2_generator_speed": round(minimum_speed, 4),
        "rated_generator_speed": round(rated_speed, 4),
        "rated_generator_torque": round(discon_value(deck, "VS_RtTq") / eta_gearbox, 3),
        "region2_gain": round(discon_value(deck, "VS_Rgn2K") / eta_gearbox, 7),
        "max_torque_rate": round(discon_value(deck, "VS_MaxRat") / eta_gearbox, 3),
        "max_generator_torque": round(discon_value(deck, "VS_MaxTq") / eta_gearbox, 3),
        "constant_power_region3": constant_power,
        "min_pitch": round(math.degrees(max(discon_value(deck, "PC_MinPit"), discon_value(deck, "PC_FinePit"))), 6),
        "max_pitch": round(math.degrees(discon_value(deck, "PC_MaxPit")), 4),
        "max_pitch_rate": round(math.degrees(discon_value(deck, "PC_MaxRat")), 4),
        "speed_filter_frequency": round(discon_value(deck, "F_LPFCornerFreq") / (2.0 * math.pi), 6),
    }
    if not math.isclose(pitch_speed, rated_speed, rel_tol=1e-9):
        values["pitch_reference_generator_speed"] = round(pitch_speed, 4)
    record.update("control", values)
    name = deck.discon_path.name
    record.taken.append(
        f"- torque law from {name} (ROSCO): rated_generator_speed = VS_RefSpd, pitch set point PC_RefSpd, "
        f"region2_generator_speed = VS_MinOMSpd (rad/s -> rpm), rated_generator_torque = VS_RtTq, region2_gain = "
        f"VS_Rgn2K, max_generator_torque = VS_MaxTq, max_torque_rate = VS_MaxRat, each / (GBoxEff/100 = "
        f"{eta_gearbox:g}); constant_power_region3 from VS_ConstPower (or VS_ControlMode 1, 3); min_pitch = "
        f"max(PC_MinPit, PC_FinePit), max_pitch = PC_MaxPit, max_pitch_rate = PC_MaxRat (rad -> deg); "
        f"speed_filter_frequency = F_LPFCornerFreq / 2 pi."
    )
    record.derived.append(
        f"- the gearbox is lossless in dlcrunner: the rotor sees the generator torque / eta_gb, so the DISCON "
        f"torques are divided by GBoxEff/100 = {eta_gearbox:g} and generator.efficiency = GenEff x GBoxEff; the "
        f"aerodynamic and electrical powers are then those of the deck in steady state."
    )
    record.derived.append(
        f"- region15_generator_speed = VS_MinOMSpd x (1 - {defaults.REGION15_BAND}): ROSCO holds the minimum speed "
        f"with a PI loop; dlcrunner's Jonkman torque law ramps from zero torque there to k w^2 at VS_MinOMSpd."
    )
    record.derived.append(
        "- pitch PI gains: designed by dlcrunner from the imported rotor at load time (pitch_design_frequency, "
        f"pitch_design_damping), as for the bundled templates; the PC_GS_KP/PC_GS_KI tables of {name} are not used."
    )
    record.default("control", defaults.CONTROL_DEFAULT_KEYS, reference,
                   "not in the deck, from the bundled nrel_5mw template (Jonkman et al. 2009)")  # fmt: skip
    return {"rated_generator_rpm": rated_speed, "rated_generator_torque": values["rated_generator_torque"],
            "electrical_power": discon_value(deck, "VS_RtPwr"),
            "generator_efficiency": discon_value(deck, "VS_GenEff") / 100.0}  # fmt: skip


def drivetrain_and_generator(deck: Deck, record: Record, reference: dict[str, Any], law: dict[str, float]) -> None:
    ed = deck.elastodyn
    gear_ratio = ed.number("GBRatio")
    eta_gearbox = ed.number("GBoxEff") / 100.0
    values = {"gear_ratio": gear_ratio, "gearbox_efficiency": 1.0, "generator_inertia": ed.number("GenIner"),
              "lss_stiffness": ed.number("DTTorSpr"), "lss_damping": ed.number("DTTorDmp")}  # fmt: skip
    record.update("drivetrain", values)
    record.taken.append(
        f"- drivetrain: GBRatio, GenIner (HSS), DTTorSpr, DTTorDmp of {ed.path.name}; gearbox_efficiency = 1 "
        f"(dlcrunner models lossless gears; GBoxEff = {100 * eta_gearbox:g} % goes into the torque law and "
        f"generator.efficiency)."
    )
    gearbox = defaults.scaled_gearbox(reference, gear_ratio, law["rated_generator_torque"] * gear_ratio,
                                      law["rated_generator_torque"])  # fmt: skip
    for key in ("stage_ratios", "stage_inertias", "stage_shaft_stiffness", "stage_shaft_damping"):
        record.put("drivetrain", key, gearbox[key])
    record.warnings.append(
        f"[drivetrain] stage_ratios, stage_inertias, stage_shaft_stiffness, stage_shaft_damping: an OpenFAST deck "
        f"has no gearbox stages; the bundled nrel_5mw three-stage gearbox rescaled by constant-stress similarity "
        f"(LSS torque ratio {gearbox['lss_torque_ratio']:.4g}, HSS {gearbox['hss_torque_ratio']:.4g})"
    )
    if deck.servodyn is not None:
        generator_efficiency = deck.servodyn.number("GenEff") / 100.0
        source = f"GenEff of {deck.servodyn.path.name}"
    else:
        generator_efficiency, source = law["generator_efficiency"], "VS_GenEff of the DISCON input"
    grid_frequency = float(reference["grid"]["f0"])
    pairs = defaults.pole_pairs(law["rated_generator_rpm"], grid_frequency)
    generator = {"rated_power": law["electrical_power"], "apparent_power": law["electrical_power"],
                 "efficiency": round(generator_efficiency * eta_gearbox, 10), "pole_pairs": pairs}  # fmt: skip
    record.update("generator", generator)
    synchronous = 60.0 * grid_frequency / pairs
    record.taken.append(
        f"- generator: rated_power = apparent_power = VS_RtPwr (electrical, unity power factor assumed); efficiency "
        f"= {source} x GBoxEff."
    )
    record.derived.append(
        f"- pole_pairs = {pairs}: round(60 f0 x 1.2 / rated speed), the rated generator speed "
        f"{law['rated_generator_rpm']:.6g} rpm is {100 * (law['rated_generator_rpm'] / synchronous - 1):.3g} % "
        f"above the synchronous {synchronous:.6g} rpm (f0 = {grid_frequency:g} Hz)."
    )
    record.default("generator", defaults.GENERATOR_DEFAULT_KEYS, reference,
                   "no DFIG data in an OpenFAST deck; the per-unit 2 MW DFIG set of the bundled nrel_5mw "
                   "template (Abad et al. 2011), which carries over to any rating")  # fmt: skip


def aerodynamic_options(deck: Deck, record: Record) -> None:
    ad = deck.aerodyn
    for key, expected in BEM_OPTIONS.items():
        value = ad.get(key)
        if value is not None and bool(value) != expected:
            record.warnings.append(f"{ad.path.name}: {key} = {value}: dlcrunner's BEM works with {key} = {expected}")
    source = deck.fst if deck.fst.get("AirDens") is not None else ad
    density = source.get("AirDens")
    if density is not None and str(density).lower() != "default":
        record.put("wind", "air_density", source.number("AirDens"))
        record.taken.append("- wind.air_density = AirDens of the deck.")


def site(record: Record, reference: dict[str, Any], rated_power: float) -> None:
    for dotted in defaults.SITE_TABLES:
        taken = record.tables.get(dotted, {})
        record.tables[dotted] = {**defaults.table(reference, dotted), **taken}
    share = defaults.PLANT_SHARE * float(reference["grid"]["S_base"]) * 1e6
    record.tables["plant"]["n_turbines"] = max(1, round(share / rated_power))
    record.warnings.append(
        "[control.inertial … control.deloaded], [wind], [grid], [solver]: frequency support, turbulence class, "
        "shear, grid and solver as the bundled nrel_5mw template; [plant] n_turbines = "
        f"{record.tables['plant']['n_turbines']} (25 % of the grid's S_base)"
    )


def deck_record(deck: Deck) -> Record:
    """Every table of the template of ``deck`` with its provenance lines and warnings."""
    reference = defaults.reference_template()
    record = Record()
    figures = rotor_and_blade(deck, record)
    tower(deck, record, figures["rotor_mass"])
    law = control(deck, record, reference)
    drivetrain_and_generator(deck, record, reference, law)
    aerodynamic_options(deck, record)
    site(record, reference, law["electrical_power"])
    return record
