"""Lifetime load spectra of a campaign: Miner damage on the S–N curves and the load-revolution distribution.

Each job stands for ``occurrences_i`` of its periods in the turbine's life, the same weights as the lifetime
DEL (:func:`dlcrunner.post.lifetime_table.weighted_groups`, :mod:`dlcrunner.post.lifetime`), so

* the lifetime damage is Miner's sum ``D_life = Σ_i occurrences_i · D_i`` of the jobs' damages ``D_i`` on
  the channel's S–N curve (``lifetime_damage.parquet``; 1 is failure);
* the lifetime LRD is ``R_life(T) = Σ_i occurrences_i · R_i(T)``, the revolutions at or above the torque
  T, each job's distribution interpolated at common levels (``lifetime_lrd.parquet``), the input of an
  IEC 61400-4 gearbox rating.

References
----------
IEC 61400-1:2019, Annex G (Miner's rule). IEC 61400-4:2012, §6.3.4 (load-revolution distribution).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from dlcrunner.channels import CHANNEL_UNITS
from dlcrunner.post.ldd import SUMMED_LDD_LEVELS, summed_load_duration
from dlcrunner.post.lifetime import wind_class_mean_speed
from dlcrunner.post.lifetime_table import LIFETIME_COLUMNS, WeightedJobs, weighted_groups
from dlcrunner.post.variants import template_key_columns
from dlcrunner.results import LIFETIME_DAMAGE_FIGURE_COLUMNS, LIFETIME_LRD_FIGURE_COLUMNS


def lifetime_damage_table(
    jobs: pd.DataFrame,
    damage: pd.DataFrame,
    mean_speed,
    lifetime_years: float = 20.0,
    shape: float = 2.0,
    combine_with_normal_production: bool = False,
    event_analyses: tuple[str, ...] = ("fatigue",),
    weighted: WeightedJobs | None = None,
) -> pd.DataFrame:
    """Lifetime Miner damage per channel and configuration.

    Parameters
    ----------
    jobs : pandas.DataFrame
        One row per job [column units].
    damage : pandas.DataFrame
        Per-job damage, the ``damage`` kind (job_id, channel, damage, record_time) [-, -, -, s].
    mean_speed : str or float
        Wind class or V_ave [- or m/s].
    lifetime_years, shape, combine_with_normal_production, event_analyses, weighted
        As :func:`dlcrunner.post.lifetime_table.lifetime_table` [year, -, -, -, -].

    Returns
    -------
    pandas.DataFrame
        channel, unit, the configuration columns, then
        :data:`dlcrunner.results.LIFETIME_DAMAGE_FIGURE_COLUMNS`; ``lifetime_damage`` NaN where the
        normal production has no wind bins.
    """
    mean_speed = wind_class_mean_speed(mean_speed)
    configuration = [*LIFETIME_COLUMNS, *template_key_columns(jobs)]
    rows = []
    weighting = (mean_speed, lifetime_years, shape, combine_with_normal_production, event_analyses, weighted)
    groups = weighted_groups(jobs, damage, [], "record_time", *weighting)
    for where, group, n_failed, _ in groups:
        occurrences = group["occurrences"].to_numpy(float)
        rows.append(
            {
                "channel": where["channel"],
                "unit": "-",
                **{column: where[column] for column in configuration},
                "lifetime_damage": float(np.sum(occurrences * group["damage"].to_numpy(float))),
                "lifetime_years": float(lifetime_years),
                "n_jobs": int(group["job_id"].nunique()),
                "n_failed_jobs": n_failed,
            }
        )
    return pd.DataFrame(rows, columns=["channel", "unit", *configuration, *LIFETIME_DAMAGE_FIGURE_COLUMNS])


def lifetime_lrd_table(
    jobs: pd.DataFrame,
    lrd: pd.DataFrame,
    mean_speed,
    lifetime_years: float = 20.0,
    shape: float = 2.0,
    combine_with_normal_production: bool = False,
    event_analyses: tuple[str, ...] = ("fatigue",),
    weighted: WeightedJobs | None = None,
    n_levels: int = SUMMED_LDD_LEVELS,
) -> pd.DataFrame:
    """Lifetime load-revolution distribution per torque channel and configuration.

    Parameters
    ----------
    jobs : pandas.DataFrame
        One row per job [column units].
    lrd : pandas.DataFrame
        Per-job LRDs, the ``lrd`` kind (job_id, channel, speed_channel, level, revolutions,
        record_time) [-, -, -, channel unit, -, s]: one row per level, or one row per job and channel
        pair with ``level`` and ``revolutions`` arrays, as a part file holds them (the same table).
    mean_speed : str or float
        Wind class or V_ave [- or m/s].
    lifetime_years, shape, combine_with_normal_production, event_analyses, weighted
        As :func:`dlcrunner.post.lifetime_table.lifetime_table` [year, -, -, -, -].
    n_levels : int
        Common torque levels of each lifetime, from the smallest to the largest job level [-].

    Returns
    -------
    pandas.DataFrame
        ``n_levels`` rows per (channel, speed_channel, configuration): channel, unit, speed_channel,
        the configuration, then :data:`dlcrunner.results.LIFETIME_LRD_FIGURE_COLUMNS`. A lifetime
        whose normal production has no wind bins is left out.
    """
    mean_speed = wind_class_mean_speed(mean_speed)
    configuration = [*LIFETIME_COLUMNS, *template_key_columns(jobs)]
    parts = []
    groups = weighted_groups(
        jobs,
        lrd,
        ["speed_channel"],
        "record_time",
        mean_speed,
        lifetime_years,
        shape,
        combine_with_normal_production,
        event_analyses,
        weighted,
    )
    for where, group, n_failed, _ in groups:
        if group["occurrences"].isna().any():
            continue
        distributions, weights = per_job_distributions(group)
        levels, revolutions = summed_load_duration(distributions, n_levels, weights)
        part = pd.DataFrame({"level": levels, "revolutions": revolutions})
        fixed = {
            "channel": where["channel"],
            "unit": CHANNEL_UNITS.get(where["channel"], ""),
            "speed_channel": where["speed_channel"],
            **{column: where[column] for column in configuration},
        }
        parts.append(
            part.assign(**fixed, lifetime_years=float(lifetime_years), n_jobs=len(weights), n_failed_jobs=n_failed)
        )
    columns = ["channel", "unit", "speed_channel", *configuration, *LIFETIME_LRD_FIGURE_COLUMNS]
    if not parts:
        return pd.DataFrame(columns=columns)
    return pd.concat(parts, ignore_index=True)[columns]


def per_job_distributions(group: pd.DataFrame) -> tuple[list[tuple[np.ndarray, np.ndarray]], list[float]]:
    """Each job's (level, revolutions) of a lifetime group and its occurrences, jobs in first-row order.

    The rows of each job in their order, as ``group.groupby("job_id", sort=False)`` gives them, from one
    stable sort of the job codes (a frame per job cost 1 ms each: 10 s for 10 000 jobs).

    Parameters
    ----------
    group : pandas.DataFrame
        ``job_id``, ``level`` [channel unit], ``revolutions`` [-], ``occurrences`` [-] rows: one per
        level, or one per job with ``level`` and ``revolutions`` arrays.
    """
    codes, uniques = pd.factorize(group["job_id"], sort=False)
    if not len(uniques):
        return [], []
    if group["level"].dtype == object:  # one row per job of arrays: each job's distribution as it is
        pairs = zip(group["level"], group["revolutions"], strict=True)
        distributions = [(np.asarray(levels, float), np.asarray(revolutions, float)) for levels, revolutions in pairs]
        return distributions, [float(value) for value in group["occurrences"].to_numpy(float)]
    order = np.argsort(codes, kind="stable")
    bounds = np.cumsum(np.bincount(codes, minlength=len(uniques)))[:-1]
    levels = np.split(group["level"].to_numpy(float)[order], bounds)
    revolutions = np.split(group["revolutions"].to_numpy(float)[order], bounds)
    firsts = np.concatenate(([0], bounds)).astype(int)
    occurrences = group["occurrences"].to_numpy(float)[order][firsts]
    return list(zip(levels, revolutions, strict=True)), [float(value) for value in occurrences]
