"""Fixtures of the campaign tests: synthetic worker reductions and the table of their jobs."""

import types

import numpy as np
import pytest

from dlcrunner.campaign.reduce import reduce_simulation
from dlcrunner.channels import CHANNELS
from dlcrunner.io.templates import load_turbine

SYNTHETIC_TABLE = (
    "dlc,description,wind_speed,seeds,duration,transient,event_time,event_size,controller,gearbox,analysis,"
    "probability\n"
    "1.2,linearity,8;12,{seeds},120,10,60,0.08,baseline;inertial,2dof,ultimate,1/year\n"
    "1.2-NP,linearity,8;12,{seeds},120,10,60,0,baseline,2dof,fatigue,1\n"
)


@pytest.fixture(scope="module")
def synthetic_table() -> str:
    """The text of a table of event and fatigue jobs at 8 and 12 m/s; ``{seeds}`` is the seed count."""
    return SYNTHETIC_TABLE


def synthetic_result(seed: int, event: bool):
    """Every glossary channel at 10 Hz for 120 s: a sine, seeded noise and a step at 60 s with an event."""
    rng = np.random.default_rng(seed)
    time = np.arange(0.0, 120.0 + 1e-9, 0.1)
    channels = {"time": time}
    for index, channel in enumerate(c for c in CHANNELS if c.name != "time"):
        values = 100.0 + index + 10.0 * np.sin(0.3 * time + index) + rng.normal(0.0, 1.0, time.size)
        channels[channel.name] = values + (5.0 * (time >= 60.0) if event else 0.0)
    channels["grid_frequency"] = 50.0 - (0.2 * (time >= 60.0) if event else 0.0) + 0.001 * rng.normal(size=time.size)
    units = {c.name: c.unit for c in CHANNELS}
    return types.SimpleNamespace(channels=channels, units=units, derived={"turbulence_sigma": 1.0},
                                 case={"wind_speed": 8.0})  # fmt: skip


@pytest.fixture(scope="module")
def reductions():
    """One worker reduction per (seed index, event or not): the records of N jobs reuse them."""
    turbine = load_turbine("windpact_1.5mw")
    exponents = dict(turbine.fatigue.wohler_exponents)
    return {
        (seed, event): reduce_simulation(
            synthetic_result(seed, event), 10.0, 60.0, 0.08 if event else 0.0, exponents, 50.0
        )  # fmt: skip
        for seed in (1, 2)
        for event in (False, True)
    }
