"""One simulation case: the operating and event conditions of a single time series."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from dlcrunner.config.fields import from_dict, parameter, to_dict
from dlcrunner.control.controllers import BASELINE, CONTROLLER_NAMES
from dlcrunner.drivetrain.models import DEFAULT_MODEL, MODELS

GEARBOX_NAMES: tuple[str, ...] = tuple(MODELS)
"""Drivetrain models, from the registry :data:`dlcrunner.drivetrain.MODELS`."""


@dataclass(frozen=True)
class SimulationCase:
    """Conditions of one simulation.

    ``ti`` of ``None`` means: the IEC 61400-1 normal turbulence model of the template's
    turbulence class at ``wind_speed``. ``ti = 0`` gives a steady wind.
    """

    wind_speed: float = parameter("m/s", "hub-height mean wind speed", minimum=0, exclusive_minimum=True, maximum=70)
    ti: float | None = parameter(
        "-", "turbulence intensity σ/V (omit: IEC NTM of the class)", default=None, minimum=0, maximum=1
    )
    seed: int = parameter("-", "turbulence seed", default=1, minimum=0)
    duration: float = parameter("s", "simulated time", default=600.0, minimum=0, exclusive_minimum=True, maximum=36000)
    event_time: float = parameter("s", "time of the generation loss", default=60.0, minimum=0)
    event_size: float = parameter("pu", "generation lost, on the system base", default=0.0, minimum=-1, maximum=1)
    controller: str = parameter("-", "frequency-support controller", default=BASELINE, choices=CONTROLLER_NAMES)
    gearbox: str = parameter("-", "drivetrain torsional model", default=DEFAULT_MODEL, choices=GEARBOX_NAMES)

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], *, source: str = "case") -> SimulationCase:
        """Build and validate a case (unknown keys and bad values raise ``InputError``)."""
        return from_dict(cls, data, source=source)

    def to_dict(self) -> dict[str, Any]:
        """Plain data of this case."""
        return to_dict(self)


def case_default(name: str):
    """Default of the case field ``name`` (the one place defaults such as ``event_time`` are written)."""
    return {f.name: f.default for f in dataclasses.fields(SimulationCase)}[name]
