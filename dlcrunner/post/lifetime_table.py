"""Lifetime damage-equivalent loads of a campaign's fatigue jobs (``lifetime.parquet``).

The formula, the occurrences and the wind-speed distribution are in :mod:`dlcrunner.post.lifetime`;
this module weights the jobs of the job table and sums them per channel, slope and configuration.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import pandas as pd

from dlcrunner.channels import CHANNEL_UNITS
from dlcrunner.post.lifetime import (
    lifetime_damage_equivalent_load,
    occurrences,
    weibull_bin_probabilities,
    wind_class_mean_speed,
)
from dlcrunner.post.variants import CASE_COLUMNS, done_jobs, key_dict, template_key_columns
from dlcrunner.results import LIFETIME_FIGURE_COLUMNS

LIFETIME_COLUMNS = ("controller", "gearbox", "event_size")
"""Configuration of one lifetime (before the template keys)."""


def lifetime_weights(jobs: pd.DataFrame) -> tuple[np.ndarray, np.ndarray]:
    """Which jobs are events, and their share of the lifetime or events per year.

    Parameters
    ----------
    jobs : pandas.DataFrame
        One row per job, the ``jobs`` schema of :mod:`dlcrunner.post.variants` [column units].

    Returns
    -------
    is_event : numpy.ndarray of bool
        True where the job is counted in events per year [-].
    weight : numpy.ndarray
        Events per year where ``is_event`` [1/year], else the share of the lifetime [-] (before the
        wind-speed probability).

    Notes
    -----
    ``events_per_year`` of bool dtype (the campaign tables): ``is_event = events_per_year``,
    ``weight = probability``. Numeric (events per year given directly): ``is_event = event_size != 0``,
    ``weight = events_per_year`` for events, ``probability`` otherwise.
    """
    if pd.api.types.is_bool_dtype(jobs["events_per_year"]):
        is_event = jobs["events_per_year"].to_numpy(bool)
        weight = jobs["probability"].to_numpy(float)
    else:
        is_event = (jobs["event_size"] != 0.0).to_numpy(bool)
        weight = np.where(is_event, jobs["events_per_year"].to_numpy(float), jobs["probability"].to_numpy(float))
    return is_event, weight


def lifetime_table(
    jobs: pd.DataFrame,
    dels: pd.DataFrame,
    mean_speed,
    lifetime_years: float = 20.0,
    shape: float = 2.0,
    lifetime_equivalent_cycles: float = 1e7,
    combine_with_normal_production: bool = False,
    event_analyses: tuple[str, ...] = ("fatigue",),
    weighted: WeightedJobs | None = None,
) -> pd.DataFrame:
    """Lifetime damage-equivalent loads per channel, S-N slope and configuration.

    Parameters
    ----------
    jobs : pandas.DataFrame
        One row per job, the ``jobs`` schema of :mod:`dlcrunner.post.variants` [column units].
    dels : pandas.DataFrame
        Per-job DELs, the ``dels`` schema of :mod:`dlcrunner.post.variants` [channel unit].
    mean_speed : str or float
        Wind class ("I", "II", "III") or the annual mean wind speed V_ave itself [- or m/s].
    lifetime_years : float
        Design lifetime Y [year].
    shape : float
        Weibull shape k of the wind-speed distribution; 2 = Rayleigh [-].
    lifetime_equivalent_cycles : float
        Equivalent cycles N_eq of the lifetime DEL [-].
    combine_with_normal_production : bool
        False (default): one lifetime per event_size from that event_size's jobs only (event_size 0:
        normal production; event_size ≠ 0: those events alone). True: the rows of event_size ≠ 0
        also include the normal production (event_size 0) of the same controller, gearbox and
        template keys, the lifetime of a turbine in normal production that also sees these events [-].
    event_analyses : tuple of str
        Analyses whose event jobs (counted in events per year) enter the lifetime: ``("fatigue",)``
        by default; ``("fatigue", "ultimate")`` also counts the fatigue damage of events classed for
        their extremes, which N events a year do whatever their analysis (the price of the service) [-].
    weighted : WeightedJobs, optional
        :func:`weighted_jobs` of these jobs, ``mean_speed`` (as V_ave), ``shape`` and ``event_analyses``, when
        the caller has it (the aggregation, for runs of channels of the same jobs); None: made here [-].

    Returns
    -------
    pandas.DataFrame
        One row per (channel, m, controller, gearbox, event_size, [template keys]) with columns
        channel, unit, m, controller, gearbox, event_size, [template keys], lifetime_del
        [channel unit], lifetime_equivalent_cycles, lifetime_years, mean_speed [m/s],
        binned_wind_probability [-] (sum of the Weibull bin probabilities,
        P(last edge) − P(first edge); NaN without normal production), n_jobs (done jobs summed),
        n_failed_jobs (jobs of the selection not done, missing from the sum).

    Notes
    -----
    Jobs entering a lifetime: ``analysis == "fatigue"``, and events of ``event_analyses``, split by
    :func:`lifetime_weights` into

    * normal production: ``share_i = P_bin(V_i) · probability_i``, with the Weibull bin
      probability of the job's wind speed among the distinct wind speeds of the normal-production
      jobs of its (controller, gearbox, template keys), all statuses, so a failed case does not
      move the bin edges (:func:`dlcrunner.post.lifetime.weibull_bin_probabilities`);
      ``occurrences_i = share_i · T_life / (T_i · n_seeds,i)``;
    * events: ``occurrences_i = events_per_year_i · Y / n_seeds,i``; the events per year are per
      job's wind speed (spread the yearly events over the wind speeds in the table).

    ``T_i`` is the analysed duration of the DEL, its ``n_eq`` (transient excluded). ``n_seeds,i`` is
    the number of done jobs of the job's (dlc, wind_speed) within the configuration: the seeds, and
    any ti or event-time variants, share the case's time (or events) equally, and failed seeds hand
    their share to the others. Then
    ``DEL_life = (Σ_i occurrences_i · n_eq,i · DEL_i^m / N_eq)^{1/m}``
    (:func:`dlcrunner.post.lifetime.lifetime_damage_equivalent_load`; assumptions in
    :mod:`dlcrunner.post.lifetime`).

    A configuration whose normal production has a single wind speed has no bin width: its normal
    production gets no weight and its rows have ``lifetime_del`` NaN (events alone are unaffected).
    """
    mean_speed = wind_class_mean_speed(mean_speed)
    configuration = [*LIFETIME_COLUMNS, *template_key_columns(jobs)]
    rows = []
    for where, group, n_failed, binned in weighted_groups(
        jobs, dels, ["m"], "n_eq", mean_speed, lifetime_years, shape, combine_with_normal_production, event_analyses,
        weighted,
    ):
        rows.append(
            {
                "channel": where["channel"],
                "unit": CHANNEL_UNITS.get(where["channel"], ""),
                "m": float(where["m"]),
                **{column: where[column] for column in configuration},
                "lifetime_del": np.nan
                if group["occurrences"].isna().any()
                else lifetime_damage_equivalent_load(
                    group["del"].to_numpy(float),
                    group["n_eq"].to_numpy(float),
                    group["occurrences"].to_numpy(float),
                    float(where["m"]),
                    lifetime_equivalent_cycles,
                ),
                "lifetime_equivalent_cycles": float(lifetime_equivalent_cycles),
                "lifetime_years": float(lifetime_years),
                "mean_speed": mean_speed,
                "binned_wind_probability": binned,
                "n_jobs": int(group["job_id"].nunique()),
                "n_failed_jobs": n_failed,
            }
        )
    columns = ["channel", "unit", "m", *configuration, *LIFETIME_FIGURE_COLUMNS]
    return pd.DataFrame(rows, columns=columns)


class WeightedJobs(NamedTuple):
    """The jobs of the lifetimes with their weights (:func:`weighted_jobs`), and what they were made for."""

    jobs: pd.DataFrame
    """The counted jobs with ``is_event``, ``bin_probability`` and ``weight`` [-, -, 1/year or -]."""
    binned_probability: dict
    """Summed wind-bin probability of each (controller, gearbox, template keys) [-]."""
    attributes: pd.DataFrame
    """The done counted jobs' case columns, ``is_event`` and ``weight``, what the per-job rows are merged with."""
    mean_speed: float
    shape: float
    event_analyses: tuple


