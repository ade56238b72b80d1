"""Linear full-system modes of the turbine: tower, blades, rotor and drivetrain, parked or rotating.

Degrees of freedom, in the order of :attr:`SystemMatrices.dof_names`: the tower's 1st and 2nd
fore-aft and side-to-side coordinates (:mod:`.tower_shapes`, unit top displacement: the beam's
modes or, with ``tower.mode_shapes = "polynomial"``, ElastoDyn's shapes), the rotor angle and
the other drivetrain inertias of the ``--gearbox`` model (:mod:`dlcrunner.drivetrain`, each angle
on its own shaft, relative to the nacelle; the generator's dropped when it is locked), then per
blade flap 1, flap 2 and edge 1 (:mod:`.blade_modes`, unit tip deflection).

The couplings are not written term by term: they follow from the kinematics of the bodies.
Every mass particle (the blades' Gauss points, the hub and the nacelle centre of mass) has its
position ``p(q, ψ)`` written with exact rotations: tower-top translation and rotation (the
modes' top slopes), shaft tilt and overhang, the blade's azimuth ``ψ + θ`` (θ the rotor DOF),
precone, and its flap and edge deflection. Kane's generalised inertia forces ``Σ m (∂p/∂q)ᵀ p̈``,
linearised at ``q = 0`` under the steady rotation ``ψ̇ = Ω``, give

``M(ψ) q̈ + (G(ψ) + C) q̇ + (K + K_Ω(ψ)) q = 0``,

``M = Σ m AᵀA`` (``A = ∂p/∂q``), the Coriolis/gyroscopic ``G = 2Ω Σ m Aᵀ ∂A/∂ψ`` and the
centripetal ``K_Ω = Ω² ∂(Σ m Aᵀ p_ψψ)/∂q`` (it holds the edge mode's ``−Ω² m``); the derivatives
are complex-step exact, the one second derivative central. So the blade flap modes load the
tower fore-aft through their root shear and tilt it through their root moments, the edge modes
turn the rotor against the shaft spring (their moment participation) and push the tower
side-to-side by azimuth, and the drivetrain's reaction rolls the tower top. ``K`` holds the
tower's modal stiffness (with gravity), the blades' ``k0 + Ω² k_cf`` and the shaft springs;
``C`` the structural damping (tower and blade damping ratios, the shaft dampers).

For the rotating 3-bladed rotor the blade DOFs go to multi-blade coordinates (Coleman:
collective, cosine, sine), ``q_b = q_0 + q_c cos ψ_b + q_s sin ψ_b``, which makes the system
time-invariant (Bir 2008): with ``q = T₁ z``, ``M_B = T₁⁻¹ M T₁``,
``C_B = T₁⁻¹(2Ω M T₂ + C T₁)``, ``K_B = T₁⁻¹(Ω² M T₃ + Ω C T₂ + K T₁)``, averaged over the
azimuth (constant to rounding for the isotropic rotor). Parked (Ω = 0) the same coordinates
are a change of basis at the fixed azimuth (blade 1 up by default).

Not modelled: gravity on the blades and the rotor-nacelle offsets (the tower modes carry the
weight on the top), aerodynamics (these are modes in vacuum, as Jonkman's Table 9-1),
structural twist and pitch (flap is out of the rotor plane), yaw and tower torsion (so the
rotor's gyroscopic tilt–yaw moment meets a rigid yaw bearing), the hub's and nacelle's rotary
inertia about axes other than the shaft (templates do not carry them; ElastoDyn's nacelle is a
point mass too, its yaw inertia acts only on the yaw DOF).

References
----------
.. [1] J. Jonkman, S. Butterfield, W. Musial, G. Scott, *Definition of a 5-MW Reference Wind
   Turbine for Offshore System Development*, NREL/TP-500-38060, 2009, Table 9-1.
.. [2] G. S. Bir, *Multi-Blade Coordinate Transformation and its Application to Wind Turbine
   Analysis*, AIAA 2008-1300 / NREL/CP-500-42553, 2008.
.. [3] T. R. Kane, D. A. Levinson, *Dynamics: Theory and Applications*, McGraw-Hill, 1985
   (generalised inertia forces).
.. [4] M. H. Hansen, "Aeroelastic stability analysis of wind turbines using an eigenvalue
   approach", Wind Energy 7, 2004 (whirling of the asymmetric rotor modes).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from dlcrunner.structure.blade_modes import MODE_NAMES, BladeModes, blade_modes_of, mode_shape_at
from dlcrunner.structure.tower_shapes import tower_dampers, tower_shapes

__all__ = [
    "RotorNacelle",
    "SystemMatrices",
    "SystemMode",
    "rotor_nacelle",
    "SystemModel",
    "modes_of",
    "system_matrices",
    "system_model",
    "system_modes",
]

N_BLADES = 3
TOWER_DOFS = ("tower_fa1", "tower_fa2", "tower_ss1", "tower_ss2")
TOWER_LABELS = {
    "tower_fa1": "tower 1st fore-aft",
    "tower_fa2": "tower 2nd fore-aft",
    "tower_ss1": "tower 1st side-to-side",
    "tower_ss2": "tower 2nd side-to-side",
}
BLADE_LABELS = {"flap1": "blade 1st flap", "flap2": "blade 2nd flap", "edge1": "blade 1st edge"}
MBC_COMPONENTS = ("collective", "cos", "sin")
_COMPLEX_STEP = 1e-30
_HESSIAN_STEP = 1e-4
_AZIMUTHS = 4
_RIGID_BODY = 2.0 * math.pi * 1e-4  # [rad/s] below this |λ| is the free rotor-generator rotation


@dataclass(frozen=True)
class RotorNacelle:
    """Mass and geometry of the rotor-nacelle assembly on the tower top (tower-top frame, x downwind, z up)."""

    overhang: float  # [m] rotor apex from the yaw axis along the shaft (negative upwind), ElastoDyn OverHang
    shaft_height: float  # [m] shaft above the tower top at the yaw axis, ElastoDyn Twr2Shft
    shaft_tilt: float  # [rad] ElastoDyn ShftTilt (negative: upwind end up)
    nacelle_mass: float  # [kg]
    nacelle_cm: tuple[float, float]  # [m] (downwind, up) of the nacelle centre of mass from the tower top
    hub_mass: float  # [kg] at the apex
    hub_inertia: float  # [kg m^2] about the shaft


def rotor_nacelle(turbine, blades: BladeModes) -> RotorNacelle:
    """The rotor-nacelle assembly of ``turbine``, consistent with its ``[rotor]`` mass and inertia.

    Parameters
    ----------
    turbine : dlcrunner.config.turbine.Turbine
        Validated turbine [-].
    blades : BladeModes
        Its blade modes (their integrated mass and inertia) [-].

    Returns
    -------
    RotorNacelle

    Notes
    -----
    ElastoDyn's ``OverHang`` is ``−rotor.overhang`` (0 when the template omits it), the shaft
    height above the tower top ``Twr2Shft = hub_height − H − OverHang sin(tilt)``; the nacelle
    centre of mass is ``tower.nacelle_cm_downwind`` and ``tower.nacelle_cm_height`` (0 when a
    template omits them). The hub's mass and inertia are what the template's rotor mass and
    inertia leave once the blades (integrated as in ``blades``) are taken out, so the rigid rotor
    keeps the template's inertia and the tower top its ``top_mass``.
    """
    rotor, tower = turbine.rotor, turbine.tower
    n = rotor.n_blades
    tilt = math.radians(rotor.shaft_tilt)
    overhang = -(rotor.overhang or 0.0)  # the template's is ElastoDyn's −OverHang, positive upwind
    return RotorNacelle(
        overhang=overhang,
        shaft_height=rotor.hub_height - tower.height - overhang * math.sin(tilt),
        shaft_tilt=tilt,
        nacelle_mass=tower.top_mass - rotor.mass,
        nacelle_cm=(tower.nacelle_cm_downwind, tower.nacelle_cm_height),
        hub_mass=max(rotor.mass - n * blades.blade_mass, 0.0),
        hub_inertia=max(rotor.inertia - n * blades.blade_inertia, 0.0),
    )


@dataclass(frozen=True, eq=False)
class SystemMatrices:
    """Second-order linear model ``M z̈ + C z' + K z = 0`` (multi-blade coordinates for the blades)."""

    dof_names: tuple[str, ...]  # [-] fixed DOFs, then blade DOFs "flap1_collective", "flap1_cos", …
    mass: np.ndarray  # [kg …]
    damping: np.ndarray  # [N s/m …]
    stiffness: np.ndarray  # [N/m …]
    rotor_speed: float  # [rad/s]
    drivetrain_dofs: tuple[str, ...]  # [-] names of the drivetrain DOFs
    azimuth_spread: float  # [-] largest relative change of the MBC matrices over the azimuth


