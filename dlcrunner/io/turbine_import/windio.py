"""A windIO 2.x ontology file (IEA Wind Task 37) as the tables of a dlcrunner template.

Read from the file: the rotor geometry (blades, hub diameter, cone, tilt, overhang, hub height, rotor
diameter), the blade's aerodynamic shape (reference-axis span, chord, twist, relative thickness, the
airfoils' spanwise positions) and the airfoil polars (blended by thickness between the spanwise
neighbours, one polar per aerodynamic station), the tower (outer diameter, wall layers and their
material: mass and bending stiffness of a thin-walled steel tube), the drivetrain ratio and
efficiency, and the control set points (rated power, cut-in/cut-out, maximum tip speed, pitch limits
and rate, torque rate). windIO files of the reference turbines give the blade as a composite lay-up
(no beam properties) and no hub or nacelle masses, so those, and what no windIO file has (gearbox
stages, DFIG, frequency support, grid), come from the template of ``--structure-from``, each named in
a warning. Every key read is checked here (type, range); a bad one is an :class:`InputError` naming
the key path.
"""

from __future__ import annotations

import contextlib
import copy
import io
import math
import re
from pathlib import Path
from typing import Any

import numpy as np

from dlcrunner.errors import InputError

from .openfast import Record

WINDIO_VERSIONS = ("2.0",)
"""windIO versions read (``windIO_version`` of the file)."""

AERODYNAMIC_STATIONS = 30
"""Aerodynamic stations along the blade, equally spaced from root to tip (as WISDEM writes AeroDyn's) [-]."""

RPM = 30.0 / math.pi

REGION15_RAMP = 0.98
"""Region 1½ starts at this fraction of the windIO minimum speed (the torque law's ramp up to it) [-]."""


class Ontology:
    """The parsed file; :meth:`get` raises an :class:`InputError` naming the file and the key path."""

    def __init__(self, path: Path):
        try:
            import yaml
        except ImportError:
            raise InputError(str(path), "", "reading a windIO file needs PyYAML: pip install 'dlcrunner[io]'") from None

        try:
            data = yaml.safe_load(path.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError, yaml.YAMLError) as error:
            raise InputError(str(path), "", f"cannot read this windIO file: {str(error).splitlines()[0]}") from None
        if not isinstance(data, dict):
            raise InputError(str(path), "", "not a windIO file: the top level must be a mapping")
        self.path = path
        self.data = data
        version = str(data.get("windIO_version", ""))
        if version not in WINDIO_VERSIONS:
            known = ", ".join(WINDIO_VERSIONS)
            raise InputError(str(path), "windIO_version", f"{version or 'missing'!r}: windIO {known} files are read "
                             "(IEA Wind Task 37 windIO)")  # fmt: skip
        self.validated_with = schema_check(path, data)

    def error(self, key: str, message: str) -> InputError:
        return InputError(str(self.path), key, message)

    def get(self, key: str, default: Any = ...) -> Any:
        node: Any = self.data
        for part in key.split("."):
            if isinstance(node, list):
                node = next((item for item in node if isinstance(item, dict) and item.get("name") == part), None)
            elif isinstance(node, dict):
                node = node.get(part)
            else:
                node = None
            if node is None:
                if default is not ...:
                    return default
                raise self.error(key, "missing; this key is needed to import the turbine")
        return node

    def number(self, key: str, minimum: float = -math.inf, maximum: float = math.inf, default: Any = ...) -> float:
        value = self.get(key, default)
        if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
            raise self.error(key, f"{value!r}: must be a finite number")
        if not minimum <= value <= maximum:
            raise self.error(key, f"{value!r}: must be within [{minimum:g}, {maximum:g}]")
        return float(value)

    def curve(self, key: str, minimum: float = -math.inf) -> tuple[np.ndarray, np.ndarray]:
        """A windIO ``{grid, values}`` pair: grid increasing in [0, 1] (or radians for polars), finite values."""
        node = self.get(key)
        if not isinstance(node, dict):
            raise self.error(key, f"{node!r}: must be a mapping with grid and values")
        grid, values = (self.array(f"{key}.{part}", node.get(part)) for part in ("grid", "values"))
        if grid.size != values.size or grid.size < 2:
            raise self.error(f"{key}.values", f"{values.size} values for {grid.size} grid points: need one each, >= 2")
        if np.any(np.diff(grid) <= 0.0):
            raise self.error(f"{key}.grid", "must increase strictly")
        if np.any(values < minimum):
            raise self.error(f"{key}.values", f"{values.min()!r}: must be at least {minimum:g}")
        return grid, values

    def array(self, key: str, value: Any) -> np.ndarray:
        numbers = isinstance(value, list) and all(isinstance(v, int | float) and not isinstance(v, bool) for v in value)
        if not numbers:
            raise self.error(key, f"{str(value)[:60]}: must be a list of numbers")
        array = np.asarray(value, dtype=float)
        if not np.all(np.isfinite(array)):
            raise self.error(key, "must be finite")
        return array


