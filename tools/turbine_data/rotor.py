"""The ``[rotor]``, ``[blade]``, ``[airfoils.*]`` and ``[tower]`` tables: taken from the files.

Apart from the AeroDyn-to-airfoil-name mapping and ElastoDyn's adjustment factors nothing is
derived here; the cross-checks of the files against each other go to the provenance notes.
"""

from __future__ import annotations

import numpy as np

from dlcrunner.io.toml_text import fmt
from dlcrunner.structure.tower_shape_names import ELASTODYN_SHAPE_NAMES

from .part import TemplatePart
from .sources import TurbineSources


def trapezoid(values: np.ndarray, positions: np.ndarray) -> float:
    return float(np.sum(0.5 * (values[1:] + values[:-1]) * np.diff(positions)))


def station_airfoils(sources: TurbineSources) -> list[str]:
    """Airfoil name of every AeroDyn blade station (BlAFID in the AFNames order)."""
    return [sources.airfoil_names[i - 1] for i in sources.aerodyn_blade["airfoil_id"]]


def blade_length(sources: TurbineSources) -> float:
    return float(sources.elastodyn["TipRad"]) - float(sources.elastodyn["HubRad"])


def rotor_part(sources: TurbineSources) -> TemplatePart:
    elastodyn, summary, turbine = sources.elastodyn, sources.summary, sources.turbine
    table = {
        "n_blades": int(elastodyn["NumBl"]),
        "tip_radius": float(elastodyn["TipRad"]),
        "hub_radius": float(elastodyn["HubRad"]),
        "hub_height": summary["hub_height"],
        "precone": float(elastodyn["PreCone(1)"]),
        "shaft_tilt": float(elastodyn["ShftTilt"]),
        "inertia": summary["rotor_inertia"],
        "mass": summary["rotor_mass"],
        "model": "bem",
        "overhang": -float(elastodyn["OverHang"]),
    }
    taken = (
        f"- rotor: NumBl, TipRad, HubRad, PreCone(1), ShftTilt from {turbine.elastodyn}; "
        f"hub_height, inertia (Rotor Inertia), mass (Rotor Mass) from {turbine.summary}. "
        "shaft_tilt keeps ElastoDyn's sign convention. overhang = -OverHang (ElastoDyn: negative "
        "upwind). model = bem: the per-blade unsteady BEM rotor (the table rotor is "
        "rotor.model = table)."
    )
    return TemplatePart(tables=[("rotor", table)], taken=[taken])


def blade_mass_density(sources: TurbineSources) -> np.ndarray:
    return sources.elastodyn_blade["mass_density"] * sources.elastodyn_blade["AdjBlMs"]


def blade_mass_trapezoid(sources: TurbineSources) -> float:
    """Trapezoidal integral of the blade mass density over the input stations [kg]."""
    return trapezoid(blade_mass_density(sources), sources.elastodyn_blade["fraction"] * blade_length(sources))


def blade_notes(sources: TurbineSources) -> list[str]:
    """Where the AeroDyn blade file and the blade mass do not fit the rest of the data."""
    ad_blade, ed_blade, summary = sources.aerodyn_blade, sources.elastodyn_blade, sources.summary
    length = blade_length(sources)
    notes = []
    if ad_blade["rows_after_table"]:
        notes.append(
            f"{sources.turbine.aerodyn_blade}: {len(ad_blade['rows_after_table'])} line(s) after the "
            f"NumBlNds = {ad_blade['span'].size} rows are ignored (as AeroDyn does): "
            + " | ".join(row.strip()[:60] for row in ad_blade["rows_after_table"])
        )
    if abs(ad_blade["span"][-1] - length) > 1e-6:
        notes.append(
            f"last AeroDyn station BlSpn = {float(ad_blade['span'][-1])!r} m, "
            f"TipRad - HubRad = {length!r} m (kept as in the file)"
        )
    mass_density = blade_mass_density(sources)
    mass_trapezoid = blade_mass_trapezoid(sources)
    if abs(mass_trapezoid / summary["blade_mass"] - 1.0) > 0.02:
        notes.append(
            f"blade mass_density integrates (trapezoid over the input stations) to "
            f"{fmt(mass_trapezoid, 6)} kg, ElastoDyn's blade mass is "
            f"{fmt(summary['blade_mass'], 7)} kg: the root station "
            f"({fmt(mass_density[0], 6)} kg/m at BlFract 0, next "
            f"{fmt(mass_density[1], 6)} kg/m at {ed_blade['fraction'][1]}) is a spike that "
            f"ElastoDyn's {int(sources.elastodyn['BldNodes'])}-node grid does not sample."
        )
    return notes