@dataclass(frozen=True)
class SystemMode:
    """One oscillatory mode of the full system."""

    name: str  # e.g. "tower 1st fore-aft", "blade 1st flap (collective)"
    frequency: float  # [Hz] undamped natural frequency |λ|/2π
    damped_frequency: float  # [Hz] Im λ / 2π
    damping_ratio: float  # [-] −Re λ / |λ|
    participation: dict  # [-] strain-energy share of each DOF group (diagonal of K), summing to 1


def _rotation_x(angle):
    """Rotations about x by ``angle`` (any shape), stacked: (..., 3, 3)."""
    c, s = np.cos(angle), np.sin(angle)
    one, zero = np.ones_like(c), np.zeros_like(c)
    return np.moveaxis(np.array([[one, zero, zero], [zero, c, -s], [zero, s, c]]), (0, 1), (-2, -1))


def _rotation_y(angle):
    """Rotations about y by ``angle`` (any shape), stacked: (..., 3, 3)."""
    c, s = np.cos(angle), np.sin(angle)
    one, zero = np.ones_like(c), np.zeros_like(c)
    return np.moveaxis(np.array([[c, zero, s], [zero, one, zero], [-s, zero, c]]), (0, 1), (-2, -1))


class _Kinematics:
    """Positions of the mass particles and their azimuth derivatives as functions of the DOFs."""

    def __init__(self, towers, blades: BladeModes, rna: RotorNacelle, n_fixed: int, rotor_index):
        self.fa_slopes, self.ss_slopes = towers[0].top_slope, towers[1].top_slope
        self.fa_shapes, self.ss_shapes = towers[0].top_shape, towers[1].top_shape
        self.rna = rna
        self.n_fixed, self.rotor_index = n_fixed, rotor_index
        points, masses = blades.quadrature()
        self.shape, _ = mode_shape_at(blades, points)
        beta = blades.precone
        self.axis = np.array([math.sin(beta), 0.0, math.cos(beta)])  # blade axis at azimuth 0 (up)
        self.flap = np.array([math.cos(beta), 0.0, -math.sin(beta)])
        self.edge = np.array([0.0, -1.0, 0.0])  # in the direction of rotation at azimuth 0
        self.span = blades.hub_radius + points
        tilt = rna.shaft_tilt
        self.shaft = _rotation_y(-tilt)  # hub frame (x along the shaft) to nacelle frame
        self.apex = np.array([0.0, 0.0, rna.shaft_height]) + rna.overhang * self.shaft[:, 0]
        self.shaft_axis = self.shaft[:, 0]
        self.lumped = np.array([self.apex, [rna.nacelle_cm[0], 0.0, rna.nacelle_cm[1]]])
        self.masses = np.concatenate([np.tile(masses, N_BLADES), [rna.hub_mass, rna.nacelle_mass]])

    def positions(self, q, azimuth, order=0):
        """Particle positions (order 0) or their 1st/2nd azimuth derivatives for a batch of DOF vectors.

        ``q`` is (batch, n_dof), real or complex; the result (batch, n_particles, 3).
        """
        translation = np.stack([q[:, 0:2] @ self.fa_shapes, q[:, 2:4] @ self.ss_shapes, 0.0 * q[:, 0]], axis=1)
        top = _rotation_x(-(q[:, 2:4] @ self.ss_slopes)) @ _rotation_y(q[:, 0:2] @ self.fa_slopes)
        theta = q[:, self.rotor_index] if self.rotor_index is not None else 0.0 * q[:, 0]
        rows = []
        for b in range(N_BLADES):
            dofs = q[:, self.n_fixed + 3 * b : self.n_fixed + 3 * b + 3]
            flap = dofs[:, 0, None] * self.shape[0] + dofs[:, 1, None] * self.shape[1]
            edge = dofs[:, 2, None] * self.shape[2]
            local = self.span[:, None] * self.axis + flap[..., None] * self.flap + edge[..., None] * self.edge
            spin = _rotation_x(azimuth + theta + 2.0 * math.pi * b / N_BLADES)
            v = np.einsum("bij,bpj->bpi", spin, local)  # rotation about the shaft (x of the hub frame)
            if order == 1:
                v = np.stack([0.0 * v[..., 0], -v[..., 2], v[..., 1]], axis=-1)  # e_x × v
            elif order == 2:
                v = np.stack([0.0 * v[..., 0], -v[..., 1], -v[..., 2]], axis=-1)  # e_x × (e_x × v)
            rows.append(v @ self.shaft.T + (self.apex if order == 0 else 0.0))
        lumped = np.broadcast_to(self.lumped * (order == 0), (q.shape[0], 2, 3))
        body = np.concatenate([*rows, lumped], axis=1)
        return np.einsum("bij,bpj->bpi", top, body) + (translation[:, None, :] if order == 0 else 0.0)

    def jacobians(self, q, azimuth, order=0):
        """∂(positions)/∂q by complex step at each of a batch of points ``q`` (batch, n_dof).

        Returns (batch, n_particles, 3, n_dof).
        """
        batch, n = q.shape
        stepped = q[:, None, :] + 1j * _COMPLEX_STEP * np.eye(n)[None, :, :]
        moved = self.positions(stepped.reshape(batch * n, n), azimuth, order).imag / _COMPLEX_STEP
        return np.moveaxis(moved.reshape(batch, n, -1, 3), 1, -1)