SCHEMA_ERROR = re.compile(r"instance path `\$\.?([^`]*)` with error message: \"(.*)\"")
"""The first error of the windio package's ``ValidationError`` text: key path and message."""


def schema_check(path: Path, data: dict[str, Any]) -> str:
    """Validate ``data`` against the windIO turbine schema when the ``windio`` package is installed.

    Returns what validated it (for the provenance), or why nothing did. The reference turbines' files
    carry WISDEM's extra blocks (``control``, the generator's electromagnetic design), so additional
    properties are allowed (``restrictive=False``); the keys the schema knows are checked by it.
    """
    try:
        import windIO
    except ImportError:
        return "not validated by the windio package (not installed: pip install 'dlcrunner[io]')"
    from importlib.metadata import version

    try:
        with contextlib.redirect_stdout(io.StringIO()):  # the package prints its errors; only the CLI prints
            windIO.validate(copy.deepcopy(data), schema_type="turbine/turbine_schema", restrictive=False)
    except Exception as error:  # jsonschema's ValidationError, or the package's own errors
        found = SCHEMA_ERROR.search(str(error))
        key, message = found.groups() if found else ("", str(error).splitlines()[0])
        key = key.replace("[", ".").replace("]", "")
        raise InputError(str(path), key, f"{message} (windIO turbine schema)") from None
    return f"validated with the windio package {version('windio')} (turbine/turbine_schema, additional keys allowed)"


def rotor_and_blade(o: Ontology, record: Record) -> dict[str, float]:
    n_blades = int(o.number("assembly.number_of_blades", 1, 3))
    hub_radius = 0.5 * o.number("components.hub.diameter", 0.0, 50.0)
    cone = o.number("components.hub.cone_angle", -20.0, 20.0)  # [deg] in windIO 2
    tilt = o.number("components.drivetrain.outer_shape.uptilt", -20.0, 20.0)  # [deg]
    z_grid, z = o.curve("components.blade.reference_axis.z")
    length = z[-1] - z[0]
    if not length > 0.0:
        raise o.error("components.blade.reference_axis.z.values", f"blade length {length!r} m: must be > 0")
    diameter = o.number("assembly.rotor_diameter", 0.0, 500.0, default=None) if o.get("assembly.rotor_diameter",
                                                                                      None) else None  # fmt: skip
    tip_radius = 0.5 * diameter if diameter else (hub_radius + length) * math.cos(math.radians(cone))
    overhang = o.number("components.drivetrain.outer_shape.overhang", -50.0, 50.0)
    record.update("rotor", {"n_blades": n_blades, "tip_radius": tip_radius, "hub_radius": hub_radius,
                            "hub_height": o.number("assembly.hub_height", 1.0, 500.0), "precone": -cone,
                            "shaft_tilt": -tilt, "model": "bem", "overhang": overhang})  # fmt: skip
    record.taken.append(
        "- rotor: n_blades = assembly.number_of_blades, hub_radius = components.hub.diameter / 2, tip_radius = "
        "assembly.rotor_diameter / 2 (else (hub radius + blade length) cos(cone)), hub_height = assembly.hub_height, "
        "precone = -components.hub.cone_angle, shaft_tilt = -components.drivetrain.outer_shape.uptilt [deg], overhang "
        "= components.drivetrain.outer_shape.overhang (ElastoDyn's signs, as the deck import)."
    )
    fraction = np.linspace(0.0, 1.0, AERODYNAMIC_STATIONS)
    chord = np.interp(fraction, *o.curve("components.blade.outer_shape.chord", minimum=1e-3))
    twist = np.interp(fraction, *o.curve("components.blade.outer_shape.twist"))
    thickness = np.interp(fraction, *o.curve("components.blade.outer_shape.rthick", minimum=1e-3))
    polars = blended_polars(o, fraction, thickness)
    names = [f"S{i:02d}" for i in range(AERODYNAMIC_STATIONS)]
    span = fraction * (tip_radius - hub_radius)
    record.update("blade", {"span": span.tolist(), "chord": chord.tolist(), "twist": twist.tolist(),
                            "airfoil": names})  # fmt: skip
    has_prebend = o.get("components.blade.reference_axis.x", None) is not None
    prebend = np.interp(fraction, *o.curve("components.blade.reference_axis.x")) if has_prebend else fraction * 0.0
    if np.any(prebend != 0.0):  # [m] positive downwind
        record.update("blade", {"precurve": prebend.tolist()})
    for name, polar in zip(names, polars, strict=True):
        record.tables[f"airfoils.{name}"] = polar
    record.taken.append(
        f"- blade aerodynamics: {AERODYNAMIC_STATIONS} stations equally spaced from root to tip (span = fraction x "
        "(tip_radius - hub_radius)); chord, twist [deg] and rthick of components.blade.outer_shape and precurve = "
        "components.blade.reference_axis.x (prebend, as WISDEM gives CCBlade) interpolated linearly on their grids. "
        "airfoils.S00 ... : at each station the polars (first polar, first re_set: cl, cd, "
        "cm against alpha [deg]) of the two airfoils of components.blade.outer_shape.airfoils around it in "
        "span, blended linearly by relative thickness, w = (t - t_a)/(t_b - t_a) clipped to [0, 1], on the union of "
        "their angles of attack."
    )
    return {"tip_radius": tip_radius, "hub_radius": hub_radius}