def blade_table(sources: TurbineSources) -> dict[str, object]:
    """AeroDyn stations and ElastoDyn structure, stiffnesses and mass density times their Adj factors."""
    ad_blade, ed_blade = sources.aerodyn_blade, sources.elastodyn_blade
    return {
        "span": [float(x) for x in ad_blade["span"]],
        "chord": [float(x) for x in ad_blade["chord"]],
        "twist": [float(x) for x in ad_blade["twist"]],
        "airfoil": station_airfoils(sources),
        "mass": sources.summary["blade_mass"],
        "structure_fraction": [float(x) for x in ed_blade["fraction"]],
        "mass_density": [float(f"{x:.10g}") for x in blade_mass_density(sources)],
        "flap_stiffness": [float(x * ed_blade["AdjFlSt"]) for x in ed_blade["flap_stiffness"]],
        "edge_stiffness": [float(x * ed_blade["AdjEdSt"]) for x in ed_blade["edge_stiffness"]],
        "damping_ratio": ed_blade["flap_damping_percent"] / 100.0,
        "structural_twist": [float(x) for x in ed_blade["structural_twist"]],
        "flexible": True,
    }


def blade_part(sources: TurbineSources) -> TemplatePart:
    ed_blade, turbine = sources.elastodyn_blade, sources.turbine
    stations = (
        f"- blade aerodynamic stations: BlSpn, BlChord, BlTwist, BlAFID (first NumBlNds = "
        f"{sources.aerodyn_blade['span'].size} rows) from {turbine.aerodyn_blade}; BlAFID mapped to names "
        f"by the AFNames order of {turbine.aerodyn}: "
        + ", ".join(f"{i + 1} = {n}" for i, n in enumerate(sources.airfoil_names))
        + "."
    )
    structure = (
        f"- blade structure: BlFract, BMassDen x AdjBlMs ({ed_blade['AdjBlMs']}), "
        f"FlpStff x AdjFlSt, EdgStff x AdjEdSt, structural_twist = StrcTwst from {turbine.elastodyn_blade}; "
        f"damping_ratio = BldFlDmp(1)/100 = {ed_blade['flap_damping_percent']} %/100 "
        f"(edge BldEdDmp(1) = {ed_blade['edge_damping_percent']} % has no key); flexible = true "
        "(flap 1, flap 2, edge 1 in the time loop); mass = blade "
        f"Mass of {turbine.summary} ({fmt(sources.summary['blade_mass'], 8)} kg; the trapezoidal "
        f"integral of mass_density over the {fmt(blade_length(sources))} m blade gives "
        f"{fmt(blade_mass_trapezoid(sources), 7)} kg, ElastoDyn integrates on its own node grid)."
    )
    return TemplatePart(
        tables=[("blade", blade_table(sources))], taken=[stations, structure], notes=blade_notes(sources)
    )


def airfoil_notes(sources: TurbineSources) -> list[str]:
    """Airfoil files whose header names another table, and Reynolds numbers low for the blade."""
    notes = []
    for name, table in sources.airfoils.items():
        first = table["header"].split()[0] if table["header"] else ""
        if first.endswith(".dat") and first.removesuffix(".dat").lower() != name.lower():
            notes.append(
                f"airfoils/{name}.dat: header names the table '{table['header'][:40]}' "
                f"(file name kept as the airfoil name)"
            )
    low_reynolds = [
        name
        for name, table in sources.airfoils.items()
        if not name.lower().startswith("cylinder") and table["reynolds"] < 1e6
    ]
    if low_reynolds:
        notes.append(
            f"Re = 0.75e6 stated for {', '.join(low_reynolds)}, low for a 63 m blade "
            "(kept as in the files; it is metadata only, one table per airfoil)"
        )
    return notes


