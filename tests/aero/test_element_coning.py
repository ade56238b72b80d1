"""Each blade element sees the inflow normal to the coned, deflected blade (AeroDyn's node orientation).

A rigid rotor of the NREL 5 MW (precone β = 2.5° upwind, shaft tilt τ = 5°) in uniform wind ``u``
without shear, shadow or turbulence: the element's normal ``e_n = cos β e_x + sin β e_r`` takes the
tilt's in-plane wind ``u sin τ``, radial ``u sin τ cos ψ`` at azimuth ψ from up, so

    v_n,wind = u (cos τ cos β + sin τ cos ψ sin β_i),     sin β_i = sin β − cos β Σ_j φ_j'(x) q_j,

with the blade bent downwind by the flap modes' displacements ``q_j`` (slope ``φ_j'``). Before, the
element took ``u cos τ cos β`` only: the top and the bottom blades saw the same normal inflow.
And the element forces ``p_n e_n + p_t e_t``, summed as vectors over the rotor, are the rotor's
lateral and vertical forces: the normal force's radial share ``p_n sin β_i`` is in them.
"""

import math

import numpy as np
import pytest

from dlcrunner.aero.blade_rotor import (
    AZIMUTH,
    LOAD_LATERAL,
    LOAD_VERTICAL,
    S_CONE,
    S_PN,
    S_PT,
    S_WIND_NORMAL,
    step_blade_rotor,
)
from dlcrunner.aero.room import aero_model, aero_scratch_shape
from dlcrunner.config import SimulationCase
from dlcrunner.io.templates import load_turbine
from dlcrunner.simulation.setup import kernel_inputs

WIND_SPEED = 8.0  # [m/s]
AZIMUTH_OF_BLADE_1 = 0.3  # [rad], so that no blade is at 0 or 90 degrees


def _case(flap_shape=None):
    overrides = [("aero.tower_shadow", False), ("aero.skewed_wake", "none"), ("blade.flexible", False),
                 ("wind.shear_exponent", 0.0), ("plant.n_turbines", 0)]  # fmt: skip
    turbine = load_turbine("nrel_5mw", overrides)
    inputs = kernel_inputs(turbine, SimulationCase(wind_speed=WIND_SPEED, ti=0.0, duration=1.0))
    if flap_shape is None:
        return turbine, inputs, inputs.models.rotor
    out_of_plane = np.vstack([flap_shape, np.zeros_like(flap_shape[:1])])  # flap 1, flap 2 and a rigid edge
    rotor = aero_model(turbine, out_of_plane_shape=out_of_plane)
    return turbine, inputs, rotor


def _step(turbine, inputs, rotor, flap):
    """One rotor step at the operating point; returns ``(loads, scratch)``."""
    point = inputs.operating_point
    state = inputs.initial_state.rotor[0].copy()
    state[AZIMUTH] = AZIMUTH_OF_BLADE_1
    loads = np.zeros(rotor.n_loads)
    scratch = np.zeros(aero_scratch_shape(rotor))
    rates = np.zeros((turbine.rotor.n_blades, 3))
    step_blade_rotor(rotor.blades, state, inputs.models.wind, 0, 1, point.rotor_speed, point.pitch, (0.0,) * 5, rates,
                     flap, loads, turbine.solver.time_step, scratch)  # fmt: skip
    return loads, scratch


def _geometry(turbine):
    tilt = math.radians(-turbine.rotor.shaft_tilt)  # positive nose-up
    cone = math.radians(-turbine.rotor.precone)  # positive upwind
    azimuths = AZIMUTH_OF_BLADE_1 + 2.0 * math.pi * np.arange(turbine.rotor.n_blades) / turbine.rotor.n_blades
    return tilt, cone, azimuths


def test_the_rigid_coned_element_sees_the_tilts_in_plane_wind():
    turbine, inputs, rotor = _case()
    _, scratch = _step(turbine, inputs, rotor, np.zeros((3, 2)))
    tilt, cone, azimuths = _geometry(turbine)
    n = rotor.blades.radius.size
    for b, psi in enumerate(azimuths):
        expected = WIND_SPEED * (math.cos(tilt) * math.cos(cone) + math.sin(tilt) * math.cos(psi) * math.sin(cone))
        np.testing.assert_allclose(scratch[S_WIND_NORMAL, b * n : (b + 1) * n], expected, rtol=1e-13)
    top, bottom = WIND_SPEED * math.sin(tilt) * math.sin(cone) * np.array([1.0, -1.0])
    assert top == pytest.approx(0.0304, abs=1e-4)  # [m/s]: the upper blade's, the lower blade's share


