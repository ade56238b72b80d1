"""Simulation jobs of a load-case campaign: the job record, its seed and id, and the expansion.

:func:`expand_row` turns the validated values of one table row (:class:`LoadCaseRow`, read by
:mod:`dlcrunner.campaign.tables`) into jobs: the Cartesian product wind speed × seed index × ti ×
event size × controller × gearbox × each template-key column in header order.

Seeds
-----
The turbulence seed of a job is :func:`turbulence_seed` of (dlc, wind speed, seed index) only, so
it does not depend on the row order, on other rows, on the file or on the worker. All variants of
a case *within a row* (ti, event size, controller, gearbox, template keys) share the seed, which
makes them paired comparisons in the same wind; rows with the same ``dlc`` share seeds too.
Different families (``1.2`` and ``1.2-FS``) get independent seeds.

Job identity
------------
:attr:`Job.job_id` hashes what defines the simulation (the case dictionary, the template
overrides and the transient), never the row number, the file name or the description, so it is
stable across runs and a re-ordered table keeps its ids. It does not include the turbine template
itself: keep the results of different templates apart.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from dlcrunner.config.case import SimulationCase
from dlcrunner.errors import InputError
from dlcrunner.wind import normal_turbulence_sigma

if TYPE_CHECKING:
    import pandas as pd  # imported where a frame is built: `dlc` commands start faster without it

__all__ = [
    "JOB_ID_LENGTH",
    "MAX_JOBS",
    "EventTimeSpread",
    "SEED_LIMIT",
    "Job",
    "LoadCaseRow",
    "check_unique_ids",
    "expand_row",
    "jobs_frame",
    "row_job_count",
    "turbulence_seed",
]

SEED_LIMIT = 2**63  # [-] seeds are below this: they fit a signed 64-bit integer (Parquet, JSON readers)
JOB_ID_LENGTH = 12  # [-] hexadecimal characters of the sha256 digest
MAX_JOBS = 100_000  # [-] jobs per run at the most unless raised (``--max-jobs``): a mistyped seeds cell cannot hang

_UNSAFE_NAME_CHARACTERS = re.compile(r"[^A-Za-z0-9._+=-]")


@dataclass(frozen=True)
class Job:
    """One simulation of a load-case campaign.

    Attributes
    ----------
    job_id : str
        Stable, content-derived identifier: the first 12 hexadecimal characters of the sha256 of
        the canonical JSON (sorted keys) of ``case``, ``overrides`` and ``transient`` [-].
    name : str
        Readable, file-name-safe name, e.g. ``dlc1.2-FS_ws07.5_s03_ev0.08_inertial_4dof`` plus
        ``_<key>=<value>`` per template override; not guaranteed unique (``job_id`` is) [-].
    dlc : str
        Load-case family, as written in the table [-].
    description : str
        Free text of the row [-].
    source : str
        ``"file.csv:line"`` of the row, for messages [-].
    case : Mapping
        Plain dictionary accepted by :meth:`SimulationCase.from_dict`: ``wind_speed`` [m/s],
        ``ti`` [-] (``None``: the template's NTM class), ``seed`` [-], ``duration`` [s],
        ``event_time`` [s], ``event_size`` [pu], ``controller``, ``gearbox``. Do not modify.
    overrides : tuple of (str, object)
        ``(dotted template key, value)`` pairs, sorted by key, for ``apply_overrides`` [-].
    seed_index : int
        Index of the turbulence realisation, 1..seeds [-].
    transient : float
        Initial time simulated and discarded in post-processing [s].
    analysis : str
        ``"fatigue"`` or ``"ultimate"`` [-].
    psf : float
        Partial safety factor for loads [-].
    probability : float
        Share of the lifetime [-], or events per year [1/year] when ``events_per_year``.
    events_per_year : bool
        Whether ``probability`` is a number of events per year [-].
    turbulence_class : str or None
        IEC class the ``ti`` was computed from, ``None`` when the row gave no class [-].
    event_time_spread : str
        The row's event-time spread (``"50..70"``, ``"50;60;70"``) this job's ``event_time`` was drawn
        from, ``""`` for a fixed event time (:class:`EventTimeSpread`) [-].
    """

    job_id: str
    name: str
    dlc: str
    description: str
    source: str
    case: Mapping[str, Any]
    overrides: tuple[tuple[str, Any], ...]
    seed_index: int
    transient: float
    analysis: str
    psf: float
    probability: float
    events_per_year: bool
    turbulence_class: str | None
    event_time_spread: str = ""

    def __hash__(self) -> int:
        return hash(self.job_id)

    def simulation_case(self) -> SimulationCase:
        """The validated :class:`SimulationCase` of this job."""
        return SimulationCase.from_dict(self.case, source=self.source)


def turbulence_seed(dlc: str, wind_speed: float, seed_index: int) -> int:
    """Turbulence seed of one realisation of a load-case family at one wind speed.

    Parameters
    ----------
    dlc : str
        Load-case family, e.g. ``"1.2"`` [-].
    wind_speed : float
        Hub-height mean wind speed, used rounded to 1e-6 [m/s].
    seed_index : int
        Index of the realisation, 1, 2, ... [-].

    Returns
    -------
    int
        ``(base + seed_index) mod 2**63`` with ``base`` the first 8 bytes of sha256 of
        ``f"{dlc}|{wind_speed:.6f}"`` as an unsigned big-endian integer shifted right by one [-]:
        a counter keyed by the case, so the seeds of one case never collide (a 31-bit hash of the
        index made 100 000 seeds of a case collide), and two cases overlap only when their
        63-bit bases fall within a case's seed count of each other. It depends on nothing else
        (row order, other rows, worker), so a case keeps its wind when the table changes. The
        turbulence generator (PCG64 through numpy's SeedSequence) gives consecutive seeds
        independent streams.
    """
    text = f"{dlc}|{float(wind_speed):.6f}"
    base = int.from_bytes(hashlib.sha256(text.encode("utf-8")).digest()[:8], "big") >> 1
    return (base + int(seed_index)) % SEED_LIMIT


def jobs_frame(jobs: Sequence[Job]) -> pd.DataFrame:
    """The job matrix as a table, one row per job.

    Parameters
    ----------
    jobs : sequence of Job
        Jobs, e.g. from :func:`expand_tables` [-].

    Returns
    -------
    pandas.DataFrame
        Columns ``job_id, name, dlc, description, source, wind_speed`` [m/s], ``seed,
        seed_index, ti`` [-] (NaN: the template's class), ``event_size`` [pu], ``event_time`` [s],
        ``controller, gearbox, duration`` [s], ``transient`` [s], ``analysis, psf, probability,
        events_per_year, turbulence_class``, then ``event_time_spread`` when a job drew its event
        time from a spread (the spread's text, a fixed event time's value as text for the others:
        the variant's event, :func:`dlcrunner.post.variants.variant_columns`), then one column per
        template key used by any job, sorted (NaN where a job does not set it).
    """
    base_columns = [
        "job_id",
        "name",
        "dlc",
        "description",
        "source",
        "wind_speed",
        "seed",
        "seed_index",
        "ti",
        "event_size",
        "event_time",
        "controller",
        "gearbox",
        "duration",
        "transient",
        "analysis",
        "psf",
        "probability",
        "events_per_year",
        "turbulence_class",
    ]
    template_keys = sorted({key for job in jobs for key, _ in job.overrides})
    if any(job.event_time_spread for job in jobs):
        base_columns.append("event_time_spread")
    import pandas as pd

    # column by column, not a dict per row: at 100 000 jobs the rows' dicts were 108 MB at once for a
    # 37 MB table, memory the dlc process then kept through its aggregation
    cases = [job.case for job in jobs]
    columns: dict[str, list] = {
        "job_id": [job.job_id for job in jobs],
        "name": [job.name for job in jobs],
        "dlc": [job.dlc for job in jobs],
        "description": [job.description for job in jobs],
        "source": [job.source for job in jobs],
        "wind_speed": [case["wind_speed"] for case in cases],
        "seed": [case["seed"] for case in cases],
        "seed_index": [job.seed_index for job in jobs],
        "ti": [np.nan if case["ti"] is None else case["ti"] for case in cases],
        "event_size": [case["event_size"] for case in cases],
        "event_time": [case["event_time"] for case in cases],
        "controller": [case["controller"] for case in cases],
        "gearbox": [case["gearbox"] for case in cases],
        "duration": [case["duration"] for case in cases],
        "transient": [job.transient for job in jobs],
        "analysis": [job.analysis for job in jobs],
        "psf": [job.psf for job in jobs],
        "probability": [job.probability for job in jobs],
        "events_per_year": [job.events_per_year for job in jobs],
        "turbulence_class": [job.turbulence_class for job in jobs],
    }
    if "event_time_spread" in base_columns:
        columns["event_time_spread"] = [
            job.event_time_spread or _short_number(case["event_time"]) for job, case in zip(jobs, cases, strict=True)
        ]
    overrides = [dict(job.overrides) for job in jobs] if template_keys else []
    for key in template_keys:
        values = [settings.get(key, np.nan) for settings in overrides]
        # a list or table value as its JSON text: one hashable, readable cell per variant
        columns[key] = [json.dumps(v, sort_keys=True) if isinstance(v, list | dict) else v for v in values]
    return pd.DataFrame(columns, columns=base_columns + template_keys)


EVENT_TIME_RESOLUTION = 0.01
"""A drawn event time is rounded to this step [s]."""

EVENT_TIME_STREAM = 0x45564E54
"""Second word of the seed sequence of an event-time draw ("EVNT"): a stream apart from the turbulence's."""


@dataclass(frozen=True)
class EventTimeSpread:
    """The event times the seeds of a row draw from, so the event meets the turbulence at many phases.

    Attributes
    ----------
    low, high : float
        Bounds of the range ``low..high`` (uniform draw), or the smallest and largest of ``values`` [s].
    values : tuple of float
        The listed event times (``a;b;c``); empty for a range [s].

    Notes
    -----
    A range gives seed ``k`` of a case the event time
    ``round(U(low, high) / EVENT_TIME_RESOLUTION) · EVENT_TIME_RESOLUTION`` with ``U`` the first
    uniform number of PCG64 seeded by ``SeedSequence([turbulence seed, EVENT_TIME_STREAM])``; a list
    gives seed ``k`` its ``((k − 1) mod n)``-th item, so every listed time is used as evenly as the
    seed count allows. Both depend on the case's turbulence seed (or seed index) only: the baseline and
    every support variant of a seed meet the event at the same time and stay paired, and a case keeps
    its event times when the table changes.
    """

    low: float
    high: float
    values: tuple[float, ...] = ()

    @property
    def text(self) -> str:
        """``"50..70"`` or ``"50;60;70"``, as the jobs table writes it [-]."""
        if self.values:
            return ";".join(_short_number(value) for value in self.values)
        return f"{_short_number(self.low)}..{_short_number(self.high)}"

    def draw(self, seed: int, seed_index: int) -> float:
        """The event time of one seed [s] (class notes)."""
        if self.values:
            return float(self.values[(seed_index - 1) % len(self.values)])
        rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence([int(seed), EVENT_TIME_STREAM])))
        steps = round(float(rng.uniform(self.low, self.high)) / EVENT_TIME_RESOLUTION)
        return float(min(max(steps * EVENT_TIME_RESOLUTION, self.low), self.high))


@dataclass(frozen=True)
class LoadCaseRow:
    """The validated values of one load-case table row, before the Cartesian expansion.

    The fields every job of the row shares (``dlc``, ``description``, ``source``, ``transient``,
    ``analysis``, ``psf``, ``probability``, ``events_per_year``, ``turbulence_class``) mean what
    the :class:`Job` attributes of the same names mean; the others are the row's list cells.

    Attributes
    ----------
    wind_speeds : list of float
        Distinct hub-height mean wind speeds [m/s].
    seeds : int
        Number of turbulence seeds per case, >= 1 [-].
    explicit_ti : list of float or None
        Distinct turbulence intensities of the ``ti`` column [-]; ``None`` when the row gives none.
    event_sizes : list of float
        Distinct generation losses [pu].
    event_time : float
        Time of the generation loss [s].
    duration : float
        Simulated time, transient included [s].
    controllers : list of str
        Distinct frequency-support controllers [-].
    gearboxes : list of str
        Distinct drivetrain models [-].
    template_columns : list of (str, list)
        ``(dotted template key, its distinct values)`` of the row's non-empty template-key
        columns, in header order [-].
    event_time_spread : EventTimeSpread or None
        Event times the seeds draw from, replacing ``event_time``; None for the fixed ``event_time`` [s].
    """

    dlc: str
    description: str
    source: str
    wind_speeds: list[float]
    seeds: int
    explicit_ti: list[float] | None
    turbulence_class: str | None
    event_sizes: list[float]
    event_time: float
    duration: float
    controllers: list[str]
    gearboxes: list[str]
    transient: float
    analysis: str
    psf: float
    probability: float
    events_per_year: bool
    template_columns: list[tuple[str, list[Any]]]
    event_time_spread: EventTimeSpread | None = None


def row_job_count(row: LoadCaseRow) -> int:
    """How many jobs :func:`expand_row` gives for ``row``: the product of its list lengths [-].

    Counted without building a job, so a row of ten million seeds is refused at once.
    """
    ti_count = len(row.explicit_ti) if row.explicit_ti is not None else 1
    lengths = [len(row.wind_speeds), row.seeds, ti_count, len(row.event_sizes), len(row.controllers)]
    lengths += [len(row.gearboxes), *(len(choices) for _, choices in row.template_columns)]
    return math.prod(lengths)


def expand_row(row: LoadCaseRow) -> list[Job]:
    """All jobs of one table row.

    Parameters
    ----------
    row : LoadCaseRow
        The validated values of the row [-].

    Returns
    -------
    list of Job
        In the product order wind speed × seed index × ti × event size × controller × gearbox ×
        each template-key column.

    Raises
    ------
    InputError
        When a job is not a valid :class:`SimulationCase`; the message names ``row.source``.
    """
    if row.explicit_ti is not None:
        ti_options: list[float | None] = list(row.explicit_ti)
    else:
        ti_options = [None]

    jobs = []
    for wind_speed, seed_index, ti_option, event_size, controller, gearbox, *key_values in itertools.product(
        row.wind_speeds,
        range(1, row.seeds + 1),
        ti_options,
        row.event_sizes,
        row.controllers,
        row.gearboxes,
        *(choices for _, choices in row.template_columns),
    ):
        ti = ti_option
        if row.turbulence_class is not None:
            ti = normal_turbulence_sigma(wind_speed, row.turbulence_class) / wind_speed
        seed = turbulence_seed(row.dlc, wind_speed, seed_index)
        spread = row.event_time_spread
        case = {
            "wind_speed": wind_speed,
            "ti": ti,
            "seed": seed,
            "duration": row.duration,
            "event_time": spread.draw(seed, seed_index) if spread is not None else row.event_time,
            "event_size": event_size,
            "controller": controller,
            "gearbox": gearbox,
        }
        SimulationCase.from_dict(case, source=row.source)  # every job must be a valid case
        overrides = tuple(sorted(zip((column for column, _ in row.template_columns), key_values, strict=True)))
        jobs.append(
            Job(
                job_id=_job_id(case, overrides, row.transient),
                name=_job_name(
                    row.dlc,
                    case,
                    seed_index,
                    explicit_ti=row.explicit_ti is not None,
                    turbulence_class=row.turbulence_class,
                    overrides=overrides,
                ),
                dlc=row.dlc,
                description=row.description,
                source=row.source,
                case=case,
                overrides=overrides,
                seed_index=seed_index,
                transient=row.transient,
                analysis=row.analysis,
                psf=row.psf,
                probability=row.probability,
                events_per_year=row.events_per_year,
                turbulence_class=row.turbulence_class,
                event_time_spread=spread.text if spread is not None else "",
            )
        )
    return jobs


def _job_id(case: Mapping[str, Any], overrides: tuple[tuple[str, Any], ...], transient: float) -> str:
    """First 12 hex characters of sha256 of the canonical JSON of the simulation's definition."""
    payload = {"case": dict(case), "overrides": [[key, value] for key, value in overrides], "transient": transient}
    text = json.dumps(payload, sort_keys=True, separators=(",", ":"), allow_nan=False)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:JOB_ID_LENGTH]


def _short_number(value: float) -> str:
    """``0.08`` → ``"0.08"``, ``0.0`` → ``"0"``, ``6.0`` → ``"6"`` (up to 6 decimals); from 1e6 up and
    below 1e-6, 6 significant digits with an exponent (``1e+300``, not 301 digits; ``2e-09``, not 0)."""
    if abs(value) >= 1e6 or 0 < abs(value) < 1e-6:
        return f"{value:.6g}"
    text = f"{value:.6f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def _wind_speed_text(wind_speed: float) -> str:
    """``7.5`` → ``"07.5"``, ``4.0`` → ``"04.0"``, ``12.25`` → ``"12.25"``."""
    text = _short_number(wind_speed)
    if "." not in text:
        text += ".0"
    integer, _, fraction = text.partition(".")
    return f"{integer.zfill(2)}.{fraction}"


def _value_text(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return _short_number(value)
    if isinstance(value, list | tuple):
        return ",".join(_value_text(item) for item in value)
    return str(value)


def _job_name(
    dlc: str,
    case: Mapping[str, Any],
    seed_index: int,
    *,
    explicit_ti: bool,
    turbulence_class: str | None,
    overrides: tuple[tuple[str, Any], ...],
) -> str:
    parts = [f"dlc{dlc}", f"ws{_wind_speed_text(case['wind_speed'])}", f"s{seed_index:02d}"]
    if explicit_ti:
        parts.append(f"ti{_short_number(case['ti'])}")
    elif turbulence_class is not None:
        parts.append(f"ntm{turbulence_class}")
    parts += [f"ev{_short_number(case['event_size'])}", case["controller"], case["gearbox"]]
    parts += [f"{key}={_value_text(value)}" for key, value in overrides]
    return _UNSAFE_NAME_CHARACTERS.sub("-", "_".join(parts))


def check_unique_ids(jobs: Sequence[Job]) -> None:
    """Raise when two jobs share a ``job_id``, naming both rows."""
    first: dict[str, Job] = {}
    for job in jobs:
        other = first.setdefault(job.job_id, job)
        if other is not job:
            raise InputError(
                job.source,
                "",
                f"job {job.name!r} (job_id {job.job_id}) is the same simulation as job {other.name!r} of "
                f"{other.source}; remove one of the rows or make them differ",
            )