def airfoils_part(sources: TurbineSources) -> TemplatePart:
    tables = []
    for name, table in sources.airfoils.items():
        section: dict[str, object] = {
            "alpha": [float(x) for x in table["alpha"]],
            "cl": [float(x) for x in table["cl"]],
            "cd": [float(x) for x in table["cd"]],
            "cm": [float(x) for x in table["cm"]],
        }
        if name.lower().startswith("cylinder"):
            section["relative_thickness"] = 1.0
        section["reynolds"] = table["reynolds"]
        tables.append((f"airfoils.{name}", section))
    taken = (
        "- airfoils: every table of the AirfoilInfo files (alpha, Cl, Cd, Cm; Cm zeros where "
        "the file has no Cm column), reynolds = Re x 1e6 from the file. relative_thickness "
        "is given only for the round root sections (1.0); the other files state no "
        "thickness, so it is omitted. Polars are interpolated linearly in dlcrunner.aero "
        "(AeroDyn InterpOrd 1)."
    )
    return TemplatePart(tables=tables, taken=[taken], notes=airfoil_notes(sources))


def tower_part(sources: TurbineSources) -> TemplatePart:
    ed_tower, summary, turbine = sources.elastodyn_tower, sources.summary, sources.turbine
    height = float(sources.elastodyn["TowerHt"])
    mass_density = ed_tower["mass_density"] * ed_tower["AdjTwMa"]
    damping = ed_tower["damping_percent"]
    table = {
        "height": height,
        "mass": summary["tower_mass"],
        "top_mass": summary["tower_top_mass"],
        "nacelle_mass": float(sources.elastodyn["NacMass"]),
        "nacelle_cm_downwind": float(sources.elastodyn["NacCMxn"]),
        "nacelle_cm_height": float(sources.elastodyn["NacCMzn"]),
        "station_fraction": [float(x) for x in ed_tower["fraction"]],
        "mass_density": [float(x) for x in mass_density],
        "fore_aft_stiffness": [float(x * ed_tower["AdjFASt"]) for x in ed_tower["fore_aft_stiffness"]],
        "side_side_stiffness": [float(x * ed_tower["AdjSSSt"]) for x in ed_tower["side_side_stiffness"]],
        "damping_ratio": damping[0] / 100.0,
        "base_diameter": float(sources.aerodyn_tower["diameter"][0]),
        "top_diameter": float(sources.aerodyn_tower["diameter"][-1]),
        **{key: ed_tower["shapes"][name] for key, name in ELASTODYN_SHAPE_NAMES.items()},
    }
    taken = (
        f"- tower: height = TowerHt ({turbine.elastodyn}); station_fraction = HtFract, "
        f"mass_density = TMassDen x AdjTwMa, stiffness x AdjFASt/AdjSSSt from "
        f"{turbine.elastodyn_tower}; mass and top_mass (Tower Mass, Tower-top Mass) from "
        f"{turbine.summary} (trapezoid of mass_density: "
        f"{fmt(trapezoid(mass_density, ed_tower['fraction'] * height), 9)} kg); "
        "nacelle_mass = NacMass, nacelle_cm_downwind = NacCMxn, nacelle_cm_height = NacCMzn; "
        f"damping_ratio = TwrFADmp(1)/100 ({damping[0]} %, "
        "same for all tower modes); base_diameter and top_diameter = the first and last TwrDiam "
        f"of {turbine.aerodyn} (tower shadow); fore_aft_shape_1, fore_aft_shape_2, side_side_shape_1, "
        f"side_side_shape_2 = TwFAM1Sh(2..6), TwFAM2Sh(2..6), TwSSM1Sh(2..6), TwSSM2Sh(2..6) of "
        f"{turbine.elastodyn_tower} (ElastoDyn's polynomial mode shapes, used with tower.mode_shapes = "
        "'polynomial'; the default 'beam' computes the modes from the stations)."
    )
    notes = [f"tower damping differs between modes {damping}; first FA value used"] if len(set(damping)) != 1 else []
    return TemplatePart(tables=[("tower", table)], taken=[taken], notes=notes)
