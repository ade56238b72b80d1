"""The per-blade unsteady BEM rotor in the time loop: steady BEM limit, signatures, convergence in Δt."""

import math

import numpy as np
import pytest

from dlcrunner.aero.bem import steady_bem
from dlcrunner.aero.blade import blade_aerodynamics
from dlcrunner.io.templates import load_turbine

UNIFORM = [
    ("rotor.model", "bem"),
    ("blade.flexible", False),  # rigid: the steady BEM has no blade motion (and gravity moves flexible blades)
    ("rotor.precone", 0.0),
    ("rotor.shaft_tilt", 0.0),
    ("aero.tower_shadow", False),
    ("aero.skewed_wake", "none"),  # the tower top's tilt under the thrust (~0.3°) would skew the wake
    ("wind.shear_exponent", 0.0),
    ("plant.n_turbines", 0),
]
STEADY = {"ti": 0.0, "duration": 30.0, "event_size": 0.0}


def steady_reference(turbine_name, overrides, rotor_speed_rpm, pitch_deg, wind_speed):
    """Thrust [kN] and torque [kNm] of the steady BEM (the table rotor's solver) at one operating point."""
    turbine = load_turbine(turbine_name, overrides)
    b, r = turbine.blade, turbine.rotor
    airfoils = {n: {"alpha": a.alpha, "cl": a.cl, "cd": a.cd} for n, a in turbine.airfoils.items()}
    aero = blade_aerodynamics(b.span, b.chord, b.twist, b.airfoil, airfoils, r.n_blades, r.tip_radius, r.hub_radius)
    omega = rotor_speed_rpm * math.pi / 30.0
    solution = steady_bem(aero, omega * r.tip_radius / wind_speed, math.radians(pitch_deg))
    q = 0.5 * turbine.wind.air_density * wind_speed**2 * math.pi * r.tip_radius**2
    return q * solution.thrust_coefficient * 1e-3, q * wind_speed * solution.power_coefficient / omega * 1e-3


@pytest.mark.parametrize(
    ("turbine", "wind_speed"), [("nrel_5mw", 8.0), ("nrel_5mw", 16.0), ("windpact_1.5mw", 9.0)]
)
def test_uniform_steady_wind_gives_the_steady_bem(runner, turbine, wind_speed):
    c = runner(turbine, UNIFORM, wind_speed=wind_speed, **STEADY).channels
    thrust, torque = steady_reference(turbine, UNIFORM, c["rotor_speed"][-1], c["pitch"][-1], wind_speed)
    assert c["thrust"][-1] == pytest.approx(thrust, rel=0.01)
    assert c["aero_torque"][-1] == pytest.approx(torque, rel=0.01)
    # settled before t = 0: no transient left in the uniform wind
    assert np.ptp(c["aero_torque"]) < 1e-3 * abs(c["aero_torque"][-1])


@pytest.mark.parametrize(("turbine", "wind_speed"), [("nrel_5mw", 8.0), ("nrel_5mw", 11.4), ("windpact_1.5mw", 9.0)])
def test_uniform_steady_wind_gives_the_steady_bem_root_flap_moment(runner, turbine, wind_speed):
    # RootMyc of a rigid blade without cone, tilt or shear is the moment of the normal loads about
    # the root, Σ f_n (r − r_hub) Δr: here from the steady BEM's element forces (the table rotor's
    # solver), against the time loop's per-blade rotor and the blade room's force summation
    c = runner(turbine, UNIFORM, wind_speed=wind_speed, **STEADY).channels
    model = load_turbine(turbine, UNIFORM)
    b, r = model.blade, model.rotor
    airfoils = {n: {"alpha": a.alpha, "cl": a.cl, "cd": a.cd} for n, a in model.airfoils.items()}
    aero = blade_aerodynamics(b.span, b.chord, b.twist, b.airfoil, airfoils, r.n_blades, r.tip_radius, r.hub_radius)
    omega = c["rotor_speed"][-1] * math.pi / 30.0
    solution = steady_bem(aero, omega * r.tip_radius / wind_speed, math.radians(c["pitch"][-1]))
    normal, _ = solution.forces_per_span(model.wind.air_density, wind_speed)
    moment = float(np.sum(normal * (aero.radius - r.hub_radius) * aero.element_width)) * 1e-3  # [kNm]
    assert c["blade1_root_flap_moment"].mean() == pytest.approx(moment, rel=0.01)


