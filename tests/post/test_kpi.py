"""Frequency-support figures on signals with known extrema."""

import numpy as np
import pytest

from dlcrunner.post.kpi import frequency_response, refined_minimum, support_figures, windowed_rocof


def test_parabolic_refinement_finds_an_off_grid_minimum():
    time = np.arange(0.0, 10.0, 0.1)
    values = (time - 3.337) ** 2 + 1.5
    t, v = refined_minimum(time, values)
    assert t == pytest.approx(3.337, abs=1e-9) and v == pytest.approx(1.5, abs=1e-9)


def test_frequency_response_of_an_exponential_dip():
    time = np.arange(0.0, 100.0, 0.01)
    after = np.clip(time - 20.0, 0.0, None)
    frequency = 50.0 - 0.3 * (1.0 - np.exp(-after / 2.0)) + 0.2 * (1.0 - np.exp(-after / 4.0))
    response = frequency_response(time, frequency, 20.0, 50.0)
    # analytic: d/dt = 0.15 e^{-t/2} - 0.05 e^{-t/4} = 0 at t = 4 ln 3
    assert response.nadir_time == pytest.approx(4.0 * np.log(3.0), rel=1e-4)
    assert response.max_rocof == pytest.approx(-0.1, rel=5e-3)  # first-difference error O(h)
    assert response.final_deviation == pytest.approx(-0.1, abs=1e-6)


@pytest.fixture
def event_run():
    """A run with an event at 20 s, 0.25 s steps, every channel piecewise linear or parabolic on the samples.

    Turbine power [kW]: 1000 before; a short dip to 900 at 20.5 s, the support peak 1200 at 22 s, back
    to 1000 at 24 s, the recovery dip to 950 at 30 s, 1000 again from 40 s. Plant power [MW]: 100, a
    triangle of +6 MW from 20 to 26 s (top at 23 s). Frequency [Hz]: 50, then 49.5 + 0.02 (t − 25)² from
    20 to 28 s, 49.68 after. Rotor speed [rpm]: 12, down to 11.4 at 30 s, back to 12 at 40 s.
    """
    time = np.arange(0, 241) * 0.25
    parabola = 49.5 + 0.02 * (time - 25.0) ** 2
    frequency = np.where(time < 20.0, 50.0, np.where(time <= 28.0, parabola, 49.68))
    turbine = np.interp(time, [0, 20, 20.5, 21, 22, 24, 30, 40, 60], [1e3, 1e3, 900, 1e3, 1200, 1e3, 950, 1e3, 1e3])
    plant = np.interp(time, [0, 20, 23, 26, 60], [100.0, 100.0, 106.0, 100.0, 100.0])
    rotor = np.interp(time, [0, 20, 30, 40, 60], [12.0, 12.0, 11.4, 12.0, 12.0])
    return support_figures(time, frequency, plant, turbine, rotor, 20.0, 50.0)


def test_recovery_dip_is_searched_after_the_support_peak(event_run):
    # the 900 kW dip at 20.5 s comes before the peak at 22 s: the recovery dip is 950 − 1000 kW
    assert event_run["recovery_power_dip"] == pytest.approx(-50.0, abs=1e-9)


def test_energy_delivered_is_the_plant_energy_above_its_pre_event_power(event_run):
    # triangle of 6 s base and 6 MW height: 18 MJ = 18 / 3600 MWh (the 100 MW before the event are not counted)
    assert event_run["energy_delivered"] == pytest.approx(18.0 / 3600.0, rel=1e-9)


def test_support_figures_of_a_parabolic_frequency_dip(event_run):
    assert event_run["frequency_nadir"] == pytest.approx(49.5, abs=1e-9)  # a parabola is refined exactly
    assert event_run["nadir_time"] == pytest.approx(5.0, abs=1e-9)
    # steepest first difference: the first step after the event, 0.04 (20.125 − 25) Hz/s
    assert event_run["max_rocof"] == pytest.approx(-0.195, abs=1e-9)
    assert event_run["steady_state_deviation"] == pytest.approx(-0.32, abs=1e-9)
    assert event_run["min_rotor_speed"] == pytest.approx(11.4, abs=1e-12)


def test_rocof_over_500_ms_of_an_exponential_dip():
    time = np.arange(0.0, 100.0, 0.01)
    after = np.clip(time - 20.0, 0.0, None)
    frequency = 50.0 - 0.3 * (1.0 - np.exp(-after / 2.0)) + 0.2 * (1.0 - np.exp(-after / 4.0))
    # the slope falls in magnitude from the event on, so the first window is the steepest:
    # (−0.3 (1 − e^{−0.25}) + 0.2 (1 − e^{−0.125})) / 0.5 = −0.0857182 Hz/s, against −0.1 at the instant
    expected = (-0.3 * (1.0 - np.exp(-0.25)) + 0.2 * (1.0 - np.exp(-0.125))) / 0.5
    assert windowed_rocof(time, frequency, 20.0) == pytest.approx(expected, rel=1e-9)
    assert windowed_rocof(time, frequency, 20.0, window=1.0) == pytest.approx(
        -0.3 * (1.0 - np.exp(-0.5)) + 0.2 * (1.0 - np.exp(-0.25)), rel=1e-9
    )


def test_support_figures_carry_the_500_ms_rocof(event_run):
    # (f(20.5) − f(20)) / 0.5 = 0.02 (4.5² − 5²) / 0.5 on the parabola
    assert event_run["rocof_500ms"] == pytest.approx(-0.19, abs=1e-9)
    assert list(event_run)[-1] == "rocof_500ms"
