"""The turbine definition: one frozen dataclass per template section.

The sections and keys mirror ``docs/template-schema.md``. Build a :class:`Turbine` with
:func:`dlcrunner.config.fields.from_dict` (through :func:`Turbine.from_dict`), never by hand from
untrusted data: that is where unknown keys, wrong types and out-of-range values are rejected.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from dlcrunner.config.control import Control
from dlcrunner.config.fatigue import DEFAULT_WOHLER_EXPONENTS, WIND_CLASS_NAMES, Fatigue, SNCurveTable
from dlcrunner.config.fields import from_dict, parameter, to_dict
from dlcrunner.config.site import TURBULENCE_CLASS_NAMES, Event, Grid, Plant, Wind
from dlcrunner.config.support import (
    DeloadedControl,
    DroopControl,
    InertialCompensationControl,
    InertialControl,
    PowerSetpointControl,
    SupportActuation,
)
from dlcrunner.generator.names import DEFAULT_GENERATOR, GENERATOR_NAMES
from dlcrunner.grid.events import FREQUENCY_RAMP, FREQUENCY_TRACE, IMPOSED_KINDS
from dlcrunner.structure.tower_shape_names import (
    DEFAULT_TOWER_MODE_SHAPES,
    SHAPE_KEYS,
    SHAPE_SUM_TOLERANCE,
    TOWER_MODE_SHAPES,
)

__all__ = [  # the sections of the template, wherever their records live
    "DEFAULT_WOHLER_EXPONENTS", "WIND_CLASS_NAMES", "Aero", "AirfoilTable", "Analysis", "Blade", "Control",
    "DeloadedControl", "Drivetrain", "DroopControl", "Event", "Fatigue", "Generator", "Grid",
    "InertialCompensationControl", "InertialControl", "Meta", "Plant", "PowerSetpointControl", "Rotor",
    "SNCurveTable", "Solver", "SupportActuation", "TURBULENCE_CLASS_NAMES", "Tower", "Turbine", "Wind",
]  # fmt: skip


@dataclass(frozen=True)
class Meta:
    """Template identity and provenance."""

    name: str = parameter("-", "template name")
    description: str = parameter("-", "one-line description", default="")
    provenance: str = parameter("-", "source files, commits and every chosen value", default="")


ROTOR_MODEL_NAMES = ("bem", "table")
"""Rotor aerodynamic models (``rotor.model``): the per-blade unsteady BEM or the quasi-steady tables."""

STEADY_ROTOR_NAMES = ("planar", "coned")
"""Steady rotor tables (``aero.steady_rotor``): the planar rotor in uniform wind, or the coned, tilted rotor in the
wind's shear, averaged over the azimuth (:mod:`dlcrunner.aero.coned_bem`)."""


@dataclass(frozen=True)
class Rotor:
    """Rotor geometry and mass properties."""

    n_blades: int = parameter("-", "number of blades", minimum=1, maximum=4)
    tip_radius: float = parameter("m", "rotor radius to the blade tip", minimum=0, exclusive_minimum=True)
    hub_radius: float = parameter("m", "radius of the blade root", minimum=0)
    hub_height: float = parameter("m", "hub height above ground", minimum=0, exclusive_minimum=True)
    precone: float = parameter("deg", "blade precone angle", minimum=-15, maximum=15)
    shaft_tilt: float = parameter("deg", "rotor shaft tilt angle", minimum=-15, maximum=15)
    inertia: float = parameter(
        "kg m^2", "rotor (blades + hub) inertia about the shaft", minimum=0, exclusive_minimum=True
    )
    mass: float = parameter("kg", "rotor (blades + hub) mass", minimum=0, exclusive_minimum=True)
    model: str = parameter(
        "-", "rotor aerodynamics: bem (per-blade unsteady BEM) or table (quasi-steady Cp/Ct of the rotor-effective "
        "wind)", default="table", choices=ROTOR_MODEL_NAMES,
    )  # fmt: skip
    overhang: float | None = parameter(
        "m", "hub centre upwind of the tower axis (ElastoDyn -OverHang; omit: no tower shadow)", default=None,
        minimum=0, exclusive_minimum=True,
    )  # fmt: skip
    initial_azimuth: float = parameter(
        "deg", "azimuth of blade 1 at t = 0, in the direction of rotation from up (the settling ends there)",
        default=0.0, minimum=0, maximum=360,
    )  # fmt: skip

    def validate(self):
        if self.hub_radius >= self.tip_radius:
            yield "hub_radius", f"{self.hub_radius!r} must be smaller than tip_radius {self.tip_radius!r} m"


