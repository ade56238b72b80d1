"""A free torsional oscillation in the time loop rings at its drivetrain mode, rolling the nacelle.

The reference: `dlc modes --decoupled` (the drivetrain model's own mode), and the same mode coupled
with the tower's side-to-side modes through the nacelle's roll (the drivetrain's speeds are relative
to the nacelle; the tower takes its roll reaction): the continuous linear model of the two rooms'
matrices, which the time loop steps with their exchange held over each step.
"""

import numpy as np
import pytest
from click.testing import CliRunner
from scipy import optimize

from dlcrunner.cli import main
from dlcrunner.config import SimulationCase
from dlcrunner.drivetrain.room import ROLL_INPUT, angular_momentum_row, drivetrain_model
from dlcrunner.io.templates import load_turbine
from dlcrunner.structure.tower import SIDE_SIDE, tower_model

EVENT_TIME = 5.0
# a near-step torque kick: fast inertial filter, no torque-rate limit, plant off the grid
KICK = [
    ("plant.n_turbines", 0),
    ("control.inertial.T_filter", 0.005),
    ("control.max_torque_rate", 1e9),
    ("solver.output_step", 0.01),
]


def reported_first_mode(turbine, gearbox, overrides):
    args = ["modes", "--decoupled", "--turbine", turbine, "--gearbox", gearbox, "--format", "csv"]
    for key, value in overrides:
        args += ["--set", f"{key}={value}"]
    result = CliRunner().invoke(main, args)
    assert result.exit_code == 0, result.output
    first = result.output.splitlines()[1].split(",")
    return float(first[2]), first[0]  # damped frequency [Hz], mode name


def roll_coupled_frequencies(turbine, gearbox):
    """Damped frequencies [Hz] of the drivetrain (free generator) and the side-to-side modes coupled by the roll.

    ``ẋ = A x + b_α α`` (the drivetrain room's continuous model, its roll column), ``M q̈ + C q̇ + K q =
    φ' cos τ R`` with the roll reaction ``R = −L A x`` (:func:`dlcrunner.drivetrain.room.nacelle_roll_moment`
    with no rotor torque) and ``α = cos τ φ'ᵀ q̈``.
    """
    case = SimulationCase.from_dict({"wind_speed": 8.0, "gearbox": gearbox})
    drive, linear = drivetrain_model(turbine, case, turbine.solver.time_step)
    tower = tower_model(turbine, case, turbine.solver.time_step, drive.added_roll_inertia)
    chosen = tower.direction == SIDE_SIDE
    block = np.ix_(chosen, chosen)
    mass_inverse = np.linalg.inv(tower.mass_matrix[block])
    slope = tower.top_slope[chosen] * tower.shaft_cos
    a = drive.state_matrix
    b = drive.input_matrix[:, ROLL_INPUT]
    momentum = angular_momentum_row(linear, a.shape[0])
    n, m = a.shape[0], slope.size
    # q̈ = F_q q + F_v q̇ + F_x x, then ẋ = A x + b (slope · q̈)
    f_q = -mass_inverse @ tower.stiffness_matrix[block]
    f_v = -mass_inverse * tower.modal_damping[chosen][None, :]
    f_x = -np.outer(mass_inverse @ slope, momentum @ a)
    system = np.zeros((n + 2 * m, n + 2 * m))
    system[:n, :n] = a + np.outer(b, slope @ f_x)
    system[:n, n : n + m] = np.outer(b, slope @ f_q)
    system[:n, n + m :] = np.outer(b, slope @ f_v)
    system[n : n + m, n + m :] = np.eye(m)
    system[n + m :, :n] = f_x
    system[n + m :, n : n + m] = f_q
    system[n + m :, n + m :] = f_v
    values = np.linalg.eigvals(system)
    return np.sort(np.abs(values.imag[values.imag > 1e-6])) / (2.0 * np.pi)


def ringing_frequency(time, signal):
    """Damped frequency [Hz] of A e^{-σt} cos(2π f t + φ) + trend fitted to the signal."""
    t = time - time[0]
    spectrum = np.abs(np.fft.rfft((signal - signal.mean()) * np.hanning(len(t))))
    guess = np.fft.rfftfreq(len(t), t[1] - t[0])[np.argmax(spectrum[1:]) + 1]

    def model(t, a, sigma, f, phi, c0, c1):
        return a * np.exp(-sigma * t) * np.cos(2 * np.pi * f * t + phi) + c0 + c1 * t

    p0 = [np.ptp(signal) / 2, 0.5, guess, 0.0, signal.mean(), 0.0]
    parameters, _ = optimize.curve_fit(model, t, signal, p0=p0, maxfev=20000)
    return abs(parameters[2])


@pytest.mark.parametrize(
    "turbine, gearbox",
    [("windpact_1.5mw", "2dof"), ("windpact_1.5mw", "4dof"), ("nrel_5mw", "2dof"), ("nrel_5mw", "4dof")],
)
def test_free_oscillation_rings_at_the_first_drivetrain_mode(runner, turbine, gearbox):
    light_damping = [("drivetrain.lss_damping", 2.0e4 if turbine == "windpact_1.5mw" else 2.0e5)]
    expected, name = reported_first_mode(turbine, gearbox, light_damping)
    assert "drivetrain" in name
    result = runner(
        turbine=turbine,
        overrides=KICK + light_damping + [("rotor.model", "table")],  # rigid blades: the drivetrain's own modes
        wind_speed=8.0,
        ti=0.0,
        duration=12.0,
        event_time=EVENT_TIME,
        event_size=0.2,
        controller="inertial",
        gearbox=gearbox,
    )
    c = result.channels
    window = (c["time"] > EVENT_TIME + 0.05) & (c["time"] < EVENT_TIME + 5.0)
    assert np.ptp(c["lss_torque"][window]) > 5.0  # kNm: the kick really excited the shaft
    measured = ringing_frequency(c["time"][window], c["lss_torque"][window])
    coupled = roll_coupled_frequencies(load_turbine(turbine, KICK + light_damping + [("rotor.model", "table")]),
                                       gearbox)  # fmt: skip
    nearest = coupled[np.argmin(np.abs(coupled - expected))]
    assert nearest < expected  # the nacelle's roll lowers the drivetrain's mode (a few per cent)
    assert measured == pytest.approx(nearest, rel=0.01)
