"""Each frequency-support controller against the baseline on identical wind (``comparison.parquet``)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from dlcrunner.channels import CHANNEL_UNITS
from dlcrunner.post.extremes import characteristic_extremes_by, done_attributes
from dlcrunner.post.lifetime import pooled_damage_equivalent_load
from dlcrunner.post.paired_stats import CHANGE_THRESHOLD, PAIRED_COLUMNS, near_zero_floor, paired_changes
from dlcrunner.post.variants import (
    BASELINE_CONTROLLER,
    COMPARISON_COLUMNS,
    done_jobs,
    key_dict,
    template_key_columns,
    variant_columns,
)
from dlcrunner.results import COMPARISON_FIGURE_COLUMNS, DEL_METRIC, LARGEST_MAX, SMALLEST_MIN

WIND_AND_EVENT_COLUMNS = ("dlc", "gearbox", "event_size", "wind_speed", "seed", "ti", "event_time")
"""Columns a baseline and a variant job share when they see the identical wind and event (ti and
event_time where present)."""


def pair_with_baseline(jobs: pd.DataFrame, baseline_controller: str = BASELINE_CONTROLLER) -> pd.DataFrame:
    """Each done variant job with the done baseline job that sees the identical wind and event.

    Parameters
    ----------
    jobs : pandas.DataFrame
        One row per job, the ``jobs`` schema of :mod:`dlcrunner.post.variants` [column units].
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
    done = done_jobs(jobs)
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
    window: str = "run",
    threshold: float = CHANGE_THRESHOLD,
    pairs: pd.DataFrame | None = None,
    attributes: pd.DataFrame | None = None,
) -> pd.DataFrame:
    """Each frequency-support controller against the baseline, on identical wind: paired and pooled changes.

    Parameters
    ----------
    jobs : pandas.DataFrame
        One row per job, the ``jobs`` schema of :mod:`dlcrunner.post.variants` [column units].
    stats : pandas.DataFrame
        Per-job channel statistics, the ``stats`` schema of :mod:`dlcrunner.post.variants` [channel unit].
    dels : pandas.DataFrame
        Per-job DELs, the ``dels`` schema of :mod:`dlcrunner.post.variants` [channel unit].
    extremes : pandas.DataFrame or None
        Output of :func:`dlcrunner.post.extremes.characteristic_extremes` for these jobs. Given:
        the extreme metrics take its rows of the paired variants, each pooled over all done seeds
        of its side. None: the characteristic extremes are recomputed from the paired jobs only, so
        both sides pool exactly the same seeds. The two agree when no job failed [channel unit].
    baseline_controller : str
        Name of the reference controller [-].
    window : str
        What ``stats`` and ``dels`` reduce, written to the ``window`` column: ``"run"`` (the whole
        analysed run) or ``"event"`` (the event window, ``event_stats`` and ``event_del``) [-].
    threshold : float
        Relative change of one pair above which it counts in ``share_above_threshold`` [-].
    pairs : pandas.DataFrame or None
        :func:`pair_with_baseline` of ``jobs`` and ``baseline_controller``, when the caller has it (the
        aggregation calls this function for runs of channels of the same jobs); None: made here [-].
    attributes : pandas.DataFrame or None
        :func:`dlcrunner.post.extremes.done_attributes` of ``jobs``, when the caller has it (as ``pairs``);
        None: made here [-].

    Returns
    -------
    pandas.DataFrame
        Long format with columns channel, dlc, wind_speed, gearbox, event_size, controller, [the
        variant's template keys], window, then :data:`dlcrunner.results.COMPARISON_FIGURE_COLUMNS`:
        one row per wind speed, never pooled over wind speeds. ``metric`` is one of

        * ``"largest_max"`` / ``"smallest_min"``: largest maximum / smallest minimum over the paired
          jobs of each side (the seeds' own maxima are what the paired columns compare);
        * ``"extreme_max"`` / ``"extreme_min"``: governing design maximum / minimum at the wind speed,
          the largest ``design_max`` / smallest ``design_min`` of ``characteristic_extremes`` over
          the paired variants of that wind speed (ti, event times); no paired columns (a design
          extreme is a figure of all seeds together);
        * ``"del"`` with the Wöhler exponent in ``m``: pooled DEL of the paired jobs,
          ``(Σ_j n_eq,j DEL_j^m / Σ_j n_eq,j)^{1/m}``
          (:func:`dlcrunner.post.lifetime.pooled_damage_equivalent_load`), the DEL of the records
          taken together at their summed equivalent cycles (equal weights, not the lifetime weighting of
          :func:`dlcrunner.post.lifetime_table.lifetime_table`); the paired columns compare each
          seed's own DEL.

        ``baseline`` and ``value`` are the baseline's and the variant's pooled figure [channel unit],
        ``relative_change = value / baseline − 1`` [-] (NaN where ``|baseline|`` is below
        ``near_zero_floor``; for negative figures a positive change means further from zero in the
        same sign, e.g. a deeper torque reversal), ``absolute_change = value − baseline`` [channel
        unit], the paired statistics of :func:`dlcrunner.post.paired_stats.paired_changes` (the mean
        relative change of the seeds with its 90 % Student-t interval, the mean increment with its
        interval [channel unit], the share of seeds above ``threshold``), ``n_pairs`` the number of
        paired jobs behind the row and ``near_zero_floor`` [channel unit].

    Notes
    -----
    Pairs from :func:`pair_with_baseline`: same dlc, gearbox, event size, wind speed, seed (ti,
    event time), both jobs done; only channels (and slopes) present for both jobs of a pair count.
    The rows are per wind speed because a support law can raise a load below rated and lower it
    above: a figure pooled over wind speeds would report the wind speed with the largest value.
    """
    attributes = done_attributes(jobs) if attributes is None else attributes
    templates = template_key_columns(jobs)
    summary_keys = ["channel", *COMPARISON_COLUMNS, *templates]
    columns = [*summary_keys, "window", *COMPARISON_FIGURE_COLUMNS]
    named = stats[["channel", "unit"]].drop_duplicates(keep="last")  # the last unit of a channel, as a dict of all rows
    units = {**CHANNEL_UNITS, **dict(zip(named["channel"], named["unit"], strict=True))}
    pairs = pair_with_baseline(jobs, baseline_controller) if pairs is None else pairs
    load_columns = ["job_id", "channel", "min", "max"]
    paired_stats = pairs.merge(stats[load_columns], on="job_id").merge(
        stats[load_columns].rename(columns={"job_id": "baseline_job_id", "min": "baseline_min", "max": "baseline_max"}),
        on=["baseline_job_id", "channel"],
    )
    rows = []
    if not paired_stats.empty:
        paired_stats["group"] = paired_stats.groupby(summary_keys, sort=True, dropna=False).ngroup()
        baseline_extremes = _paired_extremes(paired_stats, "baseline_job_id", stats, attributes, jobs, extremes)
        variant_extremes = _paired_extremes(paired_stats, "job_id", stats, attributes, jobs, extremes)
        for group_id, group in paired_stats.groupby("group", sort=True):
            where = group[summary_keys].iloc[0].to_dict()
            rows.append(_figure_row(where, LARGEST_MAX, group["baseline_max"], group["max"], np.max))
            rows.append(_figure_row(where, SMALLEST_MIN, group["baseline_min"], group["min"], np.min))
            for metric, side in (("extreme_max", "design_max"), ("extreme_min", "design_min")):
                rows.append(
                    {
                        **where,
                        "metric": metric,
                        "baseline": baseline_extremes.at[group_id, side],
                        "value": variant_extremes.at[group_id, side],
                        "n_pairs": len(group),
                    }
                )

    baseline_dels = dels[["job_id", "channel", "m", "n_eq", "del"]].rename(
        columns={"job_id": "baseline_job_id", "n_eq": "baseline_n_eq", "del": "baseline_del"}
    )
    paired_dels = pairs.merge(dels[["job_id", "channel", "m", "n_eq", "del"]], on="job_id").merge(
        baseline_dels, on=["baseline_job_id", "channel", "m"]
    )
    for key, group in paired_dels.groupby(["m", *summary_keys], sort=True, dropna=False):
        where = key_dict(["m", *summary_keys], key)
        m = float(where.pop("m"))
        row = _figure_row({**where, "m": m}, DEL_METRIC, group["baseline_del"], group["del"], None)
        row["baseline"] = pooled_damage_equivalent_load(
            group["baseline_del"].to_numpy(float), group["baseline_n_eq"].to_numpy(float), m
        )
        row["value"] = pooled_damage_equivalent_load(group["del"].to_numpy(float), group["n_eq"].to_numpy(float), m)
        rows.append(row)
    if not rows:
        return pd.DataFrame(columns=columns)
    table = pd.DataFrame(rows)
    table["m"] = table["m"].astype(float) if "m" in table else np.nan
    _add_changes(table, threshold)
    table["unit"] = table["channel"].map(lambda channel: units.get(channel, ""))
    table["n_pairs"] = table["n_pairs"].astype(int)
    table["window"] = window
    for column in COMPARISON_FIGURE_COLUMNS:
        if column not in ("metric", "unit", "n_pairs"):
            table[column] = table[column].astype(float)
    return table[columns].sort_values([*summary_keys, "metric", "m"], ignore_index=True, na_position="first")


