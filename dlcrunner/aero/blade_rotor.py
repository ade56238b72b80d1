"""Per-blade unsteady BEM rotor: every element of every blade in its own local inflow, each step.

Contract (as every kernel room): the parameter record :class:`BladeRotor`, its builder
:func:`blade_rotor` from the validated turbine, the initial state :func:`blade_rotor_initial_state`
and the numba step :func:`step_blade_rotor`, which returns the loads at the start of the step in
the ``loads`` array (layout :data:`LOAD_TORQUE` …, :func:`blade_load_index`) and advances the
induction and separation states over the step.

Local inflow of element ``i`` of blade ``b`` at azimuth ``ψ_b = ψ + 2π b/B`` (ψ = 0: blade 1
up, rotating about the downwind shaft axis): the wind room's field at the element's point
(mean wind with shear plus turbulence, :func:`dlcrunner.wind.inflow.wind_velocity_at`), the
potential-flow tower shadow (:mod:`.tower_shadow`), shaft tilt and precone, the tower top's
fore-aft and side-to-side velocities and the blade's own modal velocities (so aerodynamic
damping arises by itself), then the induced velocities carried as states
(:mod:`.unsteady_bem`, ``aero.dynamic_inflow``) and Øye's dynamic stall (:mod:`.dynamic_stall`, both selectable).

Frames and signs: the shaft axis ``n_s`` points downwind, tilted nose-up by ``−shaft_tilt``; a
blade's tangential unit vector ``t_b`` points in the direction of rotation. Normal force ``p_n``
is positive downwind, tangential force ``p_t`` positive in the direction of rotation (driving).
The root moments are in the coned, unpitched blade frame (OpenFAST's ``c`` frame):
out-of-plane (flap) ``Σ p_n x dr`` (≈ ``RootMyc``, positive bending the tip downwind) and
in-plane (edge) ``Σ p_t x dr`` (≈ ``RootMxc``, positive with the driving force), ``x`` the span
from the root.

References
----------
.. [1] M. O. L. Hansen, *Aerodynamics of Wind Turbines*, 3rd ed., Routledge, 2015, ch. 10, 12.
.. [2] J. Jonkman et al., *OpenFAST AeroDyn v15 user guide and theory manual*, NREL, 2023
   (frames, tower potential flow, nodal loads).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from dlcrunner.aero.arctangent import inflow_angle
from dlcrunner.aero.bem import steady_bem
from dlcrunner.aero.blade import blade_aerodynamics
from dlcrunner.aero.dynamic_stall import OYE_A, dynamic_lift, separation_step_of, stall_tables
from dlcrunner.aero.skewed_wake import redistribute_induction
from dlcrunner.aero.tower_shadow import tower_shadow_factor
from dlcrunner.aero.unsteady_bem import (
    OYE_K,
    decay,
    dynamic_inflow_step_of,
    inflow_time_constant,
    prandtl_coefficients,
    prandtl_loss_of,
    quasi_steady_induction_of,
    second_time_constant_factor,
)
from dlcrunner.numerics.azimuth import azimuth_offsets, blade_trig_of
from dlcrunner.wind.inflow import wind_plane_position, wind_velocity_in_plane

__all__ = [
    "BLADE_LOAD_SIZE",
    "BladeRotor",
    "ELEMENT_STATE_SIZE",
    "LOAD_LATERAL",
    "LOAD_THRUST",
    "LOAD_TILT",
    "LOAD_TORQUE",
    "LOAD_TSR",
    "LOAD_VERTICAL",
    "LOAD_WIND",
    "LOAD_YAW",
    "ROTOR_LOAD_SIZE",
    "blade_load_index",
    "blade_rotor",
    "blade_rotor_initial_state",
    "blade_rotor_state_size",
    "turbine_blade_aerodynamics",
    "rotor_load_size",
    "rotor_scratch_shape",
    "step_blade_rotor",
    "with_air_density",
]

# rotor loads at the hub, in the loads array [N m] or [N]; then BLADE_LOAD_SIZE values per blade.
# LOAD_WIND and LOAD_TSR are the free stream's rotor-effective wind and λ, which the rotor room
# (aero.room.step_aero) fills from the wind room for either rotor model
LOAD_TORQUE, LOAD_THRUST, LOAD_TILT, LOAD_YAW, LOAD_LATERAL, LOAD_VERTICAL, LOAD_WIND, LOAD_TSR = range(8)
ROTOR_LOAD_SIZE = 8
# per blade: aerodynamic root flap and edge moments [N m], modal forces of flap 1, flap 2, edge 1 [N]
BLADE_FLAP, BLADE_EDGE, BLADE_Q_FLAP1, BLADE_Q_FLAP2, BLADE_Q_EDGE1 = range(5)
BLADE_LOAD_SIZE = 5

# rotor state: azimuth [rad], the rotor-mean axial induction of the last step [-], then per blade
# and element: induced velocities W_a, W_t, Øye's intermediate W_int,a, W_int,t, the last
# quasi-steady W_qs,a, W_qs,t [m/s] and the separation function f [-]
AZIMUTH, MEAN_INDUCTION = 0, 1
ELEMENT_BASE = 2
WA, WT, WIA, WIT, QSA, QST, SEPARATION = range(7)
ELEMENT_STATE_SIZE = 7
# rows of the step's work array (rotor_scratch_shape), one column per blade element (blade-major):
# the inflow and load quantities handed from one pass over the elements to the next
(S_NORMAL, S_WIND_NORMAL, S_VN, S_VT, S_SIN, S_COS, S_SPEED_SQUARED, S_SPEED, S_POSITION, S_LIFT, S_PN,
 S_PT, S_QS_A, S_QS_T, S_BLADE_SIN, S_BLADE_COS, S_LOSS, S_CONE) = range(18)  # fmt: skip
# (S_BLADE_SIN and S_BLADE_COS hold sin ψ_b, cos ψ_b of each blade in the first n_blades columns;
# S_CONE the sine of each element's local coning, precone less the deflected blade's flap slope)
SCRATCH_ROWS = 18
QUASI_STEADY_RELAXATION = 0.5
"""``aero.dynamic_inflow = none``: the share of ``F (W_qs − W)`` taken per step [-] (see :func:`_induction_pass`)."""
# columns of the polar table
POLAR_LIFT, POLAR_DRAG, POLAR_INVISCID, POLAR_SEPARATED, POLAR_SEPARATION = range(5)


class BladeRotor(NamedTuple):
    """Blade elements, polars with their dynamic-stall tables, and the rotor geometry."""

    n_blades: int  # [-]
    radius: np.ndarray  # [m] element radius from the shaft axis (coned), (n_element,)
    span: np.ndarray  # [m] element position along the blade from the root, (n_element,)
    width: np.ndarray  # [m] element width (trapezoidal weights), (n_element,)
    chord: np.ndarray  # [m]
    twist: np.ndarray  # [rad] positive towards feather
    active: np.ndarray  # [-] 1 where Prandtl's factor is not identically 0 (not at the hub or tip node)
    cone_offset: np.ndarray  # [m] upwind offset of the element by the precone
    alpha_start: float  # [rad] uniform polar grid
    alpha_step: float  # [rad]
    polar: np.ndarray  # [-] (n_element, n_alpha, 5): POLAR_LIFT, _DRAG, _INVISCID, _SEPARATED, _SEPARATION
    dynamic_stall: bool  # [-] Øye's separation lag on (else static polars)
    dynamic_inflow: bool  # [-] Øye's dynamic inflow on (else the quasi-steady induction of each step)
    skewed_wake: bool  # [-] Pitt & Peters' skewed-wake redistribution of the axial induction on
    hub_radius: float  # [m]
    tip_radius: float  # [m]
    air_density: float  # [kg/m^3]
    cos_cone: float  # [-]
    sin_cone: float  # [-] positive coned upwind
    cos_tilt: float  # [-]
    sin_tilt: float  # [-] positive nose-up
    shadow: bool  # [-] tower shadow on
    overhang: float  # [m] hub centre upwind of the tower axis
    hub_height: float  # [m]
    tower_height: float  # [m]
    tower_base_radius: float  # [m]
    tower_top_radius: float  # [m]
    out_of_plane_shape: np.ndarray  # [-] flap 1, flap 2, edge 1 out of the rotor plane at the elements (3, n)
    in_plane_shape: np.ndarray  # [-] their in-plane components (3, n) (untwisted: only the edge's)
    flap_slope: np.ndarray  # [1/m] d/dx of the flap modes' out-of-plane parts (2, n): the bent blade's coning
    # per-element constants of the step, taken once at build time (n_element,)
    tip_loss: np.ndarray  # [-] B (R − r)/(2r): Prandtl's tip exponent times sin φ
    hub_loss: np.ndarray  # [-] B (r − R_h)/(2 R_h): its hub exponent times sin φ
    momentum_gain: np.ndarray  # [m^2/kg] B/(4πρr) of the quasi-steady induction
    inverse_tau_ratio: np.ndarray  # [-] τ₁/τ₂ = 1/(0.39 − 0.26 (r/R)²)
    stall_gain: np.ndarray  # [1/m] 1/(A c) of Øye's separation lag τ = A c/V
    half_rho_chord: np.ndarray  # [kg/m^2] ½ ρ c
    induction_weight: np.ndarray  # [-] r dr (active) over B Σ r dr: the rotor-mean induction's weights
    radius_ratio: np.ndarray  # [-] r/R of the skewed-wake correction
    alpha_inverse_step: float  # [1/rad] 1/alpha_step of the polar grid
    azimuth_offsets: np.ndarray  # [-] (sin, cos) of each blade's azimuth offset 2π b / B (numerics.azimuth)


def turbine_blade_aerodynamics(turbine):
    """The steady BEM's blade description of ``turbine`` (:func:`dlcrunner.aero.blade.blade_aerodynamics`)."""
    blade, rotor = turbine.blade, turbine.rotor
    airfoils = {name: {"alpha": t.alpha, "cl": t.cl, "cd": t.cd} for name, t in turbine.airfoils.items()}
    return blade_aerodynamics(
        blade.span, blade.chord, blade.twist, blade.airfoil, airfoils, rotor.n_blades, rotor.tip_radius,
        rotor.hub_radius,
    )  # fmt: skip