def airfoil_polar(o: Ontology, name: str) -> tuple[float, dict[str, np.ndarray], float]:
    """(relative thickness, {"alpha" [deg], "cl", "cd", "cm"} on the cl grid, Reynolds number) of airfoil ``name``."""
    key = f"airfoils.{name}"
    thickness = o.number(f"{key}.rthick", 1e-3, 1.0)
    polars = o.get(f"{key}.polars")
    if not isinstance(polars, list) or not polars or not isinstance(polars[0], dict):
        raise o.error(f"{key}.polars", "must be a list of polars")
    sets = polars[0].get("re_sets")
    if not isinstance(sets, list) or not sets or not isinstance(sets[0], dict):
        raise o.error(f"{key}.polars.re_sets", "must be a list of Reynolds-number sets")
    base = f"{key}.polars.re_sets"
    alpha, cl = _curve_of(o, f"{base}.cl", sets[0].get("cl"))
    table = {"alpha": alpha, "cl": cl}  # windIO 2 gives angles in degrees
    for part in ("cd", "cm"):
        grid, values = _curve_of(o, f"{base}.{part}", sets[0].get(part))
        table[part] = np.interp(alpha, grid, values)
    reynolds = sets[0].get("re", 0.0)
    return thickness, table, float(reynolds) if isinstance(reynolds, int | float) else 0.0


def _curve_of(o: Ontology, key: str, node: Any) -> tuple[np.ndarray, np.ndarray]:
    if not isinstance(node, dict):
        raise o.error(key, "missing; each polar needs grid and values")
    grid, values = o.array(f"{key}.grid", node.get("grid")), o.array(f"{key}.values", node.get("values"))
    if grid.size != values.size or grid.size < 2 or np.any(np.diff(grid) <= 0.0):
        raise o.error(key, "grid and values must have the same length (>= 2), the grid increasing strictly")
    return grid, values


