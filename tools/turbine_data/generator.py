"""The ``[generator]`` table: the 2 MW DFIG data set in per unit, at the turbine's rating."""

from __future__ import annotations

import math

from dlcrunner.io.toml_text import fmt

from .constants import (
    CONVERTER_TIME_CONSTANT,
    DFIG_2MW,
    GENERATOR_MODEL,
    GRID_FREQUENCY,
    REACTIVE_POWER_REFERENCE,
    ROTOR_CURRENT_LIMIT,
)
from .part import TemplatePart
from .sources import TurbineSources


def dfig_per_unit(rated_power: float, rated_voltage: float) -> dict[str, float]:
    """Per-unit DFIG parameters on the machine's own base (5 significant digits)."""
    base_impedance = rated_voltage**2 / rated_power
    base_inductance = base_impedance / (2.0 * math.pi * DFIG_2MW["frequency"])

    def five(value: float) -> float:
        return float(f"{value:.5g}")

    return {
        "stator_resistance": five(DFIG_2MW["stator_resistance"] / base_impedance),
        "rotor_resistance": five(DFIG_2MW["rotor_resistance"] / base_impedance),
        "stator_leakage_inductance": five(DFIG_2MW["stator_leakage_inductance"] / base_inductance),
        "rotor_leakage_inductance": five(DFIG_2MW["rotor_leakage_inductance"] / base_inductance),
        "magnetizing_inductance": five(DFIG_2MW["magnetizing_inductance"] / base_inductance),
        "base_impedance": base_impedance,
        "base_inductance": base_inductance,
    }


def generator_rating(sources: TurbineSources) -> tuple[float, int]:
    """Rated electrical power [W] and pole pairs [-] (chosen: 1500 rpm for the WindPACT, 1000 rpm for the 5 MW)."""
    return (1.5e6, 2) if sources.is_windpact else (5.0e6, 3)


def synchronous_speed(sources: TurbineSources) -> float:
    """Synchronous generator speed at the grid frequency [rpm]."""
    _, pole_pairs = generator_rating(sources)
    return 60.0 * GRID_FREQUENCY / pole_pairs


def generator_part(sources: TurbineSources, rated_generator_speed: float) -> TemplatePart:
    """``rated_generator_speed`` [rpm] is that of the pitch set point, quoted as the rated slip."""
    rated_power, pole_pairs = generator_rating(sources)
    per_unit = dfig_per_unit(DFIG_2MW["rated_power"], DFIG_2MW["rated_voltage"])
    table = {
        "rated_power": rated_power,
        "apparent_power": rated_power,
        "efficiency": round(float(sources.servodyn["GenEff"]) / 100.0, 10),
        "pole_pairs": pole_pairs,
        "rated_voltage": DFIG_2MW["rated_voltage"],
        "stator_resistance": per_unit["stator_resistance"],
        "rotor_resistance": per_unit["rotor_resistance"],
        "stator_leakage_inductance": per_unit["stator_leakage_inductance"],
        "rotor_leakage_inductance": per_unit["rotor_leakage_inductance"],
        "magnetizing_inductance": per_unit["magnetizing_inductance"],
        "turns_ratio": DFIG_2MW["turns_ratio"],
        "max_slip": DFIG_2MW["max_slip"],
        "converter_time_constant": CONVERTER_TIME_CONSTANT,
        "model": GENERATOR_MODEL,
        "rotor_current_limit": ROTOR_CURRENT_LIMIT,
        "reactive_power_reference": REACTIVE_POWER_REFERENCE,
    }
    impedance = DFIG_2MW["rated_voltage"] ** 2 / rated_power
    inductance = impedance / (2.0 * math.pi * GRID_FREQUENCY)
    synchronous = synchronous_speed(sources)
    derived = (
        f"- generator: rated_power = {fmt(rated_power)} W (electrical); apparent_power = "
        f"rated_power (unity power factor assumed, no separate VA rating in the sources); "
        f"pole_pairs = {pole_pairs} (synchronous {fmt(synchronous)} rpm at 50 Hz; rated "
        f"generator speed {fmt(rated_generator_speed, 6)} rpm = slip "
        f"{fmt(1 - rated_generator_speed / synchronous, 3)}, i.e. "
        f"{fmt(100 * (rated_generator_speed / synchronous - 1), 3)} % "
        f"super-synchronous, within max_slip 0.33); "
        f"rated_voltage 690 V; resistances and inductances are the per-unit values of the 2 MW "
        f"DFIG on its own base (Zb = 690^2/2e6 = {fmt(per_unit['base_impedance'], 5)} ohm, "
        f"Lb = Zb/(2 pi 50) = {fmt(per_unit['base_inductance'] * 1e6, 5)} uH), computed from "
        f"the SI values (Rs 2.6 mohm, Rr' 2.9 mohm, Lls = Llr' 87 uH, Lm 2.5 mH) and rounded to "
        f"5 significant digits: per-unit values carry over to any rating, so the set is rescaled "
        f"to this turbine's {fmt(rated_power / 1e6)} MVA, 690 V base (Zb = {fmt(impedance, 5)} ohm, "
        f"Lb = {fmt(inductance * 1e6, 5)} uH: Rs = {fmt(per_unit['stator_resistance'] * impedance * 1e3, 4)} mohm, "
        f"Rr' = {fmt(per_unit['rotor_resistance'] * impedance * 1e3, 4)} mohm, "
        f"Lls = Llr' = {fmt(per_unit['stator_leakage_inductance'] * inductance * 1e6, 4)} uH, "
        f"Lm = {fmt(per_unit['magnetizing_inductance'] * inductance * 1e3, 4)} mH); turns_ratio 0.34 "
        f"(stator/rotor, Abad's u: 0.33 x 690 V / 0.34 = 670 V on the rotor side at the largest slip), "
        f"max_slip 0.33 from the same set; converter_time_constant = 0.02 s (chosen: the torque "
        f"lag, and the DFIG current loops' design bandwidth 50 rad/s); model {GENERATOR_MODEL!r}, "
        f"rotor_current_limit {ROTOR_CURRENT_LIMIT} pu (chosen: 1.1 pu power with the "
        f"magnetising current fits), reactive_power_reference {REACTIVE_POWER_REFERENCE} "
        f"(unity stator power factor, chosen)."
    )
    taken = f"- generator efficiency = GenEff/100 from {sources.turbine.servodyn}."
    return TemplatePart(tables=[("generator", table)], taken=[taken], derived=[derived])
