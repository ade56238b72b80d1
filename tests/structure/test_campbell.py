"""Campbell diagram: the operating curve's rotor speeds and the modes' frequencies along it."""

import math

import numpy as np
import pytest

from dlcrunner.control.operating_curve import steady_point
from dlcrunner.io.templates import load_turbine
from dlcrunner.structure.campbell import campbell_diagram, operating_rotor_speeds
from dlcrunner.structure.system_modes import system_modes


@pytest.fixture(scope="module")
def windpact():
    return load_turbine("windpact_1.5mw")


def test_operating_speeds_run_from_cut_in_to_the_first_rated_point(windpact):
    winds, speeds = operating_rotor_speeds(windpact, wind_step=2.0)
    assert winds[0] == windpact.control.cut_in_wind_speed
    regions = [steady_point(windpact, float(v)).region for v in winds]
    assert regions[-1] == "3" and set(regions[:-1]) <= {"1.5", "2", "2.5"}  # below rated: the torque law's segments
    assert np.all(np.diff(speeds) >= 0.0)


def test_a_non_positive_wind_step_is_refused(windpact):
    with pytest.raises(ValueError, match="wind step"):
        operating_rotor_speeds(windpact, wind_step=-1.0)


def test_diagram_columns_are_the_system_modes_at_each_speed(windpact):
    speeds = np.array([0.5, 2.0])
    diagram = campbell_diagram(windpact, [5.0, 10.0], speeds, locked_generator=True)
    assert diagram.harmonic(3) == pytest.approx(3 * speeds / (2 * math.pi))
    for i, omega in enumerate(speeds):
        direct = {m.name: m.frequency for m in system_modes(windpact, float(omega), locked_generator=True)}
        for j, name in enumerate(diagram.names):
            assert diagram.frequency[i, j] == pytest.approx(direct.get(name, np.nan), nan_ok=True)
    means = np.nanmean(diagram.frequency, axis=0)
    assert list(means) == sorted(means)


def test_the_baseline_diagram_is_the_diagram_along_the_operating_curve_and_comes_from_disk_the_second_time(
    windpact, tmp_path, monkeypatch
):
    from dlcrunner.structure import campbell

    monkeypatch.setenv("DLCRUNNER_CACHE_DIR", str(tmp_path))  # a cold cache of its own
    campbell._baseline_diagram.cache_clear()
    winds, speeds = operating_rotor_speeds(windpact)
    direct = campbell_diagram(windpact, winds, speeds, gearbox="rigid")
    first = campbell.baseline_campbell_diagram(windpact, "rigid")
    assert first.names == direct.names
    for name in ("wind_speed", "rotor_speed", "frequency"):
        np.testing.assert_array_equal(getattr(first, name), getattr(direct, name))

    campbell._baseline_diagram.cache_clear()  # a fresh process: memory empty, disk warm
    monkeypatch.setattr(campbell, "campbell_diagram", lambda *a, **k: pytest.fail("solved again"))
    second = campbell.baseline_campbell_diagram(windpact, "rigid")
    assert second.names == first.names
    np.testing.assert_array_equal(second.frequency, first.frequency)
    campbell._baseline_diagram.cache_clear()