def blended_polars(o: Ontology, fraction: np.ndarray, thickness: np.ndarray) -> list[dict[str, Any]]:
    """One polar per station: the spanwise neighbours' polars blended by relative thickness (WISDEM's rule)."""
    anchors = o.get("components.blade.outer_shape.airfoils")
    if not isinstance(anchors, list) or len(anchors) < 2:
        raise o.error("components.blade.outer_shape.airfoils", "must list at least two airfoils with positions")
    positions, names = [], []
    for i, anchor in enumerate(anchors):
        where = f"components.blade.outer_shape.airfoils[{i}]"
        if not isinstance(anchor, dict) or not isinstance(anchor.get("name"), str):
            raise o.error(where, "needs a name and a spanwise_position")
        position = anchor.get("spanwise_position")
        if not isinstance(position, int | float) or not 0.0 <= position <= 1.0:
            raise o.error(f"{where}.spanwise_position", f"{position!r}: must be a number in [0, 1]")
        positions.append(float(position))
        names.append(anchor["name"])
    if any(b < a for a, b in zip(positions, positions[1:], strict=False)):
        raise o.error("components.blade.outer_shape.airfoils", f"spanwise positions {positions} must not decrease")
    polars = {name: airfoil_polar(o, name) for name in dict.fromkeys(names)}
    result = []
    for r, t in zip(fraction, thickness, strict=True):
        b = min(max(int(np.searchsorted(positions, r, side="right")), 1), len(positions) - 1)
        (ta, pa, rea), (tb, pb, reb) = polars[names[b - 1]], polars[names[b]]
        weight = 0.0 if math.isclose(ta, tb) else min(max((t - ta) / (tb - ta), 0.0), 1.0)
        alpha = np.union1d(pa["alpha"], pb["alpha"])
        table = {"alpha": alpha.tolist()}
        for part in ("cl", "cd", "cm"):
            low, high = np.interp(alpha, pa["alpha"], pa[part]), np.interp(alpha, pb["alpha"], pb[part])
            mixed = (1.0 - weight) * low + weight * high
            table[part] = mixed.tolist()
        table["relative_thickness"] = float((1.0 - weight) * ta + weight * tb)
        if rea > 0.0:
            table["reynolds"] = float((1.0 - weight) * rea + weight * reb)
        result.append(table)
    return result


def tower(o: Ontology, record: Record) -> None:
    key = "components.tower"
    grid, diameter = o.curve(f"{key}.outer_shape.outer_diameter", minimum=1e-2)
    z_grid, z = o.curve(f"{key}.reference_axis.z")
    layers = o.get(f"{key}.structure.layers")
    if not isinstance(layers, list) or not layers:
        raise o.error(f"{key}.structure.layers", "must list the wall layers (material, thickness)")
    wall = np.zeros_like(grid)
    density, modulus = [], []
    for i, layer in enumerate(layers):
        where = f"{key}.structure.layers[{i}]"
        material = layer.get("material") if isinstance(layer, dict) else None
        if not isinstance(material, str):
            raise o.error(f"{where}.material", "missing: each layer names its material")
        wall += np.interp(grid, *o.curve(f"{key}.structure.layers.{layer.get('name')}.thickness", minimum=0.0))
        density.append(o.number(f"materials.{material}.rho", 1.0, 30000.0))
        modulus.append(o.number(f"materials.{material}.E", 1e6, 1e13))
    if len(set(density)) > 1 or len(set(modulus)) > 1:
        raise o.error(f"{key}.structure.layers", "layers of different materials are not combined: give one material")
    if np.any(2.0 * wall >= diameter):
        raise o.error(f"{key}.structure.layers", "a wall thicker than the radius")
    outfitting = o.number(f"{key}.structure.outfitting_factor", 1.0, 2.0, default=1.0)
    height = z[-1] - z[0]
    inner = diameter - 2.0 * wall
    mass_density = outfitting * density[0] * math.pi / 4.0 * (diameter**2 - inner**2)
    stiffness = modulus[0] * math.pi / 64.0 * (diameter**4 - inner**4)
    mass = float(np.sum(0.5 * (mass_density[1:] + mass_density[:-1]) * np.diff(grid)) * height)
    record.update("tower", {"height": height, "mass": round(mass, 3), "station_fraction": grid.tolist(),
                            "mass_density": mass_density.tolist(), "fore_aft_stiffness": stiffness.tolist(),
                            "side_side_stiffness": stiffness.tolist(), "base_diameter": float(diameter[0]),
                            "top_diameter": float(diameter[-1])})  # fmt: skip
    record.taken.append(
        f"- tower: height = span of {key}.reference_axis.z; at the outer_diameter grid, the wall t = the sum of "
        f"{key}.structure.layers thicknesses (interpolated linearly), mass_density = outfitting_factor x rho x "
        "pi/4 (D^2 - (D - 2t)^2), fore_aft = side_side stiffness = E pi/64 (D^4 - (D - 2t)^4) (a thin-walled round "
        "tube of the layer's material); mass = trapezoidal integral; base/top diameter = first/last outer_diameter."
    )


