"""ElastoDyn's polynomial tower shapes (``tower.mode_shapes = "polynomial"``) by the assumed-mode method.

Against closed forms of a uniform cantilever (the static-deflection cubic gives the exact
``3 EI/H³``, the classical ``33/140`` mass and ``6P/5H`` top-load softening), against an
independent fine trapezoid of the NREL 5 MW's tapered tower, against ElastoDyn's own 20-node
midpoint sums (its ``KTFA``, ``MTFA``, ``TMssAbvNd`` loop written out here), and the full-system
modes against Jonkman's Table 9-1.
"""

import math

import numpy as np
import pytest

from dlcrunner.io.templates import load_turbine
from dlcrunner.structure import tower as room
from dlcrunner.structure.system_modes import system_modes
from dlcrunner.structure.tower_modes import GRAVITY
from dlcrunner.structure.tower_shapes import polynomial_shape, polynomial_tower_shapes, tower_shapes

H, MU, EI, TOP = 80.0, 4000.0, 3.0e11, 3.0e5  # [m], [kg/m], [N m^2], [kg]
CUBIC = (1.5, -0.5, 0.0, 0.0, 0.0)  # the static deflection of a top-loaded uniform cantilever, φ(H) = 1
SQUARE = (1.0, 0.0, 0.0, 0.0, 0.0)


def uniform(coefficients, gravity=True):
    return polynomial_tower_shapes(H, [0.0, 1.0], [MU, MU], [EI, EI], TOP, coefficients, gravity=gravity)


def test_the_static_cubic_gives_the_uniform_cantilevers_exact_stiffness_mass_and_moments():
    shapes = uniform([CUBIC], gravity=False)
    assert shapes.stiffness[0, 0] == pytest.approx(3.0 * EI / H**3, rel=1e-12)  # exact: the cubic is the static shape
    assert shapes.mass[0, 0] == pytest.approx(33.0 / 140.0 * MU * H + TOP, rel=1e-12)
    assert shapes.top_shape[0] == 1.0
    assert shapes.top_slope[0] == pytest.approx(1.5 / H, rel=1e-12)
    assert shapes.first_moment[0] == pytest.approx(0.275 * MU * H**2, rel=1e-12)  # ∫ μ z φ dz
    assert uniform([CUBIC]).weight_moment[0] == pytest.approx(0.375 * GRAVITY * MU * H, rel=1e-12)  # g ∫ μ φ dz


def test_gravity_softens_by_the_top_load_and_the_towers_own_weight():
    # ∫ N φ'² dz with N = g (m_t + μ (H − z)) and φ' = (3ξ − 1.5ξ²)/H: g/H (6/5 m_t + 3/8 μ H)
    softening = uniform([CUBIC], gravity=False).stiffness - uniform([CUBIC]).stiffness
    assert softening[0, 0] == pytest.approx(GRAVITY / H * (1.2 * TOP + 0.375 * MU * H), rel=1e-12)


def test_two_shapes_of_a_direction_couple_through_full_mass_and_stiffness():
    shapes = uniform([CUBIC, SQUARE], gravity=False)
    # ∫ EI φ₁'' φ₂'' dz = EI/H³ ∫ 3(1 − ξ) 2 dξ = 3 EI/H³; ∫ μ φ₁ φ₂ dz + m_t = 13/60 μ H + m_t
    assert shapes.stiffness[0, 1] == shapes.stiffness[1, 0] == pytest.approx(3.0 * EI / H**3, rel=1e-12)
    assert shapes.stiffness[1, 1] == pytest.approx(4.0 * EI / H**3, rel=1e-12)
    assert shapes.mass[0, 1] == shapes.mass[1, 0] == pytest.approx(13.0 / 60.0 * MU * H + TOP, rel=1e-12)
    assert shapes.mass[1, 1] == pytest.approx(MU * H / 5.0 + TOP, rel=1e-12)


def _nrel_5mw(direction="fore_aft"):
    tower = load_turbine("nrel_5mw").tower
    stiffness = getattr(tower, f"{direction}_stiffness")
    keys = ("fore_aft_shape_1", "fore_aft_shape_2") if direction == "fore_aft" else ("side_side_shape_1",
                                                                                     "side_side_shape_2")  # fmt: skip
    return tower, stiffness, [getattr(tower, key) for key in keys]


