"""Tower-top loads of an accelerating tower: Newton's and Euler's laws for the rigid rotor-nacelle assembly.

From the undeflected state (not the equilibrium) under hub loads the tower accelerates; the load
the RNA puts on the top is its own loads less its mass times the acceleration of its centre of
mass, ``F = F_hub + m g − m a_c``, with the kinematics of a rigid body on the top (small angles,
roll θ_x about x, the side-to-side displacement positive towards −y):
``a_c = (a_fa + z_c α_y, −a_ss − z_c α_x, −x_c α_y)``; about the top, Euler's law gives
``M_x = M_x,hub − m z_c a_ss − I_x α_x``. The base side-to-side moment adds the tower's own
d'Alembert moment ``−Σ_j S_j q̈_j``. The accelerations come from the modal equations
``q̈ = M⁻¹ (Q − C q̇ − K q)``. Each statement is one of the terms a one-line slip removed or turned
(the mutation pass of issue 23: the static tests hold them all at zero).
"""

import numpy as np
import pytest

from dlcrunner.io.templates import load_turbine
from dlcrunner.structure.rna import rotor_nacelle_body
from dlcrunner.structure.tower import (
    BASE_MX,
    FORE_AFT,
    TOP_FX,
    TOP_FY,
    TOP_FZ,
    TOP_MX,
    _residual_forces,
    generalised_forces,
    tower_model,
    tower_top_loads,
)
from dlcrunner.structure.tower_modes import GRAVITY

THRUST, TILT, LATERAL, ROLL = 6.0e5, 2.0e5, -8.0e4, 3.0e6  # [N], [N m], [N], [N m]


@pytest.fixture(scope="module")
def accelerating():
    turbine = load_turbine("nrel_5mw")
    tower = tower_model(turbine, None, turbine.solver.time_step)
    state = np.zeros(2 * tower.modal_mass.shape[0])  # undeflected, at rest: every load accelerates it
    forces = np.empty(tower.modal_mass.shape[0])
    generalised_forces(tower, THRUST, TILT, LATERAL, ROLL, forces)
    _residual_forces(state, forces, tower)
    q_dd = tower.mass_inverse @ forces
    fa = tower.direction == FORE_AFT
    kinematics = {
        "a_fa": tower.top_shape[fa] @ q_dd[fa], "alpha_y": tower.top_slope[fa] @ q_dd[fa],
        "a_ss": tower.top_shape[~fa] @ q_dd[~fa], "alpha_x": tower.top_slope[~fa] @ q_dd[~fa],
        "inertia_ss": tower.first_moment[~fa] @ q_dd[~fa],
    }  # fmt: skip
    loads = tower_top_loads(state, THRUST, TILT, LATERAL, ROLL, tower, np.empty(tower.modal_mass.shape[0]))
    return rotor_nacelle_body(turbine), tower, kinematics, loads


def test_the_tower_accelerates_in_every_direction(accelerating):
    _, _, k, _ = accelerating
    assert min(abs(k["a_fa"]), abs(k["alpha_y"]), abs(k["a_ss"]), abs(k["alpha_x"])) > 1e-4  # the terms are seen


def test_top_forces_are_the_hub_loads_less_the_rna_mass_times_its_centres_acceleration(accelerating):
    body, tower, k, loads = accelerating
    m, (x_c, z_c) = body.mass, body.centre_of_mass
    a_c = (k["a_fa"] + z_c * k["alpha_y"], -k["a_ss"] - z_c * k["alpha_x"], -x_c * k["alpha_y"])
    hub = (THRUST * tower.shaft_cos, LATERAL, THRUST * tower.shaft_sin - m * GRAVITY)
    lateral = -hub[1] + m * a_c[1]  # the top load is positive towards −y, as the side-to-side motion
    expected = (hub[0] - m * a_c[0], -lateral, hub[2] - m * a_c[2])
    got = (loads[TOP_FX], loads[TOP_FY], loads[TOP_FZ])
    np.testing.assert_allclose(got, expected, rtol=1e-9, atol=1e-6 * m * GRAVITY)


def test_top_roll_moment_takes_the_rna_roll_inertia_and_its_centres_lateral_acceleration(accelerating):
    body, tower, k, loads = accelerating
    static = ROLL * tower.shaft_cos - tower.shaft_height * LATERAL  # θ_x = 0: no weight moment yet
    dynamic = -body.first_moment_z * k["a_ss"] - body.roll_inertia * k["alpha_x"]
    assert abs(body.roll_inertia * k["alpha_x"]) > 1e-3 * abs(static)
    assert loads[TOP_MX] == pytest.approx(static + dynamic, rel=1e-9)


def test_base_side_to_side_moment_takes_the_towers_own_dalembert_moment(accelerating):
    body, tower, k, loads = accelerating
    carried = loads[TOP_MX] - tower.height * (loads[TOP_FY])  # θ_x = x_ss = 0 here
    assert abs(k["inertia_ss"]) > 1e-3 * abs(carried)
    assert loads[BASE_MX] == pytest.approx(carried - k["inertia_ss"], rel=1e-9)


def test_the_blades_tilt_inertia_about_their_centre_is_half_their_polar_inertia():
    """Three blades in the rotor plane (no cone, no tilt): ``Σ m z² = Σ m (y² + z²) / 2`` about their centre."""
    turbine = load_turbine("nrel_5mw", [("rotor.precone", 0.0), ("rotor.shaft_tilt", 0.0)])
    r = turbine.rotor.hub_radius + np.asarray(turbine.blade.structure_fraction) * (
        turbine.rotor.tip_radius - turbine.rotor.hub_radius
    )
    polar = turbine.rotor.n_blades * np.trapezoid(np.asarray(turbine.blade.mass_density) * r**2, r)
    assert rotor_nacelle_body(turbine).blade_tilt_inertia == pytest.approx(polar / 2, rel=0.02)
