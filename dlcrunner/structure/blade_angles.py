"""The blades' azimuth sines and cosines of one step, taken once and shared by the blade room's functions.

The blade room's time-loop functions (the weight on each mode, the interface rows, the collective
edge force, the gravity torque, the centrifugal tilt moment) each need ``sin ψ_b`` and ``cos ψ_b``
of every blade at the step start, and the modes' weight those at the step's end ``ψ_b + Ω Δt``;
taken in each function they were some 30 sines and cosines per instance and step where six
differ. Each function takes blade 1's azimuth ``ψ`` [rad] as a float, as before, or the step's table
of :func:`blade_angles_of` in its place: :func:`blade_trig` and :func:`blade_end_trig` give the
same values either way (the table holds what they compute from the float, bit for bit), so the
time loop takes the table once per instance and step and the tests and the energy ledger keep
passing the azimuth. Either way the other blades' values come from blade 1's by the rotation
of :func:`dlcrunner.numerics.azimuth.blade_trig_of`: one sine and cosine per azimuth, the
same bits as the rotor room's.
"""

from __future__ import annotations

import math

from numba import njit, types
from numba.extending import overload

from dlcrunner.numerics.azimuth import blade_trig_of

__all__ = ["ANGLE_COLUMNS", "blade_angles_of", "blade_end_trig", "blade_trig"]

ANGLE_COLUMNS = 4  # sin ψ_b, cos ψ_b, sin(ψ_b + Ω Δt), cos(ψ_b + Ω Δt)


@njit(cache=True, inline="always")
def _blade_azimuth(azimuth, blade, blades):
    """``ψ_b = ψ + 2π b / B`` [rad] of ``blade`` (0-based) from blade 1's ``azimuth`` [rad]."""
    return azimuth + 2.0 * math.pi * blade / blades.n_blades


@njit(cache=True, inline="always")
def blade_angles_of(azimuth, rotor_speed, blades, dt, out):
    """Each blade's azimuth sine and cosine at the step start and end into ``out`` (n_blades, 4) [-].

    Parameters
    ----------
    azimuth : float
        Blade 1's azimuth at the step start [rad].
    rotor_speed : float
        Ω over the step [rad/s].
    blades : BladeModel
        The record (its ``n_blades``; rigid: nothing is written) [-].
    dt : float
        Time step [s].
    out : ndarray
        Output, ``(sin ψ_b, cos ψ_b, sin ψ_b,e, cos ψ_b,e)`` per blade with ``ψ_b,e = (ψ + Ω Δt) + 2π b / B``
        (the weight's azimuth of :func:`dlcrunner.structure.blades.step_blades`) [-].
    """
    if not blades.flexible:  # rigid blades: the room's functions return before any angle
        return
    end = azimuth + rotor_speed * dt
    s, c = math.sin(azimuth), math.cos(azimuth)
    s_end, c_end = math.sin(end), math.cos(end)
    for b in range(out.shape[0]):
        out[b, 0], out[b, 1] = blade_trig_of(s, c, blades.azimuth_offsets, b)
        out[b, 2], out[b, 3] = blade_trig_of(s_end, c_end, blades.azimuth_offsets, b)


def blade_trig(azimuth, blade, blades):
    """``(sin ψ_b, cos ψ_b)`` [-] of ``blade``: from blade 1's ``azimuth`` [rad] or read from the step's table."""
    if not isinstance(azimuth, float | int):
        return azimuth[blade, 0], azimuth[blade, 1]
    return blade_trig_of(math.sin(azimuth), math.cos(azimuth), blades.azimuth_offsets, blade)


def blade_end_trig(azimuth, rotor_speed, dt, blade, blades):
    """``(sin, cos)`` [-] of ``blade``'s azimuth at the step's end, ``(ψ + Ω Δt) + 2π b / B`` (or from the table)."""
    if not isinstance(azimuth, float | int):
        return azimuth[blade, 2], azimuth[blade, 3]
    return blade_trig(azimuth + rotor_speed * dt, blade, blades)


@overload(blade_trig, inline="always")
def _blade_trig(azimuth, blade, blades):
    if isinstance(azimuth, types.Array):
        return lambda azimuth, blade, blades: (azimuth[blade, 0], azimuth[blade, 1])

    def compute(azimuth, blade, blades):
        return blade_trig_of(math.sin(azimuth), math.cos(azimuth), blades.azimuth_offsets, blade)

    return compute


@overload(blade_end_trig, inline="always")
def _blade_end_trig(azimuth, rotor_speed, dt, blade, blades):
    if isinstance(azimuth, types.Array):
        return lambda azimuth, rotor_speed, dt, blade, blades: (azimuth[blade, 2], azimuth[blade, 3])

    def compute(azimuth, rotor_speed, dt, blade, blades):
        end = azimuth + rotor_speed * dt
        return blade_trig_of(math.sin(end), math.cos(end), blades.azimuth_offsets, blade)

    return compute