@pytest.mark.parametrize("direction", ["fore_aft", "side_side"])
def test_the_nrel_5mw_polynomials_against_a_fine_trapezoid(direction):
    tower, stiffness, coefficients = _nrel_5mw(direction)
    shapes = polynomial_tower_shapes(tower.height, tower.station_fraction, tower.mass_density, stiffness,
                                     tower.top_mass, coefficients)  # fmt: skip
    z = np.linspace(0.0, tower.height, 200_001)
    stations = np.asarray(tower.station_fraction) * tower.height
    mu, ei = np.interp(z, stations, tower.mass_density), np.interp(z, stations, stiffness)
    pieces = 0.5 * (mu[1:] + mu[:-1]) * np.diff(z)
    carried = GRAVITY * (tower.top_mass + np.concatenate([np.cumsum(pieces[::-1])[::-1], [0.0]]))
    xi = z / tower.height
    phi = [np.polynomial.polynomial.polyval(xi, [0.0, 0.0, *c]) for c in coefficients]
    d1 = [np.polynomial.polynomial.polyval(xi, np.polynomial.polynomial.polyder([0.0, 0.0, *c])) / tower.height
          for c in coefficients]  # fmt: skip
    d2 = [np.polynomial.polynomial.polyval(xi, np.polynomial.polynomial.polyder([0.0, 0.0, *c], 2)) / tower.height**2
          for c in coefficients]  # fmt: skip
    for i in range(2):
        for j in range(2):
            mass = np.trapezoid(mu * phi[i] * phi[j], z) + tower.top_mass * phi[i][-1] * phi[j][-1]
            k = np.trapezoid(ei * d2[i] * d2[j], z) - np.trapezoid(carried * d1[i] * d1[j], z)
            assert shapes.mass[i, j] == pytest.approx(mass, rel=1e-8)
            assert shapes.stiffness[i, j] == pytest.approx(k, rel=1e-7)
        assert shapes.top_slope[i] == pytest.approx(d1[i][-1], rel=1e-12)
        assert shapes.first_moment[i] == pytest.approx(np.trapezoid(mu * z * phi[i], z), rel=1e-8)


def test_elastodyns_own_twenty_node_sums_agree_within_two_tenths_of_a_percent():
    # ElastoDyn (Coeff): element masses μ ΔH at the TwrNodes midpoints, TMssAbvNd the mass above each node
    # (half its own element, the top mass on the last), KTFA = Σ EI ΔH φ_i'' φ_j'', KTFAGrav = −g Σ TMssAbvNd
    # ΔH φ_i'², MTFA = TwrTpMass + Σ μ ΔH φ_i²; the quadrature here is exact, so the gap is ElastoDyn's midpoint rule
    tower, stiffness, coefficients = _nrel_5mw()
    n = 20
    dh = tower.height / n
    xi = (np.arange(n) + 0.5) / n
    stations = np.asarray(tower.station_fraction)
    element = np.interp(xi, stations, tower.mass_density) * dh
    above = np.empty(n)
    for j in range(n - 1, -1, -1):
        above[j] = 0.5 * element[j] + (tower.top_mass if j == n - 1 else 0.5 * element[j + 1] + above[j + 1])
    ei = np.interp(xi, stations, stiffness)
    shapes = polynomial_tower_shapes(tower.height, tower.station_fraction, tower.mass_density, stiffness,
                                     tower.top_mass, coefficients)  # fmt: skip
    for i, c in enumerate(coefficients):
        curvature = polynomial_shape(c, xi, 2) / tower.height**2
        slope = polynomial_shape(c, xi, 1) / tower.height
        mass = tower.top_mass + np.sum(element * polynomial_shape(c, xi) ** 2)
        k = np.sum(ei * dh * curvature**2) - GRAVITY * np.sum(above * dh * slope**2)
        assert shapes.mass[i, i] == pytest.approx(mass, rel=2e-4)
        assert shapes.stiffness[i, i] == pytest.approx(k, rel=2e-3)  # 1st: 0.09 %, 2nd: 0.14 %


def test_elastodyns_two_fore_aft_shapes_are_5_percent_stiffer_at_the_top_than_the_beam():
    # the top flexibility of both coordinates, (K⁻¹)·φ(H)·φ(H), weightless: the beam's modes hold the
    # Euler–Bernoulli ∫(H − z)²/EI dz (test_tower_modes.py), ElastoDyn's pair 5.36 % less (its 1st shape alone 5.36 %)
    tower, stiffness, coefficients = _nrel_5mw()
    shapes = polynomial_tower_shapes(tower.height, tower.station_fraction, tower.mass_density, stiffness,
                                     tower.top_mass, coefficients, gravity=False)  # fmt: skip
    z = np.linspace(0.0, tower.height, 20001)
    exact = np.trapezoid((tower.height - z) ** 2 / np.interp(z, np.asarray(tower.station_fraction) * tower.height,
                                                             stiffness), z)  # fmt: skip
    flexibility = shapes.top_shape @ np.linalg.solve(shapes.stiffness, shapes.top_shape)
    assert 1.0 - flexibility / exact == pytest.approx(0.0536, abs=0.0005)


