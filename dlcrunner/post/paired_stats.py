"""Paired changes of a support setting against its baseline over the seeds: mean, interval, share.

A support job and its baseline job see the identical wind and event (same seed), so the change of a
figure between them is the support's effect with the turbulence largely cancelled. Over the ``n``
pairs of a wind speed and setting, the changes ``c_i`` are a sample whose mean is the support's
expected effect; its confidence interval says how far the seeds leave it open.

Relative changes mean something only where the baseline figure is not near zero: a DEL of 1e-9 kNm
(a rigid drivetrain's shaft torque at constant rated torque) turns any change into a percentage of
many digits. As in the envelope check (``dlc check --floor``), a figure is near zero when its
magnitude is below a share (:data:`RELATIVE_FLOOR_SHARE`) of its channel's scale, the largest
magnitude of the same family of figures (extremes, or DELs of one Wöhler exponent) of the channel;
such a figure gets its absolute change in the channel's unit only.
"""

from __future__ import annotations

import numpy as np
from scipy import special

from dlcrunner.results import NEAR_ZERO_SHARE as RELATIVE_FLOOR_SHARE
from dlcrunner.results import PAIRED_COLUMNS
from dlcrunner.results import PAIRED_CONFIDENCE as CONFIDENCE
from dlcrunner.results import PAIRED_THRESHOLD as CHANGE_THRESHOLD


def t_interval(values, confidence: float = CONFIDENCE) -> tuple[float, float, float]:
    """Mean of a sample and its two-sided Student-t confidence interval.

    Parameters
    ----------
    values : array_like
        The sample, e.g. the paired changes of the seeds [any unit].
    confidence : float
        Two-sided confidence level, 0 < confidence < 1 [-].

    Returns
    -------
    tuple of float
        ``(mean, low, high)`` [unit of ``values``]; the interval is NaN for fewer than two values, the
        mean NaN for none.

    Notes
    -----
    ``mean ± t_{(1+confidence)/2, n−1} · s / sqrt(n)`` with the sample standard deviation
    ``s = sqrt(Σ (x_i − mean)² / (n − 1))``: the interval of the mean of a normal sample with unknown
    variance (Student 1908; e.g. Montgomery & Runger, *Applied Statistics and Probability for
    Engineers*, 6th ed., Sec. 8.2). With 6 seeds and 90 %, ``t = 2.015``.
    """
    values = np.asarray(values, dtype=float).ravel()
    if values.size == 0:
        return np.nan, np.nan, np.nan
    mean = float(np.mean(values))
    if values.size < 2:
        return mean, np.nan, np.nan
    # Student's t quantile: special.stdtrit is what scipy.stats.t.ppf calls (the same bits), without the
    # 40 MB that importing scipy.stats adds to the dlc process
    half = float(special.stdtrit(values.size - 1, 0.5 + 0.5 * confidence)) * float(np.std(values, ddof=1))
    half /= np.sqrt(values.size)
    return mean, mean - half, mean + half


def paired_changes(
    baseline, value, floor: float, threshold: float = CHANGE_THRESHOLD, confidence: float = CONFIDENCE
) -> dict[str, float]:
    """The paired statistics of one figure over the seeds: relative and absolute mean change, interval, share.

    Parameters
    ----------
    baseline, value : array_like
        The figure of each baseline job and of its paired support job (same seed), one per pair
        [channel unit].
    floor : float
        Near-zero floor of the figure's channel, ``RELATIVE_FLOOR_SHARE`` × its scale (:func:`near_zero_floor`)
        [channel unit].
    threshold : float
        Relative change above which a pair counts in the share [-].
    confidence : float
        Confidence level of the intervals [-].

    Returns
    -------
    dict
        :data:`PAIRED_COLUMNS`: ``paired_mean_change`` with ``paired_ci_low`` / ``paired_ci_high`` [-]
        (NaN when any pair's baseline is below ``floor``), ``paired_mean_increment`` with its interval
        [channel unit], the 90th percentiles ``paired_p90_change`` [-] (NaN below the floor) and
        ``paired_p90_increment`` [channel unit] (the spread of the seeds, e.g. over event times drawn
        against the turbulence), ``share_above_threshold`` [-].

    Notes
    -----
    Per pair ``i`` the increment ``d_i = v_i − b_i`` and the relative change ``r_i = v_i / b_i − 1``
    (for negative figures a positive ``r_i`` is further from zero, as ``relative_change``); the means
    and intervals are :func:`t_interval` of ``r_i`` and of ``d_i``. A pair counts in the share when
    ``d_i / b_i > threshold`` for ``|b_i| >= floor``, else when ``d_i > threshold · floor`` (a near-zero
    baseline is measured against the floor, as the envelope check's absolute tolerance).
    """
    baseline = np.asarray(baseline, dtype=float)
    value = np.asarray(value, dtype=float)
    keep = np.isfinite(baseline) & np.isfinite(value)
    baseline, value = baseline[keep], value[keep]
    increment = value - baseline
    above = np.abs(baseline) >= floor
    if baseline.size and above.all() and (baseline != 0.0).all():
        changes = value / baseline - 1.0
        relative, p90 = t_interval(changes, confidence), percentile_90(changes)
    else:
        relative, p90 = (np.nan, np.nan, np.nan), np.nan
    absolute = t_interval(increment, confidence)
    with np.errstate(divide="ignore", invalid="ignore"):
        normalised = np.where(above & (baseline != 0.0), increment / baseline, increment / max(floor, 1e-300))
    share = float(np.mean(normalised > threshold)) if baseline.size else np.nan
    figures = (*relative, *absolute, p90, percentile_90(increment), share)
    return dict(zip(PAIRED_COLUMNS, figures, strict=True))


def percentile_90(values) -> float:
    """90th percentile of a sample, linear between order statistics (numpy's default); NaN for none [unit]."""
    values = np.asarray(values, dtype=float)
    return float(np.percentile(values, 90.0)) if values.size else np.nan


def near_zero_floor(magnitudes) -> float:
    """The near-zero floor of a family of figures of one channel [channel unit].

    Parameters
    ----------
    magnitudes : array_like
        Every baseline and variant figure of the family (extremes, or the DELs of one exponent) of
        the channel [channel unit].

    Returns
    -------
    float
        ``RELATIVE_FLOOR_SHARE · max |figure|`` [channel unit] (0 for no finite figure).
    """
    magnitudes = np.abs(np.asarray(magnitudes, dtype=float))
    magnitudes = magnitudes[np.isfinite(magnitudes)]
    return RELATIVE_FLOOR_SHARE * float(magnitudes.max()) if magnitudes.size else 0.0
