"""The NREL 5 MW in the same turbulence box as OpenFAST v5.0.0 (issue 19, tests/data/openfast_reference).

OpenFAST's ``turbulent_8`` read the Mann box of ``dlc wind --turbine nrel_5mw --wind-speed 8 --ti
0.1 --seed 1 --duration 660 --format turbsim`` through InflowWind (DBEMT dynamic inflow, the closest
to dlcrunner's Øye model); here that box is made again with the same command, checked to be the
same wind field OpenFAST read (a fingerprint of its grid, to the file's 16-bit resolution), and
replayed by ``wind.box``, once with each ``tower.mode_shapes`` (the beam's own modes, the default,
and ElastoDyn's polynomial shapes). Over 60–660 s the means and
the 1 Hz damage-equivalent loads (600 equivalent cycles, Wöhler m = 10 for the blade root, 4
otherwise) are compared with OpenFAST's statistics. Held at the issue's targets (3 % for the
means, 5 % for the tower-top displacement, 10 % for the DELs) where dlcrunner meets them; the rest
at today's distance plus a margin, so that they cannot grow unseen (docs/openfast-reference.md
names the causes: the beam's tower modes for the displacement). TwrBsMxt's band at the 1st
side-to-side mode is held against OpenFAST's with ElastoDyn's shapes and damping. YawBrMxp's 3P
to 6P bands, the rotor's yaw moment turned into roll by the shaft tilt, are held against
OpenFAST's (tests/data/openfast_reference/turbulent_8_bands.csv).
"""

import pathlib

import numpy as np
import pandas as pd
import pytest
from click.testing import CliRunner

from dlcrunner.channels import CHANNELS
from dlcrunner.cli import main
from dlcrunner.io.wind_boxes import read_box
from dlcrunner.post.bands import band_amplitudes
from dlcrunner.post.fatigue import damage_equivalent_load

DATA = pathlib.Path(__file__).parents[1] / "data" / "openfast_reference"
FINGERPRINT = DATA / "turbulent_8_box_fingerprint.csv"
RESOLUTION = 5e-4  # [m/s] a few steps of the .bts file's 16-bit scaling of u (±4 m/s)
WINDOW = (60.0, 660.0)
OUTPUT_STEP = 0.02  # [s]
OPENFAST = {c.name: c for c in CHANNELS if c.openfast}

# glossary channel -> (OpenFAST channel of statistics.csv, allowed |Δ mean|, allowed |Δ DEL|)
# (None: not compared); the targets unless marked "today"
LIMITS = {
    "power_electric": ("GenPwr", 0.03, None),
    "thrust": ("RtAeroFxh", 0.03, None),
    "lss_torque": ("RotTorq", 0.03, 0.10),
    "blade1_root_flap_moment": ("RootMyc1", 0.03, 0.10),
    "tower_base_fa_moment": ("TwrBsMyt", 0.03, 0.10),
    # today: mean −0.8 %, DEL −8.9 % with the rotor's yaw moment rolling the top (−1.4 %, −6.4 % before it;
    # +4.5 %, −10.9 % before the elements' coning and the structural twist); ElastoDyn's tower shapes below
    "tower_base_ss_moment": ("TwrBsMxt", 0.03, 0.10),
    # today: mean −0.2 %, DEL −3.1 % since the rotor's yaw moment rolls the top through the shaft tilt (−9.7 %
    # before, its 3P–6P content missing; docs/tower-top-loads.md)
    "tower_top_side_moment": ("YawBrMxp", 0.03, 0.10),
    # today: mean +6.9 % (ElastoDyn's stiffer tower shape; +5.9 % before the bent blades' weight offset)
    "tower_top_fa_displacement": ("TTDspFA", 0.075, 0.10),
}
POLYNOMIAL = {  # with ElastoDyn's tower shapes, where the limit differs from the beam's
    # TwrBsMxt today: mean −0.7 %, DEL +1.4 % since the tower takes ElastoDyn's damping (the tower alone's 1 %,
    # 0.35 % with the top mass); −12.1 % before, its 1st side-to-side band 0.80 of OpenFAST's, now 1.01
    "tower_top_fa_displacement": ("TTDspFA", 0.015, 0.10),  # today: mean +0.8 % (beam +6.9 %)
}
LIMITS_OF = {"beam": LIMITS, "polynomial": LIMITS | POLYNOMIAL}