def _tower_blocks(towers, tower):
    """Tower-only generalised mass (the top mass taken out), stiffness and damping, 4 × 4.

    ``towers`` holds the fore-aft and the side-to-side :class:`.tower_shapes.TowerShapes` of the
    validated ``tower``, whose mass has its ``top_mass`` on the top: without it
    ``M_ij − top_mass φ_i(H) φ_j(H)``; the particles of the rotor-nacelle assembly put the mass back
    where it is. Each coordinate is damped as in the time loop (:func:`.tower_shapes.tower_dampers`).
    """
    mass, stiffness = np.zeros((4, 4)), np.zeros((4, 4))
    for block, shapes in zip((slice(0, 2), slice(2, 4)), towers, strict=True):
        mass[block, block] = shapes.mass - tower.top_mass * np.outer(shapes.top_shape, shapes.top_shape)
        stiffness[block, block] = shapes.stiffness
    damping = np.diag(np.concatenate([tower_dampers(tower, d, t) for d, t in zip(("fore_aft", "side_side"), towers,
                                                                                 strict=True)]))  # fmt: skip
    return mass, stiffness, damping


def _drivetrain_layout(turbine, gearbox, locked_generator):
    """Drivetrain DOFs (rotor first), their extra inertias and the springs between them."""
    from dlcrunner.drivetrain import build_drivetrain
    from dlcrunner.drivetrain.room import drivetrain_parameters

    linear = build_drivetrain(gearbox, drivetrain_parameters(turbine))
    inertias = list(linear.inertias)
    if gearbox == "rigid":  # one DOF; the generator turns with the rotor at N times its speed
        generator = inertias[1]
        gearbox_part = inertias[0].inertia - turbine.rotor.inertia  # LSS-referred, taken at LSS speed
        names = [] if locked_generator else ["rotor"]
        dof = 0 if names else None
        return names, [(dof, gearbox_part, 1.0), (dof, generator.inertia, generator.speed_ratio)], []
    names = [i.name for i in inertias]
    keep = [k for k, i in enumerate(inertias) if not (locked_generator and i.name == "generator")]
    index = {k: n for n, k in enumerate(keep)}
    bodies = [(index.get(k), i.inertia, 1.0) for k, i in enumerate(inertias) if k > 0]
    springs = [
        (index.get(s.upstream_inertia), index.get(s.downstream_inertia), s.upstream_factor, s.downstream_factor,
         s.stiffness, s.damping)
        for s in linear.springs
    ]  # fmt: skip
    return [names[k] for k in keep], bodies, springs


