"""``dlc tune``: the Pareto front of a support law's benefit against its cost, searched by Optuna.

Each trial is one setting of the law's parameters (:data:`SEARCH_SPACES`, bounds changeable per key)
run as ordinary campaign jobs through :func:`dlcrunner.campaign.runner.run_campaign` (parallel,
resumable, the same backends as ``dlc run``): one support job per seed, each paired with the baseline
job of the same seed, which every trial shares (content-derived job ids: the baselines run once).
Its benefits, costs and constraint violations are :func:`dlcrunner.post.pareto.trial_figures`.

The search is Optuna's multi-objective TPE sampler (Ozaki et al., "Multiobjective tree-structured
Parzen estimator", JAIR 75, 2022), constraints handled as in Optuna's constrained TPE, with the study
in an SQLite database ``DIR/study.db``: a trial is committed there once its jobs are done, so a
``dlc tune`` killed at any moment resumes where it stopped. Trials are asked in batches of
``batch``, all of a batch before any of its jobs runs, each by a sampler seeded from ``(seed, its
position)``, so each draw depends only on the seed, the position and the trials finished before the
batch. A kill leaves the batch's trials running: on resume they are evaluated again with their own
parameters (their finished jobs are read back, not rerun), a trial caught half-asked (its
parameters or position not all stored) is marked ``interrupted`` and left out, and the batch is
asked up to its size again at the same positions. A killed and resumed study therefore gives the
tables of an uninterrupted one; ``trial`` in them is the position, Optuna's own numbering counting
the interrupted trials too.
"""

from __future__ import annotations

import json
import math
import warnings
from collections.abc import Callable, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from dlcrunner.errors import InputError
from dlcrunner.results import TUNE_BENEFITS, TUNE_CONSTRAINTS, TUNE_COSTS, TUNE_PARAMS_PREFIX

__all__ = ["SEARCH_SPACES", "TuneParameter", "TuneSpec", "run_tune", "search_space"]

STUDY_FILE = "study.db"
"""Optuna's SQLite storage in the tune folder."""
CAMPAIGN_FOLDER = "campaign"
"""The tune folder's campaign folder: every trial's job records (``dlc run``'s layout)."""
STUDY_NAME = "dlc-tune"


@dataclass(frozen=True)
class TuneParameter:
    """One searched template key and its bounds [the key's unit]."""

    key: str
    low: float
    high: float
    log: bool = False


SEARCH_SPACES: Mapping[str, tuple[TuneParameter, ...]] = {
    "inertial": (
        TuneParameter("control.inertial.H_wt", 1.0, 8.0),
        TuneParameter("control.inertial.T_filter", 0.05, 1.0, log=True),
        TuneParameter("control.support.max_power", 1.0, 1.2),
    ),
    "inertial_comp": (
        TuneParameter("control.inertial_comp.gain", 1.0, 16.0, log=True),
        TuneParameter("control.inertial_comp.natural_frequency", 0.5, 5.0, log=True),
        TuneParameter("control.inertial_comp.damping", 0.3, 1.0),
    ),
    "droop": (TuneParameter("control.droop.k_dr", 5.0, 50.0), TuneParameter("control.support.max_power", 1.0, 1.2)),
    "power_setpoint": (
        TuneParameter("control.power_setpoint.K_pf", 5.0, 50.0),
        TuneParameter("control.power_setpoint.P_max", 0.02, 0.2),
        TuneParameter("control.power_setpoint.rate_max", 0.05, 1.0, log=True),
    ),
    "deloaded": (
        TuneParameter("control.deloaded.margin", 0.02, 0.2),
        TuneParameter("control.deloaded.k_dr", 5.0, 50.0),
    ),
}
"""Each support controller's default search space: its law's gains, filter and limits."""


