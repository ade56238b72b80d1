"""``dlc tune``'s figures of one trial from its paired jobs, its constraints, and the non-dominated set.

A trial is one setting of a support law's parameters run on ``n`` seeds, each support job paired
with the baseline job of the same seed (:func:`dlcrunner.post.comparison.pair_with_baseline`), so the
turbulence cancels. With ``i`` the pairs (support ``s_i``, baseline ``b_i``):

* benefits (larger is better, :data:`dlcrunner.results.TUNE_BENEFITS`): the means over the pairs of
  ``delta_nadir`` [Hz], ``delta_rocof_500ms`` [Hz/s] and ``extra_energy`` (energy to the nadir) [kWh]
  of :mod:`dlcrunner.post.paired_kpi`;
* costs (smaller is better, :data:`dlcrunner.results.TUNE_COSTS`): for the LSS torque and the
  tower-top side moment the mean paired change of the event window's maximum
  ``(1/n) Σ_i (max_w x_{s_i} − max_w x_{b_i})`` [kNm], and the rotor-speed dip
  ``−(1/n) Σ_i min_t (ω_{s_i} − ω_{b_i})`` [rpm];
* constraints (:data:`dlcrunner.results.TUNE_CONSTRAINTS`), each a violation ``g <= 0`` when met:
  ``min_rotor_speed`` ``L − min_i min_t ω_{s_i}``, ``max_torque`` ``max_i max_w T_{s_i} − L``,
  ``max_load_increase`` ``max_c (100/n) Σ_i (max_w x_{s_i} − max_w x_{b_i}) / |max_w x_{b_i}| − L``.

A trial ``a`` dominates ``b`` when it is no worse in every objective and better in one (Deb 2001,
*Multi-Objective Optimization using Evolutionary Algorithms*, Def. 2.5); the Pareto set is the
feasible trials no other feasible trial dominates.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pandas as pd

__all__ = ["COST_CHANNELS", "BENEFIT_FIGURES", "non_dominated", "trial_figures"]

BENEFIT_FIGURES = {"nadir_lift": "delta_nadir", "rocof_500ms": "delta_rocof_500ms", "energy_to_nadir": "extra_energy"}
"""The paired figure of :mod:`dlcrunner.post.paired_kpi` behind each benefit."""

COST_CHANNELS = {"lss_torque_max": "lss_torque", "tower_top_side_moment_max": "tower_top_side_moment"}
"""The channel whose event-window maximum each load cost compares."""


def trial_figures(
    pairs: pd.DataFrame, event_stats: pd.DataFrame, kpi: pd.DataFrame, limits: Mapping[str, float]
) -> dict[str, float]:
    """Benefits, costs and constraint violations of one trial (module documentation).

    Parameters
    ----------
    pairs : pandas.DataFrame
        The trial's rows of ``paired_kpi`` (job_id, baseline_job_id, :data:`PAIRED_KPI_UNITS`) [units there].
    event_stats : pandas.DataFrame
        ``event_stats`` of the jobs (job_id, channel, max) [channel unit].
    kpi : pandas.DataFrame
        ``kpi`` of the jobs (job_id, min_rotor_speed) [rpm].
    limits : mapping
        Constraint name → limit, of :data:`TUNE_CONSTRAINTS` [its unit].

    Returns
    -------
    dict
        ``benefit.<name>``, ``cost.<name>`` and ``constraint.<name>`` (only the limited ones) [their units].
    """
    if pairs.empty:
        raise ValueError("the trial has no support job paired with a baseline job")
    maxima = event_stats.set_index(["job_id", "channel"])["max"]
    figures = {f"benefit.{name}": float(pairs[column].mean()) for name, column in BENEFIT_FIGURES.items()}
    increases = {}
    for name, channel in COST_CHANNELS.items():
        own = maxima.loc[list(zip(pairs["job_id"], [channel] * len(pairs), strict=True))].to_numpy(float)
        base = maxima.loc[list(zip(pairs["baseline_job_id"], [channel] * len(pairs), strict=True))].to_numpy(float)
        figures[f"cost.{name}"] = float(np.mean(own - base))
        increases[name] = float(np.mean((own - base) / np.abs(base)) * 100.0)
    figures["cost.rotor_speed_dip"] = float(-pairs["rotor_speed_dip"].mean())
    if "min_rotor_speed" in limits:
        lowest = kpi.set_index("job_id").loc[list(pairs["job_id"]), "min_rotor_speed"].min()
        figures["constraint.min_rotor_speed"] = float(limits["min_rotor_speed"] - lowest)
    if "max_torque" in limits:
        torque = maxima.loc[list(zip(pairs["job_id"], ["lss_torque"] * len(pairs), strict=True))].max()
        figures["constraint.max_torque"] = float(torque - limits["max_torque"])
    if "max_load_increase" in limits:
        figures["constraint.max_load_increase"] = float(max(increases.values()) - limits["max_load_increase"])
    return figures


def non_dominated(benefits: np.ndarray, costs: np.ndarray) -> np.ndarray:
    """Which rows no other row dominates (benefits maximised, costs minimised).

    Parameters
    ----------
    benefits : ndarray, shape (n, p)
        Larger is better [their units].
    costs : ndarray, shape (n, q)
        Smaller is better [their units].

    Returns
    -------
    ndarray of bool, shape (n,)
        True for the rows of the Pareto set; two equal rows are both in it.
    """
    scores = np.hstack([-np.asarray(benefits, dtype=float), np.asarray(costs, dtype=float)])  # all minimised
    keep = np.ones(len(scores), dtype=bool)
    for i, row in enumerate(scores):
        no_worse = np.all(scores <= row, axis=1)
        better = np.any(scores < row, axis=1)
        keep[i] = not np.any(no_worse & better)
    return keep
