"""A windIO file over the template of ``--structure-from``: what the file gives replaces the template's values.

The windIO files of the reference turbines describe the blade as a composite lay-up, without beam
properties, and give no hub, nacelle or yaw-bearing masses (WISDEM computes them). These therefore
come from a template: ``--structure-from iea_3.4mw`` (imported from the same turbine's OpenFAST deck,
whose ElastoDyn blade WISDEM made from this lay-up) or any other. Each table or key taken from it is
named in a warning. The torque law is designed from the imported rotor (:func:`design_torque_law`).
"""

from __future__ import annotations

import copy
import math
from pathlib import Path
from typing import Any

from dlcrunner.errors import InputError
from dlcrunner.io.templates import read_template, resolve_template

from . import defaults
from .openfast import Record
from .windio import Ontology, windio_record

STRUCTURE_KEYS = {
    "rotor": ("mass", "inertia"),
    "blade": ("mass", "structure_fraction", "mass_density", "flap_stiffness", "edge_stiffness", "damping_ratio",
              "flexible"),
    "tower": ("top_mass", "nacelle_mass", "nacelle_cm_downwind", "nacelle_cm_height", "damping_ratio"),
    "drivetrain": ("generator_inertia", "lss_stiffness", "lss_damping", "stage_ratios", "stage_inertias",
                   "stage_shaft_stiffness", "stage_shaft_damping"),
    "generator": ("efficiency",),
    "control": ("region15_generator_speed", "region2_generator_speed", "region25_slip", "pitch_servo_time_constant",
                "pitch_design_frequency", "pitch_design_damping", "speed_filter_frequency", "min_pitch_wind_speeds",
                "min_pitch_schedule", "constant_power_region3"),
}  # fmt: skip
"""The keys a windIO file of the reference turbines does not give, taken from the ``--structure-from`` template."""


def windio_tables(path: Path, structure_from: str | None) -> tuple[dict[str, Any], Record, list[Path], str]:
    """(template data, record, files read, title) of the windIO file ``path`` over ``structure_from``."""
    ontology = Ontology(path)
    if structure_from is None:
        has_beam = ontology.get("components.blade.structure.elastic_properties", None) is not None
        why = ("its elastic_properties are not read yet" if has_beam
               else "missing: the blade is a composite lay-up without beam properties")  # fmt: skip
        raise InputError(str(path), "components.blade.structure.elastic_properties", f"{why}; give --structure-from "
                         "TEMPLATE for the blade, hub and nacelle masses and stiffnesses (e.g. iea_3.4mw)")  # fmt: skip
    base_path = resolve_template(structure_from)
    base = read_template(base_path)
    record = Record()
    figures = windio_record(ontology, record)
    data = {key: copy.deepcopy(value) for key, value in base.items() if key not in ("meta", "airfoils")}
    data["airfoils"] = {}
    for dotted, values in record.tables.items():
        node = data
        for part in dotted.split("."):
            node = node.setdefault(part, {})
        node.update(values)
    data["control"].pop("pitch_reference_generator_speed", None)
    data["control"].pop("rated_wind_speed_hint", None)
    for table, keys in STRUCTURE_KEYS.items():
        present = [k for k in keys if k in base.get(table, {}) and k not in record.tables.get(table, {})]
        if present:
            record.warnings.append(f"[{table}] {', '.join(present)}: not in the windIO file, from {base_path.name}")
    site = [k for k in base if k not in ("meta", "airfoils", *STRUCTURE_KEYS, "wind", "tower")]
    record.warnings.append(f"[wind], [{'], ['.join(site)}] and the frequency-support tables: from {base_path.name}")
    record.taken.insert(0, f"- the file was {ontology.validated_with}; every key read is checked again here.")
    stage_ratios = data["drivetrain"].get("stage_ratios")
    base_ratio = float(base["drivetrain"]["gear_ratio"])
    if stage_ratios is not None and not math.isclose(base_ratio, figures["gear_ratio"], rel_tol=1e-9):
        data["drivetrain"]["stage_ratios"] = [figures["gear_ratio"] ** (1.0 / 3.0)] * 3  # for the design's check
    if not math.isclose(base_ratio, figures["gear_ratio"], rel_tol=1e-9):
        scale = figures["gear_ratio"] / base_ratio  # the template's speeds are the rotor's, referred to its gearing
        for key in ("region15_generator_speed", "region2_generator_speed"):
            if key not in record.tables.get("control", {}):
                data["control"][key] = round(float(data["control"][key]) * scale, 4)
                record.derived.append(f"- control.{key} = {base_path.name}'s x gear ratio {figures['gear_ratio']:g} "
                                      f"/ {base_ratio:g} (the same rotor speed)")  # fmt: skip
    design_torque_law(data, figures, record)
    if stage_ratios is not None and not math.isclose(base_ratio, figures["gear_ratio"], rel_tol=1e-9):
        torque = float(data["control"]["rated_generator_torque"])
        gearbox = defaults.scaled_gearbox(base, figures["gear_ratio"], torque * figures["gear_ratio"], torque)
        for key in ("stage_ratios", "stage_inertias", "stage_shaft_stiffness", "stage_shaft_damping"):
            data["drivetrain"][key] = gearbox[key]
        record.warnings.append(f"[drivetrain] stage_*: the gearbox stages of {base_path.name} rescaled to the windIO "
                               f"gear ratio {figures['gear_ratio']:g} and the rated torques (constant-stress "
                               "similarity, as the deck import)")  # fmt: skip
    title = str(ontology.get("name", path.stem))
    return data, record, [path], title


