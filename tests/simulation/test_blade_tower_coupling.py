"""The tower's 2nd fore-aft mode in the time loop with the blades coupled to the tower top's tilt.

The NREL 5 MW parked, generator locked, in still air (as ``test_blade_free_decay.py``: modes in
vacuum, the condition of Jonkman's Table 9-1), released from a deflection of the 2nd fore-aft
tower mode: the top's fore-aft displacement rings at the full-system model's 2nd fore-aft tower
frequency (``dlc modes``, 2.90 Hz) within 1 %. Before the blades' flap modes felt the top's tilt
(and the tower their tilt moment) it rang at 2.82 Hz, −2.7 %, with the blades' rigid tilt
inertia left off the top to make up for it.

And the steady 13 m/s run stays bounded for 600 s at Δt = 0.01 and 0.02 s (the once-per-step
exchange of the same coupling diverged at 0.01 s).
"""

import numpy as np
import pytest
from test_blade_free_decay import parked_in_still_air, spectral_peak

from dlcrunner.channels import CHANNEL_LAYOUT
from dlcrunner.io.templates import load_turbine
from dlcrunner.simulation.run import run_kernel
from dlcrunner.structure.blades import blade_initial_state
from dlcrunner.structure.system_modes import system_modes

SECOND_FORE_AFT = 2  # the 2nd fore-aft mode's displacement in the tower state


def tower_free_decay(kick=0.02, duration=60.0):
    """Time [s] and tower-top fore-aft displacement [m] of the parked, locked, still-air turbine."""
    inputs = parked_in_still_air(duration)
    models, state = inputs.models, inputs.initial_state
    state.tower[:, SECOND_FORE_AFT] = kick
    state.blades[:] = blade_initial_state(models.blades, np.zeros(models.rotor.n_loads), 0.0, 0.0)
    output, _, code, _ = run_kernel(inputs)
    assert code == 0
    return output[:, CHANNEL_LAYOUT.time], output[:, CHANNEL_LAYOUT.tower_top_fa_displacement]


def test_the_second_fore_aft_tower_mode_rings_at_the_full_system_models_frequency():
    expected = {m.name: m.damped_frequency for m in system_modes(load_turbine("nrel_5mw"), locked_generator=True)}
    expected = expected["tower 2nd fore-aft"]
    time, displacement = tower_free_decay()
    measured, prominence = spectral_peak(time, displacement, expected, band=0.08)
    assert prominence > 100.0
    assert measured == pytest.approx(expected, rel=0.01)


@pytest.mark.slow
@pytest.mark.parametrize("time_step", [0.01, 0.02])
def test_a_steady_run_stays_bounded_for_600_s(runner, time_step):
    overrides = [("wind.shear_exponent", 0.0), ("plant.n_turbines", 0), ("solver.time_step", time_step),
                 ("solver.output_step", 0.02)]  # fmt: skip
    c = runner("nrel_5mw", overrides, wind_speed=13.0, ti=0.0, duration=600.0, event_size=0.0).channels
    base = c["tower_base_fa_moment"]
    late, early = base[c["time"] >= 540.0], base[(c["time"] >= 60.0) & (c["time"] < 120.0)]
    assert np.all(np.isfinite(base))
    assert np.std(late) < 1.2 * np.std(early) + 1e3  # no growth [N m]
    assert np.std(late) < 2.0 * 142.2e3  # and within 2× OpenFAST's 13 m/s std (tests/data/openfast_reference)
