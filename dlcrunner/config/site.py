"""Where the turbine stands: the site's wind, the power system, the plant and the case's grid event.

Template sections ``[wind]``, ``[grid]``, ``[plant]`` and ``[event]`` of :class:`dlcrunner.config.turbine.Turbine`
(which re-exports them), as strict records of :mod:`dlcrunner.config.fields`. The checks across sections (the
plant's share of the system base, an imposed frequency within the grid model's range) are the turbine's.
"""

from __future__ import annotations

from dataclasses import dataclass

from dlcrunner.config.fields import parameter
from dlcrunner.grid.events import EVENT_KINDS, FREQUENCY_TRACE, STEP
from dlcrunner.grid.presets import CUSTOM, GRID_PRESETS, PRIME_MOVERS
from dlcrunner.wind.inflow import WIND_MODEL_SUMMARIES
from dlcrunner.wind.kaimal_box import KAIMAL_SCALINGS

TURBULENCE_CLASS_NAMES = ("A+", "A", "B", "C")


@dataclass(frozen=True)
class Wind:
    """Site wind conditions."""

    turbulence_class: str = parameter("-", "IEC 61400-1 turbulence category", choices=TURBULENCE_CLASS_NAMES)
    air_density: float = parameter("kg/m^3", "air density", minimum=0.5, maximum=1.6)
    shear_exponent: float = parameter("-", "power-law wind shear exponent", minimum=0, maximum=1)
    shear_model: str = parameter(
        "-", "vertical profile of the mean wind: power (exponent) or log (roughness length)", default="power",
        choices=("power", "log"),
    )  # fmt: skip
    roughness_length: float = parameter(
        "m", "surface roughness length z_0 of the log profile", default=0.03, minimum=0, maximum=2,
        exclusive_minimum=True,
    )  # fmt: skip
    turbulence: str = parameter(
        "-", "turbulence model: " + "; ".join(f"{name}: {text}" for name, text in WIND_MODEL_SUMMARIES.items()),
        default="rotor_effective", choices=tuple(WIND_MODEL_SUMMARIES),
    )  # fmt: skip
    box: str | None = parameter(
        "-", "turbulence box file to replay instead (HAWC2 .bin set: its box.json or folder; TurbSim .bts)",
        default=None,
    )  # fmt: skip
    kaimal_scaling: str = parameter(
        "-", "Kaimal box amplitudes: spectrum (IEC's spectrum at every frequency above 1/T, as TurbSim) or variance "
        "(the bins normalised to σ², which folds in the variance below 1/T)", default=KAIMAL_SCALINGS[0],
        choices=KAIMAL_SCALINGS,
    )  # fmt: skip
    mann_high_frequency: bool = parameter(
        "-", "Mann box high-frequency compensation: the lateral wavenumbers beyond the grid folded onto it "
        "(Mann 1998 Eq. A.6, as HAWC2 and hipersim), so the grid points carry the model's spectrum up to the "
        "box's Nyquist frequency; false: the resolved wavenumbers only", default=True,
    )  # fmt: skip

    def validate(self):
        # refused, not warned: the results would carry a setting that changed nothing, and a warning is lost
        # among a campaign's jobs; the Mann box has its own spectral tensor (no Kaimal amplitudes to scale)
        if self.turbulence == "mann" and self.kaimal_scaling != KAIMAL_SCALINGS[0]:
            what = f"{self.kaimal_scaling!r} scales a Kaimal box's amplitudes, and wind.turbulence = 'mann' makes"
            yield "kaimal_scaling", f"{what} a Mann box: remove it, or use wind.turbulence = 'kaimal'"
        if self.turbulence == "kaimal" and not self.mann_high_frequency:
            what = "false turns off a Mann box's high-frequency compensation, and wind.turbulence = 'kaimal' makes"
            yield "mann_high_frequency", f"{what} a Kaimal box: remove it, or use wind.turbulence = 'mann'"


