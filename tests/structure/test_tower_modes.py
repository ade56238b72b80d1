"""Tower bending modes against analytic beams and the NREL 5 MW reference."""

import math

import numpy as np
import pytest

from dlcrunner.io.templates import load_turbine
from dlcrunner.structure.tower_modes import tower_mode, tower_modes

L, EI, MU = 80.0, 2.0e11, 4000.0  # a uniform steel-tower-like beam [m], [N m^2], [kg/m]
UNIFORM = {"station_fraction": [0.0, 1.0], "mass_density": [MU, MU], "stiffness": [EI, EI]}


def test_uniform_cantilever_matches_the_euler_bernoulli_roots():
    modes = tower_modes(L, top_mass=0.0, gravity=False, n_modes=2, **UNIFORM)
    for mode, beta_l in zip(modes, (1.875104069, 4.694091133), strict=True):
        exact = beta_l**2 / (2.0 * math.pi) * math.sqrt(EI / (MU * L**4))
        assert mode.frequency == pytest.approx(exact, rel=1e-4)


def test_heavy_top_mass_matches_the_spring_mass_with_a_third_of_the_beam():
    # Rayleigh: k = 3 EI/L^3 on the top mass plus 33/140 of the beam's mass
    top = 50.0 * MU * L
    mode = tower_modes(L, top_mass=top, gravity=False, n_modes=1, **UNIFORM)[0]
    expected = math.sqrt(3.0 * EI / L**3 / (top + 33.0 / 140.0 * MU * L)) / (2.0 * math.pi)
    assert mode.frequency == pytest.approx(expected, rel=1e-3)
    assert mode.modal_stiffness == pytest.approx(3.0 * EI / L**3, rel=1e-3)


def test_gravity_softening_follows_the_buckling_load():
    # a top load at half Euler's cantilever buckling load pi^2 EI/(4 L^2): frequency x sqrt(1 - 1/2)
    # (Galef's approximation, exact to about 1 % for a dominant top mass)
    critical = math.pi**2 * EI / (4.0 * L**2)
    top = 0.5 * critical / 9.80665
    light = {**UNIFORM, "mass_density": [1e-6 * MU, 1e-6 * MU]}
    without = tower_modes(L, top_mass=top, gravity=False, n_modes=1, **light)[0]
    with_weight = tower_modes(L, top_mass=top, gravity=True, n_modes=1, **light)[0]
    assert with_weight.frequency / without.frequency == pytest.approx(math.sqrt(0.5), rel=0.015)


def test_unit_top_displacement_and_load_sums():
    mode = tower_modes(L, top_mass=1e5, n_modes=1, **UNIFORM)[0]
    assert mode.shape[-1] == 1.0 and mode.shape[0] == 0.0
    assert np.all(np.diff(mode.shape) > 0)  # first mode: monotonic
    assert mode.top_slope == pytest.approx(1.5 / L, rel=0.1)  # a tip-loaded cantilever's 3/(2L)


@pytest.mark.parametrize(("direction", "published"), [("fore_aft", 0.3240), ("side_side", 0.3120)])
def test_nrel_5mw_first_tower_modes_near_jonkman_table_9_1(direction, published):
    # Jonkman 2009 Table 9-1 (FAST, full system): 0.3240 Hz fore-aft, 0.3120 Hz side-to-side. The
    # tower with the rotor-nacelle mass on top, without its rotary inertia and offsets: 0.331 Hz
    turbine = load_turbine("nrel_5mw")
    mode = tower_mode(turbine.tower, turbine.tower.top_mass, direction)
    assert mode.frequency == pytest.approx(published, rel=0.07)
    assert mode.frequency == pytest.approx(0.331, abs=0.001)


def test_second_mode_of_tower_mode_is_the_second_of_tower_modes():
    turbine = load_turbine("nrel_5mw")
    tower = turbine.tower
    both = tower_modes(
        tower.height, tower.station_fraction, tower.mass_density, tower.fore_aft_stiffness, tower.top_mass
    )
    second = tower_mode(tower, tower.top_mass, "fore_aft", order=2)
    assert second.frequency == pytest.approx(both[1].frequency, rel=1e-12)
    assert tower_mode(tower, tower.top_mass, "fore_aft").frequency == pytest.approx(both[0].frequency, rel=1e-12)
    assert second.frequency > 8.0 * both[0].frequency
    assert np.sum(np.diff(np.sign(second.shape[1:])) != 0) == 1  # one node along the tower
    with pytest.raises(ValueError, match="order"):
        tower_mode(tower, tower.top_mass, "fore_aft", order=3)


def test_second_mode_with_a_top_mass_matches_the_transcendental_root():
    # cantilever with a tip mass ratio M/(m L) = 1: β L roots 1.2479, 4.0311 (Blevins, Table 8-8)
    modes = tower_modes(L, top_mass=MU * L, gravity=False, n_modes=2, **UNIFORM)
    for mode, beta_l in zip(modes, (1.24792, 4.03114), strict=True):
        exact = beta_l**2 / (2.0 * math.pi) * math.sqrt(EI / (MU * L**4))
        assert mode.frequency == pytest.approx(exact, rel=2e-4)


def test_a_huge_top_rotary_inertia_holds_the_top_slope_clamped_guided():
    # the lowest mode is the inertia turning slowly on the beam's tip; above it the top cannot
    # rotate: the clamped-guided (sliding) beam, β L = 2.36502, 5.49780 (Blevins, Table 8-1)
    modes = tower_modes(L, top_mass=0.0, gravity=False, n_modes=3, top_inertia=1e6 * MU * L**3, **UNIFORM)
    assert modes[0].frequency < 1e-2 * modes[1].frequency
    for mode, beta_l in zip(modes[1:], (2.36502, 5.49780), strict=True):
        exact = beta_l**2 / (2.0 * math.pi) * math.sqrt(EI / (MU * L**4))
        assert mode.frequency == pytest.approx(exact, rel=2e-4)


