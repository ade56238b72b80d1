#!/usr/bin/env python3
"""Convert the public reference turbine data into dlcrunner turbine templates.

Reads the OpenFAST/FAST input files collected in ``turbine-data/`` (see its ``PROVENANCE.md``)
for the NREL WindPACT 1.5 MW baseline and the NREL 5 MW land-based baseline and writes
``dlcrunner/templates/windpact_1.5mw.toml`` and ``dlcrunner/templates/nrel_5mw.toml`` following
``docs/template-schema.md``. Every number in the templates comes from the source files, from the
constants below (each with its reference) or from a rule stated in the template's
``[meta] provenance``; this script is therefore the provenance of the templates.

Usage::

    python tools/convert_turbine_data.py [--data /work/shared/turbine-data] [--out dlcrunner/templates]

The TOML is formatted by hand (no dependency); the result is checked by reading it back with
``tomllib``.
"""

from __future__ import annotations

import argparse
import math
import re
import sys
import tomllib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

REPOSITORY = Path(__file__).resolve().parents[1]
if str(REPOSITORY) not in sys.path:
    sys.path.insert(0, str(REPOSITORY))

from dlcrunner.aero import blade_aerodynamics, steady_bem  # noqa: E402

DEFAULT_DATA = Path("/work/shared/turbine-data")
DEFAULT_OUTPUT = REPOSITORY / "dlcrunner" / "templates"

RPM_TO_RAD_PER_S = math.pi / 30.0
GRID_FREQUENCY = 50.0  # [Hz]

# ---------------------------------------------------------------------------------------------
# Constants not contained in the data files (each reported in turbine-data/PROVENANCE.md)
# ---------------------------------------------------------------------------------------------

#: NREL 5 MW baseline controller constants, OpenFAST/r-test
#: glue-codes/openfast/5MW_Baseline/ServoData/DISCON/DISCON.F90 at
#: dd5feaaaa500ba7283140107806300d551cff0a7 (code, not copied; constants as in PROVENANCE.md).
DISCON_5MW = {
    "VS_CtInSp": 70.16224,  # [rad/s] transitional generator speed between regions 1 and 1.5
    "VS_Rgn2Sp": 91.21091,  # [rad/s] transitional generator speed between regions 1.5 and 2
    "VS_RtGnSp": 121.6805,  # [rad/s] rated generator speed (torque law)
    "VS_Rgn2K": 2.332287,  # [N m/(rad/s)^2]
    "VS_SlPc": 10.0,  # [%]
    "VS_MaxRat": 15000.0,  # [N m/s]
    "VS_MaxTq": 47402.91,  # [N m]
    "VS_RtTq": 43093.55,  # [N m] = VS_RtPwr / PC_RefSpd
    "VS_RtPwr": 5296610.0,  # [W] mechanical
    "PC_RefSpd": 122.9096,  # [rad/s] pitch-controller speed set point
    "PC_MinPit": 0.0,  # [rad]
    "PC_MaxPit": 1.570796,  # [rad]
    "PC_MaxRat": 0.1396263,  # [rad/s]
    "CornerFreq": 1.570796,  # [rad/s] generator-speed low-pass filter corner
}

#: DFIG electrical data, Abad et al., "Doubly Fed Induction Machine", Wiley-IEEE 2011, ch. 3
#: (2 MW, 690 V, 50 Hz machine), as listed in PROVENANCE.md "DFIG electrical data set".
DFIG_2MW = {
    "rated_power": 2.0e6,  # [W]
    "rated_voltage": 690.0,  # [V] line-line rms
    "frequency": 50.0,  # [Hz]
    "stator_resistance": 2.6e-3,  # [ohm]
    "stator_leakage_inductance": 87e-6,  # [H]
    "magnetizing_inductance": 2.5e-3,  # [H]
    "rotor_resistance": 2.9e-3,  # [ohm] stator-referred
    "rotor_leakage_inductance": 87e-6,  # [H] stator-referred
    "turns_ratio": 0.34,  # [-] rotor/stator
    "max_slip": 0.33,  # [-]
}

#: 5 MW three-stage gearbox, IdahoLabResearch/Type_5_Wind_Turbine_Drivetrain example/input_*.m
#: (MIT), from Dabrowski & Natarajan (DTU), as listed in PROVENANCE.md.
GEARBOX_5MW = {
    "sun_teeth": 21,
    "planet_teeth": 39,
    "ring_teeth": 99,
    "n_planets": 3,
    "planet_mass": 1616.0,  # [kg]
    "planet_inertia": 334.4,  # [kg m^2]
    "sun_mass": 1904.0,
    "sun_inertia": 64.9,
    "ring_mass": 7330.0,
    "ring_inertia": 14685.0,
    "carrier_inertia": 7452.0,
    "stage1_wheel_inertia": 3371.0,
    "stage1_pinion_inertia": 45.0,
    "stage2_wheel_inertia": 389.0,
    "stage2_pinion_inertia": 9.22,
    "K1": 8.67637e8,  # [N m/rad] low-speed shaft
    "K2": 4.21e8,  # [N m/rad] -> s1
    "K3": 4.64e9,  # [N m/rad] -> s2
    "K4": 3.58e7,  # [N m/rad] -> s3
    "total_ratio": 97.0,
}

#: Stage ratios prescribed for both turbines (planetary 1 + 99/21 and parallel 82/23, rounded).
STAGE_RATIO_1 = 5.714
STAGE_RATIO_2 = 3.565

#: Rated LSS torque of the 5 MW (VS_RtTq x GBRatio), reference for rescaling the gearbox.
GEARBOX_REFERENCE_HSS_TORQUE = DISCON_5MW["VS_RtTq"]  # [N m]

# Values chosen for both templates (documented in the provenance text)
TARGET_DRIVETRAIN_FREQUENCY_WINDPACT = 2.5  # [Hz]
GEARBOX_MODE_DAMPING = 0.01  # [-]
PITCH_SERVO_TIME_CONSTANT = 0.1  # [s]
PITCH_DESIGN_FREQUENCY = 0.6  # [rad/s] Jonkman et al. 2009 sec. 7.4
PITCH_DESIGN_DAMPING = 0.7  # [-] Jonkman et al. 2009 sec. 7.4
SPEED_FILTER_FREQUENCY = DISCON_5MW["CornerFreq"] / (2.0 * math.pi)  # [Hz] = 0.25
CONVERTER_TIME_CONSTANT = 0.02  # [s]
AIR_DENSITY = 1.225  # [kg/m^3]


# ---------------------------------------------------------------------------------------------
# Parsing of the FAST / OpenFAST input files
# ---------------------------------------------------------------------------------------------


def read_lines(path: Path) -> list[str]:
    """Lines of a text file with the line endings (CRLF or LF) removed."""
    return path.read_text(encoding="latin-1").splitlines()


def _parse_scalar(token: str):
    text = token.strip().strip('"')
    if text.lower() in ("true", "false"):
        return text.lower() == "true"
    try:
        number = float(text.replace("D", "E").replace("d", "e"))
    except ValueError:
        return text
    return number


def keyword_value(lines: list[str], key: str):
    """Value of a ``value  KEY  - description`` line (first token before the key)."""
    for line in lines:
        tokens = line.split()
        if len(tokens) >= 2 and tokens[1] == key:
            return _parse_scalar(tokens[0])
    raise KeyError(key)


def numeric_rows(lines: list[str], start: int, count: int) -> np.ndarray:
    """``count`` rows of numbers from line ``start``, skipping blank and comment lines."""
    rows = []
    index = start
    while len(rows) < count:
        line = lines[index].strip()
        index += 1
        if not line or line.startswith("!"):
            continue
        rows.append([float(token) for token in line.split()])
    width = min(len(row) for row in rows)
    return np.array([row[:width] for row in rows])


def line_index(lines: list[str], pattern: str) -> int:
    for index, line in enumerate(lines):
        if pattern in line:
            return index
    raise KeyError(pattern)


def read_aerodyn_blade(path: Path) -> dict[str, np.ndarray]:
    """AeroDyn v15 blade file: BlSpn, BlTwist, BlChord, BlAFID (first NumBlNds rows only)."""
    lines = read_lines(path)
    count = int(keyword_value(lines, "NumBlNds"))
    header = line_index(lines, "BlSpn")
    table = numeric_rows(lines, header + 2, count)
    return {
        "span": table[:, 0],
        "twist": table[:, 4],
        "chord": table[:, 5],
        "airfoil_id": table[:, 6].astype(int),
        "rows_after_table": [line for line in lines[header + 2 + count :] if line.strip()],
    }