@dataclass(frozen=True)
class Grid:
    """Power-system frequency model in per unit on the system base (the study's Fig. 2).

    ``preset`` names the set the values come from (:data:`dlcrunner.grid.presets.GRID_PRESETS`);
    a named preset's keys must hold its values, ``custom`` allows any.
    """

    M: float = parameter("s", "lumped inertia of generation and load (= 2H)", minimum=0, exclusive_minimum=True)
    D: float = parameter("pu", "load damping", minimum=0)
    Kp: float = parameter("pu/pu", "speed governor proportional gain (1/R)", minimum=0)
    Ki: float = parameter("pu/(pu s)", "speed governor integral gain (automatic generation control)", minimum=0)
    tau_t: float = parameter(
        "s", "prime-mover (governor and steam chest) time constant", minimum=0, exclusive_minimum=True
    )
    f0: float = parameter("Hz", "nominal frequency", minimum=1, maximum=1000)
    S_base: float = parameter("MW", "system power base", minimum=0, exclusive_minimum=True)
    prime_mover: str = parameter(
        "-", "prime-mover model: first_order or reheat (Anderson & Mirheydar 1990)", default="first_order",
        choices=PRIME_MOVERS,
    )  # fmt: skip
    F_H: float = parameter("-", "high-pressure fraction of the reheat turbine", default=0.3, minimum=0, maximum=1)
    T_R: float = parameter("s", "reheat time constant", default=8.0, minimum=0, exclusive_minimum=True)
    K_m: float = parameter("-", "mechanical power gain of the governed generation", default=1.0, minimum=0)
    preset: str = parameter(
        "-", "named grid set the values come from (custom: none)", default=CUSTOM, choices=(CUSTOM, *GRID_PRESETS)
    )

    def validate(self):
        if self.preset == CUSTOM:
            return
        for key, value in GRID_PRESETS[self.preset].values.items():
            if getattr(self, key) != value:
                yield (
                    key,
                    (
                        f"{getattr(self, key)!r} differs from grid.preset {self.preset!r} ({value!r}); "
                        f"set grid.preset = {CUSTOM!r} to change it"
                    ),
                )


@dataclass(frozen=True)
class Plant:
    """Wind power plant: identical turbines aggregated from one simulated turbine."""

    n_turbines: int = parameter("-", "number of turbines in the plant (0: no coupling to the grid)", minimum=0)


@dataclass(frozen=True)
class Event:
    """What the case's event is (:data:`dlcrunner.grid.events.EVENT_KINDS`); it happens when ``event_size ≠ 0``."""

    kind: str = parameter(
        "-", "event: step (generation loss), frequency_trace or frequency_ramp (frequency imposed at the plant)",
        default=STEP, choices=tuple(EVENT_KINDS),
    )  # fmt: skip
    trace: str | None = parameter(
        "-", "CSV file of the frequency_trace: columns time [s] after event_time, frequency [Hz]", default=None
    )
    trace_time: tuple[float, ...] = parameter(
        "s", "the trace's times after event_time (read from event.trace)", default=(), minimum=0
    )
    trace_frequency: tuple[float, ...] = parameter(
        "Hz", "the trace's frequencies (read from event.trace)", default=(), minimum=0, exclusive_minimum=True
    )
    rocof: float = parameter(
        "Hz/s", "rate of change of frequency of the frequency_ramp", default=0.5, minimum=0, exclusive_minimum=True
    )
    depth: float = parameter("Hz", "frequency fall of the frequency_ramp (negative: a rise)", default=0.5)

    def validate(self):
        if len(self.trace_time) != len(self.trace_frequency):
            yield "trace_frequency", f"{len(self.trace_frequency)} values for {len(self.trace_time)} trace_time values"
        elif self.kind == FREQUENCY_TRACE and len(self.trace_time) < 1:
            yield "trace", "event.kind = 'frequency_trace' needs event.trace = PATH.csv (time [s], frequency [Hz])"
        elif any(b <= a for a, b in zip(self.trace_time, self.trace_time[1:], strict=False)):
            yield "trace_time", "times must increase strictly"