def weighted_jobs(jobs: pd.DataFrame, mean_speed: float, shape: float, event_analyses: tuple[str, ...]) -> WeightedJobs:
    """The jobs that enter a lifetime and the weight of each (:func:`lifetime_table`'s Notes), made once for
    every per-job table of the same jobs (:func:`weighted_groups`).

    Parameters
    ----------
    jobs : pandas.DataFrame
        One row per job [column units].
    mean_speed : float
        Annual mean wind speed V_ave [m/s].
    shape : float
        Weibull shape k [-].
    event_analyses : tuple of str
        As :func:`lifetime_table` [-].
    """
    templates = template_key_columns(jobs)
    wind_configuration = ["controller", "gearbox", *templates]
    counted = (jobs["analysis"] == "fatigue") | (lifetime_weights(jobs)[0] & jobs["analysis"].isin(event_analyses))
    jobs = jobs[counted.to_numpy(bool)].reset_index(drop=True)
    is_event, weight = lifetime_weights(jobs)
    jobs["is_event"] = is_event
    if np.any(np.isnan(weight)):
        raise ValueError(
            f"probability (share or events per year) missing for jobs {jobs['job_id'][np.isnan(weight)].tolist()}"
        )
    jobs["bin_probability"] = np.where(is_event, 1.0, np.nan)
    binned_probability = {}
    for key, group in jobs[~is_event].groupby(wind_configuration, sort=False, dropna=False):
        speeds = np.unique(group["wind_speed"].to_numpy(dtype=float))
        if speeds.size < 2:
            binned_probability[key] = np.nan
            continue
        probability = weibull_bin_probabilities(speeds, mean_speed, shape)
        binned_probability[key] = float(probability.sum())
        jobs.loc[group.index, "bin_probability"] = group["wind_speed"].map(dict(zip(speeds, probability, strict=True)))
    jobs["weight"] = weight * jobs["bin_probability"].to_numpy(float)

    attributes = ["job_id", *CASE_COLUMNS, *templates, "is_event", "weight"]
    done = done_jobs(jobs)[attributes]
    return WeightedJobs(jobs, binned_probability, done, mean_speed, shape, tuple(event_analyses))