@dataclass(frozen=True)
class Blade:
    """Aerodynamic and structural blade stations."""

    span: tuple[float, ...] = parameter("m", "aerodynamic station position from the blade root", minimum=0)
    chord: tuple[float, ...] = parameter("m", "chord at each aerodynamic station", minimum=0, exclusive_minimum=True)
    twist: tuple[float, ...] = parameter("deg", "aerodynamic twist at each station", minimum=-30, maximum=60)
    airfoil: tuple[str, ...] = parameter("-", "airfoil name (a [airfoils.NAME] table) at each station")
    mass: float = parameter("kg", "mass of one blade", minimum=0, exclusive_minimum=True)
    structure_fraction: tuple[float, ...] = parameter(
        "-", "structural station, fraction of the blade length", minimum=0, maximum=1
    )
    mass_density: tuple[float, ...] = parameter("kg/m", "blade mass per unit length", minimum=0)
    flap_stiffness: tuple[float, ...] = parameter("N m^2", "flapwise bending stiffness", minimum=0)
    edge_stiffness: tuple[float, ...] = parameter("N m^2", "edgewise bending stiffness", minimum=0)
    damping_ratio: float = parameter("-", "structural damping ratio of the blade modes", minimum=0, maximum=1)
    structural_twist: tuple[float, ...] = parameter(
        "deg", "structural twist at each structural station (ElastoDyn StrcTwst; omit: untwisted mode shapes)",
        default=(), minimum=-30, maximum=60,
    )  # fmt: skip
    flexible: bool = parameter(
        "-", "flap 1, flap 2 and edge 1 modes of every blade in the time loop (per-blade rotor only)", default=False
    )
    precurve: tuple[float, ...] = parameter(
        "m", "prebend: out-of-plane offset of the blade axis at each station, positive downwind (AeroDyn BlCrvAC; "
        "in the steady tables of aero.steady_rotor = coned); empty: a straight blade", default=(), minimum=-20,
        maximum=20,
    )  # fmt: skip

    def validate(self):
        n = len(self.span)
        for name in ("chord", "twist", "airfoil"):
            if len(getattr(self, name)) != n:
                yield name, f"has {len(getattr(self, name))} values; span has {n}: they must match"
        if self.precurve and len(self.precurve) != n:
            yield "precurve", f"has {len(self.precurve)} values; span has {n}: they must match (or omit it)"
        if any(b <= a for a, b in zip(self.span, self.span[1:], strict=False)):
            yield "span", "must increase strictly from root to tip"
        m = len(self.structure_fraction)
        for name in ("mass_density", "flap_stiffness", "edge_stiffness"):
            if len(getattr(self, name)) != m:
                yield name, f"has {len(getattr(self, name))} values; structure_fraction has {m}"
        if self.structural_twist and len(self.structural_twist) != m:
            count = len(self.structural_twist)
            yield "structural_twist", f"has {count} values; structure_fraction has {m} (or omit it)"


@dataclass(frozen=True)
class AirfoilTable:
    """Static polar of one airfoil."""

    alpha: tuple[float, ...] = parameter("deg", "angle of attack", minimum=-180, maximum=180)
    cl: tuple[float, ...] = parameter("-", "lift coefficient")
    cd: tuple[float, ...] = parameter("-", "drag coefficient", minimum=0)
    cm: tuple[float, ...] = parameter("-", "pitching-moment coefficient (quarter chord)", default=())
    relative_thickness: float | None = parameter("-", "thickness-to-chord ratio", default=None, minimum=0, maximum=1)
    reynolds: float | None = parameter("-", "Reynolds number of the table", default=None, minimum=0)

    def validate(self):
        n = len(self.alpha)
        if n < 2:
            yield "alpha", "needs at least 2 values"
        for name in ("cl", "cd"):
            if len(getattr(self, name)) != n:
                yield name, f"has {len(getattr(self, name))} values; alpha has {n}"
        if self.cm and len(self.cm) != n:
            yield "cm", f"has {len(self.cm)} values; alpha has {n}"
        if any(b <= a for a, b in zip(self.alpha, self.alpha[1:], strict=False)):
            yield "alpha", "must increase strictly"