class SystemModel:
    """The Ω-independent part of the full-system model, assembled once for any rotor speed.

    The elastic, damping and rigid-inertia matrices and, per azimuth, the particles' mass matrix
    and the unit gyroscopic (``G/Ω``) and centripetal (``K_Ω/Ω²``) matrices do not depend on the
    rotor speed; :meth:`matrices` scales and transforms them for one Ω, so a Campbell diagram
    solves the kinematics once instead of at every operating point.
    """

    def __init__(self, names, drive_names, n_fixed, kin, m_rigid, c_el, k_el, blade_k_cf, azimuth):
        self.names, self.drive_names, self.n_fixed, self.kin = names, drive_names, n_fixed, kin
        self.m_rigid, self.c_el, self.k_el, self.blade_k_cf = m_rigid, c_el, k_el, blade_k_cf
        self.azimuth = azimuth
        self._pieces: dict[float, tuple] = {}

    def _pieces_at(self, azimuth: float, rotating: bool):
        """Mass, unit gyroscopic and unit centripetal matrices at ``azimuth`` (cached)."""
        key = (float(azimuth), rotating)
        if key not in self._pieces:
            self._pieces[key] = _mixed_pieces(self.kin, self.m_rigid, azimuth, len(self.names), rotating)
        return self._pieces[key]

    def matrices(self, rotor_speed: float = 0.0) -> SystemMatrices:
        """The model at steady rotor speed ``rotor_speed`` [rad/s] (0: parked), in multi-blade coordinates."""
        omega = float(rotor_speed)
        k_el = self.k_el + omega**2 * self.blade_k_cf
        if omega == 0.0:
            azimuths = [self.azimuth]
        else:
            azimuths = self.azimuth + 2.0 * math.pi / N_BLADES * np.arange(_AZIMUTHS) / _AZIMUTHS
        transformed = []
        for psi in azimuths:
            mass, gyroscopic, centripetal = self._pieces_at(psi, omega != 0.0)
            mixed = (mass, self.c_el + omega * gyroscopic, k_el + omega**2 * centripetal)
            transformed.append(_mbc(*mixed, omega, psi, self.n_fixed))
        stacked = [np.array(t) for t in zip(*transformed, strict=True)]
        means = [s.mean(axis=0) for s in stacked]
        spread = max(
            float(np.abs(s - m).max() / max(np.abs(m).max(), 1e-300)) for s, m in zip(stacked, means, strict=True)
        )
        names = list(self.names[: self.n_fixed]) + [f"{m}_{c}" for c in MBC_COMPONENTS for m in MODE_NAMES]
        return SystemMatrices(tuple(names), means[0], means[1], means[2], omega, tuple(self.drive_names), spread)


