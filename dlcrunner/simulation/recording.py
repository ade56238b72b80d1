"""The kernel's step record: every state block and every exchanged load of the turbulent turbine.

:func:`dlcrunner.simulation.kernel.simulate_loop_recording` fills one row per output sample
(instance 0, at the start of the step, where the channels are written) with what the rooms
exchange over that step, so that a check outside the loop can do the rooms' bookkeeping of
energy (``tests/simulation/test_structural_energy_balance.py``) without a Python copy of the
loop. :class:`RecordLayout` names the slices of a row; :func:`record_step` writes one
(numba, no allocation, inlined in the loop). Nothing here is written to a file.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

__all__ = ["RecordLayout", "record_layout", "record_step", "record_width"]

HUB_LOADS = 5  # thrust [N], tilt moment [N m], lateral force [N], roll moment [N m] on the tower; the blades' torque on
# the rotor [N m] (the twisted flap modes' in-plane inertia, in u_0)
HUB_ACCELERATION = 4  # the interface's velocity change the blades receive (structure.blade_tower) [m/s, rad/s, m/s,
# rad/s]: along the shaft, tilt, lateral, the rotor speed
ACCELERATIONS = 2  # rotor [rad/s^2] and collective edge [m/s^2] over the last step
DRIVE_INPUTS = 4  # the drivetrain's inputs u (drivetrain.room.INPUT_NAMES)


class RecordLayout(NamedTuple):
    """Slices of one record row (SI)."""

    drivetrain: slice  # the drivetrain state, collective edge included (its room's layout)
    tower: slice  # the tower state (q_j, q̇_j per mode)
    blades: slice  # the blade state (displacement, velocity, acceleration per blade and mode)
    azimuth: int  # [rad] blade 1
    accelerations: slice  # rotor [rad/s^2], collective edge [m/s^2] of the last step
    loads: slice  # the rotor room's loads array (aero.blade_rotor layout)
    inputs: slice  # u of the drivetrain [N m], [N m], [N]
    hub_loads: slice  # thrust, tilt, lateral, roll on the tower (aerodynamic + the blades' impulse; roll N T_em),
    # the blades' torque on the rotor
    hub_acceleration: slice  # the interface's velocity change over the step the blades receive [m/s, rad/s, m/s, rad/s]
    width: int  # [-]


@njit(cache=True)
def record_width(n_drivetrain, n_tower, n_blades, n_loads):
    """Length of one record row [-] for the blocks' sizes."""
    return n_drivetrain + n_tower + n_blades + 1 + ACCELERATIONS + n_loads + DRIVE_INPUTS + HUB_LOADS + HUB_ACCELERATION


def record_layout(n_drivetrain: int, n_tower: int, n_blades: int, n_loads: int) -> RecordLayout:
    """The slices of a record row for the blocks' sizes [-]."""
    sizes = [n_drivetrain, n_tower, n_blades, 1, ACCELERATIONS, n_loads, DRIVE_INPUTS, HUB_LOADS, HUB_ACCELERATION]
    ends = np.cumsum(sizes)
    starts = ends - np.array(sizes)
    cut = [slice(int(a), int(b)) for a, b in zip(starts, ends, strict=True)]
    return RecordLayout(cut[0], cut[1], cut[2], int(starts[3]), cut[4], cut[5], cut[6], cut[7], cut[8], int(ends[-1]))


@njit(cache=True, inline="always")
def _put(row, start, values):
    for i in range(values.shape[0]):
        row[start + i] = values[i]
    return start + values.shape[0]


@njit(cache=True, inline="always")
def record_step(row, drivetrain, tower, blades, azimuth, accelerations, loads, inputs, hub_loads, hub_acceleration):
    """Write one step's states and exchanged loads into ``row`` (the :func:`record_layout` order) [SI]."""
    at = _put(row, 0, drivetrain)
    at = _put(row, at, tower)
    at = _put(row, at, blades)
    row[at] = azimuth
    at = _put(row, at + 1, accelerations)
    at = _put(row, at, loads)
    at = _put(row, at, inputs)
    for value in hub_loads:
        row[at] = value
        at += 1
    for value in hub_acceleration:
        row[at] = value
        at += 1
