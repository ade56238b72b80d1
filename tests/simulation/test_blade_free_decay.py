"""Blade free decay in the time loop: its spectral peaks are the frequencies `dlc modes` reports.

The NREL 5 MW parked (rotor at rest, blade 1 up), generator locked (a 1e9 kg m² generator: the
condition of `dlc modes --locked-generator` and Jonkman's Table 9-1), in still air (the rotor
room's air density set to ~0 in its record, so there is no aerodynamic damping: modes in vacuum,
as the full-system model), released from an initial flap 1, flap 2 and edge deflection of each
blade (a different amount per blade, so that every multi-blade component moves; the flap kicks
about the blades' static deflection under their weight). The root
moments' multi-blade components (Coleman at the parked azimuth: collective, cosine, sine) separate
the families; each spectrum's peak (Hann window, 300 s, zero-padded) is compared with the
full-system mode of the same name.
"""

import dataclasses
import math

import numpy as np
import pytest

from dlcrunner.aero.blade_rotor import with_air_density
from dlcrunner.channels import CHANNEL_LAYOUT
from dlcrunner.config import SimulationCase
from dlcrunner.generator import generator_initial_state
from dlcrunner.io.templates import load_turbine
from dlcrunner.simulation.run import run_kernel
from dlcrunner.simulation.setup import kernel_inputs
from dlcrunner.structure.blades import blade_initial_state
from dlcrunner.structure.system_modes import system_modes

LOCKED = [("drivetrain.generator_inertia", 1e9)]
RUN = [("plant.n_turbines", 0), ("solver.output_step", 0.01), ("solver.settle_time", 0.0)]
KICK = {"flap1": (1.0, 0.3, -0.6), "flap2": (0.2, -0.1, 0.05), "edge1": (0.2, -0.3, 0.1)}  # [m] per blade
MODE_INDEX = {"flap1": 0, "flap2": 1, "edge1": 2}
DURATION = 300.0


def parked_in_still_air(duration=DURATION, overrides=(), gearbox=None):
    """Kernel inputs of the parked, locked turbine in still air, at rest: drivetrain, tower and generator zeroed."""
    turbine = load_turbine("nrel_5mw", RUN + LOCKED + list(overrides))
    fields = {"wind_speed": 8.0, "ti": 0.0, "duration": duration, "event_size": 0.0}
    case = SimulationCase.from_dict(fields if gearbox is None else {**fields, "gearbox": gearbox})
    inputs = kernel_inputs(turbine, case)
    models = inputs.models
    still_air = models.rotor._replace(blades=with_air_density(models.rotor.blades, 1e-9))
    inputs = dataclasses.replace(inputs, models=models._replace(rotor=still_air))
    state = inputs.initial_state
    state.drivetrain[:] = 0.0  # parked: no speed, no twist, no collective edge deflection
    state.tower[:] = 0.0
    state.generator[:] = generator_initial_state(models.generator, 0.0, 0.0)
    return inputs


def run_free_decay():
    """Channels [SI] of the parked, locked, still-air free decay."""
    inputs = parked_in_still_air()
    models, state = inputs.models, inputs.initial_state
    # released from the kick about the flap modes' static deflection under their weight (blade 1 up)
    at_rest = blade_initial_state(models.blades, np.zeros(models.rotor.n_loads), 0.0, 0.0)
    blades = np.zeros(state.blades.shape[1])
    for b in range(3):
        for j in (0, 1):
            blades[(3 * b + j) * 3] = at_rest[(3 * b + j) * 3]
    for name, amounts in KICK.items():
        for b, amount in enumerate(amounts):
            blades[(3 * b + MODE_INDEX[name]) * 3] += amount
    assert abs(sum(KICK["edge1"])) < 1e-12  # the blade room's edge entries are the asymmetric parts
    state.blades[:] = blades
    output, _, code, _ = run_kernel(inputs)
    assert code == 0
    return {name: output[:, getattr(CHANNEL_LAYOUT, name)] for name in CHANNEL_LAYOUT._fields}


def reported_frequencies():
    """`dlc modes --locked-generator` of the template's turbine: damped frequency [Hz] by mode name."""
    modes = system_modes(load_turbine("nrel_5mw"), locked_generator=True, gearbox="2dof")
    return {mode.name: mode.damped_frequency for mode in modes}


@pytest.fixture(scope="module")
def free_decay():
    return run_free_decay()


@pytest.fixture(scope="module")
def reported():
    return reported_frequencies()


