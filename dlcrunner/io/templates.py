"""Find, read and validate turbine templates (bundled: ``dlcrunner/templates/*.toml``).

The bundled templates are package data, read through :mod:`importlib.resources`, so they are
found wherever the package is installed (wheel, ``pip install .``, editable), not only in a
source checkout.
"""

from __future__ import annotations

import tomllib
from collections.abc import Iterable
from importlib.resources import files
from importlib.resources.abc import Traversable
from pathlib import Path
from typing import Any

from dlcrunner.config import Turbine, apply_overrides
from dlcrunner.errors import InputError
from dlcrunner.io.paths import file_problem

TEMPLATE_DIR: Traversable = files("dlcrunner") / "templates"
"""Folder of the bundled templates inside the installed package (package data)."""
DEFAULT_TURBINE = "windpact_1.5mw"


def available_templates() -> list[str]:
    """Names of the bundled templates (none when the package data is missing)."""
    if not TEMPLATE_DIR.is_dir():
        return []
    return sorted(
        entry.name.removesuffix(".toml")
        for entry in TEMPLATE_DIR.iterdir()
        if entry.name.endswith(".toml") and entry.is_file()
    )


def resolve_template(name_or_path: str) -> Path | Traversable:
    """Path of a template file, or the package resource of a bundled template name (``nrel_5mw``).

    Raises
    ------
    InputError
        Neither a file nor a bundled name; the message lists the bundled names.
    """
    candidate = Path(name_or_path)
    if candidate.suffix == ".toml" or candidate.exists() or candidate.is_symlink():
        problem = file_problem(candidate)
        if problem is not None:
            raise InputError(str(candidate), "", f"template file: {problem}")
        return candidate
    bundled = available_templates()
    if name_or_path in bundled:
        return TEMPLATE_DIR / f"{name_or_path}.toml"
    names = ", ".join(bundled) or "none"
    raise InputError("--turbine", name_or_path, f"no such template; bundled: {names}, or give a path to a .toml file")


def template_digest(name_or_path: str) -> str:
    """SHA-256 of a template file's bytes: identifies the turbine a campaign ran on."""
    import hashlib

    return hashlib.sha256(resolve_template(name_or_path).read_bytes()).hexdigest()


def read_template(path: Path | Traversable) -> dict[str, Any]:
    """Parse a template file; a TOML syntax error names the file, line and column."""
    try:
        with path.open("rb") as stream:
            return tomllib.load(stream)
    except tomllib.TOMLDecodeError as error:
        raise InputError(str(path), "", f"not valid TOML: {error}") from error
    except UnicodeDecodeError as error:  # tomllib decodes the bytes itself: a binary file, another encoding
        where = f"byte 0x{error.object[error.start]:02x} at offset {error.start}"
        raise InputError(str(path), "", f"not UTF-8 text ({where}): a template is a UTF-8 TOML file") from None
    except OSError as error:
        raise InputError(str(path), "", f"cannot read: {error.strerror}") from error
    except RecursionError:  # tomllib parses nested arrays and inline tables recursively
        raise InputError(str(path), "", "arrays or tables nested too deeply to be a template") from None


def load_turbine(name_or_path: str = DEFAULT_TURBINE, overrides: Iterable[tuple[str, Any]] = ()) -> Turbine:
    """Load, override and validate a turbine.

    Parameters
    ----------
    name_or_path : str
        Bundled template name or path to a template file [-].
    overrides : iterable of (str, object)
        ``(dotted key, value)`` pairs applied after the file was validated, so an error in
        them is reported against ``--set`` and one in the file against the file [-].
    """
    path = resolve_template(name_or_path)
    data = read_template(path)
    turbine = Turbine.from_dict(_with_trace(data, str(path)), source=str(path))
    overrides = list(overrides)
    if not overrides:
        return turbine
    return Turbine.from_dict(_with_trace(apply_overrides(data, overrides), "--set"), source="--set")


def _with_trace(data: dict[str, Any], source: str) -> dict[str, Any]:
    """``data`` with the points of its ``event.trace`` file read into ``event.trace_time``, ``event.trace_frequency``.

    The turbine then carries the trace itself, so a worker needs no access to the file and the
    turbine's content digest (resume, caches) changes with the file's content. A defect of the file
    is reported against ``source`` and ``event.trace``, naming the file, its line and its column.
    """
    event = data.get("event")
    if not isinstance(event, dict) or not isinstance(event.get("trace"), str):
        return data
    from dlcrunner.io.frequency_trace import read_frequency_trace

    try:
        times, frequencies = read_frequency_trace(event["trace"])
    except InputError as error:
        raise InputError(source, "event.trace", str(error)) from None
    return {**data, "event": {**event, "trace_time": list(times), "trace_frequency": list(frequencies)}}