def read_aerodyn_airfoil_names(path: Path) -> list[str]:
    """File stems of the AFNames list of an AeroDyn v15 main file, in order."""
    lines = read_lines(path)
    count = int(keyword_value(lines, "NumAFfiles"))
    first = line_index(lines, "AFNames")
    names = []
    for line in lines[first : first + count]:
        quoted = re.search(r'"([^"]+)"', line).group(1)
        names.append(Path(quoted.replace("\\", "/")).stem)
    return names


def read_aerodyn_switches(path: Path) -> dict[str, object]:
    lines = read_lines(path)
    return {key: keyword_value(lines, key) for key in ("TipLoss", "HubLoss", "TanInd", "AIDrag", "TIDrag", "InCol_Cm")}


def read_airfoil(path: Path) -> dict[str, object]:
    """AirfoilInfo v1.01 file with one table: Re, alpha, cl, cd and cm (if present)."""
    lines = read_lines(path)
    if int(keyword_value(lines, "NumTabs")) != 1:
        raise ValueError(f"{path}: only single-table airfoil files are supported")
    reynolds = float(keyword_value(lines, "Re")) * 1e6
    count = int(keyword_value(lines, "NumAlf"))
    start = line_index(lines, "NumAlf") + 1
    table = numeric_rows(lines, start, count)
    moment = table[:, 3] if table.shape[1] >= 4 else np.zeros(count)
    header = lines[1].lstrip("! ").strip()
    return {
        "alpha": table[:, 0],
        "cl": table[:, 1],
        "cd": table[:, 2],
        "cm": moment,
        "has_cm": table.shape[1] >= 4,
        "reynolds": reynolds,
        "header": header,
    }


def read_elastodyn_blade(path: Path) -> dict[str, object]:
    lines = read_lines(path)
    count = int(keyword_value(lines, "NBlInpSt"))
    header = line_index(lines, "DISTRIBUTED BLADE PROPERTIES")
    table = numeric_rows(lines, header + 3, count)
    return {
        "fraction": table[:, 0],
        "mass_density": table[:, 2],
        "flap_stiffness": table[:, 3],
        "edge_stiffness": table[:, 4],
        "flap_damping_percent": float(keyword_value(lines, "BldFlDmp(1)")),
        "edge_damping_percent": float(keyword_value(lines, "BldEdDmp(1)")),
        "AdjBlMs": float(keyword_value(lines, "AdjBlMs")),
        "AdjFlSt": float(keyword_value(lines, "AdjFlSt")),
        "AdjEdSt": float(keyword_value(lines, "AdjEdSt")),
    }


def read_elastodyn_tower(path: Path) -> dict[str, object]:
    lines = read_lines(path)
    count = int(keyword_value(lines, "NTwInpSt"))
    header = line_index(lines, "DISTRIBUTED TOWER PROPERTIES")
    table = numeric_rows(lines, header + 3, count)
    return {
        "fraction": table[:, 0],
        "mass_density": table[:, 1],
        "fore_aft_stiffness": table[:, 2],
        "side_side_stiffness": table[:, 3],
        "damping_percent": [
            float(keyword_value(lines, key)) for key in ("TwrFADmp(1)", "TwrFADmp(2)", "TwrSSDmp(1)", "TwrSSDmp(2)")
        ],
        "AdjTwMa": float(keyword_value(lines, "AdjTwMa")),
        "AdjFASt": float(keyword_value(lines, "AdjFASt")),
        "AdjSSSt": float(keyword_value(lines, "AdjSSSt")),
    }


def read_elastodyn_main(path: Path) -> dict[str, object]:
    lines = read_lines(path)
    keys = (
        "NumBl",
        "TipRad",
        "HubRad",
        "PreCone(1)",
        "ShftTilt",
        "HubMass",
        "HubIner",
        "GenIner",
        "NacMass",
        "GBoxEff",
        "GBRatio",
        "DTTorSpr",
        "DTTorDmp",
        "TowerHt",
        "Twr2Shft",
        "OverHang",
        "BldNodes",
    )
    return {key: keyword_value(lines, key) for key in keys}


def read_elastodyn_summary(path: Path) -> dict[str, float]:
    text = path.read_text(encoding="latin-1").replace("\r", "")

    def number(label: str) -> float:
        match = re.search(re.escape(label) + r"\s*\([^)]*\)\s+([-+0-9.Ee]+)", text)
        if match is None:
            raise KeyError(label)
        return float(match.group(1))

    blade_mass = re.search(r"\n\s*Mass\s+\(kg\)\s+([-+0-9.Ee]+)", text)
    return {
        "hub_height": number("Hub-Height"),
        "rotor_mass": number("Rotor Mass"),
        "rotor_inertia": number("Rotor Inertia"),
        "tower_top_mass": number("Tower-top Mass"),
        "tower_mass": number("Tower Mass"),
        "blade_mass": float(blade_mass.group(1)),
    }


def read_servodyn(path: Path) -> dict[str, object]:
    lines = read_lines(path)
    keys = ("PCMode", "VSContrl", "GenEff", "VS_RtGnSp", "VS_RtTq", "VS_Rgn2K", "VS_SlPc")
    return {key: keyword_value(lines, key) for key in keys}


def read_pitch_ipt(path: Path) -> dict[int, float]:
    """CNST(i) constants of the legacy WindPACT pitch.ipt file."""
    constants = {}
    for line in read_lines(path):
        match = re.match(r"\s*([-+0-9.Ee]+)\s+CNST\((\d+)\)", line)
        if match:
            constants[int(match.group(2))] = float(match.group(1))
    return constants


def read_provenance_table(path: Path, folder: str) -> list[tuple[str, str, str]]:
    """(local file, source repo : path, commit) rows of PROVENANCE.md for one turbine folder."""
    rows = []
    for line in read_lines(path):
        if line.startswith(f"| {folder}/"):
            cells = [cell.strip() for cell in line.strip().strip("|").split("|")]
            rows.append((cells[0], cells[1], cells[2]))
    return rows


# ---------------------------------------------------------------------------------------------
# Derived quantities
# ---------------------------------------------------------------------------------------------


def trapezoid(values: np.ndarray, positions: np.ndarray) -> float:
    return float(np.sum(0.5 * (values[1:] + values[:-1]) * np.diff(positions)))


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


def gearbox_scaled(lss_torque_ratio: float, hss_torque_ratio: float, third_ratio: float) -> Gearbox:
    """5 MW gearbox rescaled by constant-stress geometric similarity.

    Each part is scaled with the rated torque T of its own shaft: length ~ T^(1/3), so inertia
    (mass x length^2) ~ T^(5/3) and torsional stiffness (G J / l) ~ T. Stages A, B and C keep
    the 5 MW ratios eta1, eta2, so their torques scale with the LSS torque; the HSS pinion and
    the HSS shaft (s3) scale with the HSS (generator) torque.
    """
    reference = gearbox_5mw_lumped(GEARBOX_5MW["total_ratio"] / (STAGE_RATIO_1 * STAGE_RATIO_2))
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


def chain_at_lss(rotor_inertia, generator_inertia, lss_stiffness, gearbox: Gearbox):
    """Inertias [rotor, A, B, C, generator] and springs [LSS, s1, s2, s3] referred to the LSS."""
    eta1, eta2, eta3 = gearbox.stage_ratios
    speed = np.array([1.0, 1.0, eta1, eta1 * eta2, eta1 * eta2 * eta3])
    inertias = np.array([rotor_inertia, *gearbox.stage_inertias, generator_inertia]) * speed**2
    spring_speed = np.array([1.0, eta1, eta1 * eta2, eta1 * eta2 * eta3])
    springs = np.array([lss_stiffness, *gearbox.stage_shaft_stiffness]) * spring_speed**2
    return inertias, springs, spring_speed


def chain_matrices(inertias, springs, dampers):
    n = inertias.size
    stiffness = np.zeros((n, n))
    damping = np.zeros((n, n))
    for i, (k, c) in enumerate(zip(springs, dampers, strict=True)):
        for matrix, value in ((stiffness, k), (damping, c)):
            matrix[i, i] += value
            matrix[i + 1, i + 1] += value
            matrix[i, i + 1] -= value
            matrix[i + 1, i] -= value
    return np.diag(inertias), stiffness, damping


