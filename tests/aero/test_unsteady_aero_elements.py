"""Element physics of the per-blade rotor against closed forms: Øye's inflow filter, Øye's stall, tower shadow."""

import math

import numpy as np
import pytest

from dlcrunner.aero.blade_rotor import blade_rotor
from dlcrunner.aero.dynamic_stall import dynamic_lift, separation_step, stall_tables, uniform_lookup
from dlcrunner.aero.tower_shadow import tower_shadow_factor
from dlcrunner.aero.unsteady_bem import OYE_K, decay, dynamic_inflow_step, high_induction_factor
from dlcrunner.io.templates import load_turbine


def test_decay_series_is_the_exponential():
    for x in (0.0, 1e-4, 0.05, 0.1999, 0.2, 1.0, 5.0):
        assert decay(x) == pytest.approx(math.exp(-x), rel=2e-12)


def test_oye_filter_after_a_step_of_the_quasi_steady_induction():
    # continuous solution for W_qs stepping from 0 to 1 at t = 0 (W = W_int = 0 before):
    # W_int = 1 − (1 − k) e^{−t/τ1}; W follows W_int through τ2
    tau1, tau2, dt = 8.0, 2.0, 0.001
    induced = intermediate = previous = 0.0
    times, values, inter = [], [], []
    for n in range(int(round(3 * tau1 / dt))):
        induced, intermediate = dynamic_inflow_step(
            induced, intermediate, previous, 1.0, tau1, math.exp(-dt / tau1), math.exp(-dt / tau2), dt
        )
        previous = 1.0
        times.append((n + 1) * dt)
        values.append(induced)
        inter.append(intermediate)
    t = np.array(times)
    np.testing.assert_allclose(inter, 1.0 - (1.0 - OYE_K) * np.exp(-t / tau1), atol=2e-3)
    # the second stage: W = W_int filtered by τ2, solved in closed form for that W_int
    a, b = tau1, tau2
    expected = 1.0 - (1.0 - OYE_K) * a / (a - b) * np.exp(-t / a) - (1.0 - (1.0 - OYE_K) * a / (a - b)) * np.exp(-t / b)
    np.testing.assert_allclose(values, expected, atol=3e-3)


def test_high_induction_factor_is_one_in_the_momentum_range_and_follows_buhl_above():
    assert high_induction_factor(0.3, 0.9) == 1.0
    a, f = 0.6, 0.8
    factor = high_induction_factor(a, f)
    thrust = 4.0 * f * a * (1.0 - factor * a)  # the momentum balance written with f_g
    assert thrust == pytest.approx(8 / 9 + (4 * f - 40 / 9) * a + (50 / 9 - 4 * f) * a * a, rel=1e-12)


@pytest.fixture(scope="module")
def tables():
    turbine = load_turbine("nrel_5mw")
    airfoil = turbine.airfoils["DU21_A17"]
    alpha = np.radians(np.asarray(airfoil.alpha))
    return stall_tables(alpha, np.asarray(airfoil.cl)[None, :], np.asarray(airfoil.cd)[None, :])


def test_stall_tables_recover_the_static_polar(tables):
    recovered = dynamic_lift(tables.separation, tables.inviscid, tables.separated)
    np.testing.assert_allclose(recovered, tables.lift, atol=1e-12)
    assert tables.separation.max() == 1.0 and tables.separation.min() == 0.0