# ElastoDyn's TwFAM1Sh and TwSSM1Sh (x^2 … x^6) of
# ../shared/turbine-data/nrel_5mw/NRELOffshrBsline5MW_Onshore_ElastoDyn_Tower.dat (tests/data/PROVENANCE.md)
ELASTODYN_TOWER_SHAPES_5MW = {
    "fore_aft": (0.7004, 2.1963, -5.6202, 6.2275, -2.504),
    "side_side": (1.385, -1.7684, 3.0871, -2.2395, 0.5357),
}


@pytest.mark.parametrize(("direction", "excess"), [("fore_aft", 0.030), ("side_side", 0.011)])
def test_elastodyns_fitted_tower_shapes_are_stiffer_than_the_beam(direction, excess):
    # Rayleigh quotient of ElastoDyn's polynomial with the same top mass and gravity: an upper bound,
    # 3.0 % above fore-aft and 1.1 % side-to-side, which is the gap to Jonkman's FAST 0.324 Hz
    tower = load_turbine("nrel_5mw").tower
    z = np.linspace(0.0, tower.height, 20001)
    xi = z / tower.height
    stations = np.asarray(tower.station_fraction) * tower.height
    mu = np.interp(z, stations, tower.mass_density)
    stiffness = np.interp(z, stations, getattr(tower, f"{direction}_stiffness"))
    c = ELASTODYN_TOWER_SHAPES_5MW[direction]
    phi = sum(ci * xi ** (i + 2) for i, ci in enumerate(c))
    slope = sum(ci * (i + 2) * xi ** (i + 1) for i, ci in enumerate(c)) / tower.height
    curvature = sum(ci * (i + 2) * (i + 1) * xi**i for i, ci in enumerate(c)) / tower.height**2
    weight_above = np.concatenate([np.cumsum((0.5 * (mu[1:] + mu[:-1]) * np.diff(z))[::-1])[::-1], [0.0]])
    compression = 9.80665 * (tower.top_mass + weight_above)
    k = np.trapezoid(stiffness * curvature**2, z) - np.trapezoid(compression * slope**2, z)
    m = np.trapezoid(mu * phi**2, z) + tower.top_mass
    polynomial = math.sqrt(k / m) / (2.0 * math.pi)
    beam = tower_mode(tower, tower.top_mass, direction).frequency
    assert polynomial / beam - 1.0 == pytest.approx(excess, abs=0.003)


def test_the_pair_is_the_first_and_second_mode_of_one_solve():
    from dlcrunner.structure.tower_modes import tower_mode_pair

    tower = load_turbine("nrel_5mw").tower
    for direction, stiffness in (("fore_aft", tower.fore_aft_stiffness), ("side_side", tower.side_side_stiffness)):
        pair = tower_mode_pair(tower, tower.top_mass, direction)
        for order, mode in enumerate(pair, start=1):
            alone = tower_modes(tower.height, tower.station_fraction, tower.mass_density, stiffness, tower.top_mass,
                                n_modes=order)[order - 1]  # fmt: skip
            assert mode.frequency == alone.frequency and mode.top_slope == alone.top_slope
    assert pair[0].frequency < pair[1].frequency


def _elastodyn_first_mode_flexibility(tower, direction):
    """1/K of ElastoDyn's fitted first-mode polynomial, weightless [m/N] (its Rayleigh–Ritz top stiffness)."""
    z = np.linspace(0.0, tower.height, 20001)
    stations = np.asarray(tower.station_fraction) * tower.height
    stiffness = np.interp(z, stations, getattr(tower, f"{direction}_stiffness"))
    c = ELASTODYN_TOWER_SHAPES_5MW[direction]
    curvature = sum(ci * (i + 2) * (i + 1) * (z / tower.height) ** i for i, ci in enumerate(c)) / tower.height**2
    return 1.0 / np.trapezoid(stiffness * curvature**2, z)


def test_two_modes_hold_the_beams_static_flexibility_and_elastodyns_shape_is_5_percent_stiffer():
    # a weightless cantilever's top deflection per top force is ∫ (H − z)² / EI dz (Euler–Bernoulli, exact);
    # the modes' Σ φ_j(H)² / k_j (unit top displacement) with two modes is within 0.02 % of it, ElastoDyn's
    # single fitted shape 5.4 % stiffer: the share of the NREL 5 MW's TTDspFA excess over OpenFAST (+6 … +8 %)
    # that is OpenFAST's, not this model's (docs/openfast-reference.md)
    tower = load_turbine("nrel_5mw").tower
    z = np.linspace(0.0, tower.height, 20001)
    stiffness = np.interp(z, np.asarray(tower.station_fraction) * tower.height, tower.fore_aft_stiffness)
    exact = np.trapezoid((tower.height - z) ** 2 / stiffness, z)
    modes = tower_modes(tower.height, tower.station_fraction, tower.mass_density, tower.fore_aft_stiffness,
                        tower.top_mass, gravity=False, n_modes=2)  # fmt: skip
    assert sum(1.0 / mode.modal_stiffness for mode in modes) == pytest.approx(exact, rel=5e-4)
    assert 1.0 - _elastodyn_first_mode_flexibility(tower, "fore_aft") / exact == pytest.approx(0.054, abs=0.002)