def undamped_frequencies(inertias, springs) -> np.ndarray:
    """Natural frequencies of the free-free chain [Hz], rigid-body mode removed."""
    mass, stiffness, _ = chain_matrices(inertias, springs, np.zeros_like(springs))
    scale = 1.0 / np.sqrt(inertias)
    eigenvalues = np.linalg.eigvalsh(stiffness * scale[:, None] * scale[None, :])
    eigenvalues = np.sort(np.clip(eigenvalues, 0.0, None))[1:]
    return np.sqrt(eigenvalues) / (2.0 * math.pi)


def damped_modes(inertias, springs, dampers) -> list[tuple[float, float]]:
    """(natural frequency [Hz], damping ratio [-]) of the oscillatory modes, ascending."""
    mass, stiffness, damping = chain_matrices(inertias, springs, dampers)
    n = inertias.size
    inverse_mass = np.diag(1.0 / inertias)
    state = np.block([[np.zeros((n, n)), np.eye(n)], [-inverse_mass @ stiffness, -inverse_mass @ damping]])
    modes = []
    for value in np.linalg.eigvals(state):
        if value.imag > 1e-6:
            omega = abs(value)
            modes.append((omega / (2.0 * math.pi), -value.real / omega))
    return sorted(modes)


def two_inertia_mode(rotor_inertia, generator_side_inertia, stiffness, damping=0.0):
    """Free-free frequency [Hz] and damping ratio [-] of rotor vs generator side (LSS)."""
    equivalent = rotor_inertia * generator_side_inertia / (rotor_inertia + generator_side_inertia)
    frequency = math.sqrt(stiffness / equivalent) / (2.0 * math.pi)
    ratio = damping / (2.0 * math.sqrt(stiffness * equivalent))
    return frequency, ratio, equivalent


def dfig_per_unit(rated_power: float, rated_voltage: float) -> dict[str, float]:
    """Per-unit DFIG parameters on the machine's own base (5 significant digits)."""
    base_impedance = rated_voltage**2 / rated_power
    base_inductance = base_impedance / (2.0 * math.pi * DFIG_2MW["frequency"])

    def five(value: float) -> float:
        return float(f"{value:.5g}")

    return {
        "stator_resistance": five(DFIG_2MW["stator_resistance"] / base_impedance),
        "rotor_resistance": five(DFIG_2MW["rotor_resistance"] / base_impedance),
        "stator_leakage_inductance": five(DFIG_2MW["stator_leakage_inductance"] / base_inductance),
        "rotor_leakage_inductance": five(DFIG_2MW["rotor_leakage_inductance"] / base_inductance),
        "magnetizing_inductance": five(DFIG_2MW["magnetizing_inductance"] / base_inductance),
        "base_impedance": base_impedance,
        "base_inductance": base_inductance,
    }


def power_coefficient_peak(blade, pitch_rad: float) -> tuple[float, float]:
    """Maximum Cp over the tip-speed ratio at a fixed pitch (0.01 resolution) and its TSR."""
    coarse = np.arange(3.0, 14.0, 0.1)
    values = [steady_bem(blade, tsr, pitch_rad).power_coefficient for tsr in coarse]
    best = coarse[int(np.argmax(values))]
    fine = np.arange(best - 0.1, best + 0.1 + 1e-9, 0.01)
    values = [steady_bem(blade, tsr, pitch_rad).power_coefficient for tsr in fine]
    index = int(np.argmax(values))
    return float(values[index]), float(fine[index])


def tracking_tip_speed_ratio(blade, gain: float, gear_ratio: float, pitch_rad: float, air_density: float) -> float:
    """Steady region-2 TSR of the law T_g = k w_g^2: Cp/TSR^3 = k N^3 / (0.5 rho pi R^5)."""
    target = gain * gear_ratio**3 / (0.5 * air_density * math.pi * blade.tip_radius**5)

    def excess(tsr: float) -> float:
        return steady_bem(blade, tsr, pitch_rad).power_coefficient / tsr**3 - target

    low, high = 4.0, 12.0
    for _ in range(60):
        middle = 0.5 * (low + high)
        if excess(middle) > 0.0:
            low = middle
        else:
            high = middle
    return 0.5 * (low + high)


def rated_wind_speed(
    blade, rotor_speed_rad: float, pitch_rad: float, mechanical_power: float, air_density: float
) -> float:
    """Wind speed at which the rotor at fixed speed and pitch delivers the rated power."""
    radius = blade.tip_radius
    area = math.pi * radius**2

    def surplus(wind_speed: float) -> float:
        cp = steady_bem(blade, rotor_speed_rad * radius / wind_speed, pitch_rad).power_coefficient
        return 0.5 * air_density * area * wind_speed**3 * cp - mechanical_power

    low, high = 5.0, 20.0
    for _ in range(60):
        middle = 0.5 * (low + high)
        if surplus(middle) < 0.0:
            low = middle
        else:
            high = middle
    return 0.5 * (low + high)


# ---------------------------------------------------------------------------------------------
# TOML output
# ---------------------------------------------------------------------------------------------