def blade_rotor(turbine, out_of_plane_shape=None, in_plane_shape=None) -> BladeRotor:
    """The per-blade rotor of ``turbine`` (mode shapes at the elements from the structure room; none: rigid).

    Parameters
    ----------
    turbine : Turbine
        Validated turbine (``[blade]``, ``[airfoils]``, ``[rotor]``, ``[tower]``, ``[aero]``) [-].
    out_of_plane_shape, in_plane_shape : ndarray, optional
        The blade modes (flap 1, flap 2, edge 1) at the aerodynamic stations, (3, n_element), out of
        and in the rotor plane (:func:`dlcrunner.structure.blades.blade_model`) [-]. The elements'
        structural velocity is ``Σ_j a_j q̇_j`` and the modal force ``Q_j = Σ (p_n a_x,j + p_t a_y,j) dr``.
    """
    rotor, tower = turbine.rotor, turbine.tower
    aero = turbine_blade_aerodynamics(turbine)
    tables = stall_tables(aero.alpha, aero.lift, aero.drag)
    cone = math.radians(-rotor.precone)  # ElastoDyn: negative precone cones the blades upwind
    tilt = math.radians(-rotor.shaft_tilt)  # ElastoDyn: negative shaft tilt raises the rotor's upwind end
    n = aero.radius.size
    active = ((aero.radius > rotor.hub_radius) & (aero.radius < rotor.tip_radius)).astype(np.float64)
    shadow = bool(
        turbine.aero.tower_shadow
        and rotor.overhang is not None
        and tower.base_diameter is not None
        and tower.top_diameter is not None
    )
    radius = np.ascontiguousarray(aero.radius * math.cos(cone))
    span = np.ascontiguousarray(aero.radius - rotor.hub_radius)
    oop = np.zeros((3, n)) if out_of_plane_shape is None else np.asarray(out_of_plane_shape, dtype=np.float64)
    tip_loss, hub_loss = prandtl_coefficients(radius, float(rotor.hub_radius), float(rotor.tip_radius), rotor.n_blades)
    rho = float(turbine.wind.air_density)
    weights = radius * aero.element_width * active
    return BladeRotor(
        n_blades=int(rotor.n_blades),
        radius=radius,
        span=span,
        width=np.ascontiguousarray(aero.element_width),
        chord=np.ascontiguousarray(aero.chord),
        twist=np.ascontiguousarray(aero.twist),
        active=active,
        cone_offset=np.ascontiguousarray(aero.radius * math.sin(cone)),
        alpha_start=tables.alpha_start,
        alpha_step=tables.alpha_step,
        polar=np.ascontiguousarray(
            np.stack([tables.lift, tables.drag, tables.inviscid, tables.separated, tables.separation], axis=-1)
        ),
        dynamic_stall=turbine.aero.dynamic_stall == "oye",
        dynamic_inflow=turbine.aero.dynamic_inflow == "oye",
        skewed_wake=turbine.aero.skewed_wake == "pitt_peters",
        hub_radius=float(rotor.hub_radius),
        tip_radius=float(rotor.tip_radius),
        air_density=float(turbine.wind.air_density),
        cos_cone=math.cos(cone),
        sin_cone=math.sin(cone),
        cos_tilt=math.cos(tilt),
        sin_tilt=math.sin(tilt),
        shadow=shadow,
        overhang=float(rotor.overhang or 0.0),
        hub_height=float(rotor.hub_height),
        tower_height=float(tower.height),
        tower_base_radius=0.5 * float(tower.base_diameter or 0.0),
        tower_top_radius=0.5 * float(tower.top_diameter or 0.0),
        out_of_plane_shape=np.ascontiguousarray(oop),
        in_plane_shape=np.ascontiguousarray(
            np.zeros((3, n)) if in_plane_shape is None else in_plane_shape, dtype=np.float64
        ),  # fmt: skip
        flap_slope=np.ascontiguousarray(np.gradient(oop[:2], span, axis=1, edge_order=2)),
        tip_loss=np.ascontiguousarray(tip_loss),
        hub_loss=np.ascontiguousarray(hub_loss),
        momentum_gain=np.ascontiguousarray(rotor.n_blades / (4.0 * math.pi * rho * radius)),
        inverse_tau_ratio=np.ascontiguousarray(1.0 / second_time_constant_factor(radius, float(rotor.tip_radius))),
        stall_gain=np.ascontiguousarray(1.0 / (OYE_A * aero.chord)),
        half_rho_chord=np.ascontiguousarray(0.5 * rho * aero.chord),
        induction_weight=np.ascontiguousarray(weights / (rotor.n_blades * np.sum(weights))),
        radius_ratio=np.ascontiguousarray(radius / (float(rotor.tip_radius) * math.cos(cone))),
        alpha_inverse_step=1.0 / tables.alpha_step,
        azimuth_offsets=azimuth_offsets(rotor.n_blades),
    )


