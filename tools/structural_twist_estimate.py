#!/usr/bin/env python3
"""What the blades' structural twist would add to the NREL 5 MW's rotor lateral force (a measurement).

OpenFAST's TwrBsMxt at 8 m/s is 3.9 % below dlcrunner's; OpenFAST run with ``StrcTwst = 0`` loses
+0.75 kN of its +1.6 kN rotor lateral force (docs/openfast-reference.md). dlcrunner's blade modes
(:mod:`dlcrunner.structure.blade_modes`) neglect the twist: flap moves out of the rotor plane,
edge in it. This prototype, outside the kernel, estimates the twist's share in dlcrunner's model by
a linear 1P harmonic balance of one blade, once with the untwisted and once with ElastoDyn's
twisted shapes, and prints both lateral forces.

Usage::

    python tools/structural_twist_estimate.py [--wind-speed V --rotor-speed RPM --pitch DEG]

The structural twist is the template's ``blade.structural_twist`` (ElastoDyn's ``StrcTwst``), the
shapes those of :func:`dlcrunner.structure.blade_modes.mode_components_at`; the operating point defaults to
dlcrunner's steady 8 m/s (9.166 rpm, pitch 0; 13 m/s: 12.1 rpm, 6.29°).

Notes
-----
* Twisted shapes (ElastoDyn's ``TwistedSF``): each mode's curvature ``φ''`` lies along its principal
  axis, turned from the rotor plane by the structural twist and the pitch, θ. With x out of
  plane (downwind) and y in plane (direction of rotation), flap bends along ``(cos θ, sin θ)``,
  edge along ``(−sin θ, cos θ)``; integrated twice from the clamped root the shapes
  ``a_j = (a_x, a_y)`` follow. Untwisted, ``a_flap = (φ, 0)`` and ``a_edge = (0, φ)``.
* One blade in its rotating frame, coordinates flap 1, flap 2, edge 1: ``M = ∫ μ a_j·a_k``,
  ``K = diag(k0 + Ω² k_cf) − Ω² ∫ μ a_y,j a_y,k``, ``C`` the structural ``2ζ√(k m)`` plus the
  aerodynamic damping of the elements' quasi-steady force derivatives at frozen induction
  (steady BEM at the operating point). The structure's velocity
  ``a·q̇`` lowers the axial and raises the tangential relative velocity.
* 1P forcing ``∝ sin ψ`` (ψ from up, in the direction of rotation): the in-plane weight
  ``g ∫ μ a_y`` and the tilt's in-plane wind ``V sin τ``; solved for ``q = q_c cos ψ + q_s sin ψ``.
* The rotor lateral force is ``3 mean(−cos ψ ∫ δF_t dr)`` (dlcrunner's sign, the per-blade rotor's
  hub loads): the part of the tangential force that varies with ``cos ψ``.
* Checked against dlcrunner's own steady 8 m/s run (no shear, 60–120 s): its blade-1 tip edge
  deflection is ``0.452 sin ψ − 0.007 cos ψ`` m, the untwisted model's ``0.456 sin ψ − 0.002 cos ψ``.

Left out: the skewed wake, the tower shadow and the flap's weight by tilt and precone (the same in
both), the Coriolis coupling and the twisted shapes' centrifugal stiffness (the untwisted ``k_cf``
is kept), dynamic inflow (frozen at 1P).

References
----------
.. [1] J. M. Jonkman, M. L. Buhl, *FAST User's Guide*, NREL/EL-500-38230, 2005 (``StrcTwst``; the
   blade's twisted mode shapes).
.. [2] M. O. L. Hansen, *Aerodynamics of Wind Turbines*, 3rd ed., Routledge, 2015, ch. 6 (blade element
   forces).
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np

REPOSITORY = Path(__file__).resolve().parents[1]
if str(REPOSITORY) not in sys.path:
    sys.path.insert(0, str(REPOSITORY))

from dlcrunner.aero.bem import steady_bem  # noqa: E402
from dlcrunner.aero.blade_rotor import turbine_blade_aerodynamics  # noqa: E402
from dlcrunner.io.templates import load_turbine  # noqa: E402
from dlcrunner.structure.blade_modes import blade_modes_of, mode_components_at  # noqa: E402
from dlcrunner.structure.tower_modes import GRAVITY  # noqa: E402

DERIVATIVE_STEP = 1e-3  # [m/s]


def blade_shapes(modes, fraction, twist, twisted, pitch=0.0):
    """Out-of-plane and in-plane components ``(a_x, a_y)`` of flap 1, flap 2, edge 1, each (3, n), and x [m].

    The shapes of :func:`dlcrunner.structure.blade_modes.mode_components_at` with ``twist`` [rad]
    at the stations ``fraction`` plus ``pitch`` [rad]; ``twisted`` false: the untwisted shapes.
    """
    x = np.linspace(0.0, float(modes.nodes[-1]), 4001)
    stations = (tuple(fraction), tuple(np.asarray(twist) + pitch)) if twisted else ((), ())
    turned = replace(modes, twist_fraction=stations[0], twist=stations[1])
    out, inp, _, _ = mode_components_at(turned, x)
    return out, inp, x


def element_derivatives(turbine, point):
    """The blade elements' ``∂(F_n, F_t)/∂(V_n, V_t)`` at frozen induction [N s/m²], and the elements.

    ``point`` is (wind speed [m/s], rotor speed [rad/s], pitch [rad]).
    """
    wind_speed, rotor_speed, pitch = point
    aero = turbine_blade_aerodynamics(turbine)
    solution = steady_bem(aero, rotor_speed * turbine.rotor.tip_radius / wind_speed, pitch)
    active = solution.loss_factor > 0
    normal = wind_speed * (1.0 - solution.axial_induction)
    tangential = rotor_speed * aero.radius * (1.0 + solution.tangential_induction)
    rho = turbine.wind.air_density

    def forces(vn, vt):
        phi = np.arctan2(vn, vt)
        alpha = phi - aero.twist - pitch
        cl = np.array([np.interp(a, aero.alpha, aero.lift[i]) for i, a in enumerate(alpha)])
        cd = np.array([np.interp(a, aero.alpha, aero.drag[i]) for i, a in enumerate(alpha)])
        q = 0.5 * rho * aero.chord * (vn**2 + vt**2) * active
        return np.array([q * (cl * np.cos(phi) + cd * np.sin(phi)), q * (cl * np.sin(phi) - cd * np.cos(phi))])

    h = DERIVATIVE_STEP
    d_normal = (forces(normal + h, tangential) - forces(normal - h, tangential)) / (2 * h)
    d_tangential = (forces(normal, tangential + h) - forces(normal, tangential - h)) / (2 * h)
    return d_normal, d_tangential, aero


def one_p_response(turbine, modes, shapes, point):
    """``(q_c, q_s, mean lateral force [N])`` of one blade with ``shapes`` (:func:`blade_shapes`) at ``point``."""
    out, inp, x = shapes
    points, masses = modes.quadrature()
    qo = np.array([np.interp(points, x, o) for o in out])
    qi = np.array([np.interp(points, x, i) for i in inp])
    (a_nn, a_tn), (a_nt, a_tt), aero = element_derivatives(turbine, point)
    span, width = aero.radius - turbine.rotor.hub_radius, aero.element_width
    ao = np.array([np.interp(span, x, o) for o in out])
    ai = np.array([np.interp(span, x, i) for i in inp])
    omega, tilt = point[1], math.radians(-turbine.rotor.shaft_tilt)
    mass = (qo * masses) @ qo.T + (qi * masses) @ qi.T
    stiffness = (np.diag(modes.modal_stiffness + omega**2 * modes.centrifugal_stiffness)
                 - omega**2 * (qi * masses) @ qi.T)  # fmt: skip
    damping = -((ao * width) @ (-(a_nn * ao).T + (a_nt * ai).T) + (ai * width) @ (-(a_tn * ao).T + (a_tt * ai).T))
    damping += np.diag(2 * modes.damping_ratio * np.sqrt(modes.modal_stiffness * modes.modal_mass))
    inplane_wind = point[0] * math.sin(tilt)
    forcing = GRAVITY * (qi * masses).sum(axis=1) + inplane_wind * ((ao * width) @ a_nt + (ai * width) @ a_tt)
    dynamic = stiffness - omega**2 * mass
    system = np.block([[dynamic, omega * damping], [-omega * damping, dynamic]])
    solved = np.linalg.solve(system, np.concatenate([np.zeros(3), forcing]))
    q_c, q_s = solved[:3], solved[3:]
    psi = np.linspace(0.0, 2.0 * math.pi, 721)[:-1]
    rate = omega * (np.outer(-np.sin(psi), q_c) + np.outer(np.cos(psi), q_s))
    dvn, dvt = -(rate @ ao), rate @ ai + inplane_wind * np.sin(psi)[:, None]
    tangential_force = (a_tn * dvn + a_tt * dvt) @ width
    return q_c, q_s, turbine.rotor.n_blades * float(np.mean(-np.cos(psi) * tangential_force))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--wind-speed", type=float, default=8.0, help="[m/s]")
    parser.add_argument("--rotor-speed", type=float, default=9.1657, help="[rpm]")
    parser.add_argument("--pitch", type=float, default=0.0, help="[deg]")
    arguments = parser.parse_args()
    point = (arguments.wind_speed, arguments.rotor_speed * math.pi / 30.0, math.radians(arguments.pitch))
    turbine = load_turbine("nrel_5mw")
    modes = blade_modes_of(turbine)
    twist = np.radians(turbine.blade.structural_twist)
    cases = {"untwisted (dlcrunner)": (0.0 * twist, False), "turned by the pitch only": (0.0 * twist, True),
             "StrcTwst + pitch (ElastoDyn)": (twist, True)}  # fmt: skip
    forces = {}
    for label, (angle, twisted) in cases.items():
        shapes = blade_shapes(modes, turbine.blade.structure_fraction, angle, twisted, point[2])
        q_c, q_s, forces[label] = one_p_response(turbine, modes, shapes, point)
        tips = f"tip of the shapes (out, in): flap1 ({shapes[0][0, -1]:.3f}, {shapes[1][0, -1]:+.3f}), " \
               f"edge1 ({shapes[0][2, -1]:+.3f}, {shapes[1][2, -1]:.3f})"  # fmt: skip
        print(f"{label:29s} 1P sin ψ amplitudes: flap1 {q_s[0]:+.3f} m, edge1 {q_s[2]:+.3f} m; {tips}; "
              f"mean lateral force {forces[label] / 1e3:+.3f} kN")  # fmt: skip
    full, pitch_only, untwisted = (forces[k] / 1e3 for k in list(cases)[::-1])
    print(
        f"at {arguments.wind_speed:g} m/s the structural twist adds {full - pitch_only:+.3f} kN (OpenFAST's StrcTwst "
        f"= 0 comparison), twist and pitch together {full - untwisted:+.3f} kN to dlcrunner's untwisted modes"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
