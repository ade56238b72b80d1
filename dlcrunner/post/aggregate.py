"""Campaign tables from the long-format per-job results: extremes, lifetime DELs, comparisons.

Input schemas (one row per job; per job and channel; per job, channel and S-N slope):

* ``jobs``: job_id, name, dlc, wind_speed [m/s], seed, seed_index, controller, gearbox,
  event_size [pu], analysis ("fatigue" or "ultimate"), psf [-], probability [-],
  events_per_year, duration [s], transient [s], status ("done"/"failed"); optionally ti [-],
  event_time [s] and template-key columns (dotted names such as ``control.inertial.H_wt``, NaN where
  a job does not set the key), as :func:`dlcrunner.campaign.tables.jobs_frame` writes them.
  ``events_per_year`` is either a flag (bool: ``probability`` is then a number of events per year,
  the campaign tables' convention) or the number of events per year itself (numeric: the jobs with
  ``event_size != 0`` are the events);
* ``stats``: job_id, channel, unit, min, max, mean, std [channel unit];
* ``dels``: job_id, channel, m [-], n_eq [-], del [channel unit].

Only jobs with ``status == "done"`` enter any figure. The *variant* of a job is what it simulates
apart from its turbulence realisation: :func:`variant_columns`, i.e. dlc, wind_speed, controller,
gearbox, event_size and, where present, ti, event_time and every template-key column; the seeds of
a variant are pooled.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from dlcrunner.channels import CHANNEL_UNITS
from dlcrunner.post.lifetime import (
    lifetime_damage_equivalent_load,
    occurrences,
    weibull_bin_probabilities,
    wind_class_mean_speed,
)
from dlcrunner.results import COMPARISON_FIGURE_COLUMNS, EXTREME_FIGURE_COLUMNS, LIFETIME_FIGURE_COLUMNS, del_metric

CASE_COLUMNS = ("dlc", "wind_speed", "controller", "gearbox", "event_size")
"""Variant columns every ``jobs`` frame has."""

OPTIONAL_CASE_COLUMNS = ("ti", "event_time")
"""Variant columns used when present."""

WIND_AND_EVENT_COLUMNS = ("dlc", "gearbox", "event_size", "wind_speed", "seed", "ti", "event_time")
"""Columns a baseline and a variant job share when they see the identical wind and event (ti and
event_time where present)."""

SUMMARY_COLUMNS = ("dlc", "gearbox", "event_size", "controller")
"""Columns of a DLC-level comparison row (before the template keys)."""

LIFETIME_COLUMNS = ("controller", "gearbox", "event_size")
"""Configuration of one lifetime (before the template keys)."""

BASELINE_CONTROLLER = "baseline"


def template_key_columns(jobs: pd.DataFrame) -> list[str]:
    """Template-key columns of a ``jobs`` frame: the dotted names (``section.key``), in order.

    Parameters
    ----------
    jobs : pandas.DataFrame
        One row per job [column units].

    Returns
    -------
    list of str
        Column names containing a ``.`` [-].
    """
    return [column for column in jobs.columns if "." in str(column)]


def variant_columns(jobs: pd.DataFrame) -> list[str]:
    """Columns that define what a job simulates apart from its seed.

    Parameters
    ----------
    jobs : pandas.DataFrame
        One row per job [column units].

    Returns
    -------
    list of str
        dlc, wind_speed, controller, gearbox, event_size, then ti and event_time when present, then
        the template-key columns [-].
    """
    optional = [column for column in OPTIONAL_CASE_COLUMNS if column in jobs.columns]
    return [*CASE_COLUMNS, *optional, *template_key_columns(jobs)]


def _done(jobs: pd.DataFrame) -> pd.DataFrame:
    return jobs[jobs["status"] == "done"]


def _key_dict(keys, key) -> dict:
    return dict(zip(keys, key if isinstance(key, tuple) else (key,), strict=True))


def _characteristics(long: pd.DataFrame, keys: list[str]) -> pd.DataFrame:
    """Characteristic and design extremes per ``keys`` of a frame of job attributes + stats."""
    columns = [keys[0], "unit", *keys[1:], *EXTREME_FIGURE_COLUMNS]
    if long.empty:
        return pd.DataFrame(columns=columns)
    long = long.reset_index(drop=True)
    groups = long.groupby(keys, sort=True, dropna=False)
    table = groups.agg(
        unit=("unit", "first"),
        analysis=("analysis", "first"),
        psf=("psf", "first"),
        event_size_value=("event_size", "first"),
        n_seeds=("job_id", "size"),
        mean_max=("max", "mean"),
        largest_max=("max", "max"),
        mean_min=("min", "mean"),
        smallest_min=("min", "min"),
    )
    for column in ("unit", "analysis", "psf"):
        differing = groups[column].nunique(dropna=False) > 1
        if differing.any():
            where = _key_dict(keys, differing.index[np.argmax(differing.to_numpy())])
            raise ValueError(f"{column} differs between the seeds of {where}")
    at_max = long.loc[groups["max"].idxmax().to_numpy()]
    at_min = long.loc[groups["min"].idxmin().to_numpy()]
    is_event = table["event_size_value"].to_numpy(float) != 0.0
    table["rule"] = np.where(is_event, "max_over_seeds", "mean_of_seed_extremes")
    table["characteristic_max"] = np.where(is_event, table["largest_max"], table["mean_max"])
    table["characteristic_min"] = np.where(is_event, table["smallest_min"], table["mean_min"])
    table["design_max"] = table["psf"] * table["characteristic_max"]
    table["design_min"] = table["psf"] * table["characteristic_min"]
    table["max_job_id"], table["max_name"] = at_max["job_id"].to_numpy(), at_max["name"].to_numpy()
    table["min_job_id"], table["min_name"] = at_min["job_id"].to_numpy(), at_min["name"].to_numpy()
    return table.reset_index()[columns]


def _job_attributes(jobs: pd.DataFrame) -> list[str]:
    return ["job_id", "name", *variant_columns(jobs), "analysis", "psf"]


def characteristic_extremes(jobs: pd.DataFrame, stats: pd.DataFrame) -> pd.DataFrame:
    """Characteristic and design maxima and minima of every channel per variant (seeds pooled).

    Parameters
    ----------
    jobs : pandas.DataFrame
        One row per job, the ``jobs`` schema of the module docstring [column units].
    stats : pandas.DataFrame
        Per-job channel statistics, the ``stats`` schema [channel unit].

    Returns
    -------
    pandas.DataFrame
        One row per channel and variant (:func:`variant_columns`) with columns channel, unit,
        dlc, wind_speed, controller, gearbox, event_size, [ti, event_time, template keys],
        analysis, psf, n_seeds (done seeds pooled), rule, characteristic_max, design_max,
        largest_max, max_job_id, max_name, characteristic_min, design_min, smallest_min,
        min_job_id, min_name [channel unit for the loads].

    Notes
    -----
    Over the done seeds of one variant:

    * no event (``event_size == 0``, normal production in turbulence): the characteristic maximum
      is the mean of the per-seed maxima, ``F_k = (1/n) Σ_s max_s`` (rule
      ``"mean_of_seed_extremes"``), the IEC 61400-1 practice for turbulent-inflow load cases
      simulated with several seeds;
    * event (``event_size != 0``): the largest maximum over the seeds, ``F_k = max_s max_s``
      (rule ``"max_over_seeds"``).

    The characteristic minimum (torque reversals) is the same with minima: the mean of the per-seed
    minima, or the smallest minimum. Design values are ``psf · F_k`` with the sign kept (a negative
    minimum becomes more negative). ``max_job_id``/``max_name`` name the driving job, the seed with
    the largest maximum (``largest_max``); ``min_job_id``/``min_name`` the one with the smallest
    minimum. ``analysis`` and ``psf`` must be the same for all seeds of a variant (else
    ``ValueError``). See :func:`governing_extremes` for the envelope over wind speeds.
    """
    long = stats.merge(_done(jobs)[_job_attributes(jobs)], on="job_id", how="inner")
    return _characteristics(long, ["channel", *variant_columns(jobs)])


def governing_extremes(extremes: pd.DataFrame) -> pd.DataFrame:
    """Envelope of :func:`characteristic_extremes` over wind speed, ti and event time.

    Parameters
    ----------
    extremes : pandas.DataFrame
        Output of :func:`characteristic_extremes` [channel unit].

    Returns
    -------
    pandas.DataFrame
        One row per (channel, dlc, gearbox, event_size, controller, [template keys]) with columns
        channel, unit, dlc, gearbox, event_size, controller, [template keys], design_max,
        max_wind_speed, max_job_id, max_name, design_min, min_wind_speed, min_job_id, min_name
        [channel unit, m/s].

    Notes
    -----
    ``design_max`` is the largest ``design_max`` of the group's variants, ``max_wind_speed`` the wind
    speed of that variant and ``max_job_id``/``max_name`` its driving job; likewise the smallest
    ``design_min``.
    """
    keys = ["channel", *SUMMARY_COLUMNS, *template_key_columns(extremes)]
    columns = [
        "channel",
        "unit",
        *keys[1:],
        "design_max",
        "max_wind_speed",
        "max_job_id",
        "max_name",
        "design_min",
        "min_wind_speed",
        "min_job_id",
        "min_name",
    ]
    if extremes.empty:
        return pd.DataFrame(columns=columns)
    extremes = extremes.reset_index(drop=True)
    groups = extremes.groupby(keys, sort=True, dropna=False)
    at_max = extremes.loc[groups["design_max"].idxmax().to_numpy()].reset_index(drop=True)
    at_min = extremes.loc[groups["design_min"].idxmin().to_numpy()].reset_index(drop=True)
    table = at_max[[*keys, "unit", "design_max", "max_job_id", "max_name"]].assign(max_wind_speed=at_max["wind_speed"])
    table = table.assign(
        design_min=at_min["design_min"],
        min_wind_speed=at_min["wind_speed"],
        min_job_id=at_min["min_job_id"],
        min_name=at_min["min_name"],
    )
    return table[columns]


def lifetime_weights(jobs: pd.DataFrame) -> tuple[np.ndarray, np.ndarray]:
    """Which jobs are events, and their share of the lifetime or events per year.

    Parameters
    ----------
    jobs : pandas.DataFrame
        One row per job, the ``jobs`` schema of the module docstring [column units].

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
) -> pd.DataFrame:
    """Lifetime damage-equivalent loads per channel, S-N slope and configuration.

    Parameters
    ----------
    jobs : pandas.DataFrame
        One row per job, the ``jobs`` schema of the module docstring [column units].
    dels : pandas.DataFrame
        Per-job DELs, the ``dels`` schema [channel unit].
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
    Jobs entering a lifetime: ``analysis == "fatigue"``, split by :func:`lifetime_weights` into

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
    templates = template_key_columns(jobs)
    configuration = [*LIFETIME_COLUMNS, *templates]
    wind_configuration = ["controller", "gearbox", *templates]
    jobs = jobs[jobs["analysis"] == "fatigue"].reset_index(drop=True)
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
    long = dels.merge(_done(jobs)[attributes], on="job_id", how="inner")
    case = ["channel", "m", *configuration, "dlc", "wind_speed"]
    seeds = long.groupby(case, dropna=False)["job_id"].transform("size")
    long["occurrences"] = occurrences(
        np.nan_to_num(long["weight"].to_numpy(float)),
        long["n_eq"].to_numpy(float),
        seeds.to_numpy(float),
        long["is_event"].to_numpy(bool),
        lifetime_years,
    )
    long.loc[long["weight"].isna(), "occurrences"] = np.nan  # normal production without bins

    failed = jobs[jobs["status"] != "done"]
    groups = list(long.groupby(["channel", "m", *configuration], sort=True, dropna=False))
    if combine_with_normal_production:
        event_size_position = 2 + configuration.index("event_size")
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
    rows = []
    for key, group in groups:
        where = _key_dict(["channel", "m", *configuration], key)
        sizes = {where["event_size"], 0.0} if combine_with_normal_production else {where["event_size"]}
        in_configuration = failed["event_size"].isin(sizes)
        for column in wind_configuration:
            in_configuration &= _equal_or_both_missing(failed[column], where[column])
        has_normal = bool((~group["is_event"]).any())
        wind_key = tuple(where[column] for column in wind_configuration)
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
                "binned_wind_probability": _lookup(binned_probability, wind_key) if has_normal else np.nan,
                "n_jobs": int(len(group)),
                "n_failed_jobs": int(in_configuration.sum()),
            }
        )
    columns = ["channel", "unit", "m", *configuration, *LIFETIME_FIGURE_COLUMNS]
    return pd.DataFrame(rows, columns=columns)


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


def _pooled_damage_equivalent_load(dels: np.ndarray, equivalent_cycles: np.ndarray, m: float) -> float:
    """DEL of several records together at their summed equivalent cycles (Miner, equal weights)."""
    return lifetime_damage_equivalent_load(dels, equivalent_cycles, 1.0, m, float(np.sum(equivalent_cycles)))


def pair_with_baseline(jobs: pd.DataFrame, baseline_controller: str = BASELINE_CONTROLLER) -> pd.DataFrame:
    """Each done variant job with the done baseline job that sees the identical wind and event.

    Parameters
    ----------
    jobs : pandas.DataFrame
        One row per job, the ``jobs`` schema of the module docstring [column units].
    baseline_controller : str
        Name of the reference controller [-].

    Returns
    -------
    pandas.DataFrame
        One row per pair: job_id (variant), baseline_job_id, controller, the wind-and-event columns
        (dlc, gearbox, event_size, wind_speed, seed, [ti, event_time]) and the variant's template keys.

    Notes
    -----
    A variant job (controller ≠ baseline) pairs with the baseline job of equal dlc, gearbox,
    event_size, wind_speed, seed (and ti and event_time where present; missing equals missing)
    and, for every template key, either the same value or none set on the baseline job (a key the
    baseline does not set, such as an inertial-controller gain, does not split the pairing). With
    several candidates the one sharing the most set template keys is taken; a tie raises
    ``ValueError``. Jobs not done never pair.
    """
    done = _done(jobs)
    templates = template_key_columns(jobs)
    wind = [column for column in WIND_AND_EVENT_COLUMNS if column in jobs.columns]
    baseline = done[done["controller"] == baseline_controller]
    variants = done[done["controller"] != baseline_controller]
    candidates = variants[["job_id", "controller", *wind, *templates]].merge(
        baseline[["job_id", *wind, *templates]].rename(columns={"job_id": "baseline_job_id"}),
        on=wind,
        suffixes=("", "_baseline"),
    )
    compatible = np.ones(len(candidates), dtype=bool)
    shared = np.zeros(len(candidates), dtype=int)
    for column in templates:
        variant_value, baseline_value = candidates[column], candidates[f"{column}_baseline"]
        same = (variant_value == baseline_value).to_numpy(bool)
        compatible &= same | baseline_value.isna().to_numpy(bool)
        shared += same
    candidates = candidates[compatible].assign(shared_keys=shared[compatible])
    best = candidates.groupby("job_id")["shared_keys"].transform("max")
    candidates = candidates[candidates["shared_keys"] == best]
    ambiguous = candidates["job_id"].duplicated(keep=False)
    if ambiguous.any():
        raise ValueError(
            f"several baseline jobs match the variant jobs {sorted(set(candidates.loc[ambiguous, 'job_id']))}"
        )
    return candidates[["job_id", "baseline_job_id", "controller", *wind, *templates]].reset_index(drop=True)


def comparison_table(
    jobs: pd.DataFrame,
    stats: pd.DataFrame,
    dels: pd.DataFrame,
    extremes: pd.DataFrame | None = None,
    baseline_controller: str = BASELINE_CONTROLLER,
) -> pd.DataFrame:
    """Each frequency-support controller against the baseline, on identical wind: relative changes.

    Parameters
    ----------
    jobs : pandas.DataFrame
        One row per job, the ``jobs`` schema of the module docstring [column units].
    stats : pandas.DataFrame
        Per-job channel statistics, the ``stats`` schema [channel unit].
    dels : pandas.DataFrame
        Per-job DELs, the ``dels`` schema [channel unit].
    extremes : pandas.DataFrame or None
        Output of :func:`characteristic_extremes` for these jobs. Given: the "extreme" metrics take
        its rows of the paired variants, each pooled over all done seeds of its side. None: the
        characteristic extremes are recomputed from the paired jobs only, so both sides pool exactly
        the same seeds. The two agree when no job failed [channel unit].
    baseline_controller : str
        Name of the reference controller [-].

    Returns
    -------
    pandas.DataFrame
        Long format with columns channel, dlc, gearbox, event_size, controller, [the variant's
        template keys], metric, baseline, value, relative_change, unit, n_pairs. ``metric`` is one of

        * ``"max"`` / ``"min"``: largest maximum / smallest minimum over the paired jobs;
        * ``"extreme"`` / ``"extreme_min"``: governing design maximum / minimum, the largest
          ``design_max`` / smallest ``design_min`` of :func:`characteristic_extremes` over the
          paired variants (wind speeds, ti, event times);
        * ``"del_m<m>"`` (e.g. ``"del_m4"``): pooled DEL of the paired jobs,
          ``(Σ_j n_eq,j DEL_j^m / Σ_j n_eq,j)^{1/m}``, the DEL of the records taken together at
          their summed equivalent cycles (equal weights, not the lifetime weighting of
          :func:`lifetime_table`);

        ``baseline`` and ``value`` are the baseline's and the variant's figure [channel unit],
        ``relative_change = value / baseline − 1`` [-] (inf or NaN for a zero baseline; for
        negative figures a positive change means further from zero in the same sign, e.g. a deeper
        torque reversal), ``n_pairs`` the number of paired jobs behind the row.

    Notes
    -----
    Pairs from :func:`pair_with_baseline`: same dlc, gearbox, event size, wind speed, seed (ti,
    event time), both jobs done; only channels (and slopes) present for both jobs of a pair count.
    """
    done = _done(jobs)
    templates = template_key_columns(jobs)
    summary_keys = ["channel", *SUMMARY_COLUMNS, *templates]
    columns = [*summary_keys, *COMPARISON_FIGURE_COLUMNS]
    units = {**CHANNEL_UNITS, **dict(zip(stats["channel"], stats["unit"], strict=True))}
    pairs = pair_with_baseline(jobs, baseline_controller)
    load_columns = ["job_id", "channel", "min", "max"]
    paired_stats = pairs.merge(stats[load_columns], on="job_id").merge(
        stats[load_columns].rename(columns={"job_id": "baseline_job_id", "min": "baseline_min", "max": "baseline_max"}),
        on=["baseline_job_id", "channel"],
    )
    frames = []
    if not paired_stats.empty:
        paired_stats["group"] = paired_stats.groupby(summary_keys, sort=True, dropna=False).ngroup()
        by_group = paired_stats.groupby("group")
        summary = by_group[summary_keys].first()
        summary["n_pairs"] = by_group.size()
        baseline_extremes = _paired_extremes(paired_stats, "baseline_job_id", stats, done, jobs, extremes)
        variant_extremes = _paired_extremes(paired_stats, "job_id", stats, done, jobs, extremes)
        figures = {
            "max": (by_group["baseline_max"].max(), by_group["max"].max()),
            "min": (by_group["baseline_min"].min(), by_group["min"].min()),
            "extreme": (baseline_extremes["design_max"], variant_extremes["design_max"]),
            "extreme_min": (baseline_extremes["design_min"], variant_extremes["design_min"]),
        }
        for metric, (baseline_figure, value) in figures.items():
            frames.append(summary.assign(metric=metric, baseline=baseline_figure, value=value))

    baseline_dels = dels[["job_id", "channel", "m", "n_eq", "del"]].rename(
        columns={"job_id": "baseline_job_id", "n_eq": "baseline_n_eq", "del": "baseline_del"}
    )
    paired_dels = pairs.merge(dels[["job_id", "channel", "m", "n_eq", "del"]], on="job_id").merge(
        baseline_dels, on=["baseline_job_id", "channel", "m"]
    )
    rows = []
    for key, group in paired_dels.groupby(["m", *summary_keys], sort=True, dropna=False):
        where = _key_dict(["m", *summary_keys], key)
        m = float(where.pop("m"))
        rows.append(
            {
                **where,
                "metric": del_metric(m),
                "baseline": _pooled_damage_equivalent_load(
                    group["baseline_del"].to_numpy(float), group["baseline_n_eq"].to_numpy(float), m
                ),
                "value": _pooled_damage_equivalent_load(group["del"].to_numpy(float), group["n_eq"].to_numpy(float), m),
                "n_pairs": len(group),
            }
        )
    frames.append(pd.DataFrame(rows, columns=[*summary_keys, "metric", "baseline", "value", "n_pairs"]))
    table = pd.concat([frame for frame in frames if not frame.empty] or [pd.DataFrame(columns=columns)])
    with np.errstate(divide="ignore", invalid="ignore"):
        table["relative_change"] = table["value"].to_numpy(float) / table["baseline"].to_numpy(float) - 1.0
    table["unit"] = table["channel"].map(lambda channel: units.get(channel, ""))
    table["n_pairs"] = table["n_pairs"].astype(int)
    for column in ("baseline", "value", "relative_change"):
        table[column] = table[column].astype(float)
    return table[columns].sort_values([*summary_keys, "metric"], ignore_index=True, na_position="first")


def _paired_extremes(
    paired_stats: pd.DataFrame,
    side_job: str,
    stats: pd.DataFrame,
    done: pd.DataFrame,
    jobs: pd.DataFrame,
    extremes: pd.DataFrame | None,
) -> pd.DataFrame:
    """Governing design extremes of one side (``side_job``: "job_id" or "baseline_job_id") per group."""
    variants = variant_columns(jobs)
    side = paired_stats[["group", "channel", side_job]].rename(columns={side_job: "job_id"})
    side = side.merge(done[_job_attributes(jobs)], on="job_id")
    if extremes is None:
        side = side.merge(stats[["job_id", "channel", "unit", "min", "max"]], on=["job_id", "channel"])
        characteristic = _characteristics(side, ["group", "channel", *variants])
    else:
        cases = side[["group", "channel", *variants]].drop_duplicates()
        characteristic = cases.merge(
            extremes[["channel", *variants, "design_max", "design_min"]], on=["channel", *variants]
        )
    grouped = characteristic.groupby("group")
    return pd.DataFrame({"design_max": grouped["design_max"].max(), "design_min": grouped["design_min"].min()})