def with_air_density(rotor: BladeRotor, air_density: float) -> BladeRotor:
    """The same rotor in air of another density, every field that depends on it rescaled.

    Parameters
    ----------
    rotor : BladeRotor
        Built rotor record (:func:`blade_rotor`) [-].
    air_density : float
        New air density ρ [kg/m^3] (> 0; e.g. ~0 for modes in vacuum).

    Returns
    -------
    BladeRotor
        ``air_density``, ``half_rho_chord`` (½ρc) and ``momentum_gain`` (B/(4πρr)) for the new ρ;
        the element loads scale with ρ, the induction does not.
    """
    if not air_density > 0.0:
        raise ValueError(f"air density {air_density!r} kg/m^3 must be > 0")
    ratio = air_density / rotor.air_density
    return rotor._replace(
        air_density=float(air_density),
        half_rho_chord=rotor.half_rho_chord * ratio,
        momentum_gain=rotor.momentum_gain / ratio,
    )


def blade_rotor_state_size(rotor: BladeRotor) -> int:
    """Length of one instance's rotor state [-]."""
    return ELEMENT_BASE + rotor.n_blades * rotor.radius.size * ELEMENT_STATE_SIZE


def rotor_scratch_shape(rotor: BladeRotor) -> tuple[int, int]:
    """Shape of the work array of :func:`step_blade_rotor` [-]: (SCRATCH_ROWS, n_blades × n_element)."""
    return SCRATCH_ROWS, rotor.n_blades * rotor.radius.size


