"""Steady BEM of the source rotor (dlcrunner.aero): Cp peak, region-2 tracking, rated wind speed."""

from __future__ import annotations

import math

import numpy as np

from dlcrunner.aero import BladeAerodynamics, blade_aerodynamics, steady_bem

from .part import TemplatePart
from .rotor import station_airfoils
from .sources import TurbineSources


def rotor_aerodynamics(sources: TurbineSources) -> BladeAerodynamics:
    """The blade of the source files as dlcrunner.aero sees it (precone and tilt neglected)."""
    airfoil_tables = {
        name: {"alpha": list(table["alpha"]), "cl": list(table["cl"]), "cd": list(table["cd"])}
        for name, table in sources.airfoils.items()
    }
    blade = sources.aerodyn_blade
    return blade_aerodynamics(
        blade["span"],
        blade["chord"],
        blade["twist"],
        station_airfoils(sources),
        airfoil_tables,
        int(sources.elastodyn["NumBl"]),
        float(sources.elastodyn["TipRad"]),
        float(sources.elastodyn["HubRad"]),
    )


def power_coefficient(blade, tsr: float, pitch_rad: float) -> float:
    return steady_bem(blade, tsr, pitch_rad).power_coefficient


def power_coefficient_peak(blade, pitch_rad: float) -> tuple[float, float]:
    """Maximum Cp over the tip-speed ratio at a fixed pitch (0.01 resolution) and its TSR."""
    coarse = np.arange(3.0, 14.0, 0.1)
    values = [power_coefficient(blade, tsr, pitch_rad) for tsr in coarse]
    best = coarse[int(np.argmax(values))]
    fine = np.arange(best - 0.1, best + 0.1 + 1e-9, 0.01)
    values = [power_coefficient(blade, tsr, pitch_rad) for tsr in fine]
    index = int(np.argmax(values))
    return float(values[index]), float(fine[index])


def bisect(function, low: float, high: float, steps: int = 60) -> float:
    """Midpoint of the bracket [low, high] after ``steps`` halvings; ``function`` > 0 means go higher."""
    for _ in range(steps):
        middle = 0.5 * (low + high)
        if function(middle) > 0.0:
            low = middle
        else:
            high = middle
    return 0.5 * (low + high)


def tracking_tip_speed_ratio(blade, gain: float, gear_ratio: float, pitch_rad: float, air_density: float) -> float:
    """Steady region-2 TSR of the law T_g = k w_g^2: Cp/TSR^3 = k N^3 / (0.5 rho pi R^5)."""
    target = gain * gear_ratio**3 / (0.5 * air_density * math.pi * blade.tip_radius**5)
    return bisect(lambda tsr: power_coefficient(blade, tsr, pitch_rad) / tsr**3 - target, 4.0, 12.0)


def rated_wind_speed(
    blade, rotor_speed_rad: float, pitch_rad: float, mechanical_power: float, air_density: float
) -> float:
    """Wind speed at which the rotor at fixed speed and pitch delivers the rated power."""
    radius = blade.tip_radius
    area = math.pi * radius**2

    def shortfall(wind_speed: float) -> float:
        cp = power_coefficient(blade, rotor_speed_rad * radius / wind_speed, pitch_rad)
        return mechanical_power - 0.5 * air_density * area * wind_speed**3 * cp

    return bisect(shortfall, 5.0, 20.0)


def bem_options_part(sources: TurbineSources) -> TemplatePart:
    """No table: the BEM options of the source, which dlcrunner.aero's defaults match."""
    switches = sources.aerodyn_switches
    taken = (
        f"- AeroDyn BEM options of the source: TipLoss {switches['TipLoss']}, HubLoss "
        f"{switches['HubLoss']}, TanInd {switches['TanInd']}, AIDrag "
        f"{switches['AIDrag']}, TIDrag {switches['TIDrag']} (dlcrunner.aero defaults "
        "match)."
    )
    return TemplatePart(taken=[taken])