def toml_value(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        number = float(value)
        if not math.isfinite(number):
            raise ValueError("non-finite number")
        if number == 0.0:
            return "0.0"
        return repr(number)
    if isinstance(value, str):
        escaped = value.replace("\\", "\\\\").replace('"', '\\"')
        return f'"{escaped}"'
    raise TypeError(type(value))


def toml_list(values, indent: str = "    ", width: int = 100) -> str:
    items = [toml_value(value) for value in values]
    single = "[" + ", ".join(items) + "]"
    if len(single) <= width - 30:
        return single
    lines = []
    current = indent
    for item in items:
        if len(current) + len(item) + 2 > width and current.strip():
            lines.append(current.rstrip())
            current = indent
        current += item + ", "
    lines.append(current.rstrip())
    return "[\n" + "\n".join(lines) + "\n]"


def toml_multiline(text: str) -> str:
    escaped = text.replace("\\", "\\\\").replace('"""', '""\\"')
    return '"""\n' + escaped.rstrip("\n") + '\n"""'


def toml_document(sections: list[tuple[str, dict[str, object]]], header: str) -> str:
    out = [header.rstrip(), ""]
    for name, table in sections:
        out.append(f"[{name}]")
        for key, value in table.items():
            if isinstance(value, (list, tuple, np.ndarray)):
                out.append(f"{key} = {toml_list(list(value))}")
            elif key == "provenance":
                out.append(f"{key} = {toml_multiline(value)}")
            else:
                out.append(f"{key} = {toml_value(value)}")
        out.append("")
    return "\n".join(out)


def fmt(value: float, digits: int = 6) -> str:
    return f"{value:.{digits}g}"


# ---------------------------------------------------------------------------------------------
# Turbine definitions
# ---------------------------------------------------------------------------------------------


@dataclass
class TurbineFiles:
    key: str
    folder: str
    name: str
    description: str
    elastodyn: str
    elastodyn_blade: str
    elastodyn_tower: str
    summary: str
    servodyn: str
    aerodyn: str
    aerodyn_blade: str
    pitch_ipt: str | None


WINDPACT = TurbineFiles(
    key="windpact_1.5mw",
    folder="windpact_1.5mw",
    name="NREL WindPACT 1.5 MW baseline",
    description=(
        "NREL WindPACT 1.5 MW baseline, 3-bladed upwind, variable speed, collective pitch, "
        "35 m rotor radius, 84.3 m hub height (FAST certification test 13 model), with a DFIG "
        "and a 3-stage gearbox rescaled from a 5 MW data set."
    ),
    elastodyn="WP_VSP_WTurb_ElastoDyn.dat",
    elastodyn_blade="Baseline_Blade.dat",
    elastodyn_tower="Baseline_Tower.dat",
    summary="WP_VSP_WTurb.ED.sum",
    servodyn="WP_VSP_WTurb_ServoDyn.dat",
    aerodyn="WP_Baseline_AeroDyn15_Dynin.dat",
    aerodyn_blade="WP_Baseline_AeroDyn_blade.dat",
    pitch_ipt="pitch.ipt",
)

NREL_5MW = TurbineFiles(
    key="nrel_5mw",
    folder="nrel_5mw",
    name="NREL 5 MW reference turbine, land-based",
    description=(
        "NREL 5 MW baseline (Jonkman et al. 2009, NREL/TP-500-38060), land-based, 3-bladed "
        "upwind, variable speed, collective pitch, 63 m rotor radius, 90 m hub height, with a "
        "DFIG and the 5 MW 3-stage gearbox data set."
    ),
    elastodyn="NRELOffshrBsline5MW_Onshore_ElastoDyn.dat",
    elastodyn_blade="NRELOffshrBsline5MW_Blade.dat",
    elastodyn_tower="NRELOffshrBsline5MW_Onshore_ElastoDyn_Tower.dat",
    summary="5MW_Land_DLL_WTurb.ED.sum",
    servodyn="NRELOffshrBsline5MW_Onshore_ServoDyn.dat",
    aerodyn="NRELOffshrBsline5MW_Onshore_AeroDyn15.dat",
    aerodyn_blade="NRELOffshrBsline5MW_AeroDyn_blade.dat",
    pitch_ipt=None,
)


def reference_5mw_drivetrain(data: Path) -> dict[str, float]:
    """Damping ratio and frequency of the 5 MW drivetrain mode (rotor vs GenIner, ElastoDyn)."""
    elastodyn = read_elastodyn_main(data / NREL_5MW.folder / NREL_5MW.elastodyn)
    summary = read_elastodyn_summary(data / NREL_5MW.folder / NREL_5MW.summary)
    generator_lss = elastodyn["GenIner"] * elastodyn["GBRatio"] ** 2
    frequency, ratio, equivalent = two_inertia_mode(
        summary["rotor_inertia"], generator_lss, elastodyn["DTTorSpr"], elastodyn["DTTorDmp"]
    )
    return {"frequency": frequency, "damping_ratio": ratio, "equivalent_inertia": equivalent}


def build_template(turbine: TurbineFiles, data: Path) -> tuple[list, dict[str, object]]:
    folder = data / turbine.folder
    elastodyn = read_elastodyn_main(folder / turbine.elastodyn)
    summary = read_elastodyn_summary(folder / turbine.summary)
    ed_blade = read_elastodyn_blade(folder / turbine.elastodyn_blade)
    ed_tower = read_elastodyn_tower(folder / turbine.elastodyn_tower)
    servodyn = read_servodyn(folder / turbine.servodyn)
    ad_blade = read_aerodyn_blade(folder / turbine.aerodyn_blade)
    af_names = read_aerodyn_airfoil_names(folder / turbine.aerodyn)
    ad_switches = read_aerodyn_switches(folder / turbine.aerodyn)
    airfoils = {name: read_airfoil(folder / "airfoils" / f"{name}.dat") for name in af_names}
    sources = read_provenance_table(data / "PROVENANCE.md", turbine.folder)
    is_windpact = turbine is WINDPACT
    odd: list[str] = []

    # ---------------- rotor and blade
    n_blades = int(elastodyn["NumBl"])
    tip_radius = float(elastodyn["TipRad"])
    hub_radius = float(elastodyn["HubRad"])
    station_names = [af_names[i - 1] for i in ad_blade["airfoil_id"]]
    blade_length = tip_radius - hub_radius
    if ad_blade["rows_after_table"]:
        odd.append(
            f"{turbine.aerodyn_blade}: {len(ad_blade['rows_after_table'])} line(s) after the "
            f"NumBlNds = {ad_blade['span'].size} rows are ignored (as AeroDyn does): "
            + " | ".join(row.strip()[:60] for row in ad_blade["rows_after_table"])
        )
    if abs(ad_blade["span"][-1] - blade_length) > 1e-6:
        odd.append(
            f"last AeroDyn station BlSpn = {float(ad_blade['span'][-1])!r} m, "
            f"TipRad - HubRad = {blade_length!r} m (kept as in the file)"
        )

    blade_mass_density = ed_blade["mass_density"] * ed_blade["AdjBlMs"]
    blade_mass_trapezoid = trapezoid(blade_mass_density, ed_blade["fraction"] * blade_length)
    if abs(blade_mass_trapezoid / summary["blade_mass"] - 1.0) > 0.02:
        odd.append(
            f"blade mass_density integrates (trapezoid over the input stations) to "
            f"{fmt(blade_mass_trapezoid, 6)} kg, ElastoDyn's blade mass is "
            f"{fmt(summary['blade_mass'], 7)} kg: the root station "
            f"({fmt(blade_mass_density[0], 6)} kg/m at BlFract 0, next "
            f"{fmt(blade_mass_density[1], 6)} kg/m at {ed_blade['fraction'][1]}) is a spike that "
            f"ElastoDyn's {int(elastodyn['BldNodes'])}-node grid does not sample."
        )
    for name, table in airfoils.items():
        first = table["header"].split()[0] if table["header"] else ""
        if first.endswith(".dat") and first.removesuffix(".dat").lower() != name.lower():
            odd.append(
                f"airfoils/{name}.dat: header names the table '{table['header'][:40]}' "
                f"(file name kept as the airfoil name)"
            )
    low_reynolds = [
        name for name, table in airfoils.items() if not name.lower().startswith("cylinder") and table["reynolds"] < 1e6
    ]
    if low_reynolds:
        odd.append(
            f"Re = 0.75e6 stated for {', '.join(low_reynolds)}, low for a 63 m blade "
            "(kept as in the files; it is metadata only, one table per airfoil)"
        )
    tower_height = float(elastodyn["TowerHt"])
    tower_mass_density = ed_tower["mass_density"] * ed_tower["AdjTwMa"]
    tower_mass_trapezoid = trapezoid(tower_mass_density, ed_tower["fraction"] * tower_height)
    tower_damping = ed_tower["damping_percent"]
    if len(set(tower_damping)) != 1:
        odd.append(f"tower damping differs between modes {tower_damping}; first FA value used")

    # ---------------- aerodynamics (derived checks)
    airfoil_tables = {
        name: {"alpha": list(table["alpha"]), "cl": list(table["cl"]), "cd": list(table["cd"])}
        for name, table in airfoils.items()
    }
    blade = blade_aerodynamics(
        ad_blade["span"],
        ad_blade["chord"],
        ad_blade["twist"],
        station_names,
        airfoil_tables,
        n_blades,
        tip_radius,
        hub_radius,
    )

    # ---------------- drivetrain
    gear_ratio = float(elastodyn["GBRatio"])
    third_ratio = exact_third_ratio(gear_ratio)
    generator_inertia = float(elastodyn["GenIner"])
    rotor_inertia = summary["rotor_inertia"]
    reference = reference_5mw_drivetrain(data)
    if is_windpact:
        rated_hss_torque = float(servodyn["VS_RtTq"])
        lss_torque_ratio = (rated_hss_torque * gear_ratio) / (GEARBOX_REFERENCE_HSS_TORQUE * GEARBOX_5MW["total_ratio"])
        hss_torque_ratio = rated_hss_torque / GEARBOX_REFERENCE_HSS_TORQUE
        gearbox = gearbox_scaled(lss_torque_ratio, hss_torque_ratio, third_ratio)
        eta1, eta2, eta3 = gearbox.stage_ratios
        generator_side = (
            generator_inertia * gear_ratio**2
            + gearbox.stage_inertias[0]
            + gearbox.stage_inertias[1] * eta1**2
            + gearbox.stage_inertias[2] * (eta1 * eta2) ** 2
        )
        equivalent = rotor_inertia * generator_side / (rotor_inertia + generator_side)
        omega = 2.0 * math.pi * TARGET_DRIVETRAIN_FREQUENCY_WINDPACT
        lss_stiffness = float(f"{equivalent * omega**2:.6g}")
        critical = 2.0 * math.sqrt(lss_stiffness * equivalent)
        lss_damping = float(f"{reference['damping_ratio'] * critical:.6g}")
        source_frequency, _, _ = two_inertia_mode(
            rotor_inertia, generator_inertia * gear_ratio**2, float(elastodyn["DTTorSpr"])
        )
    else:
        gearbox = gearbox_5mw_lumped(third_ratio)
        lss_stiffness = float(elastodyn["DTTorSpr"])
        lss_damping = float(elastodyn["DTTorDmp"])
        eta1, eta2, eta3 = gearbox.stage_ratios
        generator_side = (
            generator_inertia * gear_ratio**2
            + gearbox.stage_inertias[0]
            + gearbox.stage_inertias[1] * eta1**2
            + gearbox.stage_inertias[2] * (eta1 * eta2) ** 2
        )
    two_mass_frequency, two_mass_damping, _ = two_inertia_mode(
        rotor_inertia, generator_inertia * gear_ratio**2, lss_stiffness, lss_damping
    )
    full_frequency, full_damping, _ = two_inertia_mode(rotor_inertia, generator_side, lss_stiffness, lss_damping)

    inertias_lss, springs_lss, spring_speed = chain_at_lss(rotor_inertia, generator_inertia, lss_stiffness, gearbox)
    frequencies = undamped_frequencies(inertias_lss, springs_lss)
    beta = 2.0 * GEARBOX_MODE_DAMPING / (2.0 * math.pi * frequencies[1])
    beta = float(f"{beta:.3g}")
    stage_damping = [float(f"{beta * k:.6g}") for k in gearbox.stage_shaft_stiffness]
    dampers_lss = np.array([lss_damping, *stage_damping]) * spring_speed**2
    modes = damped_modes(inertias_lss, springs_lss, dampers_lss)
    shaft_only_dampers = np.array([0.0, *stage_damping]) * spring_speed**2
    shaft_only_modes = damped_modes(inertias_lss, springs_lss, shaft_only_dampers)
    lumped_5mw = gearbox_5mw_lumped(GEARBOX_5MW["total_ratio"] / (STAGE_RATIO_1 * STAGE_RATIO_2))
    g5 = GEARBOX_5MW
    alternative_radii = (
        math.sqrt(2 * g5["planet_inertia"] / g5["planet_mass"])
        * (g5["sun_teeth"] + g5["planet_teeth"])
        / g5["planet_teeth"],
        math.sqrt(2 * g5["sun_inertia"] / g5["sun_mass"]) * (g5["sun_teeth"] + g5["planet_teeth"]) / g5["sun_teeth"],
    )
    alternative_change = tuple(
        g5["n_planets"] * g5["planet_mass"] * (radius**2 - lumped_5mw.carrier_radius**2) / lumped_5mw.stage_inertias[0]
        for radius in alternative_radii
    )
    stage_inertias = [float(f"{value:.6g}") for value in gearbox.stage_inertias]
    stage_stiffness = [float(f"{value:.6g}") for value in gearbox.stage_shaft_stiffness]

    # ---------------- generator
    rated_power = 1.5e6 if is_windpact else 5.0e6
    pole_pairs = 2 if is_windpact else 3
    synchronous_rpm = 60.0 * GRID_FREQUENCY / pole_pairs
    per_unit = dfig_per_unit(DFIG_2MW["rated_power"], DFIG_2MW["rated_voltage"])
    efficiency = round(float(servodyn["GenEff"]) / 100.0, 10)

    # ---------------- control
    if is_windpact:
        pitch_constants = read_pitch_ipt(folder / turbine.pitch_ipt)
        rated_generator_rpm = float(servodyn["VS_RtGnSp"])
        rated_generator_torque = float(servodyn["VS_RtTq"])
        region2_gain = float(servodyn["VS_Rgn2K"]) / RPM_TO_RAD_PER_S**2
        region15_rpm = (1.0 - DFIG_2MW["max_slip"]) * synchronous_rpm
        region2_rpm = 1100.0
        torque_ratio = rated_generator_torque / DISCON_5MW["VS_RtTq"]
        max_torque_rate = float(f"{DISCON_5MW['VS_MaxRat'] * torque_ratio:.6g}")
        max_generator_torque = float(f"{rated_generator_torque * DISCON_5MW['VS_MaxTq'] / DISCON_5MW['VS_RtTq']:.6g}")
        min_pitch = pitch_constants[4]
        max_pitch = pitch_constants[5]
        max_pitch_rate = 8.0
        constant_power = False
        rated_rotor_rpm = pitch_constants[2]
        mechanical_power = rated_generator_torque * rated_generator_rpm * RPM_TO_RAD_PER_S
        rated_wind = round(
            rated_wind_speed(
                blade, rated_rotor_rpm * RPM_TO_RAD_PER_S, math.radians(min_pitch), mechanical_power, AIR_DENSITY
            ),
            1,
        )
        turbulence_class = "A"
        n_turbines = 170
        pitch_reference_rpm = None  # = rated_generator_speed (CNST(2) x GBRatio = 1800.03 rpm)
    else:
        d = DISCON_5MW
        rated_generator_rpm = d["VS_RtGnSp"] / RPM_TO_RAD_PER_S
        rated_generator_torque = d["VS_RtTq"]
        region2_gain = d["VS_Rgn2K"]
        region15_rpm = d["VS_CtInSp"] / RPM_TO_RAD_PER_S
        region2_rpm = d["VS_Rgn2Sp"] / RPM_TO_RAD_PER_S
        max_torque_rate = d["VS_MaxRat"]
        max_generator_torque = d["VS_MaxTq"]
        min_pitch = math.degrees(d["PC_MinPit"])
        max_pitch = round(math.degrees(d["PC_MaxPit"]), 3)
        max_pitch_rate = round(math.degrees(d["PC_MaxRat"]), 4)
        constant_power = True
        rated_rotor_rpm = d["PC_RefSpd"] / RPM_TO_RAD_PER_S / gear_ratio
        mechanical_power = d["VS_RtPwr"]
        rated_wind = 11.4
        turbulence_class = "B"
        n_turbines = 50
        pitch_reference_rpm = float(f"{d['PC_RefSpd'] / RPM_TO_RAD_PER_S:.7g}")
    region15_rpm = float(f"{region15_rpm:.7g}")
    region2_rpm = float(f"{region2_rpm:.7g}")
    rated_generator_rpm = float(f"{rated_generator_rpm:.7g}")
    region2_gain = float(f"{region2_gain:.7g}")
    min_pitch_rad = math.radians(min_pitch)
    cp_max, tsr_opt = power_coefficient_peak(blade, min_pitch_rad)
    cp_max_zero, tsr_opt_zero = power_coefficient_peak(blade, 0.0)
    cut_in = 3.0
    minimum_rotor_speed = region15_rpm / gear_ratio * RPM_TO_RAD_PER_S
    cut_in_tsr = minimum_rotor_speed * tip_radius / cut_in
    cut_in_cp = steady_bem(blade, cut_in_tsr, min_pitch_rad).power_coefficient
    reach_text = "> 0, so the rotor can reach it" if cut_in_cp > 0 else "<= 0 (the rotor cannot reach it at cut-in)"
    region2_tsr_wind = region2_rpm / gear_ratio * RPM_TO_RAD_PER_S * tip_radius / tsr_opt
    region2_torque = region2_gain * (region2_rpm * RPM_TO_RAD_PER_S) ** 2
    optimal_gain = 0.5 * AIR_DENSITY * math.pi * tip_radius**5 * cp_max / tsr_opt**3 / gear_ratio**3
    tracking_tsr = tracking_tip_speed_ratio(blade, region2_gain, gear_ratio, min_pitch_rad, AIR_DENSITY)
    if is_windpact:
        odd.append(
            f"VS_Rgn2K is {fmt(region2_gain / optimal_gain, 3)} x the optimal-mode gain of this "
            f"rotor: k w^2 is chosen to meet VS_RtTq at 1800 rpm (no region 2.5), so region 2 "
            f"tracks TSR {tracking_tsr:.2f} (Cp "
            f"{steady_bem(blade, tracking_tsr, min_pitch_rad).power_coefficient:.3f}) instead "
            f"of {tsr_opt:.2f}."
        )

    # ---------------- sections
    sections: list[tuple[str, dict[str, object]]] = []
    rotor = {
        "n_blades": n_blades,
        "tip_radius": tip_radius,
        "hub_radius": hub_radius,
        "hub_height": summary["hub_height"],
        "precone": float(elastodyn["PreCone(1)"]),
        "shaft_tilt": float(elastodyn["ShftTilt"]),
        "inertia": summary["rotor_inertia"],
        "mass": summary["rotor_mass"],
    }
    blade_section = {
        "span": [float(x) for x in ad_blade["span"]],
        "chord": [float(x) for x in ad_blade["chord"]],
        "twist": [float(x) for x in ad_blade["twist"]],
        "airfoil": station_names,
        "mass": summary["blade_mass"],
        "structure_fraction": [float(x) for x in ed_blade["fraction"]],
        "mass_density": [float(f"{x:.10g}") for x in blade_mass_density],
        "flap_stiffness": [float(x * ed_blade["AdjFlSt"]) for x in ed_blade["flap_stiffness"]],
        "edge_stiffness": [float(x * ed_blade["AdjEdSt"]) for x in ed_blade["edge_stiffness"]],
        "damping_ratio": ed_blade["flap_damping_percent"] / 100.0,
    }
    airfoil_sections = []
    for name, table in airfoils.items():
        section: dict[str, object] = {
            "alpha": [float(x) for x in table["alpha"]],
            "cl": [float(x) for x in table["cl"]],
            "cd": [float(x) for x in table["cd"]],
            "cm": [float(x) for x in table["cm"]],
        }
        if name.lower().startswith("cylinder"):
            section["relative_thickness"] = 1.0
        section["reynolds"] = table["reynolds"]
        airfoil_sections.append((f"airfoils.{name}", section))
    tower = {
        "height": tower_height,
        "mass": summary["tower_mass"],
        "top_mass": summary["tower_top_mass"],
        "nacelle_mass": float(elastodyn["NacMass"]),
        "station_fraction": [float(x) for x in ed_tower["fraction"]],
        "mass_density": [float(x) for x in tower_mass_density],
        "fore_aft_stiffness": [float(x * ed_tower["AdjFASt"]) for x in ed_tower["fore_aft_stiffness"]],
        "side_side_stiffness": [float(x * ed_tower["AdjSSSt"]) for x in ed_tower["side_side_stiffness"]],
        "damping_ratio": tower_damping[0] / 100.0,
    }
    drivetrain = {
        "gear_ratio": gear_ratio,
        "gearbox_efficiency": float(elastodyn["GBoxEff"]) / 100.0,
        "generator_inertia": generator_inertia,
        "lss_stiffness": lss_stiffness,
        "lss_damping": lss_damping,
        "stage_ratios": gearbox.stage_ratios,
        "stage_inertias": stage_inertias,
        "stage_shaft_stiffness": stage_stiffness,
        "stage_shaft_damping": stage_damping,
    }
    generator = {
        "rated_power": rated_power,
        "apparent_power": rated_power,
        "efficiency": efficiency,
        "pole_pairs": pole_pairs,
        "rated_voltage": DFIG_2MW["rated_voltage"],
        "stator_resistance": per_unit["stator_resistance"],
        "rotor_resistance": per_unit["rotor_resistance"],
        "stator_leakage_inductance": per_unit["stator_leakage_inductance"],
        "rotor_leakage_inductance": per_unit["rotor_leakage_inductance"],
        "magnetizing_inductance": per_unit["magnetizing_inductance"],
        "turns_ratio": DFIG_2MW["turns_ratio"],
        "max_slip": DFIG_2MW["max_slip"],
        "converter_time_constant": CONVERTER_TIME_CONSTANT,
    }
    control = {
        "cut_in_wind_speed": cut_in,
        "cut_out_wind_speed": 25.0,
        "rated_wind_speed_hint": rated_wind,
        "region15_generator_speed": region15_rpm,
        "region2_generator_speed": region2_rpm,
        "rated_generator_speed": rated_generator_rpm,
        "rated_generator_torque": rated_generator_torque,
        "region2_gain": region2_gain,
        "region25_slip": 10.0,
        "max_torque_rate": max_torque_rate,
        "max_generator_torque": max_generator_torque,
        "constant_power_region3": constant_power,
        "min_pitch": float(min_pitch),
        "max_pitch": float(max_pitch),
        "max_pitch_rate": float(max_pitch_rate),
        "pitch_servo_time_constant": PITCH_SERVO_TIME_CONSTANT,
        "pitch_design_frequency": PITCH_DESIGN_FREQUENCY,
        "pitch_design_damping": PITCH_DESIGN_DAMPING,
        "speed_filter_frequency": float(f"{SPEED_FILTER_FREQUENCY:.6g}"),
    }
    if pitch_reference_rpm is not None:
        control["pitch_reference_generator_speed"] = pitch_reference_rpm
    inertial_natural_frequency = 2.0
    frequency_support = [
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
    wind = {"turbulence_class": turbulence_class, "air_density": AIR_DENSITY, "shear_exponent": 0.2}
    grid = {"M": 8.0, "D": 1.0, "Kp": 20.0, "Ki": 2.0, "tau_t": 0.5, "f0": 50.0, "S_base": 1000.0}
    plant = {"n_turbines": n_turbines}
    solver = {"time_step": 0.01, "electrical_substeps": 1, "output_step": 0.05}

    # ---------------- provenance text
    p: list[str] = []
    p.append(
        f"{turbine.name}. Generated by tools/convert_turbine_data.py from "
        "/work/shared/turbine-data (see its PROVENANCE.md); do not edit by hand."
    )
    p.append("")
    p.append(
        "SOURCE FILES (local file <- repository : path @ commit; RT = OpenFAST/r-test, "
        "OG = glue-codes/openfast/, NF = old-NWTC/FAST)"
    )
    for local, source, commit in sources:
        p.append(f"- {local} <- {source} @ {commit}")
    if not is_windpact:
        p.append(
            "- DISCON.F90 constants: RT : OG/5MW_Baseline/ServoData/DISCON/DISCON.F90 @ "
            "dd5feaaaa500ba7283140107806300d551cff0a7 (code not copied; constants as listed "
            "in PROVENANCE.md)"
        )
    p.append(
        "- DFIG per-unit data: Abad et al., Doubly Fed Induction Machine, Wiley-IEEE 2011, "
        "ch. 3 (2 MW, 690 V, 50 Hz), as in PROVENANCE.md"
    )
    p.append(
        "- 3-stage gearbox data: IdahoLabResearch/Type_5_Wind_Turbine_Drivetrain "
        "example/input_*.m (MIT; Dabrowski & Natarajan, DTU, scaled from the NREL GRC "
        "750 kW gearbox), 5 MW, total ratio 97, as in PROVENANCE.md"
    )
    p.append("")
    p.append("TAKEN DIRECTLY")
    p.append(
        f"- rotor: NumBl, TipRad, HubRad, PreCone(1), ShftTilt from {turbine.elastodyn}; "
        f"hub_height, inertia (Rotor Inertia), mass (Rotor Mass) from {turbine.summary}. "
        "shaft_tilt keeps ElastoDyn's sign convention."
    )
    p.append(
        f"- blade aerodynamic stations: BlSpn, BlChord, BlTwist, BlAFID (first NumBlNds = "
        f"{ad_blade['span'].size} rows) from {turbine.aerodyn_blade}; BlAFID mapped to names "
        f"by the AFNames order of {turbine.aerodyn}: "
        + ", ".join(f"{i + 1} = {n}" for i, n in enumerate(af_names))
        + "."
    )
    p.append(
        f"- blade structure: BlFract, BMassDen x AdjBlMs ({ed_blade['AdjBlMs']}), "
        f"FlpStff x AdjFlSt, EdgStff x AdjEdSt from {turbine.elastodyn_blade}; "
        f"damping_ratio = BldFlDmp(1)/100 = {ed_blade['flap_damping_percent']} %/100 "
        f"(edge BldEdDmp(1) = {ed_blade['edge_damping_percent']} % has no key); mass = blade "
        f"Mass of {turbine.summary} ({fmt(summary['blade_mass'], 8)} kg; the trapezoidal "
        f"integral of mass_density over the {fmt(blade_length)} m blade gives "
        f"{fmt(blade_mass_trapezoid, 7)} kg, ElastoDyn integrates on its own node grid)."
    )
    p.append(
        "- airfoils: every table of the AirfoilInfo files (alpha, Cl, Cd, Cm; Cm zeros where "
        "the file has no Cm column), reynolds = Re x 1e6 from the file. relative_thickness "
        "is given only for the round root sections (1.0); the other files state no "
        "thickness, so it is omitted. Polars are interpolated linearly in dlcrunner.aero "
        "(AeroDyn InterpOrd 1)."
    )
    p.append(
        f"- tower: height = TowerHt ({turbine.elastodyn}); station_fraction = HtFract, "
        f"mass_density = TMassDen x AdjTwMa, stiffness x AdjFASt/AdjSSSt from "
        f"{turbine.elastodyn_tower}; mass and top_mass (Tower Mass, Tower-top Mass) from "
        f"{turbine.summary} (trapezoid of mass_density: {fmt(tower_mass_trapezoid, 9)} kg); "
        f"nacelle_mass = NacMass; damping_ratio = TwrFADmp(1)/100 ({tower_damping[0]} %, "
        "same for all tower modes)."
    )
    p.append(
        f"- drivetrain: gear_ratio = GBRatio, gearbox_efficiency = GBoxEff/100, "
        f"generator_inertia = GenIner (HSS) from {turbine.elastodyn}."
    )
    p.append(f"- generator efficiency = GenEff/100 from {turbine.servodyn}.")
    p.append(
        f"- AeroDyn BEM options of the source: TipLoss {ad_switches['TipLoss']}, HubLoss "
        f"{ad_switches['HubLoss']}, TanInd {ad_switches['TanInd']}, AIDrag "
        f"{ad_switches['AIDrag']}, TIDrag {ad_switches['TIDrag']} (dlcrunner.aero defaults "
        "match)."
    )
    p.append("")
    p.append("DERIVED OR CHOSEN (rule and reason)")
    eta_text = ", ".join(repr(x) for x in gearbox.stage_ratios)
    p.append(
        f"- stage_ratios = [{eta_text}]: eta1 = 5.714 (planetary, 1 + 99/21), eta2 = 3.565 "
        "(82/23) as prescribed, eta3 = gear_ratio/(eta1*eta2) adjusted in the last bit so "
        f"that the floating-point product equals gear_ratio = {gear_ratio!r} exactly."
    )
    g = GEARBOX_5MW
    if is_windpact:
        p.append(
            f"- lss_stiffness = {lss_stiffness!r} N m/rad (source DTTorSpr "
            f"{fmt(float(elastodyn['DTTorSpr']))} gives a drivetrain mode of "
            f"{fmt(source_frequency, 4)} Hz, unrealistically stiff): chosen for a first free-free "
            f"torsional mode of {TARGET_DRIVETRAIN_FREQUENCY_WINDPACT} Hz, "
            f"k = J_eq (2 pi f)^2 with "
            f"J_eq = J_r J_g/(J_r + J_g), J_r = rotor inertia {fmt(rotor_inertia, 10)} kg m^2, "
            f"J_g = generator side at the LSS = GenIner N^2 + J_A + J_B eta1^2 + "
            f"J_C (eta1 eta2)^2 = {fmt(generator_side, 7)} kg m^2 (J_eq = {fmt(equivalent, 7)})."
        )
        p.append(
            f"- lss_damping = {lss_damping!r} N m s/rad: c = 2 zeta sqrt(k J_eq) with zeta = "
            f"{fmt(reference['damping_ratio'], 5)}, the damping ratio of the 5 MW drivetrain mode "
            f"(DTTorDmp 6.215e6 / (2 sqrt(DTTorSpr 8.67637e8 x J_eq,5MW "
            f"{fmt(reference['equivalent_inertia'], 6)}))), rotor vs GenIner x 97^2, "
            f"{fmt(reference['frequency'], 4)} Hz). Source DTTorDmp = "
            f"{fmt(float(elastodyn['DTTorDmp']))} not used."
        )
        p.append(
            f"- gearbox rescaled from the 5 MW data set by constant-stress geometric similarity: "
            f"every part scales with the rated torque T of its own shaft, length ~ T^(1/3), "
            f"inertia ~ T^(5/3), torsional stiffness ~ T. Rated LSS torque ratio = "
            f"(VS_RtTq x GBRatio)/(43093.55 x 97) = {fmt(lss_torque_ratio, 6)} (stages A, B, C "
            f"and s1, s2, whose torques are T_LSS/eta1 and T_LSS/(eta1 eta2) with the same eta1, "
            f"eta2); HSS torque ratio = VS_RtTq/43093.55 = {fmt(hss_torque_ratio, 6)} (HSS "
            f"pinion and s3). 5 MW lumped values as for the nrel_5mw template (J_A "
            f"{fmt(lumped_5mw.stage_inertias[0])}, J_B {fmt(lumped_5mw.stage_inertias[1])} "
            f"kg m^2, C parts 434 kg m^2 + HSS pinion 9.22 kg m^2 referred by eta3^2)."
        )
    else:
        p.append(
            f"- lss_stiffness = DTTorSpr, lss_damping = DTTorDmp ({turbine.elastodyn}); = K1 of the gearbox data set."
        )
    p.append(
        f"- stage_inertias = {stage_inertias} kg m^2, each at its own shaft speed: "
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
        f"{' (then scaled, see above)' if is_windpact else ''}. "
        f"J_B (eta1 speed) = sun 64.9 + stage-1 wheel 3371. J_C (eta1 eta2 speed) = stage-1 "
        f"pinion 45 + stage-2 wheel 389 + HSS (stage-2) pinion referred by eta3^2; "
        f"generator_inertia stays GenIner (the pinion is not added to it). The ring is fixed "
        f"and omitted."
    )
    p.append(
        f"- stage_shaft_stiffness = {stage_stiffness} N m/rad = K2, K3, K4 of the data set "
        f"(s1, s2, s3 on their own shafts){' rescaled as above' if is_windpact else ''}. Gear "
        f"mesh compliances are neglected (rigid meshes)."
    )
    p.append(
        f"- stage_shaft_damping = {stage_damping} N m s/rad: no data; stiffness-proportional "
        f"c = beta k with beta = 2 zeta / omega_2 = {beta!r} s, zeta = 1 % at the lowest gearbox "
        f"mode omega_2 = 2 pi {fmt(frequencies[1], 5)} Hz (higher modes are damped more, zeta "
        f"~ omega)."
    )
    mode_text = ", ".join(f"{fmt(f, 4)} Hz / {fmt(100 * z, 3)} %" for f, z in modes)
    p.append(
        "- resulting 5-inertia chain (rotor, A, B, C, generator; LSS-referred): undamped "
        "natural frequencies " + ", ".join(f"{fmt(f, 4)}" for f in frequencies) + " Hz; "
        f"damped modes, frequency / damping ratio: {mode_text}. First mode rotor vs GenIner "
        f"only: "
        f"{fmt(two_mass_frequency, 4)} Hz / {fmt(100 * two_mass_damping, 3)} %; rotor vs "
        f"generator + gearbox: {fmt(full_frequency, 4)} Hz / {fmt(100 * full_damping, 3)} %. "
        f"With the gearbox shaft dampers alone (LSS damper removed) the gearbox modes have "
        + ", ".join(f"{fmt(100 * z, 3)} %" for _, z in shaft_only_modes[1:])
        + "; the LSS dashpot adds the rest because stage A (small inertia) moves against it."
    )
    p.append(
        f"- generator: rated_power = {fmt(rated_power)} W (electrical); apparent_power = "
        f"rated_power (unity power factor assumed, no separate VA rating in the sources); "
        f"pole_pairs = {pole_pairs} (synchronous {fmt(synchronous_rpm)} rpm at 50 Hz; rated "
        f"generator speed {fmt(rated_rotor_rpm * gear_ratio, 6)} rpm = slip "
        f"{fmt(1 - rated_rotor_rpm * gear_ratio / synchronous_rpm, 3)}, i.e. "
        f"{fmt(100 * (rated_rotor_rpm * gear_ratio / synchronous_rpm - 1), 3)} % "
        f"super-synchronous, within max_slip 0.33); "
        f"rated_voltage 690 V; resistances and inductances are the per-unit values of the 2 MW "
        f"DFIG on its own base (Zb = 690^2/2e6 = {fmt(per_unit['base_impedance'], 5)} ohm, "
        f"Lb = Zb/(2 pi 50) = {fmt(per_unit['base_inductance'] * 1e6, 5)} uH), computed from "
        f"the SI values (Rs 2.6 mohm, Rr' 2.9 mohm, Lls = Llr' 87 uH, Lm 2.5 mH) and rounded to "
        f"5 significant digits: per-unit values carry over to any rating; turns_ratio 0.34, "
        f"max_slip 0.33 from the same set; converter_time_constant = 0.02 s (chosen)."
    )
    if is_windpact:
        p.append(
            f"- torque law (ServoDyn simple VS, VSContrl = {int(servodyn['VSContrl'])}): "
            f"rated_generator_speed = VS_RtGnSp, rated_generator_torque = VS_RtTq, region2_gain "
            f"= VS_Rgn2K {servodyn['VS_Rgn2K']} N m/rpm^2 x (30/pi)^2 = {region2_gain!r} "
            f"N m/(rad/s)^2 (k w^2 at 1800 rpm = "
            f"{fmt(region2_gain * (1800 * RPM_TO_RAD_PER_S) ** 2, 6)} "
            f"N m ~ VS_RtTq). constant_power_region3 = false: the source's simple VS controller "
            f"holds VS_RtTq constant in region 3."
        )
        p.append(
            f"- region15_generator_speed = {region15_rpm!r} rpm = (1 - max_slip) x 1500 rpm, the "
            f"lowest DFIG speed (the same rule gives the 5 MW VS_CtInSp = 670 rpm with 1000 rpm "
            f"synchronous). Consistency at cut-in: at {cut_in} m/s the rotor at this speed runs at "
            f"TSR {fmt(cut_in_tsr, 4)} where Cp({fmt(min_pitch)} deg) = {fmt(cut_in_cp, 3)} "
            f"{reach_text}. "
            f"region2_generator_speed = {region2_rpm!r} rpm (chosen ~10 % above region 1.5, "
            f"region 2 then starts at k w^2 = {fmt(region2_torque, 5)} N m, the optimal-TSR "
            f"wind speed {fmt(region2_tsr_wind, 3)} m/s, well above cut-in). region25_slip = 10 % "
            f"(chosen as in DISCON; the source VS_SlPc = {servodyn['VS_SlPc']} %). Since k w^2 "
            f"meets VS_RtTq at 1800 rpm, region 2.5 is nearly degenerate."
        )
        p.append(
            f"- max_torque_rate = 15000 N m/s x VS_RtTq/43093.55 = {max_torque_rate!r} N m/s and "
            f"max_generator_torque = 1.1 x VS_RtTq = {max_generator_torque!r} N m: no source "
            f"values; scaled from the 5 MW DISCON (same fraction of rated torque)."
        )
        p.append(
            f"- pitch: min_pitch = CNST(4) = {min_pitch} deg, max_pitch = CNST(5) = {max_pitch} "
            f"deg ({turbine.pitch_ipt}); max_pitch_rate = 8 deg/s chosen (the source has no pitch "
            f"rate limit: PitManRat 2 deg/s is the override manoeuvre rate, the actuator TF4 is "
            f"off), as the 5 MW."
        )
        p.append(
            f"- rated_wind_speed_hint = {rated_wind} m/s: derived with dlcrunner.aero steady BEM, "
            f"wind speed at which the rotor at the rated speed {rated_rotor_rpm} rpm (CNST(2)) "
            f"and {min_pitch} deg pitch gives VS_RtTq x VS_RtGnSp = {fmt(mechanical_power, 7)} W "
            f"at rho = 1.225."
        )
        p.append(
            "- pitch_reference_generator_speed omitted: the pitch set point CNST(2) x "
            "GBRatio = 1800.03 rpm equals rated_generator_speed (VS_RtGnSp 1800 rpm)."
        )
        p.append("- cut_in_wind_speed 3 m/s, cut_out_wind_speed 25 m/s: not in the sources, chosen as for the 5 MW.")
        p.append(
            "- speed_filter_frequency = 0.25 Hz: the source pitch controller has no speed "
            "filter; the 5 MW DISCON corner (1.570796 rad/s) is used."
        )
    else:
        p.append(
            "- torque law from the DISCON.F90 constants: region15_generator_speed = VS_CtInSp "
            "70.16224 rad/s, region2_generator_speed = VS_Rgn2Sp 91.21091 rad/s, "
            "rated_generator_speed = VS_RtGnSp 121.6805 rad/s (converted to rpm), "
            "pitch_reference_generator_speed = PC_RefSpd 122.9096 rad/s (pitch set point; "
            "rated torque x PC_RefSpd = VS_RtPwr 5296610 W), "
            "rated_generator_torque = VS_RtPwr/PC_RefSpd = 43093.55 N m, region2_gain = VS_Rgn2K, "
            "region25_slip = VS_SlPc, max_torque_rate = VS_MaxRat, max_generator_torque = "
            "VS_MaxTq, constant power in region 3."
        )
        p.append(
            f"- pitch: PC_MinPit 0, PC_MaxPit 1.570796 rad -> {max_pitch} deg, PC_MaxRat "
            f"0.1396263 rad/s -> {max_pitch_rate} deg/s."
        )
        p.append(
            "- rated_wind_speed_hint 11.4 m/s, cut-in 3 m/s, cut-out 25 m/s: Jonkman et al. "
            "2009, NREL/TP-500-38060, Table 1-1."
        )
        p.append("- speed_filter_frequency = DISCON corner 1.570796 rad/s / 2 pi = 0.25 Hz.")
    p.append(
        "- pitch_servo_time_constant = 0.1 s (chosen, first-order actuator); "
        "pitch_design_frequency 0.6 rad/s and pitch_design_damping 0.7 from Jonkman et al. 2009, "
        "NREL/TP-500-38060, sec. 7.4 (gain-scheduled PI design values)."
    )
    p.append(
        "- frequency support defaults (chosen): inertial T_filter 0.5 s, H_wt omitted (derived "
        "from Eq. 11 at load time); inertial_comp natural_frequency 2.0 rad/s, damping 0.7, "
        "gain = natural_frequency^2 = 4.0 1/s^2 (unity DC gain); droop k_dr 20; power_setpoint "
        "K_df 0, K_pf 20, T_filter 0.5 s, P_min 0, P_max 0.1, rate_min -0.05, rate_max 0.5 pu/s; "
        "deloaded margin 0.1, k_dr 20."
    )
    p.append(
        f'- wind: turbulence_class "{turbulence_class}" (chosen: A for the WindPACT, B for '
        f"the 5 MW), air_density 1.225 kg/m^3, shear_exponent 0.2 (IEC 61400-1 normal wind "
        f"profile)."
    )
    plant_text = (
        "170 x 1.5 MW = 255 MW, 25 % of the 1000 MW system"
        if is_windpact
        else "50 x 5 MW = 250 MW, 25 % of the 1000 MW system"
    )
    p.append(
        f"- grid M 8 s, D 1, Kp 20, Ki 2, tau_t 0.5 s, f0 50 Hz, S_base 1000 MW; plant "
        f"n_turbines = {n_turbines} ({plant_text}); solver time_step 0.01 s, "
        f"electrical_substeps 1, output_step 0.05 s (chosen)."
    )
    p.append("")
    p.append("AERODYNAMIC CHECK (dlcrunner.aero steady BEM, precone and tilt neglected)")
    p.append(
        f"- Cp,max = {cp_max:.4f} at TSR {tsr_opt:.2f}, pitch {fmt(min_pitch)} deg; "
        f"at 0 deg pitch: Cp,max = {cp_max_zero:.4f} at TSR {tsr_opt_zero:.2f}"
        + (" (Jonkman et al. 2009: 0.482 at TSR 7.55, 0 deg)." if not is_windpact else ".")
    )
    p.append(
        f"- optimal region-2 gain 0.5 rho pi R^5 Cp,max/(TSR^3 N^3) = {fmt(optimal_gain, 5)} "
        f"N m/(rad/s)^2 vs region2_gain {fmt(region2_gain, 5)}; with region2_gain the "
        f"steady region-2 operating point is TSR {tracking_tsr:.2f}."
    )
    if odd:
        p.append("")
        p.append("NOTES ON THE SOURCE DATA")
        p.extend(f"- {line}" for line in odd)

    meta = {"name": turbine.name, "description": turbine.description, "provenance": "\n".join(p)}
    sections = [
        ("meta", meta),
        ("rotor", rotor),
        ("blade", blade_section),
        *airfoil_sections,
        ("tower", tower),
        ("drivetrain", drivetrain),
        ("generator", generator),
        ("control", control),
        *frequency_support,
        ("wind", wind),
        ("grid", grid),
        ("plant", plant),
        ("solver", solver),
    ]
    summary_figures = {
        "cp_max": cp_max,
        "tsr_opt": tsr_opt,
        "cp_max_zero": cp_max_zero,
        "tsr_opt_zero": tsr_opt_zero,
        "modes": modes,
        "rated_wind": rated_wind,
        "cut_in_cp": cut_in_cp,
        "cut_in_tsr": cut_in_tsr,
        "lss_stiffness": lss_stiffness,
        "lss_damping": lss_damping,
        "beta": beta,
        "optimal_gain": optimal_gain,
    }
    return sections, summary_figures


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", type=Path, default=DEFAULT_DATA)
    parser.add_argument("--out", type=Path, default=DEFAULT_OUTPUT)
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    for turbine in (WINDPACT, NREL_5MW):
        sections, figures = build_template(turbine, args.data)
        header = (
            f"# dlcrunner turbine template: {turbine.name}\n"
            "# Generated by tools/convert_turbine_data.py; schema docs/template-schema.md."
        )
        text = toml_document(sections, header)
        tomllib.loads(text)  # must parse
        path = args.out / f"{turbine.key}.toml"
        path.write_text(text, encoding="utf-8")
        modes = [(round(float(f), 2), round(float(z), 4)) for f, z in figures["modes"]]
        print(
            f"wrote {path}: Cp,max {figures['cp_max']:.4f} at TSR {figures['tsr_opt']:.2f}; "
            f"drivetrain modes {modes}; "
            f"rated wind {figures['rated_wind']} m/s; Cp at cut-in {figures['cut_in_cp']:.3f} "
            f"(TSR {figures['cut_in_tsr']:.2f})"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