def rotor_load_size(n_blades: int) -> int:
    """Length of the loads array of a rotor with ``n_blades`` [-]."""
    return ROTOR_LOAD_SIZE + n_blades * BLADE_LOAD_SIZE


@njit(cache=True, inline="always")
def blade_load_index(blade, quantity):
    """Index of ``quantity`` (``BLADE_FLAP`` …) of ``blade`` (0-based) in the loads array [-]."""
    return ROTOR_LOAD_SIZE + blade * BLADE_LOAD_SIZE + quantity


@njit(cache=True, inline="always")
def _polar_at(polar, element, cell, weight, column):
    # the five coefficients of one angle sit side by side: one lookup touches two cache lines
    low = polar[element, cell, column]
    return low + weight * (polar[element, cell + 1, column] - low)


@njit(cache=True, inline="always")
def _element_index(rotor, blade, element):
    return ELEMENT_BASE + (blade * rotor.radius.shape[0] + element) * ELEMENT_STATE_SIZE


def blade_rotor_initial_state(rotor: BladeRotor, turbine, wind_speed: float, rotor_speed: float, pitch: float):
    """Rotor state at the steady BEM solution in uniform ``wind_speed`` [m/s], ``rotor_speed`` [rad/s], ``pitch`` [rad].

    The induced velocities start at the steady solution of :func:`dlcrunner.aero.bem.steady_bem`
    (uniform inflow, no shear); the kernel's settling phase then brings them to the sheared,
    tilted, shadowed equilibrium before ``t = 0``.
    """
    aero = turbine_blade_aerodynamics(turbine)
    v = max(wind_speed, 0.1)
    solution = steady_bem(aero, max(rotor_speed * turbine.rotor.tip_radius / v, 1e-3), pitch)
    state = np.zeros(blade_rotor_state_size(rotor))
    n = rotor.radius.size
    axial = solution.axial_induction * v * rotor.active
    tangential = solution.tangential_induction * rotor_speed * rotor.radius * rotor.active
    alpha = solution.angle_of_attack
    for b in range(rotor.n_blades):
        for i in range(n):
            k = ELEMENT_BASE + (b * n + i) * ELEMENT_STATE_SIZE
            state[k + WA] = state[k + WIA] = state[k + QSA] = axial[i]
            state[k + WT] = state[k + WIT] = state[k + QST] = tangential[i]
            state[k + SEPARATION] = float(np.interp(alpha[i], _grid(rotor), rotor.polar[i, :, POLAR_SEPARATION]))
    weights = rotor.radius * rotor.width * rotor.active
    state[MEAN_INDUCTION] = float(np.sum(solution.axial_induction * weights) / np.sum(weights))
    return state


