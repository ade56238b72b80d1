"""Channel naming conventions: dlcrunner's glossary names and OpenFAST's OutList names.

``openfast`` renames every glossary channel that has an OpenFAST counterpart
(:attr:`dlcrunner.channels.Channel.openfast`) and converts its values to the OpenFAST unit
(``RtAeroMxh`` in N-m, ``RtAeroFxh`` in N, ``RtAeroPwr`` in W); ``dlcrunner`` does the reverse for a
file with OpenFAST names, so one tool's results can be set beside the other's. ``file`` keeps the
names as they are. The conversion touches no file: it sits here beside the formats it serves.
"""

from __future__ import annotations

import numpy as np

from dlcrunner.channels import CHANNELS
from dlcrunner.errors import InputError

NAMINGS = ("file", "dlcrunner", "openfast")
"""Choices of ``--names``: keep the file's names, glossary names, OpenFAST names."""

_TO_OPENFAST = {c.name: c for c in CHANNELS if c.openfast}
_FROM_OPENFAST = {c.openfast: c for c in CHANNELS if c.openfast}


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
        channel = table.get(name)
        if channel is None:
            new_name, new_unit, new_values = name, unit, values
        elif naming == "openfast":
            if unit and not _same_unit(unit, channel.unit):
                message = f"unit {unit!r}; its OpenFAST name {channel.openfast} needs {channel.unit!r}"
                raise InputError(source, name, message)
            new_name, new_unit = channel.openfast, channel.openfast_unit
            new_values = values if channel.openfast_scale == 1.0 else np.asarray(values) * channel.openfast_scale
        else:
            if unit and not _same_unit(unit, channel.openfast_unit):
                message = f"unit {unit!r}; as OpenFAST's {name} it must be {channel.openfast_unit!r}"
                raise InputError(source, name, message)
            new_name, new_unit = channel.name, channel.unit
            new_values = values if channel.openfast_scale == 1.0 else np.asarray(values) / channel.openfast_scale
        if new_name in out_channels:
            raise InputError(source, name, f"renamed to {new_name!r}, which another column already has")
        out_channels[new_name], out_units[new_name] = new_values, new_unit
    return out_channels, out_units