@pytest.fixture(scope="module")
def box(tmp_path_factory):
    folder = tmp_path_factory.mktemp("box")
    command = ["wind", "--turbine", "nrel_5mw", "--wind-speed", "8", "--ti", "0.1", "--seed", "1",
               "--duration", "660", "--format", "turbsim", "-o", str(folder)]  # fmt: skip
    result = CliRunner().invoke(main, command)
    assert result.exit_code == 0, result.output
    path = folder / "box.bts"
    written = read_box(path, hub_height=90.0, wind_speed=8.0)
    expected = pd.read_csv(FINGERPRINT, comment="#")
    ny, nz = written.u.shape[1:]
    for component in "uvw":
        values = getattr(written, component)[expected["plane"], ny // 2, nz // 2]
        if not np.allclose(values, expected[component], rtol=0.0, atol=RESOLUTION):
            pytest.fail(
                f"dlc wind no longer makes the box OpenFAST read ({component} differs from {FINGERPRINT.name} by up to "
                f"{np.abs(values - expected[component]).max():.3g} m/s): rerun OpenFAST's turbulent_8 on the new box "
                "(tools/openfast_reference.md) and update statistics.csv and the fingerprint"
            )
    return path


@pytest.fixture(scope="module", params=list(LIMITS_OF))
def mode_shapes(request):
    return request.param


@pytest.fixture(scope="module")
def ours(runner, box, mode_shapes):
    overrides = [("wind.box", str(box)), ("plant.n_turbines", 0), ("solver.output_step", OUTPUT_STEP),
                 ("tower.mode_shapes", mode_shapes)]  # fmt: skip
    channels = runner("nrel_5mw", overrides, wind_speed=8.0, ti=0.1, seed=1, duration=WINDOW[1],
                      event_size=0.0).channels  # fmt: skip
    keep = channels["time"] >= WINDOW[0]
    return {name: values[keep] * OPENFAST[name].openfast_scale for name, values in channels.items() if name in LIMITS}


@pytest.fixture(scope="module")
def openfast():
    return pd.read_csv(DATA / "statistics.csv").set_index(["case", "channel"]).xs("turbulent_8")


def _reference(openfast, name, column):
    """OpenFAST's ``column`` for the channel, in the channel's OpenFAST unit (RotTorq: LSShftTq's kN-m)."""
    reference = LIMITS[name][0]
    assert openfast.loc[reference, "unit"] == OPENFAST[name].openfast_unit, name
    return openfast.loc[reference, column]


@pytest.mark.parametrize("name", list(LIMITS))
def test_mean_in_the_same_box_as_openfast(ours, openfast, mode_shapes, name):
    allowed = LIMITS_OF[mode_shapes][name][1]
    assert float(ours[name].mean()) == pytest.approx(_reference(openfast, name, "mean"), rel=allowed)


@pytest.mark.parametrize("name", [name for name, limit in LIMITS.items() if limit[2] is not None])
def test_damage_equivalent_load_in_the_same_box_as_openfast(ours, openfast, mode_shapes, name):
    allowed = LIMITS_OF[mode_shapes][name][2]
    exponent = _reference(openfast, name, "del_wohler_exponent")
    value = damage_equivalent_load(ours[name], exponent, WINDOW[1] - WINDOW[0])
    assert value == pytest.approx(_reference(openfast, name, "del_1hz"), rel=allowed)


# (OpenFAST channel, band of turbulent_8_bands.csv) -> allowed |ratio − 1| of dlcrunner's band amplitude
BAND_LIMITS = {
    # the rotor's yaw moment, turned into roll by the shaft tilt (0.087 of it): today 1.04, 0.97, 1.03 of
    # OpenFAST's with either tower; 0.33, 0.34, 0.21 when the tower top's roll had only the drivetrain's reaction
    ("YawBrMxp", "3P"): 0.15,
    ("YawBrMxp", "3P_to_6P"): 0.15,
    ("YawBrMxp", "6P"): 0.15,
    ("RotTorq", "3P"): 0.15,  # today 1.06: the shaft torque's 3P, the rest of YawBrMxp's, was always there
}
GLOSSARY_OF = {limit[0]: name for name, limit in LIMITS.items()}


def _band(ours, channel, band):
    """dlcrunner's and OpenFAST's amplitude of ``channel`` in ``band`` (turbulent_8_bands.csv), OpenFAST's unit."""
    bands = pd.read_csv(DATA / "turbulent_8_bands.csv", comment="#").set_index(["channel", "band"])
    row = bands.loc[(channel, band)]
    name = GLOSSARY_OF[channel]
    assert row["unit"] == OPENFAST[name].openfast_unit, name
    return band_amplitudes(ours[name], 1.0 / OUTPUT_STEP, [(row["f_low"], row["f_high"])])[0], row["amplitude"]


@pytest.mark.parametrize(("channel", "band"), list(BAND_LIMITS))
def test_band_amplitude_in_the_same_box_as_openfast(ours, mode_shapes, channel, band):
    value, reference = _band(ours, channel, band)
    assert value == pytest.approx(reference, rel=BAND_LIMITS[(channel, band)])


def test_first_side_to_side_band_with_elastodyns_tower(ours, mode_shapes):
    """TwrBsMxt at the 1st side-to-side mode (0.25–0.37 Hz): with ElastoDyn's shapes and damping 1.01 of OpenFAST's
    (0.80 with the loaded tower damped at 1 %); the beam's modes keep the 1 % on the loaded tower (today 0.88)."""
    value, reference = _band(ours, "TwrBsMxt", "tower_ss1")
    allowed = {"polynomial": 0.10, "beam": 0.15}[mode_shapes]
    assert value == pytest.approx(reference, rel=allowed)
