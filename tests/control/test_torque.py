"""The torque–speed law: continuity between regions and the published 5 MW constants."""

import math

import numpy as np
import pytest

from dlcrunner.control.torque import limit_torque, torque_demand, torque_law_from_control
from dlcrunner.io.templates import load_turbine


@pytest.fixture(scope="module")
def law_5mw():
    turbine = load_turbine("nrel_5mw")
    return torque_law_from_control(turbine.control, turbine.pitch_reference_speed)


def test_law_is_continuous_across_regions(law_5mw):
    law = law_5mw
    for boundary in (law.region15_speed, law.region2_speed, law.transition_speed, law.rated_speed):
        below = torque_demand(boundary * (1 - 1e-9), 0.0, law)
        above = torque_demand(boundary * (1 + 1e-9), 0.0, law)
        assert above == pytest.approx(below, rel=1e-6, abs=1e-6 * law.rated_torque)


def test_region25_line_reaches_region3_power_at_rated_speed(law_5mw):
    # DISCON: the line ends at VS_RtPwr/VS_RtGnSp = 5296610 W / 121.6805 rad/s, not at the rated
    # torque VS_RtPwr/PC_RefSpd (that step of 1 % at rated speed was a relay in the speed loop)
    law = law_5mw
    assert torque_demand(law.rated_speed * (1 - 1e-12), 0.0, law) == pytest.approx(5296610.0 / 121.6805, rel=1e-5)


def test_constant_torque_region3_line_ends_at_rated_torque():
    control = load_turbine("windpact_1.5mw").control
    law = torque_law_from_control(control, 1.01 * control.rated_generator_speed * math.pi / 30.0)
    assert torque_demand(law.rated_speed * (1 - 1e-12), 0.0, law) == pytest.approx(law.rated_torque, rel=1e-9)
    assert torque_demand(law.rated_speed * (1 + 1e-12), 0.0, law) == pytest.approx(law.rated_torque, rel=1e-9)


def test_jonkman_5mw_region25_constants(law_5mw):
    # Jonkman et al. 2009 (DISCON): VS_SySp = VS_RtGnSp/(1 + 0.01 VS_SlPc) = 121.6805/1.1 rad/s
    assert law_5mw.synchronous_speed == pytest.approx(121.6805 / 1.1, rel=1e-5)
    # VS_Slope25 = (VS_RtPwr/VS_RtGnSp)/(VS_RtGnSp − VS_SySp)
    assert law_5mw.region25_slope == pytest.approx((5296610.0 / 121.6805) / (121.6805 - 121.6805 / 1.1), rel=1e-5)


def test_region2_is_k_omega_squared(law_5mw):
    w = 0.5 * (law_5mw.region2_speed + law_5mw.transition_speed)
    assert torque_demand(w, 0.0, law_5mw) == pytest.approx(2.332287 * w * w, rel=1e-6)


def test_region3_holds_constant_power(law_5mw):
    for w in (law_5mw.rated_speed, 1.05 * law_5mw.rated_speed):
        assert torque_demand(w, math.radians(5.0), law_5mw) * w == pytest.approx(law_5mw.rated_power, rel=1e-12)


def test_rate_limit_bounds_the_change_per_step(law_5mw):
    limited = limit_torque(40000.0, 30000.0, 0.01, law_5mw)
    assert limited == pytest.approx(30000.0 + 15000.0 * 0.01)
    assert np.isclose(limit_torque(-5.0, 0.0, 0.01, law_5mw), 0.0)


def test_region3_is_forced_one_degree_above_the_minimum_pitch(law_5mw):
    # DISCON (Jonkman et al. 2009): VS_Rgn3MP = 0.01745329 rad = 1 deg above the minimum pitch (0 deg for the
    # 5 MW). Issue 23: written as radians(min) + 1 (1 rad), the torque below rated fell by 28 % unnoticed
    control = load_turbine("nrel_5mw").control
    assert law_5mw.region3_min_pitch == pytest.approx(math.radians(control.min_pitch) + 0.01745329, abs=1e-8)
    w = 0.999 * law_5mw.rated_speed  # just below rated: on the region-2½ line unless the pitch forces region 3
    line = law_5mw.region25_slope * (w - law_5mw.synchronous_speed)
    below = math.radians(control.min_pitch + 0.5)
    above = math.radians(control.min_pitch + 1.5)
    assert torque_demand(w, below, law_5mw) == pytest.approx(line, rel=1e-12)
    assert torque_demand(w, above, law_5mw) == pytest.approx(law_5mw.rated_power / w, rel=1e-12)
