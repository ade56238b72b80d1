"""NREL 5 MW steady loads at 8 and 11.4 m/s against published and OpenFAST-reported figures (issue 9).

The per-blade unsteady BEM rotor with flexible blades (``rotor.model = "bem"``,
``blade.flexible = true``) runs in steady, uniform wind (``ti = 0``, no shear, as the
references); the means over the last whole rotor revolutions of a settled record are compared
with the figures in ``tests/data/reference_loads_nrel_5mw.toml``, whose provenance is in
``tests/data/PROVENANCE.md`` ("NREL 5 MW steady loads").

References
----------
Jonkman, J., Butterfield, S., Musial, W., Scott, G. (2009), *Definition of a 5-MW Reference
Wind Turbine for Offshore System Development*, NREL/TP-500-38060: sec. 7.1 (rated generator
torque 43 093.55 N m), Table 1-1 (gear ratio 97), sec. 9 / Fig. 9-1 (steady responses).
NREL turbine-models, ``Offshore/NREL_5MW_126_RWT_corrected.csv``: aerodynamic thrust.
OpenFAST r-test ``5MW_Land_Linear_Aero_CalcSteady.1.lin``: ElastoDyn steady operating point at
8 m/s (blade flap and tower modal deflections, generator torque).

Definitions (how each comparison is made like-for-like)
-------------------------------------------------------
* thrust: dlcrunner's ``thrust`` is the aerodynamic thrust (RtAeroFxh), compared with the
  *corrected* curve; FAST's RotThrust (the uncorrected curve) adds the rotor weight's shaft
  component, ``m_rotor g sin(tilt)`` = 93.5 kN, which the data file keeps to document it.
* blade 1 tip out-of-plane deflection: OpenFAST's ``q_BF1 + q_BF2`` (tip-normalised modes),
  averaged over its three blades (the three azimuths of one instant); ours is averaged over whole
  revolutions of blade 1.
* tower-base fore-aft moment: OpenFAST's TwrBsMyt contains the moment of the rotor–nacelle
  weight about the tower axis, ``W x_cm`` (``x_cm`` the tower-top mass centre, −0.41 m, upwind);
  so does dlcrunner's ``tower_base_fa_moment`` (the rotor-nacelle assembly's equilibrium). No published
  steady TwrBsMyt was found: the reference is the static balance of the published thrust along
  the tilted shaft at the rotor apex plus the weight on the deflected tower top,
  ``M = T (h cos θ − |x_apex| sin θ) + W (x_cm + δ_top)``, with OpenFAST's tower-top deflection
  at 8 m/s and that deflection scaled by the thrust at 11.4 m/s; the tower's own weight on its
  deflection (≈ 0.2 MN m) is left out.
* tower-base side-to-side moment: no published steady TwrBsMxt was found; the reference is the
  shaft-torque reaction projected on the tower axis, ``Q cos θ``: at 8 m/s ``Q`` is the
  published electrical power over the 94.4 % generator efficiency at the rotor speed of the
  published optimal tip-speed ratio 7.55 (OpenFAST's trimmed steady state agrees to 0.5 %), at
  11.4 m/s the published rated torque; the rotor's lateral force and the side-to-side P-Δ are
  left out.
* blade root flap moment (RootMyc1): no published or OpenFAST-reported steady value was found;
  it is not compared here (see the PROVENANCE section).
"""

from __future__ import annotations

import math
import tomllib
from pathlib import Path

import numpy as np
import pytest

from dlcrunner.config import SimulationCase
from dlcrunner.io.templates import load_turbine
from dlcrunner.simulation.run import simulate

DATA = Path(__file__).resolve().parents[1] / "data" / "reference_loads_nrel_5mw.toml"
TOLERANCE = 0.10  # issue 9: within 10 %
SETTLE = 30.0  # [s] discarded: the rotor speed and the pitch loop settle near rated
AVERAGE = 40.0  # [s] averaging window (trimmed to whole revolutions)
WIND_SPEEDS = (8.0, 11.4)


def load_references() -> dict:
    with DATA.open("rb") as stream:
        return tomllib.load(stream)


REFERENCES = load_references()


def steady_means(wind_speed: float) -> dict[str, float]:
    """Means of the settled steady record [channel units] over whole revolutions of the rotor."""
    overrides = [
        ("rotor.model", "bem"),
        ("blade.flexible", True),
        ("plant.n_turbines", 0),
        ("wind.shear_exponent", REFERENCES["conditions"]["shear_exponent"]),
        ("wind.air_density", REFERENCES["conditions"]["air_density"]),
    ]
    turbine = load_turbine("nrel_5mw", overrides)
    result = simulate(turbine, SimulationCase(wind_speed=wind_speed, ti=0.0, duration=SETTLE + AVERAGE))
    channels = result.channels
    time = channels["time"]
    window = time > time[-1] - AVERAGE
    revolution = 60.0 / float(np.mean(channels["rotor_speed"][window]))  # [s], rotor_speed in rpm
    span = math.floor(AVERAGE / revolution) * revolution
    whole = time > time[-1] - span
    return {name: float(np.mean(values[whole])) for name, values in channels.items()}


@pytest.fixture(scope="module")
def ours() -> dict[float, dict[str, float]]:
    return {v: steady_means(v) for v in WIND_SPEEDS}


def tower_top_mass_centre(geometry: dict) -> float:
    """Downwind position [m] of the rotor–nacelle mass centre from the tower axis (ElastoDyn data)."""
    tilt = math.radians(geometry["shaft_tilt"])
    apex = geometry["overhang"] * math.cos(tilt)
    blade_offset = (geometry["hub_radius"] + geometry["blade_cm_radius"]) * math.sin(math.radians(geometry["precone"]))
    blades = apex + blade_offset * math.cos(tilt)
    first_moment = (
        geometry["nacelle_mass"] * geometry["nacelle_cm_downwind"]
        + geometry["hub_mass"] * apex
        + 3 * geometry["blade_mass"] * blades
    )
    return first_moment / geometry["tower_top_mass"]