def _grid(rotor: BladeRotor) -> np.ndarray:
    return rotor.alpha_start + rotor.alpha_step * np.arange(rotor.polar.shape[1])


@njit(cache=True, inline="always")
def step_blade_rotor(rotor, state, wind, step, instance, rotor_speed, pitch, hub_velocity, blade_rates, blade_flap,
                     loads, dt, scratch):  # fmt: skip
    """Loads at the start of the step into ``loads``; advance induction and separation over ``dt``.

    Parameters
    ----------
    rotor : BladeRotor
        Blade elements and geometry [-].
    state : ndarray
        This instance's rotor state (azimuth first), advanced in place [SI].
    wind : WindModel
        Inflow, sampled per element [-].
    step, instance : int
        Mechanical step and turbine instance [-].
    rotor_speed : float
        Rotor speed [rad/s].
    pitch : float
        Collective pitch [rad].
    hub_velocity : tuple of float
        The tower top's motion as the rotor sees it (:func:`dlcrunner.structure.tower.tower_top_velocity`):
        the hub's fore-aft (downwind) and side-to-side (the tower room's coordinate, towards −y)
        velocities [m/s], the top's tilt and roll rates [rad/s] (an element ``z`` above the
        hub moves downwind by ``ω_y z``; the roll adds ``ω_x r cos τ`` to its speed in the plane and,
        about the tilted hub's z axis, moves it downwind by ``ω_x sin τ r sin ψ``)
        and its tilt angle θ_y [rad] (the skewed wake's disk orientation).
    blade_rates : ndarray
        Modal velocities of flap 1, flap 2, edge 1 per blade, (n_blades, 3) [m/s].
    blade_flap : ndarray
        Modal displacements of flap 1 and flap 2 per blade, (n_blades, 2) [m] (the deflected blade's slope).
    loads : ndarray
        Output, :func:`rotor_load_size` values [N], [N m] (see the module constants).
    dt : float
        Mechanical step [s].
    scratch : ndarray
        Work array of :func:`rotor_scratch_shape` [SI].

    Notes
    -----
    Each element's normal is that of the coned, deflected blade, ``e_n = cos β_i e_x + sin β_i e_r``
    (``e_x`` the shaft axis downwind, ``e_r`` radially out in the rotor plane), with the local
    upwind coning ``sin β_i = sin β − cos β Σ_j φ_j'(x_i) q_j`` (precone β less the flap modes'
    slope), as AeroDyn takes each node's orientation from the structure: the inflow normal to the
    element is ``v_n = (u cos τ − w sin τ) cos β + V_r sin β_i`` with ``V_r`` the in-plane wind's
    radial component (the shaft tilt's ``u sin τ cos ψ``, a lateral or vertical gust), and the
    normal force's radial component ``p_n sin β_i`` enters the rotor's lateral and vertical
    forces. Under the tilt this gives a once-per-revolution difference between the upper and
    the lower blade, so a mean lateral force (−0.4 kN of the precone, more and of the other sign
    of a blade bent downwind, at 8 m/s for the NREL 5 MW; docs/openfast-reference.md).

    The elements are independent within a step, so the work runs as short passes over all of
    them (inflow; inflow angle and polar position; lift and stall; quasi-steady induction; Øye's filter;
    load sums), the
    quantities handed on in ``scratch``: each pass's iterations overlap in the processor, where
    one long pass per element would wait on its own chain of square root, arctangent, table
    lookup and exponentials. The arithmetic is the same as element by element.

    With ``aero.skewed_wake = pitt_peters`` the quasi-steady induction is that of the
    axisymmetric (unskewed) induction state, and the loads are those of the state redistributed
    by :func:`dlcrunner.aero.skewed_wake.redistribute_induction`: the order of AeroDyn's BEMT
    (the BEM solution, its dynamic filter, then the skewed-wake correction of the induction the
    loads see), at the cost of a second inflow angle and polar lookup per element.
    """
    disk_wind = _inflow_pass(rotor, state, wind, step, instance, rotor_speed, hub_velocity, blade_rates, blade_flap,
                             scratch)  # fmt: skip
    _angle_pass(rotor, pitch, scratch)
    _lift_pass(rotor, state, dt, scratch, not rotor.skewed_wake)
    _quasi_steady_pass(rotor, state, scratch)
    if rotor.skewed_wake:  # the loads with the induction redistributed; the momentum balance without (AeroDyn)
        first = _element_index(rotor, 0, 0) + WA
        redistribute_induction(rotor, state, MEAN_INDUCTION, first, ELEMENT_STATE_SIZE, disk_wind, hub_velocity,
                               scratch[S_VN], scratch[S_BLADE_SIN], scratch[S_BLADE_COS])  # fmt: skip
        _angle_pass(rotor, pitch, scratch)
        _lift_pass(rotor, state, dt, scratch, True)
    _induction_pass(rotor, state, wind, dt, scratch)
    _load_pass(rotor, loads, scratch)


