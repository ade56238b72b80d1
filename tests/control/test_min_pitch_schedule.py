"""The below-rated minimum-pitch schedule (control.min_pitch_wind_speeds / min_pitch_schedule).

The template gives the lowest pitch against the wind speed (as ROSCO's PS_WindSpeeds/PS_BldPitchMin);
the controller follows it by the torque law's demand, which rises with the wind speed below rated.
Evidence: the steady point at each scheduled wind speed has exactly the scheduled pitch (the
wind-speed and torque forms of the schedule agree), the kernel's interpolation equals np.interp, a
pitch held up by the schedule does not switch the torque law to region 3, the C_P-maximising
design is a maximum of the independent BEM, and bad schedules are refused naming the key.
"""

import math

import numpy as np
import pytest

from dlcrunner.aero.blade_rotor import turbine_blade_aerodynamics
from dlcrunner.aero.coefficients import rotor_coefficients
from dlcrunner.config import Turbine
from dlcrunner.control.operating_curve import max_power_pitch, min_pitch_torques, steady_point
from dlcrunner.control.pitch import scheduled_min_pitch
from dlcrunner.control.schedule import pitch_controller
from dlcrunner.control.torque import torque_demand, torque_law_from_control
from dlcrunner.errors import InputError
from dlcrunner.io.templates import load_turbine, read_template, resolve_template


@pytest.fixture(scope="module")
def iea():
    return load_turbine("iea_3.4mw")


def test_steady_pitch_at_each_scheduled_wind_speed_is_the_scheduled_pitch(iea):
    c = iea.control
    assert len(c.min_pitch_wind_speeds) == 9  # region 1.5, then the 1 deg of region 2 to the 0 deg rated knee
    for wind_speed, pitch in zip(c.min_pitch_wind_speeds, c.min_pitch_schedule, strict=True):
        point = steady_point(iea, wind_speed)
        assert point.region == ("1.5" if wind_speed < 6.0 else "2")
        assert math.degrees(point.pitch) == pytest.approx(pitch, abs=1e-9)


def test_torques_increase_and_region_three_keeps_the_last_value(iea):
    torques, pitches = min_pitch_torques(iea)
    assert np.all(np.diff(torques) > 0.0)
    np.testing.assert_allclose(np.degrees(pitches), iea.control.min_pitch_schedule, rtol=1e-12)
    # between two scheduled wind speeds the pitch lies between their values
    point = steady_point(iea, 3.8)
    assert iea.control.min_pitch_schedule[2] < math.degrees(point.pitch) < iea.control.min_pitch_schedule[1]
    assert math.degrees(steady_point(iea, 8.0).pitch) == pytest.approx(1.0, abs=1e-12)  # region 2: min_pitch


def test_kernel_interpolation_equals_numpy(iea):
    controller = pitch_controller(iea)
    torques, pitches = controller.min_pitch_torque, controller.min_pitch_values
    for torque in np.linspace(-100.0, 1.2 * torques[-1], 57):
        assert scheduled_min_pitch(torque, controller) == np.interp(torque, torques, pitches)


def test_scheduled_pitch_is_not_region_three(iea):
    """At 3 m/s the schedule holds 3.96 deg, above min_pitch + 1 deg; the law stays on its speed ramp."""
    law = torque_law_from_control(iea.control, iea.pitch_reference_speed)
    speed = 0.5 * (law.region15_speed + law.region2_speed)
    raised = math.radians(3.96 - iea.control.min_pitch)
    ramp = torque_demand(speed, math.radians(iea.control.min_pitch), law)
    assert torque_demand(speed, math.radians(3.96), law, raised) == ramp
    region3 = law.rated_power / speed if law.constant_power > 0.5 else law.rated_torque
    assert torque_demand(speed, math.radians(3.96), law) == region3 != ramp  # without the raise: region 3


def test_design_is_the_maximum_of_the_bem_power_coefficient(iea):
    rotor_speed = iea.control.region2_generator_speed * math.pi / 30.0 / iea.drivetrain.gear_ratio
    wind_speeds = [3.0, 4.5]
    design = max_power_pitch(iea, wind_speeds, rotor_speed)
    blade = turbine_blade_aerodynamics(iea)
    for wind_speed, pitch in zip(wind_speeds, design, strict=True):
        tsr = rotor_speed * iea.rotor.tip_radius / wind_speed
        grid = np.radians(pitch + np.array([-0.3, 0.0, 0.3]))
        cp = rotor_coefficients(blade, np.array([tsr, tsr + 1e-3]), grid).power[0]
        assert cp[1] > cp[0] and cp[1] > cp[2]


def test_bundled_schedule_is_the_design(iea):
    """The iea_3.4mw region-1½ values are max_power_pitch at 6.9 rpm, held at the 1 deg fine pitch (its provenance)."""
    c = iea.control
    rotor_speed = c.region2_generator_speed * math.pi / 30.0 / iea.drivetrain.gear_ratio
    design = np.maximum(max_power_pitch(iea, c.min_pitch_wind_speeds[:7], rotor_speed), 1.0)
    np.testing.assert_allclose(c.min_pitch_schedule[:7], design, atol=6e-4)
    assert c.min_pitch_schedule[7:] == (1.0, 0.0)  # the table's region 2 and its rated knee


def without_schedule_error(**control):
    data = read_template(resolve_template("iea_3.4mw"))
    data["control"].update(control)
    with pytest.raises(InputError) as error:
        min_pitch_torques(Turbine.from_dict(data, source="t.toml"))
    return str(error.value)


@pytest.mark.parametrize(
    ("control", "key", "text"),
    [
        ({"min_pitch_schedule": [3.0, 2.0]}, "control.min_pitch_schedule", "2 values for 9"),
        (
            {"min_pitch_wind_speeds": [3.0, 3.0, 4, 4.5, 5, 5.3, 5.7, 9.5, 9.8]},
            "control.min_pitch_wind_speeds",
            "increase",
        ),
        ({"min_pitch_schedule": [3, 2, 2, 2, 2, 2, 1, 1, -0.5]}, "control.min_pitch_schedule", "at least min_pitch"),
    ],
)
def test_bad_schedule_is_refused_naming_the_key(control, key, text):
    message = without_schedule_error(**control)
    assert key in message and text in message


def test_schedule_above_rated_is_refused():
    message = without_schedule_error(min_pitch_wind_speeds=[3.0, 3.5, 4.0, 4.5, 5.0, 5.4, 5.7, 9.5, 15.0])
    assert "control.min_pitch_wind_speeds" in message and "above rated" in message


@pytest.mark.parametrize("wind_speed", [3.5, 4.5])
def test_time_loop_holds_the_scheduled_pitch(runner, iea, wind_speed):
    """Started at the steady point, 60 s of steady wind keep its pitch and speed: the kernel follows the schedule
    (without it the PI's lower limit would pull the pitch to the 1 deg fine pitch within seconds)."""
    point = steady_point(iea, wind_speed)
    channels = runner("iea_3.4mw", [("wind.shear_exponent", 0.0)], wind_speed=wind_speed, ti=0.0, duration=60.0,
                      event_size=0.0).channels  # fmt: skip
    late = channels["time"] >= 30.0
    pitch = channels["pitch"][late]  # [deg]
    assert pitch.mean() == pytest.approx(math.degrees(point.pitch), abs=0.05)
    assert pitch.min() > 2.0  # above the 1 deg fine pitch
    assert channels["rotor_speed"][late].mean() == pytest.approx(point.rotor_speed * 30.0 / math.pi, rel=0.005)
