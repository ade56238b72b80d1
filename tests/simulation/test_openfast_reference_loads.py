"""The NREL 5 MW's steady loads against OpenFAST v5.0.0 (tests/data/openfast_reference, issue 19).

Steady 8 and 13 m/s, no shear, tower influence (potential flow) on, the mean over the last 60 s of a
120 s run against OpenFAST's statistics over whole revolutions of its settled run, with each setting
of ``tower.mode_shapes``: the beam's own modes (the default) and ElastoDyn's polynomial shapes. What
this model gets within the issue's 3 % is held here at 3 % with both. The tower-top displacement is
within the issue's 5 % with ElastoDyn's shapes (+1.3 % at 8 m/s, +0.2 % at 13 m/s, held at 2 %);
with the beam's it is +7.0 % / +6.0 %, held at 7.5 % (ElastoDyn's fitted tower shape is 5.4 % stiffer
than the beam, tests/structure/test_tower_shapes.py). TwrBsMxt is within 3 % at 13 m/s since the skewed-wake
model (``aero.skewed_wake``, +1.2 kN of lateral force; it was +4.9 %), and held at its +3.0 % plus a
margin at 8 m/s (+3.9 % before the elements took the inflow normal to the coned, bent blade), where
the rest of OpenFAST's lateral force comes from its structurally twisted flap modes under the weight
(docs/openfast-reference.md, tests/simulation/test_openfast_lateral_force.py). The tower-base fore-aft std, within
the issue's 2× since the blades' flap modes are coupled to the tower top's tilt
(structure.blade_tower), is held at today's ratio to OpenFAST's ± 8 %.
"""

import functools
import pathlib
from typing import NamedTuple

import pandas as pd
import pytest

REFERENCE = pathlib.Path(__file__).parents[1] / "data" / "openfast_reference" / "statistics.csv"
# dlcrunner channel -> (OpenFAST channel, factor to dlcrunner's unit)
CHANNELS = {
    "thrust": ("RtAeroFxh", 1e-3),  # aerodynamic thrust: AeroDyn's, not ElastoDyn's RotThrust (+ rotor weight)
    "lss_torque": ("RotTorq", 1.0),
    "blade1_root_flap_moment": ("RootMyc1", 1.0),  # −7.4 % before the precone's, the weight's, the deflection's terms
    "tower_base_fa_moment": ("TwrBsMyt", 1.0),
    "tower_top_side_moment": ("YawBrMxp", 1.0),
    "tower_top_fa_force": ("YawBrFxp", 1.0),
    "tower_top_axial_force": ("YawBrFzp", 1.0),
}
WITHIN = 0.03


@pytest.fixture(scope="module")
def reference():
    return pd.read_csv(REFERENCE).set_index(["case", "channel"])


@functools.cache  # one run per case and setting for the whole module
def steady_means(runner, wind_speed, mode_shapes):
    overrides = [("wind.shear_exponent", 0.0), ("plant.n_turbines", 0), ("solver.output_step", 0.02),
                 ("tower.mode_shapes", mode_shapes)]  # fmt: skip
    c = runner("nrel_5mw", overrides, wind_speed=wind_speed, ti=0.0, duration=120.0, event_size=0.0).channels
    keep = c["time"] >= 60.0
    means = {name: float(values[keep].mean()) for name, values in c.items()}
    return means | {f"std {name}": float(values[keep].std()) for name, values in c.items()}


class Case(NamedTuple):
    ours: dict
    openfast: pd.DataFrame
    mode_shapes: str


CASES = [(v, name, shapes) for shapes in ("beam", "polynomial") for v, name in ((8.0, "steady_8"), (13.0, "steady_13"))]


@pytest.fixture(scope="module", params=CASES, ids=[f"{v:g} m/s, {shapes}" for v, _, shapes in CASES])
def case(request, runner, reference):
    wind_speed, name, shapes = request.param
    return Case(steady_means(runner, wind_speed, shapes), reference.xs(name), shapes)


@pytest.mark.parametrize("channel", list(CHANNELS))
def test_mean_load_within_three_percent_of_openfast(case, channel):
    ours, openfast, _ = case
    name, factor = CHANNELS[channel]
    expected = openfast.loc[name, "mean"] * factor
    assert ours[channel] == pytest.approx(expected, rel=WITHIN)


