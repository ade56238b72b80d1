"""Channel naming conventions: dlcrunner's glossary names and OpenFAST's OutList names.

``openfast`` renames every glossary channel that has an OpenFAST counterpart
(:attr:`dlcrunner.channels.Channel.openfast`) and converts its values to the OpenFAST unit
(``RtAeroMxh`` in N-m, ``RtAeroFxh`` in N, ``RtAeroPwr`` in W), and gives every other channel its
``short`` name in the glossary's unit (``GridFreq`` in Hz), so that every name is unique within
OpenFAST's ten characters; ``dlcrunner`` does the reverse for a file with OpenFAST names, so one
tool's results can be set beside the other's. ``file`` keeps the names as they are. The conversion
touches no file: it sits here beside the formats it serves.
"""

from __future__ import annotations

import numpy as np

from dlcrunner.channels import CHANNELS
from dlcrunner.errors import InputError

NAMINGS = ("file", "dlcrunner", "openfast")
"""Choices of ``--names``: keep the file's names, glossary names, OpenFAST names."""

_TO_OPENFAST = {c.name: (c.openfast, c.unit, c.openfast_unit, c.openfast_scale) for c in CHANNELS if c.openfast}
_TO_OPENFAST |= {c.name: (c.short, c.unit, c.unit, 1.0) for c in CHANNELS if c.short}
"""Glossary name: (OpenFAST or short name, glossary unit, its unit there, factor from the glossary unit to it)."""
_FROM_OPENFAST = {new: (name, there, unit, scale) for name, (new, unit, there, scale) in _TO_OPENFAST.items()}
"""The reverse: OpenFAST or short name: (glossary name, its unit there, glossary unit, the same factor)."""


def _same_unit(a: str, b: str) -> bool:
    """Units equal up to case, spaces, ``·`` and ``-`` between factors (``kN-m`` = ``kNm`` = ``kN·m``)."""

    def normal(unit: str) -> str:
        return "".join(unit.split()).replace("·", "").replace("*", "").replace("-", "").lower() or "-"

    return normal(a) == normal(b)


def renamed(
    channels: dict[str, np.ndarray], units: dict[str, str], naming: str, source: str
) -> tuple[dict[str, np.ndarray], dict[str, str]]:
    """``channels`` under ``naming``, values converted to the unit of the new name.

    Parameters
    ----------
    channels : dict of ndarray
        Columns [units].
    units : dict of str
        Unit of each column [-].
    naming : str
        One of :data:`NAMINGS` [-].
    source : str
        The file the columns come from, for error messages [-].

    Returns
    -------
    tuple
        ``(channels, units)`` in the same order [new units].

    Raises
    ------
    InputError
        A channel whose unit is not the one its counterpart expects (a glossary channel in another
        unit than the glossary's, an OpenFAST channel in another unit than OpenFAST's), or two
        columns that would get the same name.
    """
    if naming not in NAMINGS:
        raise InputError("command line", "--names", f"{naming!r}: allowed {', '.join(NAMINGS)}")
    if naming == "file":
        return dict(channels), dict(units)
    table = _TO_OPENFAST if naming == "openfast" else _FROM_OPENFAST
    out_channels, out_units = {}, {}
    for name, values in channels.items():
        unit = units.get(name, "")
        entry = table.get(name)
        if entry is None:
            new_name, new_unit, new_values = name, unit, values
        else:
            new_name, expected, new_unit, scale = entry
            if unit and not _same_unit(unit, expected):
                side = f"its OpenFAST name {new_name} needs" if naming == "openfast" else f"as {name} it must be"
                raise InputError(source, name, f"unit {unit!r}; {side} {expected!r}")
            if scale == 1.0:
                new_values = values
            else:
                new_values = np.asarray(values) * scale if naming == "openfast" else np.asarray(values) / scale
        if new_name in out_channels:
            raise InputError(source, name, f"renamed to {new_name!r}, which another column already has")
        out_channels[new_name], out_units[new_name] = new_values, new_unit
    return out_channels, out_units