@dataclass(frozen=True)
class TuneSpec:
    """What a tune study searches, on which case; everything but ``trials`` and ``batch`` fixes the study."""

    controller: str
    parameters: tuple[TuneParameter, ...]
    wind_speed: float  # [m/s]
    seeds: int  # [-]
    duration: float  # [s]
    event_time: float  # [s]
    event_size: float  # [pu]
    ti: float | None = None  # [-] (None: the template's NTM class)
    gearbox: str = "2dof"
    transient: float = 0.0  # [s]
    constraints: tuple[tuple[str, float], ...] = ()  # (name of TUNE_CONSTRAINTS, limit [its unit])
    seed: int = 1  # [-] the sampler's
    trials: int = 12  # [-]
    batch: int = 2  # [-] trials asked and run together
    overrides: tuple[tuple[str, Any], ...] = field(default=())  # --set and fixed --param values

    def identity(self) -> dict[str, Any]:
        """The settings a resumed study must share (all but the budget and the batch size)."""
        data = asdict(self)
        data.pop("trials")
        data.pop("batch")
        return json.loads(json.dumps(data, default=str))


def search_space(controller: str, bounds: Sequence[tuple[str, str]], keys: Mapping[str, str]):
    """The parameters of ``controller``'s default space with the ``--param`` changes applied.

    Parameters
    ----------
    controller : str
        A support controller of :data:`SEARCH_SPACES` [-].
    bounds : sequence of (str, str)
        ``(template key, "LOW:HIGH")`` to search that key between its bounds, or ``(key, "VALUE")`` to
        fix it [the key's unit].
    keys : mapping
        Every template key → its type name (``number``, ...), to name the allowed keys [-].

    Returns
    -------
    tuple
        The searched :class:`TuneParameter` in order, and the fixed ``(key, value)`` overrides.
    """
    if controller not in SEARCH_SPACES:
        raise InputError("--controller", controller, f"has nothing to tune; use one of {', '.join(SEARCH_SPACES)}")
    space = {p.key: p for p in SEARCH_SPACES[controller]}
    fixed: list[tuple[str, float]] = []
    given: set[str] = set()
    for key, text in bounds:
        if key in given:
            raise InputError("--param", key, f"{text!r}: given twice; give each key once")
        given.add(key)
        if not keys.get(key, "").startswith("number"):
            raise InputError("--param", key, "not a numeric template key (see dlc keys)")
        parts = text.split(":")
        try:
            values = [float(part) for part in parts]
        except ValueError:
            raise InputError("--param", key, f"{text!r}: give LOW:HIGH or one VALUE, numbers") from None
        if len(values) == 1:
            if not math.isfinite(values[0]):
                raise InputError("--param", key, f"{text!r}: a fixed value is a finite number")
            space.pop(key, None)
            fixed.append((key, values[0]))
            continue
        if len(values) != 2 or not values[0] < values[1] or not all(map(math.isfinite, values)):
            raise InputError("--param", key, f"{text!r}: give LOW:HIGH with LOW < HIGH")
        log = space[key].log if key in space else False
        if log and values[0] <= 0.0:
            raise InputError("--param", key, f"{text!r}: this key is searched on a log scale; LOW must be > 0")
        space[key] = TuneParameter(key, values[0], values[1], log)
    if not space:
        raise InputError("--param", "", "every parameter is fixed: nothing left to search")
    return tuple(space.values()), tuple(fixed)


def _rows(spec: TuneSpec, controller: str, params: Mapping[str, float]):
    """The jobs of one controller on the spec's case, each searched key a template column of one value."""
    from dlcrunner.campaign.jobs import LoadCaseRow, expand_row

    row = LoadCaseRow(
        dlc="tune",
        description=f"dlc tune {spec.controller}",
        source="dlc tune",
        wind_speeds=[spec.wind_speed],
        seeds=spec.seeds,
        explicit_ti=None if spec.ti is None else [spec.ti],
        turbulence_class=None,
        event_sizes=[spec.event_size],
        event_time=spec.event_time,
        duration=spec.duration,
        controllers=[controller],
        gearboxes=[spec.gearbox],
        transient=spec.transient,
        analysis="ultimate",
        psf=1.0,
        probability=1.0,
        events_per_year=True,
        template_columns=[(key, [value]) for key, value in params.items()],
    )
    return expand_row(row)


