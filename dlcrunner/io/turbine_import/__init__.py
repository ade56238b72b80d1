"""``dlc turbine import``: an OpenFAST deck or a windIO file as a dlcrunner turbine template, validated like the
bundled ones.

:func:`import_turbine` reads the deck (:mod:`.fast_deck`) and builds the tables (:mod:`.openfast`), or
reads a windIO 2.x ontology file (:mod:`.windio`) over the template of ``structure_from``; it fills
what the source lacks from documented defaults (:mod:`.defaults`, each named in a warning), applies
the ``--set`` overrides (recorded in the provenance), validates the result with
:meth:`dlcrunner.config.Turbine.from_dict` and returns the TOML text.
"""

from __future__ import annotations

import hashlib
import tomllib
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from dlcrunner.config import Turbine, apply_overrides
from dlcrunner.errors import InputError
from dlcrunner.io.atomic import replacing
from dlcrunner.io.toml_text import toml_document

from .fast_deck import read_deck
from .openfast import deck_record

SECTION_ORDER = ("rotor", "blade", "airfoils", "tower", "drivetrain", "generator", "control", "wind", "grid",
                 "plant", "solver")  # fmt: skip
"""Order of the tables in the written template (that of the bundled ones)."""

SUFFIXES = {".fst": "OpenFAST deck", ".yaml": "windIO file", ".yml": "windIO file"}
"""What ``dlc turbine import`` reads, by file suffix."""


@dataclass(frozen=True)
class ImportedTurbine:
    """The result of an import: the template text, the validated turbine and the warnings."""

    text: str
    turbine: Turbine
    warnings: list[str]


def file_line(path: Path, root: Path) -> str:
    data = path.read_bytes()
    try:
        shown = path.relative_to(root)
    except ValueError:
        shown = path
    return f"- {shown} ({len(data)} bytes, sha256 {hashlib.sha256(data).hexdigest()[:16]})"


def nested(tables: dict[str, dict[str, Any]]) -> dict[str, Any]:
    """``{"control.droop": {...}}`` as the nested mapping a parsed TOML file gives."""
    data: dict[str, Any] = {}
    for dotted, table in tables.items():
        node = data
        for part in dotted.split("."):
            node = node.setdefault(part, {})
        node.update(table)
    return data


def ordered_sections(data: dict[str, Any], prefix: str = "") -> list[tuple[str, dict[str, Any]]]:
    """The tables of ``data`` as ``(dotted name, values)``, values before sub-tables, in :data:`SECTION_ORDER`."""
    sections = []
    keys = [k for k in SECTION_ORDER if k in data] + [k for k in data if k not in SECTION_ORDER] if not prefix else data
    for key in keys:
        value = data[key]
        if not isinstance(value, dict):
            continue
        name = f"{prefix}{key}"
        plain = {k: v for k, v in value.items() if not isinstance(v, dict)}
        if plain:
            sections.append((name, plain))
        sections.extend(ordered_sections({k: v for k, v in value.items() if isinstance(v, dict)}, f"{name}."))
    return sections


def import_turbine(
    path: Path,
    overrides: Iterable[tuple[str, Any]] = (),
    *,
    name: str | None = None,
    notes: Iterable[str] = (),
    output: str = "template",
    structure_from: str | None = None,
) -> ImportedTurbine:
    """Import the turbine of ``path`` (an OpenFAST ``.fst`` deck or a windIO ``.yaml`` file).

    Parameters
    ----------
    path : Path
        The ``.fst`` or ``.yaml`` file [-].
    overrides : iterable of (str, object)
        ``(dotted key, value)`` set after the import, in the template's units; listed in the provenance [-].
    name : str, optional
        ``[meta] name`` (default: the file's name) [-].
    notes : iterable of str
        Why the overrides were set (their sources), written after them in the provenance [-].
    output : str
        Where the template goes, for the messages of its validation [-].
    structure_from : str, optional
        windIO only: bundled template name or ``.toml`` path giving what the file lacks (blade beam
        properties, hub and nacelle masses, drivetrain stiffness, generator, site) [-].

    Raises
    ------
    InputError
        Unsupported file type, unreadable file, missing or bad key, or a template that does not validate.
    """
    suffix = path.suffix.lower()
    if suffix not in SUFFIXES:
        allowed = ", ".join(f"{s} ({what})" for s, what in SUFFIXES.items())
        raise InputError(str(path), "", f"cannot import a {path.suffix or 'suffix-less'} file; allowed: {allowed}")
    if SUFFIXES[suffix] == "windIO file":
        from .windio_template import windio_tables

        data, record, files, title = windio_tables(path, structure_from)
        source = "windIO file"
    else:
        if structure_from is not None:
            raise InputError("--structure-from", "", "is for windIO files; a deck gives its own structure")
        deck = read_deck(path)
        record = deck_record(deck)
        data, files = nested(record.tables), deck.files
        title = str(deck.fst.get("description", "") or "").strip() or path.stem
        source = "OpenFAST deck"
    overrides = list(overrides)
    data = apply_overrides(data, overrides)
    root = path.resolve().parent
    lines = [f"Imported by `dlc turbine import` from the {source} {path.name} (files relative to its folder):"]
    lines += [file_line(p, root) for p in files]
    lines += ["", f"TAKEN FROM THE {source.upper()}", *record.taken, "", "DERIVED (rule and reason)", *record.derived]
    lines += ["", f"DEFAULTS (not in the {source}; each also a warning of the import)"]
    lines += [f"- {w}" for w in record.warnings]
    if overrides:
        lines += ["", "SET ON THE COMMAND LINE (--set)", *(f"- {key} = {value!r}" for key, value in overrides)]
        lines += [f"- {note}" for note in notes]
    meta = {"name": name or path.stem, "description": f"Imported from the {source} {path.name}: {title}",
            "provenance": "\n".join(lines)}  # fmt: skip
    text = toml_document([("meta", meta), *ordered_sections(data)], f"# dlcrunner turbine template: {meta['name']}\n"
                         "# Written by `dlc turbine import`; schema docs/template-schema.md.")  # fmt: skip
    turbine = Turbine.from_dict(tomllib.loads(text), source=output)
    return ImportedTurbine(text=text, turbine=turbine, warnings=record.warnings)


def write_template(path: Path, text: str) -> None:
    """Write a template atomically (a reader never sees half a file)."""
    with replacing(path) as temporary:
        temporary.write_text(text, encoding="utf-8")
