"""The OpenFAST reference statistics of the NREL 5 MW (``tests/data/openfast_reference/``) obey the balances they must.

The file holds statistics of OpenFAST v5.0.0 runs (ElastoDyn, AeroDyn, ServoDyn with the baseline
DISCON; provenance in ``tests/data/PROVENANCE.md``, "OpenFAST reference runs"). These tests check
the numbers against laws that hold in OpenFAST's own model, independently of dlcrunner, so a
mistyped or mis-assigned figure fails here before any model is compared with it:

* steady state, lossless gearbox (``GBoxEff`` 100 %, ratio N = 97): the mean shaft torque equals
  N times the mean generator torque, ``RotTorq = N GenTq``;
* ServoDyn's electrical power is the efficiency times the mechanical generator power,
  ``GenPwr = η GenTq N Ω`` with η = 94.4 % (in steady wind the fluctuations are below 0.3 %, so
  the product of the means stands for the mean of the product);
* the tower-top vertical force carries the rotor–nacelle weight plus the aerodynamic thrust's
  component along the 5° tilted shaft: ``−YawBrFzp = m_top g + RtAeroFxh sin 5°`` to within the
  rotor's in-plane aerodynamic forces on the tilted disc (a few kN). (``RotThrust`` would count the
  rotor weight twice: it is the shaft's axial force, weight component included);
* above rated (pitch off its 0° limit) the baseline controller holds the mechanical power
  ``VS_RtPwr`` = 5 296 610 W, so ServoDyn's electrical power is 94.4 % of it, 5000.0 kW, at every
  point of the sweep around rated (``sweep_rated.csv``);
* a statistic is ordered: ``min ≤ mean ≤ max`` and ``std ≥ 0``.

References
----------
Jonkman, J., Butterfield, S., Musial, W., Scott, G. (2009), *Definition of a 5-MW Reference Wind
Turbine for Offshore System Development*, NREL/TP-500-38060, Table 1-1 (gear ratio 97, shaft tilt
5°), sec. 5 (generator efficiency 94.4 %); tower-top mass 349 389.842 kg from OpenFAST's
``.ED.sum`` of the same deck.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import pytest

FOLDER = Path(__file__).parents[1] / "data" / "openfast_reference"
DATA = FOLDER / "statistics.csv"
SWEEP = FOLDER / "sweep_rated.csv"
STEADY = ("steady_8", "steady_11.4", "steady_13", "steady_13_no_tower_influence")
GEAR_RATIO = 97.0  # [-] ElastoDyn GBRatio
EFFICIENCY = 0.944  # [-] ServoDyn GenEff / 100
TOWER_TOP_MASS = 349389.842  # [kg] .ED.sum "Tower-top Mass"
GRAVITY = 9.80665  # [m/s^2] OpenFAST Gravity
TILT = math.radians(5.0)  # [rad] ElastoDyn ShftTilt (magnitude)
RATED_MECHANICAL_POWER = 5296610.0  # [W] DISCON VS_RtPwr


def _rows(path: Path = DATA, key: str = "case") -> dict[tuple[str, str], dict[str, str]]:
    with path.open(newline="") as handle:
        return {(row[key], row["channel"]): row for row in csv.DictReader(handle)}


def _mean(rows, case: str, channel: str) -> float:
    return float(rows[(case, channel)]["mean"])


@pytest.mark.parametrize("case", STEADY)
def test_shaft_torque_is_gear_ratio_times_generator_torque(case):
    rows = _rows()
    assert rows[(case, "RotTorq")]["unit"] == "kN-m" and rows[(case, "GenTq")]["unit"] == "kN-m"
    assert _mean(rows, case, "RotTorq") == pytest.approx(GEAR_RATIO * _mean(rows, case, "GenTq"), rel=2e-3)


@pytest.mark.parametrize("case", STEADY)
def test_electrical_power_is_efficiency_times_generator_power(case):
    rows = _rows()
    generator_speed = _mean(rows, case, "RotSpeed") * GEAR_RATIO * math.pi / 30.0  # [rad/s]
    mechanical = _mean(rows, case, "GenTq") * generator_speed  # [kW] from kN m and rad/s
    assert _mean(rows, case, "GenPwr") == pytest.approx(EFFICIENCY * mechanical, rel=3e-3)


@pytest.mark.parametrize("case", STEADY)
def test_tower_top_vertical_force_carries_the_weight_and_the_tilted_thrust(case):
    rows = _rows()
    weight = TOWER_TOP_MASS * GRAVITY / 1e3  # [kN]
    assert rows[(case, "RtAeroFxh")]["unit"] == "N"
    expected = weight + _mean(rows, case, "RtAeroFxh") / 1e3 * math.sin(TILT)
    assert -_mean(rows, case, "YawBrFzp") == pytest.approx(expected, abs=10.0)


def test_electrical_power_above_rated_is_efficiency_times_the_rated_mechanical_power():
    rows = _rows(SWEEP, "wind_speed")
    above = [v for (v, channel), row in rows.items() if channel == "BldPitch1" and float(row["min"]) > 0.0]
    assert len(above) >= 6
    for v in above:
        assert rows[(v, "GenPwr")]["unit"] == "kW"
        assert float(rows[(v, "GenPwr")]["mean"]) == pytest.approx(EFFICIENCY * RATED_MECHANICAL_POWER / 1e3, rel=1e-4)


@pytest.mark.parametrize("path", [DATA, SWEEP], ids=["statistics", "sweep"])
def test_every_statistic_is_ordered(path):
    for row in _rows(path, "case" if path == DATA else "wind_speed").values():
        low, mean, high, std = (float(row[k]) for k in ("min", "mean", "max", "std"))
        assert low <= mean <= high and std >= 0.0, row
