"""The NREL 5 MW steady operating curve against the published figures.

Reference: Jonkman et al. (2009), NREL/TP-500-38060: peak power coefficient 0.482 at TSR 7.55
and 0° pitch (§7.1); rated 11.4 m/s at 12.1 rpm (Table 1-1); steady pitch at 25 m/s 23.47°
(Fig. 7-? / Table of §7.4 operating points, about 23°); rated power 5 MW electrical.
"""

import math

import numpy as np
import pytest

from dlcrunner.control.operating_curve import steady_point
from dlcrunner.io.templates import load_turbine


@pytest.fixture(scope="module")
def curve():
    turbine = load_turbine("nrel_5mw")
    speeds = np.round(np.arange(3.0, 25.0 + 1e-9, 0.1), 2)
    return turbine, {float(v): steady_point(turbine, float(v)) for v in speeds}


def test_peak_power_coefficient_near_published(curve):
    _, points = curve
    best = max(points.values(), key=lambda p: p.power_coefficient)
    assert best.power_coefficient == pytest.approx(0.482, abs=0.015)
    assert best.tip_speed_ratio == pytest.approx(7.55, abs=0.5)
    assert best.pitch == 0.0


def test_rated_wind_speed_and_rotor_speed(curve):
    _, points = curve
    rated = min(v for v, p in points.items() if p.region == "3")
    assert rated == pytest.approx(11.4, abs=0.35)
    assert points[rated].rotor_speed * 30.0 / math.pi == pytest.approx(12.1, abs=0.01)


def test_rated_electrical_power_is_5_mw(curve):
    turbine, points = curve
    assert points[15.0].aero_power * turbine.generator.efficiency == pytest.approx(5.0e6, rel=1e-3)


def test_pitch_rises_smoothly_to_about_23_degrees(curve):
    _, points = curve
    region3 = [p for p in points.values() if p.region == "3"]
    pitch = np.degrees([p.pitch for p in region3])
    assert pitch[-1] == pytest.approx(23.47, abs=1.0)
    assert np.all(np.diff(pitch) > 0.0)
    # smooth: no jump larger than a few times the mean increment per 0.1 m/s
    assert np.max(np.diff(pitch)) < 4.0 * np.mean(np.diff(pitch)) + 0.5
