"""``--set section.key=value`` overrides applied to raw template data before validation.

The same dotted names are used as load-case table columns, so both go through
:func:`apply_overrides`; validation afterwards (``Turbine.from_dict``) names the bad key.
"""

from __future__ import annotations

import copy
import tomllib
from collections.abc import Iterable, Mapping
from typing import Any

from dlcrunner.errors import InputError
from dlcrunner.grid.presets import CUSTOM, GRID_PRESET_KEYS, GRID_PRESETS

PRESET_KEY = "grid.preset"


def parse_value(text: str) -> Any:
    """Parse an override value as a TOML literal (number, bool, list, quoted string).

    A bare word that is not a TOML literal (``4dof``, ``inertial``) is taken as a string.

    Raises
    ------
    ValueError
        Arrays or inline tables nested too deeply for the parser (:data:`TOO_DEEP`).
    """
    try:
        return tomllib.loads(f"value = {text}")["value"]
    except tomllib.TOMLDecodeError:
        return text.strip()
    except RecursionError:  # tomllib parses nested arrays recursively: a traceback otherwise
        raise ValueError(TOO_DEEP) from None


TOO_DEEP = "arrays or tables nested too deeply for a value"
"""Why :func:`parse_value` refuses a value of thousands of nested brackets."""


def parse_override(text: str, *, source: str = "--set") -> tuple[str, Any]:
    """Split ``"section.key=value"`` into the dotted key and the parsed value.

    Raises
    ------
    InputError
        When there is no ``=`` or the key has no section.
    """
    key, separator, value = text.partition("=")
    key = key.strip()
    if not separator or not key:
        raise InputError(source, text, "expected section.key=value, e.g. control.inertial.H_wt=4.0")
    if "." not in key:
        raise InputError(source, key, "expected a dotted key section.key, e.g. grid.M=8")
    try:
        return key, parse_value(value)
    except ValueError as error:
        raise InputError(source, key, str(error)) from None


def apply_overrides(
    data: Mapping[str, Any], overrides: Iterable[tuple[str, Any]], *, source: str = "--set"
) -> dict[str, Any]:
    """Return a deep copy of ``data`` with each ``(dotted key, value)`` set.

    Missing tables on the way are created (an optional section such as ``[fatigue]`` or
    ``[control.inertial]`` may be absent from a template); a misspelt section or key is then
    reported by the validation that follows, which knows the schema.

    ``grid.preset = NAME`` is applied first, whatever its position: it writes the preset's values
    (:data:`dlcrunner.grid.presets.GRID_PRESETS`); any other override of one of those keys then
    marks the grid ``custom``.
    """
    result = copy.deepcopy(dict(data))
    overrides = list(overrides)
    # a named grid set first, so that the other overrides change it (the grid is then custom)
    presets = [(key, value) for key, value in overrides if key == PRESET_KEY]
    others = [(key, value) for key, value in overrides if key != PRESET_KEY]
    for _, name in presets:
        grid = result.setdefault("grid", {})
        if not isinstance(grid, dict):
            raise InputError(source, PRESET_KEY, "'grid' is a value, not a section")
        if not isinstance(name, str) or (name not in GRID_PRESETS and name != CUSTOM):
            allowed = ", ".join(map(repr, (CUSTOM, *GRID_PRESETS)))
            raise InputError(source, PRESET_KEY, f"{name!r} is not a grid preset; allowed: {allowed}")
        grid.update(GRID_PRESETS[name].values if name in GRID_PRESETS else {})
        grid["preset"] = name
    for key, value in others:
        if key.startswith("grid.") and key.removeprefix("grid.") in GRID_PRESET_KEYS:
            grid = result.get("grid")
            if isinstance(grid, dict) and grid.get("preset", CUSTOM) != CUSTOM:
                grid["preset"] = CUSTOM
        parts = key.split(".")
        node: Any = result
        for depth, part in enumerate(parts[:-1]):
            node = node.setdefault(part, {})
            if not isinstance(node, dict):
                raise InputError(source, key, f"{'.'.join(parts[: depth + 1])!r} is a value, not a section")
        node[parts[-1]] = value
    return result