def key(wind_speed: float) -> str:
    return f"{wind_speed:g}"


def relative_error(value: float, reference: float) -> float:
    return (value - reference) / abs(reference)


def test_tower_top_mass_centre_agrees_with_the_tower_top_mass_of_elastodyn():
    """The masses recorded for the weight-moment correction add up to ElastoDyn's tower-top mass, and
    their centre agrees with the tower-top mass offset of NREL's BModes tower model of the 5 MW."""
    g = REFERENCES["geometry"]
    total = g["nacelle_mass"] + g["hub_mass"] + 3 * g["blade_mass"]
    assert total == pytest.approx(g["tower_top_mass"], rel=1e-9)
    assert tower_top_mass_centre(g) == pytest.approx(g["bmodes_tower_top_cm"], abs=0.015)


def test_uncorrected_thrust_differs_by_the_rotor_weight_shaft_component():
    """Documents the definition: RotThrust − aerodynamic thrust = m_rotor g sin(tilt) (ED.sum rotor mass)."""
    g = REFERENCES["geometry"]
    weight_component = g["rotor_mass"] * g["gravity"] * math.sin(math.radians(g["shaft_tilt"])) / 1e3
    for v in WIND_SPEEDS:
        difference = REFERENCES["rotthrust"][key(v)]["value"] - REFERENCES["thrust"][key(v)]["value"]
        assert difference == pytest.approx(weight_component, rel=0.01)


@pytest.mark.slow
@pytest.mark.parametrize("wind_speed", WIND_SPEEDS)
def test_mean_aerodynamic_thrust_matches_the_published_curve(ours, wind_speed):
    reference = REFERENCES["thrust"][key(wind_speed)]["value"]
    assert abs(relative_error(ours[wind_speed]["thrust"], reference)) <= TOLERANCE


@pytest.mark.slow
def test_blade_tip_flap_deflection_at_8_mps_matches_openfast(ours):
    of = REFERENCES["openfast_8"]
    reference = float(np.mean(np.add(of["blade_flap1"], of["blade_flap2"])))
    assert abs(relative_error(ours[8.0]["blade1_tip_flap_deflection"], reference)) <= TOLERANCE


def fore_aft_reference(wind_speed: float) -> float:
    """Derived TwrBsMyt [kN m]: published thrust on the tilted shaft plus the weight on the deflected top."""
    g = REFERENCES["geometry"]
    tilt = math.radians(g["shaft_tilt"])
    thrust = REFERENCES["thrust"][key(wind_speed)]["value"]  # kN
    apex = abs(g["overhang"]) * math.cos(tilt)
    lever = g["hub_height"] * math.cos(tilt) - apex * math.sin(tilt)
    of = REFERENCES["openfast_8"]
    deflection = of["tower_fa1"] * thrust / REFERENCES["thrust"]["8"]["value"]
    weight = g["tower_top_mass"] * g["gravity"] / 1e3  # kN
    return thrust * lever + weight * (tower_top_mass_centre(g) + deflection)


@pytest.mark.slow
@pytest.mark.parametrize("wind_speed", WIND_SPEEDS)
def test_tower_base_fore_aft_moment_matches_the_static_balance_of_the_published_thrust(ours, wind_speed):
    value = ours[wind_speed]["tower_base_fa_moment"]  # the weight's offset moment W x_cm included
    assert abs(relative_error(value, fore_aft_reference(wind_speed))) <= TOLERANCE


def shaft_torque_reference(wind_speed: float) -> float:
    """Published steady low-speed-shaft torque [kN m].

    8 m/s (region 2): the published electrical power over the generator efficiency, at the rotor
    speed of the published optimal tip-speed ratio, ``Q = P / (η Ω)``, ``Ω = λ* V / R``;
    11.4 m/s (rated): the rated generator torque times the gear ratio.
    """
    rated = REFERENCES["rated"]
    if wind_speed == 8.0:
        speed = rated["optimal_tip_speed_ratio"] * wind_speed / rated["tip_radius"]  # rad/s
        return REFERENCES["power"]["8"]["value"] / rated["generator_efficiency"] / speed
    return rated["generator_torque"] * rated["gear_ratio"] / 1e3


def test_published_torque_at_8_mps_agrees_with_openfasts_trimmed_steady_state():
    """Cross-check of the two sources: OpenFAST's aerodynamic power Q Ω at its trimmed 9.53 rpm
    equals the published electrical power over the generator efficiency to 0.5 % (Cp is flat)."""
    of = REFERENCES["openfast_8"]
    openfast_power = of["generator_torque"] * REFERENCES["rated"]["gear_ratio"] * of["rotor_speed"]  # kW
    published = REFERENCES["power"]["8"]["value"] / REFERENCES["rated"]["generator_efficiency"]
    assert openfast_power == pytest.approx(published, rel=0.005)


def side_to_side_reference(wind_speed: float) -> float:
    """Derived TwrBsMxt [kN m]: the shaft torque's reaction projected on the tower axis, ``Q cos θ``."""
    tilt = math.radians(REFERENCES["geometry"]["shaft_tilt"])
    return shaft_torque_reference(wind_speed) * math.cos(tilt)


@pytest.mark.slow
@pytest.mark.parametrize("wind_speed", WIND_SPEEDS)
def test_tower_base_side_to_side_moment_matches_the_torque_reaction(ours, wind_speed):
    value = ours[wind_speed]["tower_base_ss_moment"]
    assert abs(relative_error(value, side_to_side_reference(wind_speed))) <= TOLERANCE
