"""Read an OpenFAST deck: the ``.fst`` file and the ElastoDyn, AeroDyn 15, ServoDyn and DISCON files it names.

The files are parsed by label with weio's ``FASTInputFile`` (the reader behind pyDatView and the
OpenFAST toolbox), so decks of every OpenFAST 3.x to 5.x input format are read; openfast-io 5.0.0
reads each module's lines by position, in the OpenFAST 5.0 format only, and stops on the ROSCO
NREL-5MW (4.x) and the IEA-3.4-130-RWT (3.5) decks. A ROSCO ``DISCON.IN`` (``value ! KEY - text``
lines) is read here directly.

Every value is returned as in the files (their units); :mod:`dlcrunner.io.turbine_import.openfast`
converts them. A missing file or key is an :class:`~dlcrunner.errors.InputError` naming the file
and the key.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from dlcrunner.errors import InputError
from dlcrunner.io.paths import file_problem

MAX_NODES = 10_000
"""The most analysis nodes (``BldNodes``, ``TwrNodes``) a deck may ask for: ElastoDyn decks use tens [-]."""

KEY_ALIASES = {
    "BldFlDmp(1)": ("BldFlDmp(1)", "BldFlDmp1"),
    "BldEdDmp(1)": ("BldEdDmp(1)", "BldEdDmp1"),
    "TwrFADmp(1)": ("TwrFADmp(1)", "TwrFADmp1"),
    "BldFile(1)": ("BldFile(1)", "BldFile1"),
    "PreCone(1)": ("PreCone(1)", "PreCone1"),
}
"""Labels spelled differently by OpenFAST versions (``BldFlDmp(1)`` in 4.x, ``BldFlDmp1`` in 3.x)."""


class FastFile:
    """One OpenFAST input file parsed by label; ``file[key]`` raises an :class:`InputError` naming both."""

    def __init__(self, path: Path, what: str):
        from weio.fast_input_file import FASTInputFile

        problem = file_problem(path)
        if problem is not None:
            raise InputError(str(path), "", f"{what}: {problem}")
        if not path.read_bytes().strip():
            raise InputError(str(path), "", f"{what}: the file is empty")
        try:
            self._file = FASTInputFile(str(path))
        except NameError as error:  # weio 0.x names an exception it never defined on a file with no input lines
            raise InputError(str(path), "", f"cannot read this {what}: it has no input lines") from error
        except Exception as error:  # weio raises its own and plain errors for files it cannot parse
            raise InputError(str(path), "", f"cannot read this {what}: {str(error).splitlines()[0]}") from error
        self.path = path
        self.keys = set(self._file.keys())

    def get(self, key: str, default: Any = None) -> Any:
        for label in KEY_ALIASES.get(key, (key,)):
            if label in self.keys:
                value = self._file[label]
                return value.strip().strip('"') if isinstance(value, str) else value
        return default

    def __getitem__(self, key: str) -> Any:
        value = self.get(key)
        if value is None:
            raise InputError(str(self.path), key, "missing; this key is needed to import the turbine")
        return value

    def number(self, key: str, default: float | None = None) -> float:
        """The finite number under ``key`` (``default`` when the key is absent and a default is given)."""
        value = self[key] if default is None else self.get(key, default)
        try:
            number = float(value)
        except (TypeError, ValueError):
            raise InputError(str(self.path), key, f"{value!r} is not a number") from None
        if not math.isfinite(number):
            raise InputError(str(self.path), key, f"{value!r}: a finite number is needed")
        return number

    def count(self, key: str, low: int, high: int) -> int:
        """The whole number under ``key``, between ``low`` and ``high`` (a count of blades, nodes, tables)."""
        number = self.number(key)
        if number != int(number) or not low <= number <= high:
            raise InputError(str(self.path), key, f"{self[key]!r}: a whole number from {low} to {high} is needed")
        return int(number)

    def table(self, key: str, min_columns: int) -> np.ndarray:
        try:
            value = np.asarray(self[key], dtype=float)
        except (TypeError, ValueError):
            raise InputError(str(self.path), key, "the table holds a value that is not a number") from None
        if value.ndim != 2 or value.shape[1] < min_columns or value.shape[0] < 2:
            allowed = f"needs >= 2 rows of >= {min_columns} columns"
            raise InputError(str(self.path), key, f"table of shape {value.shape}: {allowed}")
        bad = np.argwhere(~np.isfinite(value))
        if len(bad):
            row, column = (int(i) for i in bad[0])
            where = f"{float(value[row, column])!r} at row {row + 1} of the table, column {column + 1}"
            raise InputError(str(self.path), key, f"{where}: a finite number is needed")
        return value

    def file_named(self, key: str) -> Path:
        """The file a quoted path under ``key`` names, relative to this file's folder."""
        name = str(self[key]).replace("\\", "/")
        if name.lower() in ("unused", "none", ""):
            raise InputError(str(self.path), key, f"{name!r}: no file named, and the import needs it")
        return resolved(self.path.parent / name)


