"""Characteristic and design extremes of a campaign (``extremes.parquet``) and their envelope over wind speeds."""

from __future__ import annotations

import numpy as np
import pandas as pd

from dlcrunner.post.variants import (
    SUMMARY_COLUMNS,
    done_jobs,
    job_attributes,
    key_dict,
    template_key_columns,
    variant_columns,
)
from dlcrunner.results import EXTREME_FIGURE_COLUMNS


def design_extreme(characteristic, psf, direction: int):
    """Design extreme: the partial safety factor applied to a load in the direction of its extreme.

    Parameters
    ----------
    characteristic : array_like
        Characteristic maxima (``direction = +1``) or minima (``direction = −1``) [channel unit].
    psf : array_like
        Partial safety factors for loads γ_f [-].
    direction : int
        +1 for a maximum, −1 for a minimum [-].

    Returns
    -------
    numpy.ndarray
        ``γ_f F_k`` where the extreme lies on its own side of zero (a maximum above zero, a minimum
        below it: a load in that direction), else ``F_k`` unchanged [channel unit].

    Notes
    -----
    IEC 61400-1 factors the characteristic load, ``F_d = γ_f F_k``. A minimum above zero (a shaft that
    never reverses) or a maximum below zero is no load in the direction of that extreme: multiplying it
    by γ_f > 1 would move it towards the other extreme (a 300 kNm minimum would become a 405 kNm
    "design minimum"), so it is kept as characteristic.
    """
    characteristic = np.asarray(characteristic, dtype=float)
    factored = np.asarray(psf, dtype=float) * characteristic
    return np.where(direction * characteristic > 0.0, factored, characteristic)


def characteristic_extremes_by(long: pd.DataFrame, keys: list[str]) -> pd.DataFrame:
    """Characteristic and design extremes per ``keys`` of a frame of job attributes and stats.

    Parameters
    ----------
    long : pandas.DataFrame
        One row per job and channel: the :func:`dlcrunner.post.variants.job_attributes` of the job
        and its ``unit``, ``min`` and ``max`` [channel unit].
    keys : list of str
        Grouping columns, ``channel`` (or another first key) first; the seeds of a group are
        pooled by the rules of :func:`characteristic_extremes` [-].

    Returns
    -------
    pandas.DataFrame
        ``keys[0]``, unit, the other keys, then :data:`dlcrunner.results.EXTREME_FIGURE_COLUMNS`
        [channel unit].
    """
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
            where = key_dict(keys, differing.index[np.argmax(differing.to_numpy())])
            raise ValueError(f"{column} differs between the seeds of {where}")
    at_max = long.loc[groups["max"].idxmax().to_numpy()]
    at_min = long.loc[groups["min"].idxmin().to_numpy()]
    is_event = table["event_size_value"].to_numpy(float) != 0.0
    table["rule"] = np.where(is_event, "max_over_seeds", "mean_of_seed_extremes")
    table["characteristic_max"] = np.where(is_event, table["largest_max"], table["mean_max"])
    table["characteristic_min"] = np.where(is_event, table["smallest_min"], table["mean_min"])
    table["design_max"] = design_extreme(table["characteristic_max"].to_numpy(float), table["psf"].to_numpy(float), +1)
    table["design_min"] = design_extreme(table["characteristic_min"].to_numpy(float), table["psf"].to_numpy(float), -1)
    table["max_job_id"], table["max_name"] = at_max["job_id"].to_numpy(), at_max["name"].to_numpy()
    table["min_job_id"], table["min_name"] = at_min["job_id"].to_numpy(), at_min["name"].to_numpy()
    return table.reset_index()[columns]


def characteristic_extremes(
    jobs: pd.DataFrame, stats: pd.DataFrame, attributes: pd.DataFrame | None = None
) -> pd.DataFrame:
    """Characteristic and design maxima and minima of every channel per variant (seeds pooled).

    Parameters
    ----------
    jobs : pandas.DataFrame
        One row per job, the ``jobs`` schema of :mod:`dlcrunner.post.variants` [column units].
    stats : pandas.DataFrame
        Per-job channel statistics, the ``stats`` schema of :mod:`dlcrunner.post.variants` [channel unit].
    attributes : pandas.DataFrame or None
        :func:`done_attributes` of ``jobs``, when the caller has it (the aggregation calls this function
        for runs of channels of the same jobs); None: made here [column units].

    Returns
    -------
    pandas.DataFrame
        One row per channel and variant (:func:`dlcrunner.post.variants.variant_columns`) with columns channel, unit,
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
    minima, or the smallest minimum. Design values are ``psf · F_k`` for a maximum above zero and a
    minimum below zero (a negative minimum becomes more negative); a minimum above zero or a maximum
    below zero stays ``F_k`` (:func:`design_extreme`). ``max_job_id``/``max_name`` name the driving job, the seed with
    the largest maximum (``largest_max``); ``min_job_id``/``min_name`` the one with the smallest
    minimum. ``analysis`` and ``psf`` must be the same for all seeds of a variant (else
    ``ValueError``). See :func:`governing_extremes` for the envelope over wind speeds.
    """
    attributes = done_attributes(jobs) if attributes is None else attributes
    long = stats.merge(attributes, on="job_id", how="inner")
    return characteristic_extremes_by(long, ["channel", *variant_columns(jobs)])


def done_attributes(jobs: pd.DataFrame) -> pd.DataFrame:
    """The :func:`dlcrunner.post.variants.job_attributes` columns of the done jobs, what the per-job tables are
    merged with (:func:`characteristic_extremes`).

    Parameters
    ----------
    jobs : pandas.DataFrame
        One row per job, the ``jobs`` schema of :mod:`dlcrunner.post.variants` [column units].
    """
    return done_jobs(jobs)[job_attributes(jobs)]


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