def system_model(turbine, *, gearbox="2dof", locked_generator=False, azimuth=0.0, rna=None, blades=None):
    """The full-system model of ``turbine`` for any rotor speed (:class:`SystemModel`).

    Parameters
    ----------
    turbine : dlcrunner.config.turbine.Turbine
        Validated turbine (3 blades).
    gearbox : str
        Drivetrain model, a :data:`dlcrunner.drivetrain.MODELS` name [-].
    locked_generator : bool
        Hold the generator fixed to the nacelle (no generator DOF) [-].
    azimuth : float
        Blade 1 azimuth from up, for the parked model [rad] (rotating: averaged over it).
    rna : RotorNacelle or None
        Rotor-nacelle assembly; default :func:`rotor_nacelle` of the turbine.
    blades : BladeModes or None
        Blade modes; default :func:`.blade_modes.blade_modes_of`.

    Returns
    -------
    SystemModel
    """
    if turbine.rotor.n_blades != N_BLADES:
        raise ValueError(f"the full-system model needs {N_BLADES} blades; the turbine has {turbine.rotor.n_blades}")
    blades = blade_modes_of(turbine) if blades is None else blades
    rna = rotor_nacelle(turbine, blades) if rna is None else rna
    tower = turbine.tower
    towers = [tower_shapes(tower, tower.top_mass, d) for d in ("fore_aft", "side_side")]
    drive_names, bodies, springs = _drivetrain_layout(turbine, gearbox, locked_generator)
    fixed = list(TOWER_DOFS) + drive_names
    n_fixed = len(fixed)
    rotor_index = 4 if drive_names else None
    blade_dofs = [f"blade{b + 1}_{m}" for b in range(N_BLADES) for m in MODE_NAMES]
    n = n_fixed + len(blade_dofs)
    kin = _Kinematics(towers, blades, rna, n_fixed, rotor_index)
    tower_mass, tower_stiffness, tower_damping = _tower_blocks(towers, tower)
    roll_rate = np.zeros(n)  # shaft-axis component of the tower-top rotation rate per unit q̇
    roll_rate[2:4] = -kin.ss_slopes * kin.shaft_axis[0]
    k_el, c_el, m_rigid, k_cf = np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n))
    k_el[:4, :4], c_el[:4, :4], m_rigid[:4, :4] = tower_stiffness, tower_damping, tower_mass
    for dof, inertia, ratio in [(0 if drive_names else None, rna.hub_inertia, 1.0), *bodies]:
        rate = roll_rate.copy()  # ½ J (r φ̇ + ω_shaft)², φ the DOF, r its speed ratio
        if dof is not None:
            rate[4 + dof] += ratio
        m_rigid += inertia * np.outer(rate, rate)
    for up, down, a, b, stiffness, damping in springs:
        w = np.zeros(n)
        if up is not None:
            w[4 + up] += a
        if down is not None:
            w[4 + down] -= b
        k_el += stiffness * np.outer(w, w)
        c_el += damping * np.outer(w, w)
    blade_c = 2.0 * blades.damping_ratio * np.sqrt(blades.modal_stiffness * blades.modal_mass)
    for b in range(N_BLADES):
        span = slice(n_fixed + 3 * b, n_fixed + 3 * b + 3)
        k_el[span, span] += np.diag(blades.modal_stiffness)
        k_cf[span, span] += np.diag(blades.centrifugal_stiffness)
        c_el[span, span] += np.diag(blade_c)
    return SystemModel(tuple(fixed + blade_dofs), drive_names, n_fixed, kin, m_rigid, c_el, k_el, k_cf, azimuth)