def _shape(name: str, elastodyn: str) -> Any:
    """A ``[tower]`` polynomial shape key: the coefficients of (z/H)² … (z/H)⁶, ElastoDyn's ``<name>(2..6)``."""
    return parameter(
        "-", f"{name} shape for mode_shapes = polynomial: coefficients of (z/H)^2 ... (z/H)^6, sum 1 "
        f"(ElastoDyn {elastodyn}(2..6); omit: none)", default=None, minimum=-1e4, maximum=1e4, length=5,
    )  # fmt: skip


@dataclass(frozen=True)
class Tower:
    """Tower geometry, mass and stiffness stations."""

    height: float = parameter("m", "tower height", minimum=0, exclusive_minimum=True)
    mass: float = parameter("kg", "tower mass", minimum=0, exclusive_minimum=True)
    top_mass: float = parameter("kg", "mass on the tower top (rotor, nacelle, hub)", minimum=0, exclusive_minimum=True)
    nacelle_mass: float = parameter("kg", "nacelle mass", minimum=0)
    station_fraction: tuple[float, ...] = parameter(
        "-", "station height as a fraction of the tower height", minimum=0, maximum=1
    )
    mass_density: tuple[float, ...] = parameter("kg/m", "tower mass per unit length", minimum=0)
    fore_aft_stiffness: tuple[float, ...] = parameter("N m^2", "fore-aft bending stiffness", minimum=0)
    side_side_stiffness: tuple[float, ...] = parameter("N m^2", "side-side bending stiffness", minimum=0)
    damping_ratio: float = parameter("-", "structural damping ratio of the tower modes", minimum=0, maximum=1)
    base_diameter: float | None = parameter(
        "m", "outer diameter at the tower base, for the tower shadow (omit: none)", default=None, minimum=0,
        exclusive_minimum=True,
    )  # fmt: skip
    top_diameter: float | None = parameter(
        "m", "outer diameter at the tower top, for the tower shadow (omit: none)", default=None, minimum=0,
        exclusive_minimum=True,
    )  # fmt: skip
    nacelle_cm_downwind: float = parameter(
        "m",
        "nacelle centre of mass downwind of the tower top (ElastoDyn NacCMxn)",
        default=0.0,
        minimum=-30,
        maximum=30,
    )
    nacelle_cm_height: float = parameter(
        "m", "nacelle centre of mass above the tower top (ElastoDyn NacCMzn)", default=0.0, minimum=-10, maximum=20
    )
    mode_shapes: str = parameter(
        "-", "the tower's shape functions: the beam's own modes or ElastoDyn's polynomials (docs/tower-mode-shapes.md)",
        default=DEFAULT_TOWER_MODE_SHAPES, choices=tuple(TOWER_MODE_SHAPES),
    )  # fmt: skip
    fore_aft_shape_1: tuple[float, ...] | None = _shape("1st fore-aft", "TwFAM1Sh")
    fore_aft_shape_2: tuple[float, ...] | None = _shape("2nd fore-aft", "TwFAM2Sh")
    side_side_shape_1: tuple[float, ...] | None = _shape("1st side-to-side", "TwSSM1Sh")
    side_side_shape_2: tuple[float, ...] | None = _shape("2nd side-to-side", "TwSSM2Sh")

    def validate(self):
        keys = [key for pair in SHAPE_KEYS.values() for key in pair]
        for key in keys:
            value = getattr(self, key)
            if value is not None and abs(sum(value) - 1.0) > SHAPE_SUM_TOLERANCE:
                yield (
                    key,
                    f"{list(value)!r} sums to {sum(value):.6g}: a shape's coefficients must sum to 1 within "
                    f"{SHAPE_SUM_TOLERANCE:g} (its top displacement, as ElastoDyn requires)",
                )
        if self.mode_shapes == "polynomial":
            for key in keys:
                if getattr(self, key) is None:
                    yield key, "missing: tower.mode_shapes = 'polynomial' needs the coefficients of all four shapes"