# Jonkman et al. 2009, NREL/TP-500-38060, Table 9-1, FAST column (parked, generator locked) [Hz]
TABLE_9_1_TOWER = {
    "tower 1st fore-aft": 0.3240,
    "tower 1st side-to-side": 0.3120,
    "tower 2nd fore-aft": 2.9003,
    "tower 2nd side-to-side": 2.9361,
}


@pytest.fixture(scope="module")
def polynomial_modes():
    turbine = load_turbine("nrel_5mw", [("tower.mode_shapes", "polynomial")])
    return {m.name: m.frequency for m in system_modes(turbine, 0.0, gearbox="2dof", locked_generator=True)}


@pytest.mark.parametrize("name", sorted(TABLE_9_1_TOWER))
def test_with_elastodyns_shapes_the_tower_modes_are_within_1_percent_of_table_9_1(polynomial_modes, name):
    # beam: 1st fore-aft −2.9 %, the others within 0.2 %; polynomial: +0.3, +0.9, 0.0, +0.6 %
    assert polynomial_modes[name] == pytest.approx(TABLE_9_1_TOWER[name], rel=0.01)


def test_the_polynomial_first_fore_aft_mode_is_3_percent_above_the_beams():
    beam = tower_shapes(load_turbine("nrel_5mw").tower, load_turbine("nrel_5mw").tower.top_mass, "fore_aft")
    tower = load_turbine("nrel_5mw", [("tower.mode_shapes", "polynomial")]).tower
    polynomial = tower_shapes(tower, tower.top_mass, "fore_aft")
    assert polynomial.frequency[0] / beam.frequency[0] - 1.0 == pytest.approx(0.029, abs=0.002)
    assert math.isclose(beam.mass[0, 1], 0.0) and not math.isclose(polynomial.mass[0, 1], 0.0)


def test_with_the_polynomials_the_base_moment_is_the_top_load_carried_down_plus_the_towers_weight():
    # at rest under hub loads: the base moments from the tower room against the statics of the deflected
    # polynomial shapes (the tower's own displaced weight g ∫ μ u dz by a fine trapezoid)
    turbine = load_turbine("nrel_5mw", [("tower.mode_shapes", "polynomial")])
    tower = room.tower_model(turbine, None, turbine.solver.time_step)
    thrust, tilt, lateral, roll = 700e3, 1.5e6, 40e3, 4.2e6
    state = room.tower_initial_state(tower, thrust, roll, tilt, lateral)
    loads = room.tower_top_loads(state, thrust, tilt, lateral, roll, tower, np.empty(4))
    t = turbine.tower
    z = np.linspace(0.0, t.height, 20001)
    mu = np.interp(z, np.asarray(t.station_fraction) * t.height, t.mass_density)
    q = state[0::2]
    top, weight = {}, {}
    for offset, keys in (
        (0, ("fore_aft_shape_1", "fore_aft_shape_2")),
        (2, ("side_side_shape_1", "side_side_shape_2")),
    ):
        c = [getattr(t, key) for key in keys]
        u = sum(q[offset + j] * polynomial_shape(c[j], z / t.height) for j in range(2))
        slope = sum(q[offset + j] * polynomial_shape(c[j], 1.0, 1) / t.height for j in range(2))
        top[offset], weight[offset] = (u[-1], slope), GRAVITY * np.trapezoid(mu * u, z)
    (u_fa, theta_y), (u_ss, theta_x) = top[0], top[2]
    m = tower.rna_mass
    fx_base, fy_base = loads[room.TOP_FX] - m * GRAVITY * theta_y, loads[room.TOP_FY] + m * GRAVITY * theta_x
    expected_my = loads[room.TOP_MY] + t.height * fx_base - u_fa * loads[room.TOP_FZ] + weight[0]
    expected_mx = loads[room.TOP_MX] - t.height * fy_base - u_ss * loads[room.TOP_FZ] + weight[2]
    assert loads[room.BASE_MY] == pytest.approx(expected_my, rel=1e-7)
    assert loads[room.BASE_MX] == pytest.approx(expected_mx, rel=1e-7)
