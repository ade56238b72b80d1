"""TOML text of turbine templates, formatted by hand (no dependency) in the layout of the bundled ones.

Used by ``dlc turbine import`` and by ``tools/convert_turbine_data.py`` (the bundled templates).
"""

from __future__ import annotations

import math

import numpy as np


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