@njit(cache=True, inline="always")
def _inflow_pass(rotor, state, wind, step, instance, rotor_speed, hub_velocity, blade_rates, blade_flap, scratch):
    """Free-stream and relative inflow of every element: normal, its wind part, and v_n, v_t [m/s]; local coning."""
    n = rotor.radius.shape[0]
    fa_velocity, ss_velocity, tilt_rate, roll_rate, _ = hub_velocity
    u_sum = v_sum = w_sum = 0.0
    plane = wind_plane_position(wind, step)  # the box's planes of this step, for every element
    cos_tilt, sin_tilt, cos_cone, sin_cone = rotor.cos_tilt, rotor.sin_tilt, rotor.cos_cone, rotor.sin_cone
    normal_fa = fa_velocity * cos_tilt * cos_cone
    normal_tilt = tilt_rate * cos_tilt * cos_cone  # per metre above the hub
    # the roll's component about the tilted hub's z axis (ω_x sin τ) moves an element at r sin ψ downwind
    normal_roll = roll_rate * sin_tilt * cos_cone
    spin = rotor_speed + roll_rate * cos_tilt  # the rotor's speed in space: relative to the nacelle plus its roll
    sin_first, cos_first = math.sin(state[AZIMUTH]), math.cos(state[AZIMUTH])  # blade 1's; the others rotated
    for b in range(rotor.n_blades):
        s, c = blade_trig_of(sin_first, cos_first, rotor.azimuth_offsets, b)
        scratch[S_BLADE_SIN, b] = s
        scratch[S_BLADE_COS, b] = c
        flap1_rate, flap2_rate, edge_rate = blade_rates[b, 0], blade_rates[b, 1], blade_rates[b, 2]
        flap1, flap2 = blade_flap[b, 0], blade_flap[b, 1]
        for i in range(n):
            e = b * n + i
            r = rotor.radius[i]
            y = -r * s
            z_plane = r * c
            u, v, w = wind_velocity_in_plane(wind, plane, step, instance, y, z_plane * cos_tilt)
            if rotor.shadow:
                u *= tower_shadow_factor(rotor, y, z_plane, rotor.cone_offset[i])
            u_sum += u
            v_sum += v
            w_sum += w
            up = u * sin_tilt + w * cos_tilt  # the wind's in-plane components: up, and v along y
            cone = sin_cone - cos_cone * (rotor.flap_slope[0, i] * flap1 + rotor.flap_slope[1, i] * flap2)
            wind_normal = (u * cos_tilt - w * sin_tilt) * cos_cone + (c * up - s * v) * cone
            wind_tangential = -v * c - s * up
            out_of_plane, in_plane = rotor.out_of_plane_shape, rotor.in_plane_shape
            normal = (wind_normal - normal_fa - normal_tilt * z_plane - normal_roll * r * s
                      - out_of_plane[0, i] * flap1_rate - out_of_plane[1, i] * flap2_rate
                      - out_of_plane[2, i] * edge_rate - ss_velocity * s * cone)  # fmt: skip
            structure = in_plane[0, i] * flap1_rate + in_plane[1, i] * flap2_rate + in_plane[2, i] * edge_rate
            tangential = spin * r + ss_velocity * c + structure - wind_tangential
            k = _element_index(rotor, b, i)
            scratch[S_NORMAL, e] = normal
            scratch[S_CONE, e] = cone
            scratch[S_WIND_NORMAL, e] = wind_normal
            scratch[S_VN, e] = normal - state[k + WA]
            scratch[S_VT, e] = tangential + state[k + WT]
    inverse_count = 1.0 / (rotor.n_blades * n)
    return u_sum * inverse_count, v_sum * inverse_count, w_sum * inverse_count