@dataclass(frozen=True)
class Drivetrain:
    """Shafts, gear stages and generator inertia."""

    gear_ratio: float = parameter("-", "total gearbox ratio", minimum=1)
    generator_inertia: float = parameter(
        "kg m^2", "generator rotor inertia at the HSS", minimum=0, exclusive_minimum=True
    )
    lss_stiffness: float = parameter(
        "N m/rad", "low-speed shaft torsional stiffness", minimum=0, exclusive_minimum=True
    )
    lss_damping: float = parameter("N m s/rad", "low-speed shaft torsional damping", minimum=0)
    stage_ratios: tuple[float, ...] = parameter("-", "gear ratios of the three stages", minimum=1, length=3)
    stage_inertias: tuple[float, ...] = parameter(
        "kg m^2",
        "lumped inertias of stages A, B, C, each at its own speed",
        minimum=0,
        exclusive_minimum=True,
        length=3,
    )
    stage_shaft_stiffness: tuple[float, ...] = parameter(
        "N m/rad", "stiffness of shafts s1, s2, s3, each on its own shaft", minimum=0, exclusive_minimum=True, length=3
    )
    stage_shaft_damping: tuple[float, ...] = parameter("N m s/rad", "damping of shafts s1, s2, s3", minimum=0, length=3)
    gearbox_efficiency: float = parameter(
        "-", "gear-mesh efficiency (only lossless gears, 1.0, are modelled)", default=1.0, minimum=1.0, maximum=1.0
    )

    def validate(self):
        product = math.prod(self.stage_ratios)
        if abs(product / self.gear_ratio - 1.0) > 1e-6:
            yield (
                "stage_ratios",
                (f"multiply to {product:.6g}, but gear_ratio is {self.gear_ratio:.6g}: they must agree"),
            )


@dataclass(frozen=True)
class Generator:
    """Generator ratings, the model and the DFIG's per-unit equivalent circuit and converter.

    Per-unit values are on the generator's own base: ``apparent_power`` and ``rated_voltage``
    (``Z_b = V²/S``, ``L_b = Z_b/(2π f0)``), so one per-unit set fits any rating.
    """

    rated_power: float = parameter("W", "rated electrical power", minimum=0, exclusive_minimum=True)
    apparent_power: float = parameter("VA", "generator apparent-power base S_base", minimum=0, exclusive_minimum=True)
    efficiency: float = parameter(
        "-",
        "generator efficiency, shaft to grid: P = efficiency T ω (dfig: its copper losses and the rest together)",
        minimum=0,
        maximum=1,
        exclusive_minimum=True,
    )
    pole_pairs: int = parameter("-", "number of pole pairs", minimum=1)
    rated_voltage: float = parameter("V", "rated stator line-line rms voltage", minimum=0, exclusive_minimum=True)
    stator_resistance: float = parameter("pu", "stator resistance", minimum=0)
    rotor_resistance: float = parameter("pu", "rotor resistance (stator-referred)", minimum=0, exclusive_minimum=True)
    stator_leakage_inductance: float = parameter("pu", "stator leakage inductance", minimum=0)
    rotor_leakage_inductance: float = parameter(
        "pu", "rotor leakage inductance (stator-referred)", minimum=0, exclusive_minimum=True
    )
    magnetizing_inductance: float = parameter("pu", "magnetising inductance", minimum=0, exclusive_minimum=True)
    turns_ratio: float = parameter(
        "-",
        "stator/rotor turns ratio u = N_s/N_r (Abad 2011: rotor-side voltage = stator-referred / u); "
        "informative, the model works stator-referred",
        minimum=0,
        exclusive_minimum=True,
    )
    max_slip: float = parameter(
        "-",
        "largest slip magnitude of the DFIG converter (rotor voltage limit 1.1 × max_slip × stator voltage)",
        minimum=0,
        maximum=1,
        exclusive_minimum=True,
    )
    converter_time_constant: float = parameter(
        "s",
        "converter torque response: torque_lag's first-order lag; dfig's current-loop design 1/α",
        minimum=0,
        exclusive_minimum=True,
    )
    model: str = parameter(
        "-", "generator model (torque_lag | dfig)", default=DEFAULT_GENERATOR, choices=GENERATOR_NAMES
    )
    rotor_current_limit: float = parameter(
        "pu",
        "DFIG rotor current limit (rated stator current base, stator-referred)",
        default=1.3,
        minimum=0,
        exclusive_minimum=True,
    )
    reactive_power_reference: float = parameter(
        "pu", "DFIG stator reactive power delivered to the grid (generator base)", default=0.0, minimum=-1, maximum=1
    )


@dataclass(frozen=True)
class Solver:
    """Time integration settings."""

    time_step: float = parameter("s", "mechanical time step", minimum=1e-4, maximum=0.1)
    electrical_substeps: int = parameter("-", "electrical sub-steps per mechanical step", minimum=1, maximum=1000)
    output_step: float = parameter("s", "time step of the written time series", minimum=1e-4, maximum=10)
    settle_time: float = parameter(
        "s", "time the per-blade rotor runs in the mean wind, grid held, before t = 0 (sheared equilibrium)",
        default=30.0, minimum=0, maximum=600,
    )  # fmt: skip

    def validate(self):
        ratio = self.output_step / self.time_step
        if abs(ratio - round(ratio)) > 1e-9 or round(ratio) < 1:
            yield "output_step", f"{self.output_step!r} s must be a whole multiple of time_step {self.time_step!r} s"