def test_the_bent_blade_is_coned_by_its_flap_slope():
    turbine, _, rotor0 = _case()
    length = turbine.rotor.tip_radius - turbine.rotor.hub_radius
    x = rotor0.blades.span
    shapes = np.stack([(x / length) ** 2, x / length * (1.0 - x / length)])  # [-] quadratic: its slope is exact
    turbine, inputs, rotor = _case(shapes)
    flap = np.zeros((3, 2))
    flap[1] = 2.0, -0.5  # [m] blade 2 bent downwind by the first mode
    _, scratch = _step(turbine, inputs, rotor, flap)
    tilt, cone, azimuths = _geometry(turbine)
    slope = 2.0 * 2.0 * x / length**2 - 0.5 * (1.0 - 2.0 * x / length) / length  # [-] dw/dx of the bent blade
    sin_local = math.sin(cone) - math.cos(cone) * slope
    n = x.size
    np.testing.assert_allclose(scratch[S_CONE, n : 2 * n], sin_local, rtol=1e-12, atol=1e-15)
    expected = WIND_SPEED * (math.cos(tilt) * math.cos(cone) + math.sin(tilt) * math.cos(azimuths[1]) * sin_local)
    np.testing.assert_allclose(scratch[S_WIND_NORMAL, n : 2 * n], expected, rtol=1e-12)
    assert sin_local[-1] < -0.02  # the tip bent 2 m downwind is coned downwind, against the 2.5° upwind precone
    np.testing.assert_allclose(scratch[S_CONE, :n], math.sin(cone), rtol=1e-15)  # blade 1 unbent


def test_the_rotors_side_forces_are_the_vector_sum_of_the_element_forces():
    # p_n along the local normal (cos β_i e_x + sin β_i e_r), p_t along the direction of rotation, in 3-D
    turbine, _, rotor0 = _case()
    length = turbine.rotor.tip_radius - turbine.rotor.hub_radius
    shapes = np.stack([(rotor0.blades.span / length) ** 2, np.zeros_like(rotor0.blades.span)])
    turbine, inputs, rotor = _case(shapes)
    flap = np.array([[3.0, 0.0], [1.0, 0.0], [-0.5, 0.0]])  # [m] unequal: the radial shares do not cancel
    loads, scratch = _step(turbine, inputs, rotor, flap)
    tilt, _, azimuths = _geometry(turbine)
    blades = rotor.blades
    n = blades.radius.size
    total = np.zeros(3)  # (shaft axis, y, the rotor plane's up)
    for b, psi in enumerate(azimuths):
        e = slice(b * n, (b + 1) * n)
        sin_local = scratch[S_CONE, e]
        radial = np.array([0.0, -math.sin(psi), math.cos(psi)])
        tangential = np.array([0.0, -math.cos(psi), -math.sin(psi)])
        axial = np.array([1.0, 0.0, 0.0])
        p_n, p_t = scratch[S_PN, e] * blades.width, scratch[S_PT, e] * blades.width
        total += np.sum(p_n * np.sqrt(1.0 - sin_local**2)) * axial + np.sum(p_n * sin_local) * radial
        total += np.sum(p_t) * tangential
    assert loads[LOAD_LATERAL] == pytest.approx(total[1], rel=1e-12)
    assert loads[LOAD_VERTICAL] == pytest.approx(total[2] * math.cos(tilt), rel=1e-12)
    radial_share = sum(np.sum(scratch[S_PN, b * n:(b + 1) * n] * blades.width * scratch[S_CONE, b * n:(b + 1) * n])
                       * -math.sin(psi) for b, psi in enumerate(azimuths))  # fmt: skip
    assert abs(radial_share) > 1e3  # [N]: the radial shares are a visible part of the lateral force