@njit(cache=True, inline="always")
def _angle_pass(rotor, pitch, scratch):
    """Relative speed, inflow angle φ (sine, cosine) and the angle of attack's place on the polar grid."""
    n = rotor.radius.shape[0]
    alpha_start, alpha_inverse_step = rotor.alpha_start, rotor.alpha_inverse_step
    for b in range(rotor.n_blades):
        for i in range(n):
            e = b * n + i
            vn, vt = scratch[S_VN, e], scratch[S_VT, e]
            speed_squared = vn * vn + vt * vt
            speed = math.sqrt(speed_squared) + 1e-12
            inverse_speed = 1.0 / speed
            alpha = inflow_angle(vn, vt) - rotor.twist[i] - pitch
            if alpha < -math.pi or alpha >= math.pi:
                alpha = (alpha + math.pi) % (2.0 * math.pi) - math.pi
            scratch[S_SIN, e] = vn * inverse_speed
            scratch[S_COS, e] = vt * inverse_speed
            scratch[S_SPEED_SQUARED, e] = speed_squared
            scratch[S_SPEED, e] = speed
            scratch[S_POSITION, e] = (alpha - alpha_start) * alpha_inverse_step


@njit(cache=True, inline="always")
def _lift_pass(rotor, state, dt, scratch, advance):
    """Lift and drag of every element from its polar (Øye's lagged separation, advanced over ``dt`` if ``advance``)."""
    n = rotor.radius.shape[0]
    n_alpha = rotor.polar.shape[1]
    polar = rotor.polar
    for b in range(rotor.n_blades):
        for i in range(n):
            e = b * n + i
            position = scratch[S_POSITION, e]
            cell = min(max(int(position), 0), n_alpha - 2)
            weight = position - cell
            if rotor.dynamic_stall:
                k = _element_index(rotor, b, i)
                separation = state[k + SEPARATION]
                cl = dynamic_lift(
                    separation,
                    _polar_at(polar, i, cell, weight, POLAR_INVISCID),
                    _polar_at(polar, i, cell, weight, POLAR_SEPARATED),
                )
                static_separation = _polar_at(polar, i, cell, weight, POLAR_SEPARATION)
                step_ratio = dt * max(scratch[S_SPEED, e], 0.1) * rotor.stall_gain[i]
                if advance:
                    state[k + SEPARATION] = separation_step_of(separation, static_separation, step_ratio)
            else:
                cl = _polar_at(polar, i, cell, weight, POLAR_LIFT)
            cd = _polar_at(polar, i, cell, weight, POLAR_DRAG)
            pressure = rotor.half_rho_chord[i] * scratch[S_SPEED_SQUARED, e]
            lift = pressure * cl
            drag = pressure * cd
            sin_phi, cos_phi = scratch[S_SIN, e], scratch[S_COS, e]
            active = rotor.active[i]
            scratch[S_LIFT, e] = lift
            scratch[S_PN, e] = (lift * cos_phi + drag * sin_phi) * active
            scratch[S_PT, e] = (lift * sin_phi - drag * cos_phi) * active


@njit(cache=True, inline="always")
def _quasi_steady_pass(rotor, state, scratch):
    """The induced velocities each element's lift would sustain in a steady wake (Prandtl, Buhl) [m/s]."""
    n = rotor.radius.shape[0]
    for b in range(rotor.n_blades):
        for i in range(n):
            e = b * n + i
            sin_phi, cos_phi = scratch[S_SIN, e], scratch[S_COS, e]
            loss = prandtl_loss_of(rotor.tip_loss[i], rotor.hub_loss[i], sin_phi)
            qs_a, qs_t = quasi_steady_induction_of(
                scratch[S_LIFT, e], sin_phi, cos_phi, rotor.momentum_gain[i], loss, scratch[S_NORMAL, e],
                state[_element_index(rotor, b, i) + WA],
            )  # fmt: skip
            active = rotor.active[i]
            scratch[S_QS_A, e] = qs_a * active
            scratch[S_QS_T, e] = qs_t * active
            scratch[S_LOSS, e] = loss