MAX_PLANT_SHARE = 1.0
"""Largest plant rating as a share of the system base: the plant is one part of the power system [-]."""


@dataclass(frozen=True)
class Analysis:
    """Post-processing of each job: the window around the event whose loads are reduced beside the whole run's."""

    event_window_start: float = parameter(
        "s", "start of the event window, relative to the event time", default=-10.0, maximum=0.0
    )
    event_window_end: float = parameter(
        "s", "end of the event window, relative to the event time", default=40.0, minimum=0.0, exclusive_minimum=True
    )


@dataclass(frozen=True)
class Aero:
    """Options of the per-blade unsteady BEM rotor (``rotor.model = "bem"``)."""

    dynamic_stall: str = parameter(
        "-", "dynamic stall model: oye (separation lag) or none (static polars)", default="oye",
        choices=("oye", "none"),
    )  # fmt: skip
    dynamic_inflow: str = parameter(
        "-", "dynamic inflow model: oye (Øye's two time constants) or none (quasi-steady BEM induction)",
        default="oye", choices=("oye", "none"),
    )  # fmt: skip
    skewed_wake: str = parameter(
        "-", "skewed-wake correction of the axial induction: pitt_peters (Pitt & Peters 1981, AeroDyn's "
        "Skew_Mod = 1) or none (axisymmetric)", default="pitt_peters", choices=("pitt_peters", "none"),
    )  # fmt: skip
    tower_shadow: bool = parameter(
        "-", "potential-flow tower shadow upwind of the tower (needs rotor.overhang and the tower diameters)",
        default=True,
    )  # fmt: skip
    steady_rotor: str = parameter(
        "-", "steady rotor tables (dlc steady, rotor.model = table): planar (rotor normal to a uniform wind) or "
        "coned (rotor.precone, rotor.shaft_tilt and wind.shear_exponent, averaged over 8 azimuths as CCBlade)",
        default="planar", choices=STEADY_ROTOR_NAMES,
    )  # fmt: skip