# today: +7.0 / +6.0 % and +1.3 / +0.2 % at 8 / 13 m/s since the bent blades' weight offset tilts the top
# (+0.18 MN m at 8 m/s; +6.2 / +5.4 % and +0.6 / −0.3 % before it)
TOWER_TOP_FA_DISPLACEMENT = {"beam": 0.075, "polynomial": 0.02}


def test_tower_top_fore_aft_displacement_against_openfast(case):
    ours, openfast, shapes = case
    allowed = TOWER_TOP_FA_DISPLACEMENT[shapes]
    assert ours["tower_top_fa_displacement"] == pytest.approx(openfast.loc["TTDspFA", "mean"], rel=allowed)


def test_elastodyns_tower_shapes_bring_the_displacement_within_the_issues_five_percent(runner, reference):
    # the beam's modes are outside the target at 8 m/s, ElastoDyn's shapes within: the tower as stiff as OpenFAST's
    openfast = reference.xs("steady_8").loc["TTDspFA", "mean"]
    beam, polynomial = (steady_means(runner, 8.0, shapes)["tower_top_fa_displacement"] / openfast - 1.0
                        for shapes in ("beam", "polynomial"))  # fmt: skip
    assert beam > 0.05 > abs(polynomial)
    assert beam - polynomial == pytest.approx(0.055, abs=0.005)  # the shapes' 5.4 % stiffer top


def test_tower_top_tilt_moment_has_openfasts_sign_and_size(case):
    # the rotor-nacelle assembly's weight 0.405 m upwind of the yaw axis (−1.39 MN m) outweighs the thrust's
    # arm: YawBrMyp is negative at 8 and 13 m/s, as in OpenFAST (it was +974 and +1270 kN m as N T_em's twin)
    ours, openfast, _ = case
    expected = openfast.loc["YawBrMyp", "mean"]
    assert ours["tower_top_fa_moment"] < 0.0
    # kN m, of a 1.39 MN m weight moment: today −640 / −374 (beam) and −643 / −378 (polynomial) against −660 /
    # −412 kN m at 8 / 13 m/s since the bent blades' weight offset (+0.18 MN m) is in the top's tilt moment;
    # −827 / −586 before it (docs/tower-top-loads.md)
    assert ours["tower_top_fa_moment"] == pytest.approx(expected, abs=60.0)


# today −1.75 % (beam) / −1.67 % (polynomial) at 8 m/s, −0.35 / −0.30 % at 13 m/s, with the elements' coning,
# the blades' structural twist and the rotor's yaw moment in the top's roll (−2.0 / −0.01 % before the yaw;
# +4.0 / +2.7 % before the coning and the twist)
TOWER_BASE_SIDE = {8.0: 0.03, 13.0: 0.03}


def test_tower_base_side_to_side_moment_against_openfast(case):
    ours, openfast, _ = case
    allowed = TOWER_BASE_SIDE[round(ours["wind_speed"])]  # the steady case's wind [m/s]
    assert ours["tower_base_ss_moment"] == pytest.approx(openfast.loc["TwrBsMxt", "mean"], rel=allowed)


# the tower-base fore-aft std against OpenFAST's, the (lowest, highest) ratio allowed: today 0.92 at
# 13 m/s (131 against 142 kN m; 2.8x before the flap modes were coupled to the top's tilt, 7.6x before
# the rotor saw the top's rotation) and 0.81 at 8 m/s (124 against 154 kN m; it was 1.5x); with ElastoDyn's
# tower shapes 1.08 and 1.05 since they take ElastoDyn's damping (0.35 % for the 1st modes; 1.02 and 1.01 at 1 %;
# 1.04 and 1.05 over 340-400 s of 400 s, OpenFAST's window: the settling's transient decays more slowly)
TOWER_BASE_FA_STD = {
    "beam": {8.0: (0.74, 0.88), 13.0: (0.85, 1.0)},
    "polynomial": {8.0: (0.97, 1.13), 13.0: (0.99, 1.16)},
}


def test_tower_base_fore_aft_std_against_openfast(case):
    ours, openfast, shapes = case
    low, high = TOWER_BASE_FA_STD[shapes][round(ours["wind_speed"])]
    ratio = ours["std tower_base_fa_moment"] / openfast.loc["TwrBsMyt", "std"]
    assert low < ratio < high, ratio