def system_matrices(
    turbine, rotor_speed=0.0, *, gearbox="2dof", locked_generator=False, azimuth=0.0, rna=None, blades=None
):
    """The linear full-system model at ``rotor_speed`` [rad/s] in multi-blade coordinates.

    Parameters
    ----------
    turbine : dlcrunner.config.turbine.Turbine
        Validated turbine (3 blades).
    rotor_speed : float
        Steady rotor speed Ω [rad/s]; 0 for parked.
    gearbox, locked_generator, azimuth, rna, blades
        As :func:`system_model`.

    Returns
    -------
    SystemMatrices
    """
    model = system_model(
        turbine, gearbox=gearbox, locked_generator=locked_generator, azimuth=azimuth, rna=rna, blades=blades
    )
    return model.matrices(rotor_speed)


def _mixed_pieces(kin, m_rigid, azimuth, n, rotating):
    """M, G/Ω and K_Ω/Ω² at ``azimuth`` with the blade DOFs in each blade's own (rotating) frame."""
    origin = np.zeros((1, n))
    masses = kin.masses[:, None, None]
    a0 = kin.jacobians(origin, azimuth)[0]
    mass = m_rigid + np.einsum("pij,pik->jk", masses * a0, a0)
    if not rotating:
        return mass, np.zeros((n, n)), np.zeros((n, n))
    a_psi = kin.jacobians(origin, azimuth, order=1)[0]
    gyroscopic = 2.0 * np.einsum("pij,pik->jk", masses * a0, a_psi)
    a_psipsi = kin.jacobians(origin, azimuth, order=2)[0]
    centripetal = kin.positions(origin, azimuth, order=2)[0]
    steps = _HESSIAN_STEP * np.concatenate([np.eye(n), -np.eye(n)])
    gradients = np.einsum("pi,bpij->bj", kin.masses[:, None] * centripetal, kin.jacobians(steps, azimuth))
    hessian = ((gradients[:n] - gradients[n:]) / (2.0 * _HESSIAN_STEP)).T
    return mass, gyroscopic, hessian + np.einsum("pij,pik->jk", masses * a0, a_psipsi)


