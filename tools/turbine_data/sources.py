"""The source data of one turbine: readers of the FAST / OpenFAST input files and the file lists.

Each reader takes one file of ``turbine-data/`` (see its ``PROVENANCE.md``) and returns the
values the templates use, unconverted; :func:`read_turbine_sources` reads all files of one turbine.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np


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


def read_aerodyn_tower(path: Path) -> dict[str, np.ndarray]:
    """AeroDyn v15 tower table: TwrElev [m] and TwrDiam [m] of its NumTwrNds rows."""
    lines = read_lines(path)
    count = int(keyword_value(lines, "NumTwrNds"))
    start = line_index(lines, "TwrElev") + 2  # header and units lines
    rows = numeric_rows(lines, start, count)
    return {"elevation": rows[:, 0], "diameter": rows[:, 1]}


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


def distributed_properties(lines: list[str], count_key: str, heading: str) -> np.ndarray:
    """The ``count_key`` rows of the table under ``heading`` (below its name and unit lines) of ElastoDyn."""
    return numeric_rows(lines, line_index(lines, heading) + 3, int(keyword_value(lines, count_key)))


def keyword_floats(lines: list[str], keys: tuple[str, ...]) -> dict[str, float]:
    return {key: float(keyword_value(lines, key)) for key in keys}


def read_elastodyn_blade(path: Path) -> dict[str, object]:
    lines = read_lines(path)
    table = distributed_properties(lines, "NBlInpSt", "DISTRIBUTED BLADE PROPERTIES")
    return {
        "fraction": table[:, 0],
        "structural_twist": table[:, 1],
        "mass_density": table[:, 2],
        "flap_stiffness": table[:, 3],
        "edge_stiffness": table[:, 4],
        "flap_damping_percent": float(keyword_value(lines, "BldFlDmp(1)")),
        "edge_damping_percent": float(keyword_value(lines, "BldEdDmp(1)")),
        **keyword_floats(lines, ("AdjBlMs", "AdjFlSt", "AdjEdSt")),
    }


def read_elastodyn_tower(path: Path) -> dict[str, object]:
    lines = read_lines(path)
    table = distributed_properties(lines, "NTwInpSt", "DISTRIBUTED TOWER PROPERTIES")
    return {
        "fraction": table[:, 0],
        "mass_density": table[:, 1],
        "fore_aft_stiffness": table[:, 2],
        "side_side_stiffness": table[:, 3],
        "damping_percent": list(
            keyword_floats(lines, ("TwrFADmp(1)", "TwrFADmp(2)", "TwrSSDmp(1)", "TwrSSDmp(2)")).values()
        ),
        **keyword_floats(lines, ("AdjTwMa", "AdjFASt", "AdjSSSt")),
        "shapes": {
            name: [float(keyword_value(lines, f"{name}({power})")) for power in range(2, 7)]
            for name in ("TwFAM1Sh", "TwFAM2Sh", "TwSSM1Sh", "TwSSM2Sh")
        },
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
        "NacCMxn",
        "NacCMzn",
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


@dataclass(frozen=True)
class TurbineFiles:
    """A turbine's template name, its folder in ``turbine-data/`` and its file names there."""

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


@dataclass(frozen=True)
class TurbineSources:
    """Everything read from the data folder for one turbine (values as in the files)."""

    turbine: TurbineFiles
    elastodyn: dict[str, object]
    summary: dict[str, float]
    elastodyn_blade: dict[str, object]
    elastodyn_tower: dict[str, object]
    servodyn: dict[str, object]
    aerodyn_blade: dict[str, np.ndarray]
    airfoil_names: list[str]
    aerodyn_switches: dict[str, object]
    aerodyn_tower: dict[str, np.ndarray]
    airfoils: dict[str, dict[str, object]]
    provenance_rows: list[tuple[str, str, str]]
    pitch_constants: dict[int, float] | None
    reference_elastodyn: dict[str, object]
    reference_summary: dict[str, float]

    @property
    def is_windpact(self) -> bool:
        return self.turbine == WINDPACT


def read_turbine_sources(turbine: TurbineFiles, data: Path) -> TurbineSources:
    """Read every source file of ``turbine`` from ``data``, plus the 5 MW drivetrain files.

    The 5 MW ElastoDyn drivetrain is the reference for the damping of every template (see
    :func:`turbine_data.drivetrain.reference_5mw_drivetrain`), so it is read for both turbines.
    """
    folder = data / turbine.folder
    airfoil_names = read_aerodyn_airfoil_names(folder / turbine.aerodyn)
    return TurbineSources(
        turbine=turbine,
        elastodyn=read_elastodyn_main(folder / turbine.elastodyn),
        summary=read_elastodyn_summary(folder / turbine.summary),
        elastodyn_blade=read_elastodyn_blade(folder / turbine.elastodyn_blade),
        elastodyn_tower=read_elastodyn_tower(folder / turbine.elastodyn_tower),
        servodyn=read_servodyn(folder / turbine.servodyn),
        aerodyn_blade=read_aerodyn_blade(folder / turbine.aerodyn_blade),
        airfoil_names=airfoil_names,
        aerodyn_switches=read_aerodyn_switches(folder / turbine.aerodyn),
        aerodyn_tower=read_aerodyn_tower(folder / turbine.aerodyn),
        airfoils={name: read_airfoil(folder / "airfoils" / f"{name}.dat") for name in airfoil_names},
        provenance_rows=read_provenance_table(data / "PROVENANCE.md", turbine.folder),
        pitch_constants=read_pitch_ipt(folder / turbine.pitch_ipt) if turbine.pitch_ipt else None,
        reference_elastodyn=read_elastodyn_main(data / NREL_5MW.folder / NREL_5MW.elastodyn),
        reference_summary=read_elastodyn_summary(data / NREL_5MW.folder / NREL_5MW.summary),
    )