def control(o: Ontology, record: Record, tip_radius: float, gear_ratio: float, efficiency: float) -> None:
    key = "control"
    rated_power = o.number("assembly.rated_power", 1e3, 1e8)
    rated_rotor_speed = o.number(f"{key}.supervisory.maxTS", 1.0, 200.0) / tip_radius  # [rad/s]
    eta_gearbox = efficiency
    values = {
        "cut_in_wind_speed": o.number(f"{key}.supervisory.Vin", 0.1, 50.0),
        "cut_out_wind_speed": o.number(f"{key}.supervisory.Vout", 0.1, 80.0),
        "rated_generator_speed": round(rated_rotor_speed * gear_ratio * RPM, 4),
        "min_pitch": o.number(f"{key}.pitch.min_pitch", -10.0, 90.0),
        "max_pitch": o.number(f"{key}.pitch.max_pitch", -10.0, 95.0),
        "max_pitch_rate": o.number(f"{key}.pitch.max_pitch_rate", 1e-3, 90.0),
        "max_torque_rate": round(o.number(f"{key}.torque.max_torque_rate", 1.0, 1e12) / eta_gearbox, 3),
    }
    minimum_speed = o.number(f"{key}.torque.VS_minspd", 0.0, 100.0, default=0.0)  # [rpm] rotor
    if minimum_speed > 0.0:
        values["region2_generator_speed"] = round(minimum_speed * gear_ratio, 4)
        values["region15_generator_speed"] = round(REGION15_RAMP * minimum_speed * gear_ratio, 4)
    record.update("control", values)
    record.put("generator", "rated_power", rated_power)
    record.put("generator", "apparent_power", rated_power)
    record.taken.append(
        "- control: cut_in/cut_out = control.supervisory.Vin/Vout; rated_generator_speed = maxTS / tip_radius x "
        "gear_ratio [rad/s -> rpm]; min_pitch, max_pitch [deg], max_pitch_rate [deg/s] = control.pitch; "
        "max_torque_rate = control.torque.max_torque_rate / gearbox efficiency; region2_generator_speed = "
        f"VS_minspd x gear_ratio when VS_minspd > 0 (region15_generator_speed {REGION15_RAMP} x that: a 2 % ramp, "
        "as iea_3.4mw); generator rated_power = apparent_power = assembly.rated_power."
    )
    record.derived.append(
        "- rated_generator_torque and region2_gain: designed from the imported rotor after the import (the torque "
        "that gives assembly.rated_power at rated speed; k = rho pi R^5 C_P(tsr, min_pitch) / (2 tsr^3 N^3) with "
        "control.torque.tsr), as ROSCO's tuning does from the CCBlade rotor."
    )


def windio_record(o: Ontology, record: Record) -> dict[str, float]:
    """Fill ``record`` with what ``o`` gives; returns the figures the torque-law design needs."""
    figures = rotor_and_blade(o, record)
    tower(o, record)
    gear_ratio = o.number("components.drivetrain.gearbox.gear_ratio", 1.0, 1000.0)
    efficiency = o.number("components.drivetrain.gearbox.efficiency", 0.5, 1.0)
    record.update("drivetrain", {"gear_ratio": gear_ratio, "gearbox_efficiency": 1.0})
    record.taken.append(
        "- drivetrain: gear_ratio = components.drivetrain.gearbox.gear_ratio; gearbox_efficiency = 1 (lossless "
        "gears, as the deck import): the gearbox efficiency divides the torques of the law and multiplies "
        "generator.efficiency."
    )
    control(o, record, figures["tip_radius"], gear_ratio, efficiency)
    return {**figures, "gear_ratio": gear_ratio, "gearbox_efficiency": efficiency,
            "tsr": o.number("control.torque.tsr", 1.0, 20.0)}  # fmt: skip