def weighted_groups(
    jobs: pd.DataFrame,
    per_job: pd.DataFrame,
    figure_keys: list[str],
    duration_column: str,
    mean_speed: float,
    lifetime_years: float,
    shape: float,
    combine_with_normal_production: bool,
    event_analyses: tuple[str, ...],
    weighted: WeightedJobs | None = None,
):
    """Each lifetime's rows of a per-job table with every job's occurrences in the lifetime.

    Parameters
    ----------
    jobs : pandas.DataFrame
        One row per job [column units].
    per_job : pandas.DataFrame
        Per-job figures with ``job_id``, ``channel``, the ``figure_keys`` and ``duration_column``
        (the analysed duration T_i of the job [s]); several rows per job allowed (e.g. the levels of
        an LRD) [-].
    figure_keys : list of str
        Columns that split a channel's lifetimes besides the configuration (``["m"]`` for DELs) [-].
    duration_column : str
        Column of ``per_job`` holding T_i [s].
    mean_speed : float
        Annual mean wind speed V_ave [m/s].
    lifetime_years, shape, combine_with_normal_production, event_analyses
        As :func:`lifetime_table` [year, -, -, -].
    weighted : WeightedJobs, optional
        :func:`weighted_jobs` of ``jobs``, ``mean_speed``, ``shape`` and ``event_analyses``, when the caller
        has it (the aggregation calls this for runs of channels of the same jobs); None: made here [-].

    Yields
    ------
    (dict, pandas.DataFrame, int, float)
        The group's key (``channel``, the figure keys, the configuration), its rows with an
        ``occurrences`` column (NaN for normal production without wind bins), the failed jobs of its
        configuration, and its summed wind-bin probability (NaN without normal production).

    Notes
    -----
    The selection, wind-bin probabilities, seed counts and occurrences are those described in
    :func:`lifetime_table`; seeds are counted as distinct jobs of a case.
    """
    if weighted is None:
        weighted = weighted_jobs(jobs, mean_speed, shape, event_analyses)
    elif (weighted.mean_speed, weighted.shape, weighted.event_analyses) != (mean_speed, shape, tuple(event_analyses)):
        raise ValueError("the weighted jobs were made for another mean wind speed, Weibull shape or event analyses")
    templates = template_key_columns(jobs)  # of the jobs given (the weighted ones have three columns more)
    jobs, binned_probability = weighted.jobs, weighted.binned_probability
    configuration = [*LIFETIME_COLUMNS, *templates]
    wind_configuration = ["controller", "gearbox", *templates]
    long = per_job.merge(weighted.attributes, on="job_id", how="inner")
    case = ["channel", *figure_keys, *configuration, "dlc", "wind_speed"]
    seeds = long.groupby(case, dropna=False)["job_id"].transform("nunique")
    long["occurrences"] = occurrences(
        np.nan_to_num(long["weight"].to_numpy(float)),
        long[duration_column].to_numpy(float),
        seeds.to_numpy(float),
        long["is_event"].to_numpy(bool),
        lifetime_years,
    )
    long.loc[long["weight"].isna(), "occurrences"] = np.nan  # normal production without bins

    failed = jobs[jobs["status"] != "done"]
    keys = ["channel", *figure_keys, *configuration]
    groups = list(long.groupby(keys, sort=True, dropna=False))
    if combine_with_normal_production:
        event_size_position = len(keys) - len(configuration) + configuration.index("event_size")
        by_key = {_normalised(key): group for key, group in groups}
        combined = []
        for key, group in groups:
            if key[event_size_position] != 0.0:
                normal_key = list(key)
                normal_key[event_size_position] = 0.0
                normal_rows = by_key.get(_normalised(tuple(normal_key)))
                if normal_rows is not None:
                    group = pd.concat([group, normal_rows])
            combined.append((key, group))
        groups = combined
    for key, group in groups:
        where = key_dict(keys, key)
        sizes = {where["event_size"], 0.0} if combine_with_normal_production else {where["event_size"]}
        in_configuration = failed["event_size"].isin(sizes)
        for column in wind_configuration:
            in_configuration &= _equal_or_both_missing(failed[column], where[column])
        has_normal = bool((~group["is_event"]).any())
        wind_key = tuple(where[column] for column in wind_configuration)
        binned = _lookup(binned_probability, wind_key) if has_normal else np.nan
        yield where, group, int(in_configuration.sum()), binned


def _is_missing(value) -> bool:
    return value is None or (isinstance(value, float) and np.isnan(value))


def _normalised(key: tuple) -> tuple:
    """A group key with every missing value as None, so NaN keys compare equal in a dict."""
    return tuple(None if _is_missing(value) else value for value in key)


def _lookup(table: dict, key: tuple):
    wanted = _normalised(key)
    for candidate, value in table.items():
        if _normalised(candidate if isinstance(candidate, tuple) else (candidate,)) == wanted:
            return value
    return np.nan


def _equal_or_both_missing(column: pd.Series, value) -> pd.Series:
    if _is_missing(value):
        return column.isna()
    return column == value