def multi_blade(c, kind):
    """Collective, cosine and sine components of the three blades' root ``kind`` moments (parked azimuth)."""
    moments = np.stack([c[f"blade{b}_root_{kind}_moment"] for b in (1, 2, 3)], axis=1)
    psi = c["azimuth"][0] + 2.0 * math.pi * np.arange(3) / 3
    return {
        "collective": moments.mean(axis=1),
        "cos": 2.0 / 3.0 * moments @ np.cos(psi),
        "sin": 2.0 / 3.0 * moments @ np.sin(psi),
    }


def spectral_peak(time, signal, expected, band=0.05):
    """Frequency [Hz] of the largest spectral peak within ``expected`` ± ``band`` (relative), and its prominence."""
    x = signal - signal.mean()
    n_fft = 16 * len(x)
    magnitude = np.abs(np.fft.rfft(x * np.hanning(len(x)), n_fft))
    frequency = np.fft.rfftfreq(n_fft, time[1] - time[0])
    inside = np.nonzero(np.abs(frequency / expected - 1.0) < band)[0]
    i = inside[np.argmax(magnitude[inside])]
    assert inside[0] < i < inside[-1], "the band's largest value sits on its edge: no peak inside"
    # parabolic interpolation of the log magnitude through the three bins about the maximum
    a, b, c = np.log(magnitude[i - 1 : i + 2])
    shift = 0.5 * (a - c) / (a - 2.0 * b + c)
    analysed = (frequency > 0.1) & (frequency < 3.5)
    return frequency[i] + shift * (frequency[1] - frequency[0]), magnitude[i] / np.median(magnitude[analysed])


# (signal, component, mode name in `dlc modes`)
PEAKS = [
    ("flap", "collective", "blade 1st flap (collective)"),
    ("flap", "cos", "blade 1st flap (asymmetric, pitch)"),
    ("flap", "sin", "blade 1st flap (asymmetric, yaw)"),
    ("edge", "sin", "blade 1st edge (asymmetric, pitch)"),
    ("edge", "cos", "blade 1st edge (asymmetric, yaw)"),
    ("flap", "collective", "blade 2nd flap (collective)"),
    ("flap", "sin", "blade 2nd flap (asymmetric, yaw)"),
]


@pytest.mark.parametrize("kind, component, name", PEAKS)
def test_root_moment_spectrum_peaks_at_the_reported_mode(free_decay, reported, kind, component, name):
    c = free_decay
    measured, prominence = spectral_peak(c["time"], multi_blade(c, kind)[component], reported[name])
    assert prominence > 100.0  # a resonance, not the floor of the spectrum
    assert measured == pytest.approx(reported[name], rel=0.02), name


def test_second_asymmetric_pitch_flap_tilts_the_tower_top_as_in_the_full_system(free_decay, reported):
    # `dlc modes` tilts the tower top with the blades' root flap moments (1.901 Hz); since the flap
    # modes and the tower are coupled through the mass matrix (structure.blade_tower) the time loop
    # does too, so the cosine (pitch) component rings below the yaw one (1.948 Hz, which the fixed
    # yaw does not couple). Before, it rang at the yaw one's frequency: +2.4 %
    c = free_decay
    pitch, _ = spectral_peak(c["time"], multi_blade(c, "flap")["cos"], reported["blade 2nd flap (asymmetric, pitch)"])
    yaw, _ = spectral_peak(c["time"], multi_blade(c, "flap")["sin"], reported["blade 2nd flap (asymmetric, yaw)"])
    assert pitch == pytest.approx(reported["blade 2nd flap (asymmetric, pitch)"], rel=3e-3)
    assert yaw - pitch > 0.03


def test_tip_deflections_and_shaft_ring_at_the_reported_modes(free_decay, reported):
    c = free_decay
    for channel, name in (
        ("blade1_tip_flap_deflection", "blade 1st flap (asymmetric, yaw)"),
        ("blade1_tip_flap_deflection", "blade 1st flap (collective)"),
        ("blade1_tip_flap_deflection", "blade 2nd flap (collective)"),
        ("blade1_tip_edge_deflection", "blade 1st edge (asymmetric, yaw)"),
        ("lss_torque", "drivetrain 1st torsion"),  # the collective edge with the shaft, generator locked
    ):
        measured, prominence = spectral_peak(c["time"], c[channel], reported[name], band=0.02)
        assert prominence > 100.0, (channel, name)
        assert measured == pytest.approx(reported[name], rel=0.02), (channel, name)