def amplitude_at(signal, time, frequency):
    """Amplitude of the sinusoid of ``frequency`` [Hz] in ``signal`` (least squares over whole periods)."""
    basis = np.column_stack([np.cos(2 * np.pi * frequency * time), np.sin(2 * np.pi * frequency * time)])
    coefficients, *_ = np.linalg.lstsq(basis, signal - signal.mean(), rcond=None)
    return float(np.hypot(*coefficients))


def test_without_shear_the_blade_loads_are_axisymmetric(runner):
    c = runner("nrel_5mw", UNIFORM + [("solver.output_step", 0.01)], wind_speed=8.0, **STEADY).channels
    flap = c["blade1_root_flap_moment"]
    assert amplitude_at(flap, c["time"], c["rotor_speed"].mean() / 60.0) < 1e-4 * abs(flap.mean())
    # the tower's small sway as it settles reaches each element by its height above the hub (its tilt rate,
    # a few µrad/s): the blades differ by a few 1e-6 of their moment, and by no more
    np.testing.assert_allclose(c["blade2_root_flap_moment"], flap, rtol=1e-5)


def test_shear_puts_a_one_per_revolution_into_the_flap_moment(runner):
    sheared = [o for o in UNIFORM if o[0] != "wind.shear_exponent"] + [("wind.shear_exponent", 0.2)]
    c = runner("nrel_5mw", sheared + [("solver.output_step", 0.01)], wind_speed=8.0, **STEADY).channels
    one_p = c["rotor_speed"].mean() / 60.0
    flap = c["blade1_root_flap_moment"]
    assert amplitude_at(flap, c["time"], one_p) > 0.05 * flap.mean()  # more wind at the top
    # blade 1 is up at t = 0 and the flap moment is largest near the top
    top = np.argmax(flap[: int(round(1.0 / one_p / 0.01))])
    azimuth = c["azimuth"][top]
    assert min(azimuth, 360.0 - azimuth) < 45.0


def test_gravity_gives_the_edge_moment_a_one_per_revolution_of_the_blade_weight_moment(runner):
    turbine = load_turbine("nrel_5mw")
    c = runner("nrel_5mw", UNIFORM + [("solver.output_step", 0.01)], wind_speed=8.0, **STEADY).channels
    one_p = c["rotor_speed"].mean() / 60.0
    length = turbine.rotor.tip_radius - turbine.rotor.hub_radius
    x = np.asarray(turbine.blade.structure_fraction) * length
    weight_moment = 9.80665 * np.trapezoid(np.asarray(turbine.blade.mass_density) * x, x) * 1e-3  # kNm
    assert amplitude_at(c["blade1_root_edge_moment"], c["time"], one_p) == pytest.approx(weight_moment, rel=0.02)


def test_tower_loads_carry_three_per_revolution_in_sheared_wind(runner):
    c = runner("nrel_5mw", [("rotor.model", "bem"), ("plant.n_turbines", 0), ("solver.output_step", 0.01)],
            wind_speed=8.0, **STEADY).channels  # fmt: skip
    one_p = c["rotor_speed"].mean() / 60.0
    tilt = c["rotor_tilt_moment"]
    assert amplitude_at(tilt, c["time"], 3 * one_p) > 10 * amplitude_at(tilt, c["time"], 2 * one_p)
    assert amplitude_at(c["thrust"], c["time"], 3 * one_p) > 0.002 * c["thrust"].mean()


def test_halving_the_time_step_changes_the_turbulent_loads_little(runner):
    overrides = [("rotor.model", "bem"), ("plant.n_turbines", 0)]
    case = {"wind_speed": 10.0, "ti": 0.12, "duration": 60.0, "event_size": 0.0, "seed": 3}
    coarse = runner("nrel_5mw", overrides, **case).channels
    fine = runner("nrel_5mw", overrides + [("solver.time_step", 0.005)], **case).channels
    for name in ("aero_power", "thrust", "blade1_root_flap_moment", "tower_base_fa_moment"):
        assert fine[name].mean() == pytest.approx(coarse[name].mean(), rel=0.01), name
        assert fine[name].std() == pytest.approx(coarse[name].std(), rel=0.05), name
