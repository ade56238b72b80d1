"""The 1st tower modes' free decay in the time loop against OpenFAST v5.0.0's, ElastoDyn's tower shapes.

The NREL 5 MW parked, generator locked, in vacuum (``test_blade_free_decay.parked_in_still_air``),
``tower.mode_shapes = polynomial``, released from 0.5 m of the 1st side-to-side (or fore-aft)
coordinate; OpenFAST's run of the same (``tests/data/openfast_reference/tower_free_decay.csv``:
parked, ``GenDOF`` and ``YawDOF`` off, no aerodynamics, ``TTDspSS`` or ``TTDspFA`` 0.5 m). The
frequency and the damping ratio of the top displacement come from a least-squares fit of a damped
cosine over 5–120 s, as OpenFAST's. Before the tower took ElastoDyn's damping definition
(:func:`dlcrunner.structure.tower_shapes.tower_dampers`) the side-to-side mode decayed at 1.01 %
against OpenFAST's 0.352 %.

The fore-aft mode decays at 0.3528 % at the default 10 ms step (0.3527 % at 5 ms). The
side-to-side mode has a numerical damping of first order in the step on top: 0.4329, 0.3924 and
0.3722 % at 10, 5 and 2.5 ms (the differences halve with the step), whose Richardson extrapolation
to Δt → 0 is 0.3520 %, OpenFAST's. Only the roll has it, and it comes from the roll's exchanges
that are explicit, once per step: with a rigid gearbox and rigid blades the mode decays at
0.3524 % at 10 and at 5 ms; the 2-DOF drivetrain alone (rigid blades) makes it 0.4258 / 0.3899 %
(the nacelle's roll acceleration into the drivetrain and its roll reaction into the tower,
``simulation/kernel.py`` steps 5 and 6), the flexible blades alone (rigid gearbox) 0.3974 /
0.3738 %. It is held at the default step as measured; in the same-box run it moves TwrBsMxt's
1st side-to-side band by 0.2 % (571 kN·m at 5 ms against 570 at 10 ms).
"""

import pathlib

import numpy as np
import pandas as pd
import pytest
import scipy.optimize
from test_blade_free_decay import parked_in_still_air

from dlcrunner.channels import CHANNEL_LAYOUT
from dlcrunner.simulation.run import run_kernel
from dlcrunner.structure.blades import blade_initial_state

DECAY = pd.read_csv(pathlib.Path(__file__).parents[1] / "data" / "openfast_reference" / "tower_free_decay.csv",
                    comment="#").set_index("channel")  # fmt: skip
KICK = 0.5  # [m] of the coordinate (unit top displacement)
# OpenFAST channel -> (tower state index of the 1st mode's displacement, glossary channel)
CASES = {"TTDspSS": (4, "tower_top_ss_displacement"), "TTDspFA": (0, "tower_top_fa_displacement")}
# allowed |Δζ / ζ| at the default step: today +23 % (side-to-side, first order in the step), +0.2 % (fore-aft)
DAMPING_LIMIT = {"TTDspSS": 0.27, "TTDspFA": 0.02}


def damped_cosine_fit(time, signal, start):
    """Frequency [Hz] and damping ratio [-] of ``A e^{−σt} cos(2π f t + φ) + c`` fitted from ``start`` [s] on."""
    keep = time >= start
    t, x = time[keep] - time[keep][0], signal[keep] - signal[keep].mean()
    n_fft = 16 * len(x)
    spectrum = np.abs(np.fft.rfft(x * np.hanning(len(x)), n_fft))
    f0 = np.fft.rfftfreq(n_fft, t[1] - t[0])[np.argmax(spectrum)]

    def residual(p):
        amplitude, sigma, frequency, phase, offset = p
        return amplitude * np.exp(-sigma * t) * np.cos(2.0 * np.pi * frequency * t + phase) + offset - x

    amplitude, sigma, frequency, _, _ = scipy.optimize.least_squares(residual, [np.abs(x).max(), 0.01, f0, 0.0, 0.0]).x
    return frequency, sigma / np.hypot(sigma, 2.0 * np.pi * frequency)


def free_decay(channel, overrides=(), duration=120.0, gearbox=None):
    """Time [s] and the top displacement [m] of the parked free decay from the 1st mode in ``channel``'s direction."""
    index, name = CASES[channel]
    inputs = parked_in_still_air(duration, [("tower.mode_shapes", "polynomial"), *overrides], gearbox)
    models, state = inputs.models, inputs.initial_state
    state.tower[:, index] = KICK
    state.blades[:] = blade_initial_state(models.blades, np.zeros(models.rotor.n_loads), 0.0, 0.0)
    output, _, code, _ = run_kernel(inputs)
    assert code == 0
    return output[:, CHANNEL_LAYOUT.time], output[:, getattr(CHANNEL_LAYOUT, name)]


@pytest.mark.parametrize("channel", list(CASES))
def test_the_first_tower_mode_decays_as_in_openfast(channel):
    reference = DECAY.loc[channel]
    time, displacement = free_decay(channel)
    frequency, damping = damped_cosine_fit(time, displacement, reference["window_start_s"])
    assert frequency == pytest.approx(reference["frequency_hz"], rel=0.005)
    assert damping == pytest.approx(reference["damping_ratio"], rel=DAMPING_LIMIT[channel])


def test_the_side_to_side_damping_converges_to_openfasts_with_the_step():
    """Richardson extrapolation of the first-order numerical damping from 5 and 2.5 ms: within 2 % of OpenFAST's."""
    reference = DECAY.loc["TTDspSS"]
    ratios = []
    for step in (0.005, 0.0025):
        time, displacement = free_decay("TTDspSS", [("solver.time_step", step)])
        ratios.append(damped_cosine_fit(time, displacement, reference["window_start_s"])[1])
    assert ratios[1] < ratios[0]  # the step's share shrinks
    assert 2.0 * ratios[1] - ratios[0] == pytest.approx(reference["damping_ratio"], rel=0.02)


@pytest.mark.parametrize("step", [0.01, 0.005])
def test_without_the_explicit_roll_exchanges_the_side_to_side_decay_is_openfasts_at_any_step(step):
    """A rigid gearbox and rigid blades leave the tower and the rotor-nacelle body alone: exact at either step."""
    reference = DECAY.loc["TTDspSS"]
    time, displacement = free_decay("TTDspSS", [("solver.time_step", step), ("blade.flexible", False)], gearbox="rigid")
    frequency, damping = damped_cosine_fit(time, displacement, reference["window_start_s"])
    assert frequency == pytest.approx(reference["frequency_hz"], rel=0.01)  # 0.3169 Hz: no blade or shaft flexibility
    assert damping == pytest.approx(reference["damping_ratio"], rel=0.01)