def resolved(path: Path) -> Path:
    """``path`` made absolute with its links followed; a link loop is left as it is, for its reader to name."""
    try:
        return path.resolve()
    except (RuntimeError, OSError):  # Python 3.11 raises RuntimeError on a symbolic link loop
        return path.absolute()


DISCON_LINE = re.compile(r"^\s*(?P<value>[^!]+?)\s*!\s*(?P<key>[A-Za-z_][A-Za-z0-9_]*)")


def read_discon(path: Path) -> dict[str, Any]:
    """The ``value(s) ! KEY - description`` lines of a ROSCO ``DISCON.IN``: floats, lists of floats or text."""
    problem = file_problem(path)
    if problem is not None:
        raise InputError(str(path), "", f"DISCON input file (ServoDyn DLL_InFile): {problem}")
    values: dict[str, Any] = {}
    for line in path.read_text(encoding="latin-1").splitlines():
        match = DISCON_LINE.match(line)
        if match is None:
            continue
        tokens = match["value"].split()
        try:
            numbers = [float(token) for token in tokens]
        except ValueError:
            values[match["key"]] = match["value"].strip().strip('"')
            continue
        values[match["key"]] = numbers[0] if len(numbers) == 1 else numbers
    return values


@dataclass
class Deck:
    """The files of one OpenFAST deck, parsed: main, ElastoDyn (+ blade, tower), AeroDyn 15 (+ blade, polars),
    ServoDyn and the DISCON input where there is one."""

    fst: FastFile
    elastodyn: FastFile
    blade: FastFile
    tower: FastFile
    aerodyn: FastFile
    aerodyn_blade: FastFile
    airfoils: dict[str, FastFile]
    servodyn: FastFile | None
    discon: dict[str, Any] | None
    discon_path: Path | None
    files: list[Path] = field(default_factory=list)


def airfoil_name(path: Path, prefix: str) -> str:
    """A polar file's name in the template: its stem, less the prefix every polar of the deck shares."""
    stem = path.stem
    name = stem[len(prefix) :] if prefix and len(stem) > len(prefix) else stem
    return f"AF{name}" if name[0].isdigit() else name  # ``Polar_07`` -> ``AF07``: a name, not a number


def read_deck(path: Path) -> Deck:
    """Parse the deck of the ``.fst`` file ``path`` (every file it needs; BeamDyn, HydroDyn, … are not read).

    Raises
    ------
    InputError
        A file is missing or unreadable, a needed key is missing, or the deck selects a module the
        import does not take (CompElast must be 1, ElastoDyn; CompAero 2, AeroDyn 15).
    """
    fst = FastFile(path, "OpenFAST main input file")
    if int(fst.number("CompElast")) != 1:
        raise InputError(str(path), "CompElast", f"{fst['CompElast']}: only 1 (ElastoDyn blades and tower) is imported")
    if int(fst.number("CompAero")) != 2:
        raise InputError(str(path), "CompAero", f"{fst['CompAero']}: only 2 (AeroDyn 15) is imported")
    elastodyn = FastFile(fst.file_named("EDFile"), "ElastoDyn file")
    aerodyn = FastFile(fst.file_named("AeroFile"), "AeroDyn 15 file")
    blade = FastFile(elastodyn.file_named("BldFile(1)"), "ElastoDyn blade file")
    tower = FastFile(elastodyn.file_named("TwrFile"), "ElastoDyn tower file")
    aerodyn_blade = FastFile(aerodyn.file_named("ADBlFile(1)"), "AeroDyn 15 blade file")
    polar_paths = [resolved(aerodyn.path.parent / str(name).strip().strip('"').replace("\\", "/"))
                   for name in aerodyn["AFNames"]]  # fmt: skip
    stems = [p.stem for p in polar_paths]
    prefix = _common_prefix(stems)
    airfoils = {airfoil_name(p, prefix): FastFile(p, "AeroDyn 15 airfoil file") for p in polar_paths}
    servodyn = None
    discon = discon_path = None
    if int(fst.number("CompServo")) == 1:
        servodyn = FastFile(fst.file_named("ServoFile"), "ServoDyn file")
        if int(servodyn.number("VSContrl")) == 5 and str(servodyn.get("DLL_InFile", "")).strip():
            candidate = servodyn.file_named("DLL_InFile")
            if candidate.is_file():
                discon, discon_path = read_discon(candidate), candidate
    files = [fst.path, elastodyn.path, blade.path, tower.path, aerodyn.path, aerodyn_blade.path, *polar_paths]
    files += [f.path for f in (servodyn,) if f is not None] + ([discon_path] if discon_path else [])
    return Deck(fst, elastodyn, blade, tower, aerodyn, aerodyn_blade, airfoils, servodyn, discon, discon_path, files)


def _common_prefix(stems: list[str]) -> str:
    """The longest prefix ending in ``_`` shared by every polar name (``IEA-3.4-130-RWT_AeroDyn15_Polar_``)."""
    if len(stems) < 2:
        return ""
    shared = stems[0]
    for stem in stems[1:]:
        while not stem.startswith(shared):
            shared = shared[:-1]
    return shared[: shared.rfind("_") + 1] if "_" in shared else ""
