"""The registry of generator models (``generator.model`` once there is more than one)."""

from __future__ import annotations

from collections.abc import Callable
from types import MappingProxyType

from dlcrunner.generator.torque_lag import GeneratorModel, torque_lag_model

__all__ = ["GENERATOR_MODELS", "generator_model"]

GENERATOR_MODELS: MappingProxyType[str, Callable[..., GeneratorModel]] = MappingProxyType(
    {"torque_lag": torque_lag_model}
)
"""Generator models by name: builder ``(turbine, case, time_step) -> parameter record``."""


def generator_model(turbine, case, time_step: float, name: str = "torque_lag") -> GeneratorModel:
    """Build the generator model ``name`` of ``turbine`` for ``time_step`` [s] (``ValueError`` lists the names)."""
    try:
        builder = GENERATOR_MODELS[name]
    except KeyError:
        raise ValueError(f"unknown generator model {name!r}; allowed: {', '.join(GENERATOR_MODELS)}") from None
    return builder(turbine, case, time_step)