def test_stall_tables_return_the_separation_a_polar_was_built_from():
    # Øye: f_st = (2 sqrt(c_l/c_l,inv) - 1)^2, so c_l = c_l,inv ((1 + sqrt f)/2)^2 for a prescribed f(α):
    # attached (f = 1) within 6° of zero lift, a cosine fall to f = 0 at 30°, on c_l,inv = 2π α. Issue 23:
    # the square dropped from f_st survived, since the static polar is recovered by construction.
    alpha = np.radians(np.arange(-180.0, 180.0 + 1e-9, 0.25))
    ramp = np.clip((np.abs(np.degrees(alpha)) - 6.0) / 24.0, 0.0, 1.0)
    prescribed = 0.5 * (1.0 + np.cos(np.pi * ramp))
    lift = 2.0 * np.pi * alpha * ((1.0 + np.sqrt(prescribed)) / 2.0) ** 2
    built = stall_tables(alpha, lift[None, :], np.full((1, alpha.size), 0.01))
    grid = built.alpha_start + built.alpha_step * np.arange(alpha.size)
    inside = (np.abs(grid) < np.radians(40.0)) & (np.abs(grid) > 1e-9)  # at zero lift c_l/c_l,inv is 0/0
    np.testing.assert_allclose(built.separation[0][inside], prescribed[inside], atol=1e-9)
    assert built.separation[0][np.abs(np.degrees(grid) - 18.0) < 1e-6] == pytest.approx(0.5, abs=1e-9)


def test_a_fast_pitch_up_overshoots_the_static_maximum_lift_and_a_slow_one_does_not(tables):
    def peak_lift(duration):
        chord, speed, dt = 1.5, 60.0, 0.001
        start = math.radians(4.0)
        f = uniform_lookup(tables.alpha_start, tables.alpha_step, tables.separation, 0, start)
        peak = -np.inf
        for n in range(int(round(duration / dt))):
            alpha = start + math.radians(16.0) * (n + 1) * dt / duration
            cl = dynamic_lift(
                f,
                uniform_lookup(tables.alpha_start, tables.alpha_step, tables.inviscid, 0, alpha),
                uniform_lookup(tables.alpha_start, tables.alpha_step, tables.separated, 0, alpha),
            )
            peak = max(peak, cl)
            static = uniform_lookup(tables.alpha_start, tables.alpha_step, tables.separation, 0, alpha)
            f = separation_step(f, static, chord, speed, dt)
        return peak

    grid = np.linspace(math.radians(4.0), math.radians(20.0), 400)
    static_max = max(uniform_lookup(tables.alpha_start, tables.alpha_step, tables.lift, 0, a) for a in grid)
    assert peak_lift(0.2) > 1.15 * static_max  # τ = 4c/V = 0.1 s: the separation lags
    assert peak_lift(50.0) == pytest.approx(static_max, rel=0.01)


def test_tower_shadow_is_potential_flow_about_the_tower():
    geometry = blade_rotor(load_turbine("nrel_5mw"))._replace(
        cos_tilt=1.0, sin_tilt=0.0, tower_base_radius=2.0, tower_top_radius=2.0, overhang=4.0
    )
    # 2 radii upwind on the centre line: u/U = 1 − R²/x² = 0.75
    assert tower_shadow_factor(geometry, 0.0, -40.0, 0.0) == pytest.approx(0.75, rel=1e-12)
    # on the 45° line x² = y² the axial perturbation vanishes
    assert tower_shadow_factor(geometry, 4.0, -40.0, 0.0) == pytest.approx(1.0, rel=1e-12)
    # above the tower top: no shadow
    assert tower_shadow_factor(geometry, 0.0, 10.0, 0.0) == 1.0


def test_tower_shadow_uses_the_template_tower_radii_half_their_diameters():
    # issue 23: the top diameter used as the radius was found only by an unrelated tolerance
    turbine = load_turbine("nrel_5mw")
    geometry = blade_rotor(turbine)._replace(cos_tilt=1.0, sin_tilt=0.0)
    tower, x = turbine.tower, -geometry.overhang
    for fraction in (0.999999, 0.5):
        z_plane = fraction * tower.height - turbine.rotor.hub_height
        diameter = tower.base_diameter + fraction * (tower.top_diameter - tower.base_diameter)
        expected = 1.0 - (diameter / 2.0) ** 2 / x**2  # centre line, y = 0: u/U = 1 - R^2/x^2
        assert tower_shadow_factor(geometry, 0.0, z_plane, 0.0) == pytest.approx(expected, rel=1e-9)
