"""The rotor's mean lateral aerodynamic force against OpenFAST v5.0.0, one setting changed at a time (issue 19).

NREL 5 MW, steady 8 m/s without shear: OpenFAST's `RtAeroFyh`, `RtAeroFzh` turned back by the azimuth
(`tests/data/openfast_reference/lateral_force_8.csv`, 150 s runs of the `steady_8` deck, the whole
revolutions of the last 60 s) against dlcrunner's rotor lateral force over 60–120 s of a 120 s run.
This force (about 1 kN) is what the tower-base side-to-side moment carries over the hub height
(87.6 m: 0.1 kN is 9 kN·m, 0.5 % of TwrBsMxt). On the rigid rotor (OpenFAST's blade DOFs off,
dlcrunner's ``blade.flexible = false``) it agrees within 0.1 kN with the skew model on and off,
without the tower's influence, without precone and without tilt, since each element takes the
inflow normal to its coned blade: before, it was 0.92 against 0.40 kN, −0.34 against −0.82 kN
without the skew, 1.24 against 0.70 kN without the tower (tests/aero/test_element_coning.py). With
flexible blades dlcrunner, whose modes carry no structural twist, is held against OpenFAST with
``StrcTwst`` = 0 (1.19 against 1.10 kN); OpenFAST's own deck gives 1.63 kN, the twist's +0.54 kN.
"""

import functools
import pathlib

import numpy as np
import pandas as pd
import pytest

from dlcrunner.aero.blade_rotor import LOAD_LATERAL
from dlcrunner.channels import CHANNEL_LAYOUT
from dlcrunner.config import SimulationCase
from dlcrunner.io.templates import load_turbine
from dlcrunner.simulation.recording import record_layout
from dlcrunner.simulation.run import run_kernel_recording
from dlcrunner.simulation.setup import kernel_inputs

REFERENCE = pathlib.Path(__file__).parents[1] / "data" / "openfast_reference" / "lateral_force_8.csv"
RIGID = (("blade.flexible", False),)
# OpenFAST case -> dlcrunner's settings, and the agreement held [kN]
CASES = {
    "rigid": (RIGID, 0.1),
    "rsk0": ((*RIGID, ("aero.skewed_wake", "none")), 0.1),
    "rnotwr": ((*RIGID, ("aero.tower_shadow", False)), 0.1),
    "rcone0": ((*RIGID, ("rotor.precone", 0.0)), 0.1),
    "tilt0rigid": ((*RIGID, ("rotor.shaft_tilt", 0.0)), 0.1),
    "tw0": ((("blade.structural_twist", ()),), 0.15),  # flexible, untwisted: OpenFAST with StrcTwst = 0
}


@functools.cache
def lateral_force(settings):
    """dlcrunner's mean rotor lateral aerodynamic force [kN] over 60–120 s at 8 m/s."""
    overrides = [("wind.shear_exponent", 0.0), ("plant.n_turbines", 0), ("solver.output_step", 0.02), *settings]
    turbine = load_turbine("nrel_5mw", overrides)
    inputs = kernel_inputs(turbine, SimulationCase(wind_speed=8.0, ti=0.0, duration=120.0, event_size=0.0))
    output, _, code, failed_step, record = run_kernel_recording(inputs)
    assert code == 0, (code, failed_step)
    state, models = inputs.initial_state, inputs.models
    layout = record_layout(state.drivetrain.shape[1], state.tower.shape[1], state.blades.shape[1], models.rotor.n_loads)
    keep = output[:, CHANNEL_LAYOUT.time] >= 60.0
    return float(np.mean(record[keep, layout.loads][:, LOAD_LATERAL])) / 1e3


@pytest.fixture(scope="module")
def openfast():
    return pd.read_csv(REFERENCE).set_index("case")["rotor_lateral_force"]


@pytest.mark.parametrize("case", list(CASES))
def test_rotor_lateral_force_against_openfast(case, openfast):
    settings, within = CASES[case]
    assert lateral_force(settings) == pytest.approx(openfast[case], abs=within)


def test_the_structural_twists_share_of_the_flexible_rotors_force(openfast):
    # OpenFAST's own deck less its StrcTwst = 0 run: +0.54 kN. dlcrunner's twisted modes (blade.structural_twist,
    # on in the template) less its untwisted run: today +0.98 kN (2.17 against 1.19 kN; OpenFAST's deck 1.63 kN),
    # 1.8x OpenFAST's share: with the elements' coning the twist's larger 1P flap motion also tilts the elements
    # (the twist alone, before the coning, gave +0.3 kN); the same +0.97 … +0.99 kN with the skew, the tilt or
    # the precone off, so no product with them; held here so that it cannot grow unseen, not explained:
    # docs/openfast-reference.md, "Coning and twist together"
    twist = openfast["r8"] - openfast["tw0"]
    ours = lateral_force(()) - lateral_force(CASES["tw0"][0])
    assert ours > 0.0
    assert ours == pytest.approx(twist, abs=0.5)