@dataclass(frozen=True)
class Turbine:
    """A complete turbine template."""

    meta: Meta = parameter("-", "identity and provenance")
    rotor: Rotor = parameter("-", "rotor")
    blade: Blade = parameter("-", "blade")
    airfoils: dict[str, AirfoilTable] = parameter("-", "airfoil polars by name")
    tower: Tower = parameter("-", "tower")
    drivetrain: Drivetrain = parameter("-", "drivetrain")
    generator: Generator = parameter("-", "generator")
    control: Control = parameter("-", "control")
    wind: Wind = parameter("-", "site wind")
    grid: Grid = parameter("-", "power system")
    plant: Plant = parameter("-", "wind power plant")
    solver: Solver = parameter("-", "solver")
    fatigue: Fatigue = parameter("-", "fatigue post-processing", default_factory=Fatigue)
    analysis: Analysis = parameter("-", "event-window post-processing", default_factory=Analysis)
    aero: Aero = parameter("-", "per-blade rotor aerodynamics options", default_factory=Aero)
    event: Event = parameter("-", "the case's grid event", default_factory=Event)

    def validate(self):
        for index, name in enumerate(self.blade.airfoil):
            if name not in self.airfoils:
                yield (
                    f"blade.airfoil[{index}]",
                    (f"{name!r} is not an [airfoils] table; available: {', '.join(sorted(self.airfoils))}"),
                )
        yield from self._check_synchronous_speed()
        yield from self._check_imposed_frequency()
        plant_rating = self.plant.n_turbines * self.generator.apparent_power / 1e6  # MW
        if plant_rating > MAX_PLANT_SHARE * self.grid.S_base:
            yield (
                "plant.n_turbines",
                f"{self.plant.n_turbines!r} turbines of {self.generator.apparent_power / 1e6:g} MVA are "
                f"{plant_rating:g} MW, more than {MAX_PLANT_SHARE:.0%} of the system base grid.S_base "
                f"{self.grid.S_base:g} MW: the lumped grid model cannot carry it",
            )

    def _check_imposed_frequency(self):
        """An imposed frequency (ramp or trace) must stay within the grid model's ±10 % of ``grid.f0``.

        The time loop fails a job whose frequency deviation ``f/f0 − 1`` leaves
        ``±grid.power_system.FREQUENCY_LIMIT`` (no power system stays connected beyond): an imposed
        event that goes there is refused here, before any job runs, on the same expression.
        """
        event, f0 = self.event, self.grid.f0
        if event.kind not in IMPOSED_KINDS:
            return
        from dlcrunner.grid.power_system import FREQUENCY_LIMIT  # numba: imported only for an imposed event

        low, high = f0 * (1.0 - FREQUENCY_LIMIT), f0 * (1.0 + FREQUENCY_LIMIT)
        allowed = f"allowed: |f/f0 - 1| <= {FREQUENCY_LIMIT:g} as the grid model computes it, {low:.6g} to "
        allowed += f"{high:.6g} Hz for grid.f0 = {f0:g} Hz (beyond, no power system stays connected)"
        if event.kind == FREQUENCY_RAMP and abs((f0 - event.depth) / f0 - 1.0) > FREQUENCY_LIMIT:
            yield "event.depth", f"{event.depth!r} Hz takes the frequency to {f0 - event.depth:.6g} Hz; {allowed}"
        points = zip(event.trace_time, event.trace_frequency, strict=False) if event.kind == FREQUENCY_TRACE else ()
        for point, (time, frequency) in enumerate(points, 1):
            if abs(frequency / f0 - 1.0) > FREQUENCY_LIMIT:
                where = f"{event.trace}: point {point} (time {time!r} s after the event)"
                yield "event.trace", f"{where}: {frequency!r} Hz; {allowed}"
                return

    def _check_synchronous_speed(self):
        """The grid frequency and the pole pairs must put rated speed within the generator's slip range.

        ``ω_sm = 2π f0 / p`` is the synchronous speed of the generator, the base of the support
        torque (``T_b = S/ω_sm``) and the speed of the turbine's own inertia constant (study Eq. 11,
        ``H = J ω_sm² / 2S``); the rated slip ``1 − ω_rated/ω_sm`` must stay within
        ``generator.max_slip``, as a real machine's on its grid. ``grid.f0 = 1000`` with 2 pole pairs
        put 1800 rpm at slip 0.94 and changed the support 20-fold.
        """
        rated = self.control.rated_generator_speed * math.pi / 30.0  # [rad/s]
        slip = 1.0 - rated / self.synchronous_generator_speed
        limit, p = self.generator.max_slip, self.generator.pole_pairs
        if abs(slip) > limit:
            low, high = (p * rated / (2.0 * math.pi * (1.0 + k)) for k in (limit, -limit))
            yield (
                "grid.f0",
                f"{self.grid.f0!r} Hz with generator.pole_pairs {p} is a synchronous speed of "
                f"{self.synchronous_generator_speed * 30.0 / math.pi:.6g} rpm: the rated generator speed "
                f"{self.control.rated_generator_speed:g} rpm would run at slip {slip:.3g}, beyond generator.max_slip "
                f"{limit:g}; allowed: f0 from {low:.4g} to {high:.4g} Hz, or pole pairs to match f0",
            )

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], *, source: str) -> Turbine:
        """Build and validate a turbine from parsed template data (see ``fields.from_dict``)."""
        return from_dict(cls, data, source=source)

    def to_dict(self) -> dict[str, Any]:
        """Plain data of this turbine (round-trips through :meth:`from_dict`)."""
        return to_dict(self)

    def content_text(self) -> str:
        """:meth:`to_dict` as canonical JSON (sorted keys): the content key of what is cached per turbine."""
        return json.dumps(self.to_dict(), sort_keys=True)

    # ---- derived quantities used across subsystems -------------------------------------
    @property
    def synchronous_generator_speed(self) -> float:
        """Mechanical synchronous speed ω_sm = 2π f0 / pole pairs [rad/s]."""
        return 2.0 * math.pi * self.grid.f0 / self.generator.pole_pairs

    @property
    def pitch_reference_speed(self) -> float:
        """Generator speed held by the pitch controller [rad/s]."""
        c = self.control
        rpm = c.pitch_reference_generator_speed or c.rated_generator_speed
        return rpm * math.pi / 30.0

    @property
    def rated_mechanical_power(self) -> float:
        """Region-3 mechanical power: rated torque at the pitch reference speed [W]."""
        return self.control.rated_generator_torque * self.pitch_reference_speed
