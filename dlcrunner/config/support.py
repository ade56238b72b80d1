"""Template sections of the frequency-support laws: ``[control.inertial]``, ``[control.droop]``, … .

Parameters of the laws of :mod:`dlcrunner.control.frequency_support` (the study's Sec. III: inertial
response, its compensation element, droop, the power set-point law, de-loaded operation) and of
the limits the support torque meets on its way to the generator; nested in
:class:`dlcrunner.config.turbine.Control`.
"""

from __future__ import annotations

from dataclasses import dataclass

from dlcrunner.config.fields import parameter


@dataclass(frozen=True)
class InertialControl:
    """Inertial response T = 2 H_wt dω_s/dt through a first-order filter."""

    H_wt: float | None = parameter(
        "s", "inertia-constant gain (omit: the turbine's own, Eq. 11)", default=None, minimum=0, maximum=100
    )  # machines' own inertia constants are 2–10 s (Kundur 1994, Table 3.2): 100 s is ten times any of them
    T_filter: float = parameter(
        "s", "time constant of the first-order filter", default=0.5, minimum=0, exclusive_minimum=True
    )


@dataclass(frozen=True)
class InertialCompensationControl:
    """Inertial response through the compensation element k/(s² + 2ξω_n s + ω_n²)."""

    gain: float = parameter("1/s^2", "numerator k (ω_n² for unity DC gain)", default=4.0, minimum=0)
    damping: float = parameter("-", "damping ratio ξ", default=0.7, minimum=0, exclusive_minimum=True)
    natural_frequency: float = parameter(
        "rad/s", "natural frequency ω_n", default=2.0, minimum=0, exclusive_minimum=True
    )


@dataclass(frozen=True)
class DroopControl:
    """Droop T = k_dr (ω0 − ω_s)."""

    k_dr: float = parameter("pu/pu", "torque per unit frequency deviation", default=20.0, minimum=0)


@dataclass(frozen=True)
class PowerSetpointControl:
    """Extra power P_ir added to the optimal power set-point, limited in value and rate."""

    K_df: float = parameter("pu s", "gain on -dω_s/dt", default=0.0, minimum=0)
    K_pf: float = parameter("pu/pu", "gain on ω0 - ω_s", default=20.0, minimum=0)
    T_filter: float = parameter(
        "s", "time constant of the frequency-derivative filter", default=0.5, minimum=0, exclusive_minimum=True
    )
    P_min: float = parameter("pu", "lower limit of P_ir (rated power base)", default=0.0, minimum=-1, maximum=1)
    P_max: float = parameter("pu", "upper limit of P_ir (rated power base)", default=0.1, minimum=-1, maximum=1)
    rate_min: float = parameter("pu/s", "lowest rate of change of P_ir", default=-0.05, maximum=0)
    rate_max: float = parameter("pu/s", "highest rate of change of P_ir", default=0.5, minimum=0)

    def validate(self):
        if self.P_min > self.P_max:
            yield "P_min", f"{self.P_min!r} is above P_max {self.P_max!r}"


@dataclass(frozen=True)
class SupportActuation:
    """What limits the frequency-support torque on its way to the generator.

    The study's Fig. 7 adds the support torque ``T_ir*`` after the torque law, so by default the
    law's rate limit (``control.max_torque_rate``) acts on the law alone and the sum is limited
    only by the generator's torque limit (``control.max_generator_torque``) and by the
    converter's power limit ``max_power`` (DFIG converters carry a short-term overload of about
    10 %). ``rate_limited = true`` sends the sum through the law's rate limit (dlcrunner ≤ 0.1).
    """

    rate_limited: bool = parameter("-", "the torque law's rate limit also limits the support torque", default=False)
    max_power: float = parameter(
        "pu", "converter power limit on law plus support (generator base)", default=1.1, minimum=0,
        exclusive_minimum=True, maximum=10,
    )  # fmt: skip


@dataclass(frozen=True)
class DeloadedControl:
    """De-loaded operation holding a reserve, released by droop."""

    margin: float = parameter("-", "reserve as a fraction of the available power", default=0.1, minimum=0, maximum=0.5)
    k_dr: float = parameter("pu/pu", "droop gain releasing the reserve", default=20.0, minimum=0)