def _figure_row(where: dict, metric: str, baseline, value, pool) -> dict:
    """One comparison row's pooled figures (``pool`` of each side; None: set by the caller) and its pairs."""
    baseline, value = baseline.to_numpy(float), value.to_numpy(float)
    row = {**where, "metric": metric, "n_pairs": len(baseline), "_pairs": (baseline, value)}
    if pool is not None:
        row["baseline"], row["value"] = float(pool(baseline)), float(pool(value))
    return row


def _add_changes(table: pd.DataFrame, threshold: float) -> None:
    """The relative and absolute changes of the pooled figures and the paired statistics, in place.

    The near-zero floor of a row is :func:`dlcrunner.post.paired_stats.near_zero_floor` of every
    figure (pooled and per pair, both sides) of its channel and family: the extremes together, the
    DELs of one Wöhler exponent.
    """
    pairs = table.pop("_pairs") if "_pairs" in table else pd.Series([None] * len(table), index=table.index)
    family = np.where(table["metric"] == DEL_METRIC, "del" + table["m"].astype(str), "extreme")
    floors = {}
    for (channel, kind), index in table.groupby([table["channel"], family]).groups.items():
        figures = [table.loc[index, "baseline"].to_numpy(float), table.loc[index, "value"].to_numpy(float)]
        figures += [np.concatenate(pair) for pair in pairs.loc[index] if isinstance(pair, tuple)]
        floors[(channel, kind)] = near_zero_floor(np.concatenate(figures))
    floor = np.array([floors[(channel, kind)] for channel, kind in zip(table["channel"], family, strict=True)])
    baseline, value = table["baseline"].to_numpy(float), table["value"].to_numpy(float)
    meaningful = (np.abs(baseline) >= floor) & (baseline != 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        table["relative_change"] = np.where(meaningful, value / baseline - 1.0, np.nan)
    table["absolute_change"] = value - baseline
    table["near_zero_floor"] = floor
    paired = [
        paired_changes(*pair, floor=row_floor, threshold=threshold) if isinstance(pair, tuple) else {}
        for pair, row_floor in zip(pairs, floor, strict=True)
    ]
    for column in PAIRED_COLUMNS:
        table[column] = [figures.get(column, np.nan) for figures in paired]


def _paired_extremes(
    paired_stats: pd.DataFrame,
    side_job: str,
    stats: pd.DataFrame,
    attributes: pd.DataFrame,
    jobs: pd.DataFrame,
    extremes: pd.DataFrame | None,
) -> pd.DataFrame:
    """Governing design extremes of one side (``side_job``: "job_id" or "baseline_job_id") per group;
    ``attributes`` the done jobs' :func:`dlcrunner.post.variants.job_attributes` columns."""
    variants = variant_columns(jobs)
    side = paired_stats[["group", "channel", side_job]].rename(columns={side_job: "job_id"})
    side = side.merge(attributes, on="job_id")
    if extremes is None:
        side = side.merge(stats[["job_id", "channel", "unit", "min", "max"]], on=["job_id", "channel"])
        characteristic = characteristic_extremes_by(side, ["group", "channel", *variants])
    else:
        cases = side[["group", "channel", *variants]].drop_duplicates()
        characteristic = cases.merge(
            extremes[["channel", *variants, "design_max", "design_min"]], on=["channel", *variants]
        )
    grouped = characteristic.groupby("group")
    return pd.DataFrame({"design_max": grouped["design_max"].max(), "design_min": grouped["design_min"].min()})
