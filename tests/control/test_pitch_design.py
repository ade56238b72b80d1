"""Pitch gains designed from the frozen-wake BEM sensitivities regulate the rotor speed in region 3.

Reference: Jonkman et al. (2009), NREL/TP-500-38060, §7.4: the NREL 5 MW gains from FAST
linearised with a frozen wake, PC_KP = 0.01882681 s and PC_KI = 0.008068634 at 0° pitch,
scheduled by 1/(1 + θ/θ_K) with θ_K = 6.302336° (DISCON PC_KK = 0.1099965 rad).
"""

import math

import numpy as np
import pytest

from dlcrunner.control.pitch import design_pitch_gains
from dlcrunner.control.schedule import pitch_design
from dlcrunner.io.templates import load_turbine


def test_gain_numerators_follow_the_second_order_design():
    # K_P(θ)(−∂P/∂θ) N = 2 J ω_r0 ζ ω_n and K_I(θ)(−∂P/∂θ) N = J ω_r0 ω_n², by hand
    design = design_pitch_gains([12.0, 14.0], [0.05, 0.15], [-2e7, -4e7], 4.0e7, 1.26, 97.0, 0.6, 0.7)
    assert design.proportional_numerator == pytest.approx(2 * 4.0e7 * 1.26 * 0.7 * 0.6 / 97.0)
    assert design.integral_numerator == pytest.approx(4.0e7 * 1.26 * 0.36 / 97.0)
    # a linear sensitivity table gives Jonkman's doubling pitch exactly: -1e7 - 2e8 θ, θ_K = a/b = 0.05
    assert design.fit_doubling_pitch == pytest.approx(0.05)


def test_positive_sensitivity_is_rejected():
    with pytest.raises(ValueError, match="not negative"):
        design_pitch_gains([12.0, 14.0], [0.05, 0.15], [1e6, -4e7], 4.0e7, 1.26, 97.0, 0.6, 0.7)


@pytest.mark.parametrize("pitch_deg", [2.0, 4.0, 8.0, 15.0, 20.0])
def test_5mw_gains_follow_jonkmans_schedule(pitch_deg):
    # the frozen-wake design reproduces the published gains (seen: −14 … +3 %); the equilibrium
    # sensitivity of the steady tables gave 2.6× the published K_P at 2° and a limit cycle near rated
    design = pitch_design(load_turbine("nrel_5mw"))
    pitch = math.radians(pitch_deg)
    sensitivity = np.interp(pitch, design.pitch, design.sensitivity)
    schedule = 1.0 / (1.0 + pitch / math.radians(6.302336))
    assert design.proportional_numerator / -sensitivity == pytest.approx(0.01882681 * schedule, rel=0.2)
    assert design.integral_numerator / -sensitivity == pytest.approx(0.008068634 * schedule, rel=0.2)


@pytest.mark.parametrize("turbine", ["nrel_5mw", "windpact_1.5mw"])
def test_sensitivity_is_negative_and_grows_with_pitch(turbine):
    design = pitch_design(load_turbine(turbine))
    assert np.all(design.sensitivity < 0.0)
    assert design.sensitivity[-1] < 3.0 * design.sensitivity[0]


@pytest.mark.parametrize("turbine", ["nrel_5mw", "windpact_1.5mw"])
def test_speed_is_regulated_in_turbulent_region3(runner, turbine):
    model = load_turbine(turbine)
    result = runner(turbine=turbine, wind_speed=18.0, ti=0.12, seed=2, duration=300.0, gearbox="2dof")
    c = result.channels
    steady = c["time"] > 30.0
    reference = model.pitch_reference_speed * 30.0 / np.pi
    error = c["generator_speed"][steady] / reference - 1.0
    assert abs(error.mean()) < 0.005
    # seen: std 2.3 % (5 MW), 4.7 % (WindPACT, lighter rotor); max 7.6 % and 15.6 % (std 3.9 %, max 10 %
    # on the WindPACT before the Mann box carried its spectrum up to 1.7 Hz: faster gusts than the pitch follows)
    assert error.std() < 0.05
    assert np.abs(error).max() < 0.18
    assert c["pitch"][steady].min() > model.control.min_pitch + 1.0  # regulating, not saturated
