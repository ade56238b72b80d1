"""Tolerances of the envelope check (``dlc check``, ``dlc report --baseline``), validated."""

from __future__ import annotations

import math
from collections.abc import Iterable

from dlcrunner.channels import CHANNEL_NAMES
from dlcrunner.errors import InputError

ABSOLUTE_FLOOR_SHARE = 0.01
"""Default ``--floor`` of the envelope check: a figure's change is allowed up to this share of its channel's
largest |extreme| (for extremes) or |lifetime DEL| (for DELs) in the frozen envelope [-]
(:func:`dlcrunner.post.envelope.compare_envelopes`)."""


def envelope_tolerances(rtol: float, floor: float, atol: Iterable[str] = ()) -> dict:
    """Keyword arguments ``rtol``, ``floor`` and ``atol`` of :func:`dlcrunner.post.envelope.compare_envelopes`.

    Parameters
    ----------
    rtol : float
        Allowed relative change, >= 0 [-].
    floor : float
        Absolute floor as a share of the channel's largest envelope figure, >= 0 [-].
    atol : iterable of str
        ``CHANNEL=VALUE`` absolute floors, a glossary channel and a number >= 0 [channel unit].

    Raises
    ------
    InputError
        Naming the option, the value and what is allowed.
    """
    for name, value in (("--rtol", rtol), ("--floor", floor)):
        if not (math.isfinite(value) and value >= 0):
            raise InputError("command line", name, f"{value!r} must be a number >= 0")
    absolute = {}
    for text in atol:
        channel, _, number = (part.strip() for part in text.partition("="))
        if channel not in CHANNEL_NAMES[1:]:
            raise InputError(
                "command line", "--atol", f"{text!r}: unknown channel; channels: {', '.join(CHANNEL_NAMES[1:])}"
            )
        try:
            value = float(number)
        except ValueError:
            value = math.nan
        if not (math.isfinite(value) and value >= 0):
            raise InputError("command line", "--atol", f"{text!r}: expected CHANNEL=VALUE with a number >= 0")
        absolute[channel] = value
    return {"rtol": rtol, "floor": floor, "atol": absolute}