def design_torque_law(data: dict[str, Any], figures: dict[str, float], record: Record) -> None:
    """Rated torque and the region-2 gain from the imported rotor (in place in ``data``).

    Notes
    -----
    ``k = ρ π R⁵ C_P(λ*, θ_min) / (2 λ*³ N³)`` [N m s²/rad²] on the HSS, with λ* the windIO
    ``control.torque.tsr`` and ``C_P`` of dlcrunner's BEM tables of the imported rotor: the law that
    holds λ* in region 2 (Jonkman et al. 2009, NREL/TP-500-38060, §7.1; ROSCO's ``VS_Rgn2K``).
    ``T_rated = P_rated / (η ω_g,rated)`` with η = ``generator.efficiency`` (the gears are lossless),
    and the torque limit keeps the ``--structure-from`` template's ratio to the rated torque.
    """
    from dlcrunner.aero.rotor import rotor_coefficients_at, rotor_model
    from dlcrunner.config import Turbine

    control, generator = data["control"], data["generator"]
    ratio = figures["gear_ratio"]
    old_rated, old_max = float(control["rated_generator_torque"]), float(control["max_generator_torque"])
    speed = control["rated_generator_speed"] * math.pi / 30.0
    control["rated_generator_torque"] = round(generator["rated_power"] / (generator["efficiency"] * speed), 3)
    control["max_generator_torque"] = round(control["rated_generator_torque"] * old_max / old_rated, 3)
    generator["pole_pairs"] = defaults.pole_pairs(control["rated_generator_speed"], float(data["grid"]["f0"]))
    meta = {"name": "windio", "description": "torque-law design", "provenance": "-"}
    provisional = {**data, "meta": meta, "generator": {**generator, "model": "torque_lag"}}  # only the rotor is used
    turbine = Turbine.from_dict(provisional, source="windIO import (torque-law design)")
    rotor = rotor_model(turbine)
    tsr = figures["tsr"]
    cp, _ = rotor_coefficients_at(tsr, math.radians(control["min_pitch"]), rotor)
    radius = turbine.rotor.tip_radius
    gain = turbine.wind.air_density * math.pi * radius**5 * cp / (2.0 * tsr**3 * ratio**3)
    control["region2_gain"] = round(float(gain), 7)
    record.derived.append(
        f"- region2_gain = rho pi R^5 C_P / (2 tsr^3 N^3) = {gain:.6g} N m/(rad/s)^2 with tsr = {tsr:g} "
        f"(control.torque.tsr), C_P = {cp:.5f} of dlcrunner's BEM at min_pitch; rated_generator_torque = rated_power "
        f"/ (generator.efficiency x rated speed) = {control['rated_generator_torque']:.6g} N m; max_generator_torque "
        f"= {old_max / old_rated:.4g} x that (the ratio of the structure template); generator.pole_pairs = "
        f"{generator['pole_pairs']}: round(60 f0 x 1.2 / rated generator rpm), as the deck import."
    )
    if not control["region15_generator_speed"] <= control["region2_generator_speed"] < control["rated_generator_speed"]:
        raise InputError("windIO import", "control.region2_generator_speed", "the minimum speed of the structure "
                         "template is not below the windIO rated speed; set it with --set")  # fmt: skip