@njit(cache=True, inline="always")
def _induction_pass(rotor, state, wind, dt, scratch):
    """Øye's filter of every element's induced velocities over ``dt``; the rotor-mean induction.

    Notes
    -----
    With ``aero.dynamic_inflow = none`` the filter is replaced by one relaxed fixed-point step
    of the BEM per time step, ``W ← W + r F (W_qs − W)`` with ``r`` = :data:`QUASI_STEADY_RELAXATION`
    and Prandtl's factor F: its fixed point is the quasi-steady induction (the steady BEM's, the
    same as Øye's), reached within a few steps where F ≈ 1. The plain iteration ``W ← W_qs``
    diverges in an alternating cycle at the tip, where ``∂W_qs/∂W ∝ 1/F``; the factor F keeps
    the step stable there (the tip element, which carries almost no load, then follows in about
    ``Δt/(r F)``).
    """
    n = rotor.radius.shape[0]
    tau1 = inflow_time_constant(rotor.tip_radius, wind.mean_speed, state[MEAN_INDUCTION])
    decay1 = decay(dt / tau1)
    step_over_tau1 = dt / tau1
    rate_weight = OYE_K * tau1 / dt
    mean_induction = 0.0
    for b in range(rotor.n_blades):
        for i in range(n):
            e = b * n + i
            k = _element_index(rotor, b, i)
            qs_a, qs_t = scratch[S_QS_A, e], scratch[S_QS_T, e]
            if rotor.dynamic_inflow:
                decay2 = decay(step_over_tau1 * rotor.inverse_tau_ratio[i])
                induced_a, state[k + WIA] = dynamic_inflow_step_of(
                    state[k + WA], state[k + WIA], state[k + QSA], qs_a, rate_weight, decay1, decay2
                )
                state[k + WT], state[k + WIT] = dynamic_inflow_step_of(
                    state[k + WT], state[k + WIT], state[k + QST], qs_t, rate_weight, decay1, decay2
                )
            else:
                # quasi-steady: one relaxed fixed-point step of F W = F W_qs (stable where F -> 0 at the tip)
                relaxation = QUASI_STEADY_RELAXATION * scratch[S_LOSS, e]
                induced_a = state[k + WA] + relaxation * (qs_a - state[k + WA])
                state[k + WT] += relaxation * (qs_t - state[k + WT])
                state[k + WIA] = induced_a
                state[k + WIT] = state[k + WT]
            state[k + WA] = induced_a
            state[k + QSA] = qs_a
            state[k + QST] = qs_t
            mean_induction += induced_a / max(scratch[S_WIND_NORMAL, e], 0.1) * rotor.induction_weight[i]
    state[MEAN_INDUCTION] = mean_induction


@njit(cache=True, inline="always")
def _load_pass(rotor, loads, scratch):
    """Hub loads and each blade's root moments and modal forces from the elements' p_n, p_t [N], [N m]."""
    n = rotor.radius.shape[0]
    torque = thrust = tilt = yaw = lateral = vertical = 0.0
    for b in range(rotor.n_blades):
        s, c = scratch[S_BLADE_SIN, b], scratch[S_BLADE_COS, b]
        flap = edge = q_flap1 = q_flap2 = q_edge = 0.0
        blade_normal = blade_tangential = blade_normal_moment = blade_radial = 0.0
        for i in range(n):
            e = b * n + i
            dr = rotor.width[i]
            normal_force = scratch[S_PN, e] * dr
            tangential_force = scratch[S_PT, e] * dr
            r = rotor.radius[i]
            torque += tangential_force * r
            blade_normal += normal_force
            blade_normal_moment += normal_force * r
            blade_tangential += tangential_force
            blade_radial += normal_force * scratch[S_CONE, e]  # the normal force's share along e_r
            flap += normal_force * rotor.span[i]
            edge += tangential_force * rotor.span[i]
            out_of_plane, in_plane = rotor.out_of_plane_shape, rotor.in_plane_shape
            q_flap1 += normal_force * out_of_plane[0, i] + tangential_force * in_plane[0, i]
            q_flap2 += normal_force * out_of_plane[1, i] + tangential_force * in_plane[1, i]
            q_edge += normal_force * out_of_plane[2, i] + tangential_force * in_plane[2, i]
        # the element at (y, z) = r (−sin ψ, cos ψ): the blade's sums times its direction
        thrust += blade_normal
        tilt += blade_normal_moment * c
        yaw += blade_normal_moment * s
        lateral -= blade_tangential * c + blade_radial * s
        vertical += blade_radial * c - blade_tangential * s
        base = ROTOR_LOAD_SIZE + b * BLADE_LOAD_SIZE
        loads[base + BLADE_FLAP] = flap
        loads[base + BLADE_EDGE] = edge
        loads[base + BLADE_Q_FLAP1] = q_flap1
        loads[base + BLADE_Q_FLAP2] = q_flap2
        loads[base + BLADE_Q_EDGE1] = q_edge
    loads[LOAD_TORQUE] = torque
    loads[LOAD_THRUST] = thrust * rotor.cos_cone
    loads[LOAD_TILT] = tilt
    loads[LOAD_YAW] = yaw
    loads[LOAD_LATERAL] = lateral
    loads[LOAD_VERTICAL] = vertical * rotor.cos_tilt
    for j in range(LOAD_VERTICAL + 1, ROTOR_LOAD_SIZE):
        loads[j] = 0.0
