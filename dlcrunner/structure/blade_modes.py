"""Blade bending modes from the template's structural stations: 1st and 2nd flap, 1st edge, as ElastoDyn.

Each blade is a clamped Euler–Bernoulli beam from the root (``rotor.hub_radius`` from the rotor
axis) to the tip, with the ``[blade]`` mass and stiffness stations (:mod:`.beam` elements). As in
ElastoDyn the mode shapes are fixed: computed once at standstill, out-of-plane (``flap_stiffness``,
modes ``flap1``, ``flap2``) and in-plane (``edge_stiffness``, ``edge1``), each scaled to a unit
tip deflection. Without a structural twist flap is out of the rotor plane, edge in it, and there
is no flap–edge structural coupling; with ``blade.structural_twist`` (ElastoDyn's ``StrcTwst``)
each shape has an out-of-plane and an in-plane component (:func:`mode_components_at`, ElastoDyn's
``TwistedSF``): its curvature lies along its principal axis, turned from the rotor plane by the
twist (and a fixed pitch), integrated twice from the clamped root. ``blade.damping_ratio`` is the
damping of all three modes (the templates carry one value; the WindPACT blade file has 5.9 % for
edge against 3.9 % for flap).

Rotation enters through the modal stiffness ``k(Ω) = k0 + Ω² k_cf`` on the fixed shape, with the
centrifugal tension ``N(x) = Ω² cos²β ∫_x^L μ(s) r(s) ds`` (``r(s) = (r_hub + s) cos β`` the
distance from the rotor axis, ``β`` the precone) as geometric stiffness. The in-plane (edge) mode
also loses the ``−Ω² m`` of its own centripetal acceleration (a particle moved along the rotor
plane sees the centrifugal field turn with it): that term is kinematics, not stiffness, so it is
not in ``centrifugal_stiffness``; :func:`rotating_frequencies` applies it, and the full-system
model (:mod:`.system_modes`) gets it from the blade particles' motion by itself.

Notes
-----
Per mode j (shape φ_j, unit tip deflection):

* ``m_j = ∫ μ φ_j² dx`` (= φᵀ M φ of the consistent mass), ``k0_j = φᵀ K φ``, ``ω_j² = k0_j / m_j``;
* ``k_cf,j = φᵀ K_G(N/Ω²) φ = ∫ (N/Ω²) φ_j'² dx`` [kg];
* ``s_j = ∫ μ φ_j dx`` [kg] (root shear per unit modal acceleration, the coupling to a hub
  translation), ``S_j = ∫ μ r φ_j dx`` [kg m] (moment about the rotor axis, arm ``r`` from the
  axis: the edge mode's coupling to the rotor rotation, the flap modes' to the hub tilt and yaw);
* ``blade_first_moment = ∫ μ r dx`` [kg m] and ``blade_inertia = ∫ μ r² dx`` [kg m²] about the
  rotor axis.

Rotating (Southwell form), flap ``ω² = (k0 + Ω² k_cf)/m``, edge ``ω² = (k0 + Ω² k_cf)/m − Ω²``.

Twisted shapes, x out of the rotor plane (downwind), y in it (direction of rotation), θ(x) the
structural twist plus the pitch: flap j bends along ``(cos θ, sin θ)``, edge along
``(−sin θ, cos θ)``, so ``a_j'' = φ_j'' (cos θ, sin θ)`` and ``a_e'' = φ_e'' (−sin θ, cos θ)`` with
``a(0) = a'(0) = 0``. The principal curvatures are then the untwisted ones, so the bending
stiffness stays ``diag(k0)``; the mass couples, ``M_jk = ∫ μ a_j·a_k dx``
(:attr:`BladeModes.mass_matrix`), and the in-plane kinematic term becomes ``−Ω² ∫ μ a_y,j a_y,k``.

References
----------
.. [1] J. M. Jonkman, *Dynamics of Offshore Floating Wind Turbines — Model Development and
   Verification*, Wind Energy 12, 2009, and the ElastoDyn theory (FAST User's Guide,
   NREL/EL-500-38230, 2005): assumed blade modes flap 1, flap 2, edge 1, clamped at the root.
.. [2] D. H. Hodges, M. J. Rutkowski, "Free-vibration analysis of rotating beams by a
   variable-order finite-element method", AIAA Journal 19(11), 1981, 1459–1466 (uniform rotating
   cantilever frequencies, the test reference).
.. [3] R. D. Cook, D. S. Malkus, M. E. Plesha, *Concepts and Applications of Finite Element
   Analysis*, 3rd ed., Wiley, 1989, §16.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg

from dlcrunner.structure.beam import clamped_beam, clamped_modes, hermite_interpolate

__all__ = [
    "MODE_NAMES",
    "BladeModes",
    "blade_modes",
    "blade_modes_of",
    "coupled_frequencies",
    "uncoupling_basis",
    "mode_components_at",
    "mode_shape_at",
    "rotating_frequencies",
]

MODE_NAMES = ("flap1", "flap2", "edge1")
"""The blade modes, in this order in every array of :class:`BladeModes`."""

IN_PLANE = np.array([False, False, True])
"""Which modes move in the rotor plane (edge) [-]."""

DEFAULT_ELEMENTS = 60
_GAUSS_POINTS, _GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(4)  # exact for φ² of a cubic
_TWIST_GRID = 8001  # points of the twisted shapes' double integration along the blade


@dataclass(frozen=True, eq=False)
class BladeModes:
    """Fixed mode shapes of one blade and their modal properties, per mode in :data:`MODE_NAMES` order."""

    frequency: np.ndarray  # [Hz] at standstill, (3,)
    modal_mass: np.ndarray  # [kg] m_j = ∫ μ φ² dx
    modal_stiffness: np.ndarray  # [N/m] k0_j at standstill
    centrifugal_stiffness: np.ndarray  # [kg] k_cf,j: k = k0 + Ω² k_cf (the edge's −Ω² m not included)
    damping_ratio: np.ndarray  # [-]
    mass_participation: np.ndarray  # [kg] ∫ μ φ dx
    moment_participation: np.ndarray  # [kg m] ∫ μ r φ dx, r from the rotor axis
    blade_mass: float  # [kg] ∫ μ dx of the elements
    blade_first_moment: float  # [kg m] ∫ μ r dx about the rotor axis
    blade_inertia: float  # [kg m^2] ∫ μ r² dx about the rotor axis
    length: float  # [m] root to tip, along the blade
    hub_radius: float  # [m] root distance from the rotor apex, along the blade
    precone: float  # [rad] β
    nodes: np.ndarray  # [m] FE nodes from the root
    vectors: np.ndarray  # [-, 1/m] nodal (w, θ) of each mode, (2 n_nodes, 3)
    element_mass_per_length: np.ndarray  # [kg/m] μ of each element (constant per element)
    twist_fraction: tuple = ()  # [-] stations of the structural twist, fractions of the length (none: untwisted)
    twist: tuple = ()  # [rad] structural twist plus the fixed pitch at those stations
    mass_matrix: np.ndarray | None = None  # [kg] M_jk = ∫ μ a_j·a_k dx (3, 3); diag(modal_mass) untwisted
    out_of_plane_participation: np.ndarray | None = None  # [kg] ∫ μ a_x,j dx (3,)
    in_plane_participation: np.ndarray | None = None  # [kg] ∫ μ a_y,j dx (3,)
    in_plane_mass: np.ndarray | None = None  # [kg] ∫ μ a_y,j a_y,k dx (3, 3): the rotating in-plane term
    centrifugal_matrix: np.ndarray | None = None  # [kg] ∫ (N/Ω²) a_j'·a_k' dx (3, 3); its diagonal is k_cf

    @property
    def twisted(self) -> bool:
        """Whether the shapes have both components (a structural twist or a pitch is given) [-]."""
        return len(self.twist) > 0

    @property
    def angular_frequency(self) -> np.ndarray:
        """ω_j at standstill [rad/s]."""
        return 2.0 * math.pi * self.frequency

    def radius(self, span) -> np.ndarray:
        """Distance from the rotor axis of the points ``span`` [m] from the root [m]."""
        return (self.hub_radius + np.asarray(span, dtype=float)) * math.cos(self.precone)

    def quadrature(self):
        """Gauss points along the blade [m from the root] and their masses [kg] (4 per element).

        Exact for the modal integrals: ``Σ m φ_j φ_k`` is the consistent ``φ_jᵀ M φ_k``.
        """
        l = self.nodes[1] - self.nodes[0]
        left = self.nodes[:-1, None]
        points = left + 0.5 * l * (_GAUSS_POINTS[None, :] + 1.0)
        masses = self.element_mass_per_length[:, None] * 0.5 * l * _GAUSS_WEIGHTS[None, :]
        return points.ravel(), masses.ravel()


def mode_shape_at(modes: BladeModes, span):
    """Mode shapes and slopes at ``span`` [m] from the root (e.g. the aerodynamic stations).

    Parameters
    ----------
    modes : BladeModes
        The blade's modes.
    span : array_like
        Positions along the blade from the root, 0 … ``modes.length`` [m].

    Returns
    -------
    shape : numpy.ndarray, shape (3, n)
        φ_j at the points [-] (per unit tip deflection), rows in :data:`MODE_NAMES` order.
    slope : numpy.ndarray, shape (3, n)
        φ_j' [1/m].
    """
    span = np.atleast_1d(np.asarray(span, dtype=float))
    if span.size and (span.min() < -1e-9 * modes.length or span.max() > modes.length * (1 + 1e-9)):
        raise ValueError(f"span {span.min():g}..{span.max():g} m is outside the blade, 0..{modes.length:g} m")
    pairs = [hermite_interpolate(modes.nodes, modes.vectors[:, j], span) for j in range(len(MODE_NAMES))]
    return np.array([p[0] for p in pairs]), np.array([p[1] for p in pairs])


def _curvature(modes: BladeModes, x):
    """φ_j'' at ``x`` [1/m^2] of the Hermite elements (linear within each), (3, n)."""
    nodes = modes.nodes
    length = nodes[1] - nodes[0]
    element = np.clip(((x - nodes[0]) / length).astype(int), 0, len(nodes) - 2)
    xi = (x - nodes[element]) / length
    basis = np.array([(-6 + 12 * xi) / length**2, (-4 + 6 * xi) / length, (6 - 12 * xi) / length**2,
                      (-2 + 6 * xi) / length])  # fmt: skip
    dofs = np.array([modes.vectors[2 * element + i] for i in range(4)])  # (4, n, 3)
    return np.einsum("in,inj->jn", basis, dofs)


def _twice(values, x):
    """``(∫_0^x ∫_0^s v, ∫_0^x v)`` from a clamped root (trapezoid) along the last axis."""

    def integral(f):
        steps = 0.5 * (f[..., 1:] + f[..., :-1]) * np.diff(x)
        return np.concatenate([np.zeros(f.shape[:-1] + (1,)), np.cumsum(steps, axis=-1)], axis=-1)

    first = integral(values)
    return integral(first), first


def mode_components_at(modes: BladeModes, span):
    """Out-of-plane and in-plane components of each mode shape and their slopes at ``span`` [m].

    Parameters
    ----------
    modes : BladeModes
        The blade's modes (with ``twist``: ElastoDyn's twisted shapes).
    span : array_like
        Positions along the blade from the root, 0 … ``modes.length`` [m].

    Returns
    -------
    out_of_plane, in_plane : numpy.ndarray, shape (3, n)
        ``a_x,j`` (downwind) and ``a_y,j`` (direction of rotation) [-] per unit modal coordinate,
        rows in :data:`MODE_NAMES` order.
    out_of_plane_slope, in_plane_slope : numpy.ndarray, shape (3, n)
        Their derivatives along the blade [1/m].

    Notes
    -----
    ``a_j'' = φ_j'' (cos θ, sin θ)`` for the flap modes, ``φ_e'' (−sin θ, cos θ)`` for the edge,
    θ the twist (linear between its stations), integrated twice from ``a(0) = a'(0) = 0`` on a
    fine grid (trapezoid, relative error ~1e-7). Untwisted, exactly ``(φ, 0)`` and ``(0, φ)``
    (:func:`mode_shape_at`). ElastoDyn's ``TwistedSF`` does the same on its polynomial shapes [1]_.

    References
    ----------
    .. [1] J. M. Jonkman, M. L. Buhl, *FAST User's Guide*, NREL/EL-500-38230, 2005 (``StrcTwst``).
    """
    span = np.atleast_1d(np.asarray(span, dtype=float))
    shape, slope = mode_shape_at(modes, span)
    if not modes.twisted:
        out_rows, in_rows = (~IN_PLANE)[:, None], IN_PLANE[:, None]
        return shape * out_rows, shape * in_rows, slope * out_rows, slope * in_rows
    x = np.linspace(0.0, modes.length, _TWIST_GRID)
    curvature = _curvature(modes, x)
    theta = np.interp(x / modes.length, np.asarray(modes.twist_fraction), np.asarray(modes.twist))
    c, s = np.cos(theta), np.sin(theta)
    out_curvature = np.where(IN_PLANE[:, None], -s, c) * curvature
    in_curvature = np.where(IN_PLANE[:, None], c, s) * curvature
    out_shape, out_slope = _twice(out_curvature, x)
    in_shape, in_slope = _twice(in_curvature, x)

    def at(values):
        return np.array([np.interp(span, x, row) for row in values])

    return at(out_shape), at(in_shape), at(out_slope), at(in_slope)


def coupled_frequencies(modes: BladeModes, rotor_speed: float = 0.0) -> np.ndarray:
    """Frequencies of the three coupled modes (twisted shapes) at ``rotor_speed`` [rad/s] [Hz].

    The eigenvalues of ``(diag(k0) + Ω² K_cf − Ω² M_y, M)`` with the coupled mass matrix, the
    centrifugal stiffness ``K_cf = ∫ (N/Ω²) a'·a'ᵀ dx`` and ``M_y = ∫ μ a_y a_yᵀ dx`` (Southwell
    form with the in-plane kinematic term) of the twisted shapes; untwisted they are
    :func:`rotating_frequencies`. Returned in increasing order.
    """
    stiffness = (np.diag(modes.modal_stiffness) + rotor_speed**2 * modes.centrifugal_matrix
                 - rotor_speed**2 * modes.in_plane_mass)  # fmt: skip
    values = scipy.linalg.eigh(stiffness, modes.mass_matrix, eigvals_only=True)
    return np.sqrt(np.maximum(values, 0.0)) / (2.0 * math.pi)


def uncoupling_basis(modes: BladeModes) -> np.ndarray:
    """The combinations ``V`` (3, 3) of the twisted shapes that are mass- and stiffness-orthogonal [-].

    The columns are the standstill eigenvectors of ``(diag(k0), M)``, in :data:`MODE_NAMES` order
    (each column's largest entry names its mode) and scaled so that entry is 1: mode k of the time
    loop has the shape ``Σ_j V_jk a_j`` (flap 1 with a little edge, and so on), a diagonal mass
    ``Vᵀ M V`` and stiffness ``Vᵀ diag(k0) V``, so the per-mode oscillators of
    :mod:`.blades` stay uncoupled at standstill (the same subspace as ElastoDyn's coupled
    mass matrix). Untwisted: the identity, exactly.
    """
    if not modes.twisted:
        return np.eye(len(MODE_NAMES))
    _, vectors = scipy.linalg.eigh(np.diag(modes.modal_stiffness), modes.mass_matrix)
    owner = np.argmax(np.abs(vectors), axis=0)
    if sorted(owner) != list(range(len(MODE_NAMES))):
        raise ValueError(f"the twisted blade modes mix too strongly to name them (dominant entries {owner})")
    basis = np.empty_like(vectors)
    basis[:, owner] = vectors / vectors[owner, np.arange(len(owner))]
    return basis


def rotating_frequencies(modes: BladeModes, rotor_speed: float) -> np.ndarray:
    """Isolated-blade frequencies at ``rotor_speed`` on the fixed shapes (Southwell form).

    Parameters
    ----------
    modes : BladeModes
        The blade's modes.
    rotor_speed : float
        Rotor speed Ω [rad/s].

    Returns
    -------
    numpy.ndarray, shape (3,)
        Frequencies [Hz] in :data:`MODE_NAMES` order: ``ω² = (k0 + Ω² k_cf)/m``, minus ``Ω²`` for
        the in-plane (edge) mode; an upper bound of the rotating beam's (the shape does not adapt),
        exact as Ω → 0 and 3 % high for a uniform beam at Ω = 12 sqrt(EI/(m L⁴)).
    """
    omega_squared = (modes.modal_stiffness + rotor_speed**2 * modes.centrifugal_stiffness) / modes.modal_mass
    omega_squared = omega_squared - rotor_speed**2 * IN_PLANE
    return np.sqrt(np.maximum(omega_squared, 0.0)) / (2.0 * math.pi)


def _centrifugal_tension(length, hub_radius, precone, station_fraction, mass_density):
    """N(x)/Ω² [kg m] as a function of the span x from the root (piecewise-linear μ, fine trapezoid)."""
    x = np.linspace(0.0, length, 4001)
    mu = np.interp(x, np.asarray(station_fraction, dtype=float) * length, np.asarray(mass_density, dtype=float))
    integrand = mu * (hub_radius + x) * math.cos(precone) ** 2
    outward = np.concatenate([[0.0], np.cumsum(0.5 * (integrand[1:] + integrand[:-1]) * np.diff(x))])
    remaining = outward[-1] - outward

    def tension(points):
        return np.interp(points, x, remaining)

    return tension


def blade_modes(
    length,
    station_fraction,
    mass_density,
    flap_stiffness,
    edge_stiffness,
    *,
    hub_radius=0.0,
    precone=0.0,
    damping_ratio=0.0,
    n_elements=DEFAULT_ELEMENTS,
    structural_twist=(),
    pitch=None,
):
    """Flap 1, flap 2 and edge 1 modes of a blade clamped at its root.

    Parameters
    ----------
    length : float
        Blade length root to tip L [m].
    station_fraction : sequence of float
        Structural stations as fractions of L [-].
    mass_density : sequence of float
        μ at the stations [kg/m].
    flap_stiffness, edge_stiffness : sequence of float
        EI out of and in the rotor plane at the stations [N m^2].
    hub_radius : float
        Distance of the root from the rotor axis, along the blade [m].
    precone : float
        Precone angle β [rad].
    damping_ratio : float
        Structural damping ratio of every mode [-].
    n_elements : int
        Beam elements [-].
    structural_twist : sequence of float
        Structural twist θ_s at the stations [rad] (ElastoDyn ``StrcTwst``); empty: none.
    pitch : float or None
        A fixed pitch angle added to the twist [rad] (ElastoDyn turns the shapes by the initial
        pitch); ``None`` with no twist keeps the untwisted shapes exactly.

    Returns
    -------
    BladeModes
    """
    tension = _centrifugal_tension(length, hub_radius, precone, station_fraction, mass_density)
    flap = clamped_beam(length, station_fraction, mass_density, flap_stiffness, n_elements, tension)
    edge = clamped_beam(length, station_fraction, mass_density, edge_stiffness, n_elements, tension)
    _, flap_vectors = clamped_modes(flap.stiffness, flap.mass, 2)
    _, edge_vectors = clamped_modes(edge.stiffness, edge.mass, 1)
    vectors = np.column_stack([flap_vectors, edge_vectors])
    beams = (flap, flap, edge)
    mass = np.array([vectors[:, j] @ b.mass @ vectors[:, j] for j, b in enumerate(beams)])
    stiffness = np.array([vectors[:, j] @ b.stiffness @ vectors[:, j] for j, b in enumerate(beams)])
    centrifugal = np.array([vectors[:, j] @ b.geometric @ vectors[:, j] for j, b in enumerate(beams)])
    partial = BladeModes(
        frequency=np.sqrt(stiffness / mass) / (2.0 * math.pi),
        modal_mass=mass,
        modal_stiffness=stiffness,
        centrifugal_stiffness=centrifugal,
        damping_ratio=np.full(3, float(damping_ratio)),
        mass_participation=np.zeros(3),
        moment_participation=np.zeros(3),
        blade_mass=0.0,
        blade_first_moment=0.0,
        blade_inertia=0.0,
        length=float(length),
        hub_radius=float(hub_radius),
        precone=float(precone),
        nodes=flap.nodes,
        vectors=vectors,
        element_mass_per_length=flap.element_mass_per_length,
        **_twist_stations(station_fraction, structural_twist, pitch),
    )
    points, masses = partial.quadrature()
    shape, _ = mode_shape_at(partial, points)
    radius = partial.radius(points)
    out_of_plane, in_plane, _, _ = mode_components_at(partial, points)
    if partial.twisted:
        x = np.linspace(0.0, float(length), _TWIST_GRID)
        _, _, out_slope, in_slope = mode_components_at(partial, x)
        weight = tension(x) * np.gradient(x)  # trapezoid weights, N/Ω² times the step
        weight[[0, -1]] *= 0.5
        centrifugal_matrix = (out_slope * weight) @ out_slope.T + (in_slope * weight) @ in_slope.T
    else:  # the consistent K_G of each plane's beam, the flap modes' cross term included
        centrifugal_matrix = np.diag(centrifugal)
        centrifugal_matrix[0, 1] = centrifugal_matrix[1, 0] = vectors[:, 0] @ flap.geometric @ vectors[:, 1]
    return BladeModes(
        **{
            **partial.__dict__,
            "mass_matrix": (out_of_plane * masses) @ out_of_plane.T + (in_plane * masses) @ in_plane.T
            if partial.twisted
            else np.diag(mass),
            "out_of_plane_participation": out_of_plane @ masses,
            "in_plane_participation": in_plane @ masses,
            "in_plane_mass": (in_plane * masses) @ in_plane.T,
            "centrifugal_matrix": centrifugal_matrix,
            "mass_participation": shape @ masses,
            "moment_participation": shape @ (masses * radius),
            "blade_mass": float(masses.sum()),
            "blade_first_moment": float(masses @ radius),
            "blade_inertia": float(masses @ radius**2),
        }
    )


def _twist_stations(station_fraction, structural_twist, pitch):
    """The ``twist_fraction``, ``twist`` fields: none, or the twist plus the pitch [-, rad]."""
    twist = np.asarray(structural_twist, dtype=float)
    if twist.size == 0 and pitch is None:
        return {"twist_fraction": (), "twist": ()}
    fraction = np.asarray(station_fraction, dtype=float)
    if twist.size == 0:
        twist = np.zeros(fraction.size)
    return {"twist_fraction": tuple(fraction), "twist": tuple(twist + (pitch or 0.0))}


def blade_modes_of(turbine, n_elements=DEFAULT_ELEMENTS, pitch=0.0) -> BladeModes:
    """The modes of a validated turbine's blade.

    Parameters
    ----------
    turbine : dlcrunner.config.turbine.Turbine
        Its ``[blade]`` structural stations, damping and structural twist [deg] (none: untwisted),
        ``[rotor]`` hub and tip radii (length ``tip_radius − hub_radius``) and precone [-].
    n_elements : int
        Beam elements [-].
    pitch : float
        A fixed pitch [rad] that turns the twisted shapes with the blade (ElastoDyn's pitched ``j``
        frame); only with a structural twist, so that an untwisted template keeps its shapes exactly.

    Returns
    -------
    BladeModes
    """
    rotor, blade = turbine.rotor, turbine.blade
    return blade_modes(
        rotor.tip_radius - rotor.hub_radius,
        blade.structure_fraction,
        blade.mass_density,
        blade.flap_stiffness,
        blade.edge_stiffness,
        hub_radius=rotor.hub_radius,
        precone=math.radians(rotor.precone),
        damping_ratio=blade.damping_ratio,
        n_elements=n_elements,
        structural_twist=np.radians(blade.structural_twist),
        pitch=float(pitch) if len(blade.structural_twist) else None,
    )