def check_case(spec: TuneSpec) -> None:
    """Refuse a case that cannot give a paired figure: no event, or an event outside the analysed run.

    Raises
    ------
    InputError
        ``--duration`` not after ``transient``, ``--event-size`` 0, or ``--event-time`` not after
        ``transient`` and before ``--duration`` [s].
    """
    if not spec.duration > spec.transient:
        raise InputError("--duration", f"{spec.duration!r}", f"must be more than the transient, {spec.transient:g} s")
    if spec.event_size == 0.0:
        raise InputError("--event-size", "0", "gives no event, so nothing to pair; use e.g. 0.08 [pu]")
    if not spec.transient < spec.event_time < spec.duration:
        raise InputError(
            "--event-time", f"{spec.event_time!r}", f"must lie inside the run, between {spec.transient:g} and "
            f"--duration {spec.duration:g} s",
        )  # fmt: skip


def _objectives(figures: Mapping[str, float]) -> list[float]:
    return [figures[f"benefit.{name}"] for name in TUNE_BENEFITS] + [figures[f"cost.{name}"] for name in TUNE_COSTS]


def _violations(trial) -> list[float]:
    """Optuna's constraints function: the trial's violations (<= 0 when met), none for a failed trial."""
    figures = trial.user_attrs.get("figures") or {}
    return [figures.get(f"constraint.{name}", 0.0) for name in TUNE_CONSTRAINTS if f"constraint.{name}" in figures]


