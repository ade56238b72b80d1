"""The kernel's records: its subsystems, its state blocks and its loop settings.

Each turbine instance (0: the turbulent turbine, 1: the plant's mean-wind companion) has one row
in every per-instance block; the blocks' layouts belong to the rooms that own them (e.g.
:data:`dlcrunner.control.room.PITCH`). Everything is allocated once in the set-up; the time loop
updates the blocks in place.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from dlcrunner.aero.room import AeroModel
from dlcrunner.control.room import ControlModel
from dlcrunner.drivetrain.room import DrivetrainModel
from dlcrunner.generator import GeneratorModel
from dlcrunner.grid.power_system import GridModel, PlantModel
from dlcrunner.structure.blade_tower import BladeTowerCoupling
from dlcrunner.structure.blades import BladeModel
from dlcrunner.structure.tower import TowerModel
from dlcrunner.wind.inflow import WindModel

__all__ = ["KernelState", "LoopSettings", "Subsystems", "stack_instances"]


class Subsystems(NamedTuple):
    """Parameter records of every room, in the order the time loop calls them."""

    wind: WindModel
    rotor: AeroModel
    control: ControlModel
    generator: GeneratorModel
    drivetrain: DrivetrainModel
    tower: TowerModel
    blades: BladeModel
    grid: GridModel
    plant: PlantModel
    coupling: BladeTowerCoupling  # the blades' and the tower's modes through the mass matrix (structure.blade_tower)


class KernelState(NamedTuple):
    """The whole state of the time loop, one named block per room."""

    rotor: np.ndarray  # (n_instances, n_rotor): azimuth [rad], then the per-blade rotor's induction and stall states
    control: np.ndarray  # (n_instances, CONTROL_STATE_SIZE): speed filter, demand, pitch, PI, support [SI]
    support: np.ndarray  # (n_instances, n_filter): frequency-support filter states [filter unit]
    generator: np.ndarray  # (n_instances, GENERATOR_STATE_SIZE): torque, powers, rotor flux, current loops [SI]
    drivetrain: np.ndarray  # (n_instances, n_states): speeds [rad/s], twists [rad]
    tower: np.ndarray  # (n_instances, 2 n_modes): each mode's displacement [m] and velocity [m/s]
    grid: np.ndarray  # (3,): Δω, governor integral, ΔP_m [pu]
    blades: np.ndarray  # (n_instances, n_blades × 3 modes × 3): modal displacement, velocity, acceleration

    def copy(self) -> KernelState:
        """An independent copy (the time loop updates its state in place)."""
        return KernelState(*(np.array(block, copy=True) for block in self))


class LoopSettings(NamedTuple):
    """Time grid of the loop."""

    time_step: float  # [s] mechanical step
    n_steps: int  # [-] steps after t = 0
    output_every: int  # [-] steps between output samples
    settle_steps: int = 0  # [-] steps in the mean wind with the grid held, before t = 0


def stack_instances(block: np.ndarray, n_instances: int) -> np.ndarray:
    """One room's initial state of one turbine repeated for every instance, C-contiguous float64."""
    return np.ascontiguousarray(np.tile(np.asarray(block, dtype=np.float64), (n_instances, 1)))