def _mbc(mass, damping, stiffness, omega, azimuth, n_fixed):
    """Coleman transform of the blade DOFs (Bir 2008), the fixed DOFs unchanged."""
    n = mass.shape[0]
    t1, t2, t3 = np.eye(n), np.zeros((n, n)), np.zeros((n, n))
    for b in range(N_BLADES):
        psi = azimuth + 2.0 * math.pi * b / N_BLADES
        c, s = math.cos(psi), math.sin(psi)
        for d in range(len(MODE_NAMES)):
            row = n_fixed + 3 * b + d
            t1[row, row] = 0.0
            for component, (v1, v2, v3) in enumerate(((1.0, 0.0, 0.0), (c, -s, -c), (s, c, -s))):
                col = n_fixed + 3 * component + d
                t1[row, col], t2[row, col], t3[row, col] = v1, v2, v3
    inverse = np.linalg.inv(t1)
    m_b = inverse @ mass @ t1
    c_b = inverse @ (2.0 * omega * mass @ t2 + damping @ t1)
    k_b = inverse @ (omega**2 * mass @ t3 + omega * damping @ t2 + stiffness @ t1)
    return m_b, c_b, k_b


def _ordinal(n: int) -> str:
    """1st, 2nd, 3rd, 4th, …, 11th, 12th, 13th, 21st, …"""
    suffix = "th" if 10 <= n % 100 <= 20 else {1: "st", 2: "nd", 3: "rd"}.get(n % 10, "th")
    return f"{n}{suffix}"


def _share_labels(names, drivetrain_dofs):
    """Label of each DOF for the participation (the drivetrain's DOFs share one) and its family."""
    labels = []
    for name in names:
        if name in TOWER_LABELS:
            labels.append((TOWER_LABELS[name], TOWER_LABELS[name]))
        elif name in drivetrain_dofs:
            labels.append(("drivetrain", "drivetrain"))
        else:
            labels.append((name, name.rsplit("_", 1)[0]))  # e.g. ("flap1_cos", "flap1")
    return labels