def _sampler(spec: TuneSpec, first_number: int):
    import optuna

    with warnings.catch_warnings():  # constraints in TPE: "experimental" in Optuna 4, deprecated for a new API in 5
        warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
        warnings.filterwarnings("ignore", message="`constraints_func` has been deprecated", category=FutureWarning)
        return optuna.samplers.TPESampler(
            seed=(spec.seed * 1_000_003 + first_number) % 2**32,
            n_startup_trials=max(2, min(10, spec.trials // 2)),
            constraints_func=_violations if spec.constraints else None,
        )


@contextmanager
def _readable_storage(folder: Path):
    """Within the block, a study database SQLite cannot read (truncated, overwritten) is bad input.

    Raises
    ------
    InputError
        Naming ``DIR/study.db`` and what to do: the finished jobs in ``DIR/campaign`` are kept and reused.
    """
    from sqlalchemy.exc import DatabaseError

    try:
        yield
    except DatabaseError as error:
        reason = str(getattr(error, "orig", None) or error).splitlines()[0]
        raise InputError(
            str(folder / STUDY_FILE), "", f"is not a readable Optuna study database ({reason}); move it away and "
            f"run the same command to start the study again (the finished jobs in {CAMPAIGN_FOLDER}/ are reused)",
        ) from None  # fmt: skip


def _open_study(spec: TuneSpec, folder: Path):
    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    storage = f"sqlite:///{folder / STUDY_FILE}"
    directions = ["maximize"] * len(TUNE_BENEFITS) + ["minimize"] * len(TUNE_COSTS)
    study = optuna.create_study(
        storage=storage, study_name=STUDY_NAME, directions=directions, sampler=_sampler(spec, 0), load_if_exists=True
    )
    identity = json.dumps(spec.identity(), sort_keys=True)
    stored = study.user_attrs.get("spec")
    if stored is None:
        study.set_user_attr("spec", identity)
    elif stored != identity:
        old, new = json.loads(stored), json.loads(identity)
        changed = ", ".join(key for key in new if old.get(key) != new.get(key))
        raise InputError(
            "--output", str(folder), f"holds a tune study of other settings ({changed} differ); use another folder"
        )
    return study


def _evaluate(spec, trials, base, campaign, run_jobs) -> list[tuple[Any, dict | None, str]]:
    """Run the jobs of ``trials`` (Optuna trials, their parameters set) with the baselines.

    Returns ``(trial, figures, error)`` per trial: figures None (and the reason) when a job failed.
    """
    from dlcrunner.campaign.aggregate import record_frames
    from dlcrunner.campaign.jobs import jobs_frame
    from dlcrunner.post.paired_kpi import paired_kpi_table
    from dlcrunner.post.pareto import trial_figures

    own = {trial.number: _rows(spec, spec.controller, trial.params) for trial in trials}  # Optuna's unique number
    jobs = base + [job for number in sorted(own) for job in own[number]]
    records = run_jobs(jobs, campaign)
    frames = record_frames(records)
    table = jobs_frame(jobs)
    table["status"] = [record["status"] for record in records]
    series = {record["job_id"]: record["kpi_series"] for record in records if record.get("kpi_series")}
    paired = paired_kpi_table(table, frames["kpi"], series)
    errors = {record["job_id"]: record.get("error") for record in records if record["status"] != "done"}
    limits = dict(spec.constraints)
    results = []
    for trial in trials:
        ids = [job.job_id for job in own[trial.number]]
        failed = list(dict.fromkeys(errors[i] for i in [job.job_id for job in base] + ids if i in errors))
        pairs = paired[paired["job_id"].isin(ids)]
        figures = None
        if not failed and len(pairs) == len(ids):
            figures = trial_figures(pairs, frames["event_stats"], frames["kpi"], limits)
            if not all(math.isfinite(value) for value in figures.values()):
                failed, figures = ["a figure is not finite (too few samples after the event?)"], None
        results.append((trial, figures, "; ".join(str(f) for f in failed) or ("no pair" if figures is None else "")))
    return results


POSITION = "position"
"""User attribute of a trial: its place in the study's sequence (the ``trial`` column), set once it is asked."""
INTERRUPTED = "interrupted"
"""User attribute of a trial caught by a kill while it was being asked: it never ran and is left out."""


def _finished(study):
    """The trials told complete or failed, interrupted ones left out, in position order."""
    from optuna.trial import TrialState

    told = study.get_trials(deepcopy=False, states=(TrialState.COMPLETE, TrialState.FAIL))
    return sorted((t for t in told if not t.user_attrs.get(INTERRUPTED)), key=lambda t: t.user_attrs[POSITION])


def _resume_state(study, distributions):
    """How many trials are finished, and the running ones left by a kill (fully asked, in position order).

    A running trial without all its parameters or its position was caught half-asked: it is told
    failed with :data:`INTERRUPTED` set, and its position is asked again.
    """
    import optuna
    from optuna.trial import TrialState

    stale = []
    for frozen in study.get_trials(deepcopy=False, states=(TrialState.RUNNING,)):
        trial = optuna.Trial(study, frozen._trial_id)  # Optuna's ask-and-tell handle of a stored trial
        if set(frozen.params) == set(distributions) and POSITION in frozen.user_attrs:
            stale.append(trial)
        else:
            trial.set_user_attr(INTERRUPTED, True)
            study.tell(trial, state=TrialState.FAIL)
    return len(_finished(study)), sorted(stale, key=lambda trial: trial.user_attrs[POSITION])


def run_tune(
    spec: TuneSpec,
    folder: Path,
    run_jobs: Callable[[list, Path], list[dict[str, Any]]],
    on_trial: Callable[[int, str, dict | None, str], None] | None = None,
    on_batch: Callable[[Any, Any], None] | None = None,
):
    """Search ``spec`` until ``spec.trials`` trials are finished in ``folder``; return the tables.

    Parameters
    ----------
    spec : TuneSpec
        The study's settings [-].
    folder : Path
        The tune folder: ``study.db``, ``campaign/`` [-].
    run_jobs : callable
        ``run_jobs(jobs, campaign_folder)`` runs the jobs as a campaign (skipping those done) and
        returns their records in order (:func:`dlcrunner.campaign.runner.run_campaign`) [-].
    on_trial : callable, optional
        Called with ``(position, state, figures, error)`` after each trial is told [-].
    on_batch : callable, optional
        Called with the tables of :func:`tune_tables` after each batch (to write them as the study goes) [-].

    Returns
    -------
    tuple of pandas.DataFrame
        ``trials`` and ``pareto`` (:func:`tune_tables`).
    """
    check_case(spec)
    base = _rows(spec, "baseline", {})  # a bad case is refused before the study exists
    folder.mkdir(parents=True, exist_ok=True)
    with _readable_storage(folder):
        return _search(spec, folder, base, run_jobs, on_trial, on_batch)


def _search(spec, folder, base, run_jobs, on_trial, on_batch):
    """:func:`run_tune`'s loop: open or resume the study and run batches until it has its trials."""
    from optuna.distributions import FloatDistribution
    from optuna.trial import TrialState

    study = _open_study(spec, folder)
    distributions = {p.key: FloatDistribution(p.low, p.high, log=p.log) for p in spec.parameters}
    campaign = folder / CAMPAIGN_FOLDER
    while True:
        finished, stale = _resume_state(study, distributions)
        if not stale and finished >= spec.trials:
            break
        batch = stale  # a killed batch: its asked trials, topped up below at the positions it lacked
        for position in range(finished + len(stale), finished + min(spec.batch, spec.trials - finished)):
            study.sampler = _sampler(spec, position)
            trial = study.ask(distributions)
            trial.set_user_attr(POSITION, position)
            batch.append(trial)
        for trial, figures, error in _evaluate(spec, batch, base, campaign, run_jobs):
            if figures is None:
                trial.set_user_attr("error", error)
                study.tell(trial, state=TrialState.FAIL)
            else:
                trial.set_user_attr("figures", figures)
                study.tell(trial, _objectives(figures))
            if on_trial:
                on_trial(trial.user_attrs[POSITION], "failed" if figures is None else "complete", figures, error)
        if on_batch:
            on_batch(*tune_tables(study, spec))
    return tune_tables(study, spec)


def tune_tables(study, spec: TuneSpec):
    """``trials`` (every finished trial in position order) and ``pareto`` (its non-dominated feasible rows).

    Parameters
    ----------
    study : optuna.Study
        The study of :func:`run_tune` [-].
    spec : TuneSpec
        Its settings: the searched keys and the limited constraints name the columns [-].

    Notes
    -----
    Columns: trial, state (``complete``/``failed``), ``params.<key>`` [the key's unit],
    ``benefit.<name>``, ``cost.<name>``, ``constraint.<name>`` of the limited constraints
    (:data:`dlcrunner.results.TUNE_UNITS`), feasible, pareto, error.
    """
    import numpy as np
    import pandas as pd
    from optuna.trial import TrialState

    from dlcrunner.post.pareto import non_dominated

    figure_columns = [f"benefit.{n}" for n in TUNE_BENEFITS] + [f"cost.{n}" for n in TUNE_COSTS]
    figure_columns += [f"constraint.{name}" for name, _ in spec.constraints]
    rows = []
    for trial in _finished(study):
        figures = trial.user_attrs.get("figures") or {}
        row = {
            "trial": trial.user_attrs[POSITION],
            "state": "complete" if trial.state == TrialState.COMPLETE else "failed",
        }
        row |= {f"{TUNE_PARAMS_PREFIX}{p.key}": float(trial.params[p.key]) for p in spec.parameters}
        row |= {column: float(figures.get(column, np.nan)) for column in figure_columns}
        row["error"] = trial.user_attrs.get("error", "")
        rows.append(row)
    columns = ["trial", "state", *(f"{TUNE_PARAMS_PREFIX}{p.key}" for p in spec.parameters), *figure_columns]
    trials = pd.DataFrame(rows, columns=[*columns, "error"]).sort_values("trial", ignore_index=True)
    limits = trials[[f"constraint.{name}" for name, _ in spec.constraints]].to_numpy(float)
    trials["feasible"] = (trials["state"] == "complete").to_numpy() & np.all(limits <= 0.0, axis=1)
    trials["pareto"] = False
    feasible = trials[trials["feasible"]]
    if not feasible.empty:
        front = non_dominated(
            feasible[[f"benefit.{n}" for n in TUNE_BENEFITS]].to_numpy(float),
            feasible[[f"cost.{n}" for n in TUNE_COSTS]].to_numpy(float),
        )
        trials.loc[feasible.index[front], "pareto"] = True
    trials = trials[[*columns, "feasible", "pareto", "error"]]
    return trials, trials[trials["pareto"]].reset_index(drop=True)