def _mode_name(vector, model: SystemMatrices, labels):
    """Name of a mode by its largest strain-energy share, and the shares of each label.

    The strain energy of a label is the quadratic form of its own block of K (the drivetrain's
    DOFs together, so a chain turning rigidly stores none).
    """
    shares: dict[str, float] = {}
    for label in dict.fromkeys(label for label, _ in labels):
        block = [i for i, (other, _) in enumerate(labels) if other == label]
        v = vector[block]
        shares[label] = abs(float(np.real(np.conj(v) @ model.stiffness[np.ix_(block, block)] @ v)))
    total = sum(shares.values())
    shares = {label: e / total for label, e in shares.items()}
    totals: dict[str, float] = {}
    for label, family in dict.fromkeys(labels):
        totals[family] = totals.get(family, 0.0) + shares[label]
    dominant = max(totals, key=totals.get)
    if dominant == "drivetrain":
        return "drivetrain", shares
    if dominant not in MODE_NAMES:
        return dominant, shares
    index = {name: i for i, name in enumerate(model.dof_names)}
    collective = shares[f"{dominant}_collective"]
    cos_part, sin_part = shares[f"{dominant}_cos"], shares[f"{dominant}_sin"]
    label = BLADE_LABELS[dominant]
    if collective >= cos_part + sin_part:
        return f"{label} (collective)", shares
    qc, qs = vector[index[f"{dominant}_cos"]], vector[index[f"{dominant}_sin"]]
    if model.rotor_speed > 0.0 and min(cos_part, sin_part) > 0.1 * max(cos_part, sin_part):
        return f"{label} ({'progressive' if (qs / qc).imag < 0.0 else 'regressive'})", shares
    vertical = cos_part > sin_part  # the cos component varies with height
    pitch = vertical if dominant.startswith("flap") else not vertical  # edge: cos pushes sideways
    return f"{label} (asymmetric, {'pitch' if pitch else 'yaw'})", shares


def system_modes(turbine, rotor_speed=0.0, *, gearbox="2dof", locked_generator=False, azimuth=0.0, **kwargs):
    """Oscillatory modes of the full system, named by their dominant participation, lowest first.

    Parameters
    ----------
    turbine : dlcrunner.config.turbine.Turbine
        Validated turbine.
    rotor_speed : float
        Steady rotor speed [rad/s]; 0 parked.
    gearbox : str
        Drivetrain model [-].
    locked_generator : bool
        Generator held (Jonkman 2009 Table 9-1) [-].
    azimuth : float
        Parked azimuth of blade 1 from up [rad].
    **kwargs
        ``rna``, ``blades`` for :func:`system_matrices`.

    Returns
    -------
    list of SystemMode
        Frequencies in the fixed (non-rotating) frame. Drivetrain modes are numbered
        ``drivetrain 1st torsion``, …; a name met twice gets ``#2``.
    """
    model = system_matrices(
        turbine, rotor_speed, gearbox=gearbox, locked_generator=locked_generator, azimuth=azimuth, **kwargs
    )
    return modes_of(model)


def modes_of(model: SystemMatrices) -> list:
    """Oscillatory modes of a linear model, named by their dominant participation, lowest first.

    Parameters
    ----------
    model : SystemMatrices
        The model at one rotor speed (:meth:`SystemModel.matrices`) [-].

    Returns
    -------
    list of SystemMode
        As :func:`system_modes`.
    """
    n = model.mass.shape[0]
    inverse = np.linalg.inv(model.mass)
    state = np.block([[np.zeros((n, n)), np.eye(n)], [-inverse @ model.stiffness, -inverse @ model.damping]])
    values, vectors = np.linalg.eig(state)
    labels = _share_labels(model.dof_names, model.drivetrain_dofs)
    oscillatory = (values.imag > 1e-9 * np.abs(values)) & (np.abs(values) > _RIGID_BODY)  # not the free rotation
    keep = [i for i in np.argsort(np.abs(values)) if oscillatory[i]]
    modes, seen, drivetrain_count = [], {}, 0
    for i in keep:
        name, shares = _mode_name(vectors[:n, i], model, labels)
        if name == "drivetrain":
            name = f"drivetrain {_ordinal(drivetrain_count + 1)} torsion"
            drivetrain_count += 1
        seen[name] = seen.get(name, 0) + 1
        if seen[name] > 1:
            name = f"{name} #{seen[name]}"
        magnitude = abs(values[i])
        modes.append(
            SystemMode(
                name=name,
                frequency=float(magnitude / (2.0 * math.pi)),
                damped_frequency=float(values[i].imag / (2.0 * math.pi)),
                damping_ratio=float(-values[i].real / magnitude),
                participation=shares,
            )
        )
    return modes
