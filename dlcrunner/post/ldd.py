"""Load-duration distribution (LDD) of one channel: how long a load is reached or exceeded.

:func:`load_duration` is one record's distribution; :func:`summed_load_duration` adds those of
several records (the seeds of a variant) and :func:`level_at_share` reads a level off a distribution.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

SUMMED_LDD_LEVELS = 200
"""Levels of a summed load-duration distribution (several jobs, e.g. the seeds of a variant) [-]."""


def load_duration(values, time_step: float, n_levels: int = 50) -> tuple[np.ndarray, np.ndarray]:
    """Time spent at or above each of ``n_levels`` evenly spaced load levels.

    Parameters
    ----------
    values : array_like
        Channel samples, uniformly spaced in time [channel unit].
    time_step : float
        Time between samples [s].
    n_levels : int
        Number of levels, evenly spaced from the minimum to the maximum of ``values`` [-].

    Returns
    -------
    levels : numpy.ndarray
        ``n_levels`` load levels, ``levels[0] = min(values)``, ``levels[-1] = max(values)``
        [channel unit].
    duration : numpy.ndarray
        Time the signal is at or above each level [s].

    Raises
    ------
    ValueError
        If ``values`` is empty, ``time_step <= 0`` or ``n_levels < 2``.

    Notes
    -----
    Sample-counting convention: each sample stands for one ``time_step`` of the record, so a
    record of ``N`` samples lasts ``N · time_step`` and

    ``duration[i] = time_step · #{ k : values[k] >= levels[i] }``.

    Hence ``duration[0] = N · time_step`` (the whole record) and ``duration[-1]`` is the time of the
    samples equal to the maximum (one sample's time, ``time_step``, when the maximum is unique). The
    counting error against the continuous signal is at most one ``time_step`` per crossing of the
    level. For a constant signal every level equals the value and every duration is the whole record.
    """
    values = np.asarray(values, dtype=float).ravel()
    if values.size == 0:
        raise ValueError("load_duration needs at least one sample")
    if not time_step > 0.0:
        raise ValueError(f"time_step must be > 0, got {time_step}")
    if n_levels < 2:
        raise ValueError(f"n_levels must be >= 2, got {n_levels}")
    levels = np.linspace(values.min(), values.max(), int(n_levels))
    levels[0], levels[-1] = values.min(), values.max()  # exact end points
    ordered = np.sort(values)
    samples_at_or_above = values.size - np.searchsorted(ordered, levels, side="left")
    return levels, samples_at_or_above * float(time_step)


def summed_load_duration(
    distributions: Sequence[tuple[np.ndarray, np.ndarray]],
    n_levels: int = SUMMED_LDD_LEVELS,
    weights: Sequence[float] | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Sum the load-duration (or load-revolution) distributions of several jobs at common levels.

    Parameters
    ----------
    distributions : sequence of (levels, duration)
        Each job's increasing levels [channel unit] and time (or revolutions) at or above them [s or -].
    n_levels : int
        Common levels, evenly spaced from the smallest to the largest level of all jobs [-].
    weights : sequence of float, optional
        Factor of each job's distribution, e.g. its occurrences in the lifetime; 1 for every job by
        default [-].

    Returns
    -------
    levels : numpy.ndarray
        The common levels [channel unit].
    duration : numpy.ndarray
        Summed (weighted) time or revolutions at or above each level [s or -].

    Notes
    -----
    Each job's distribution is interpolated linearly between its levels; below its smallest level
    it counts its whole record, above its largest level nothing.
    """
    low = min(float(levels[0]) for levels, _ in distributions)
    high = max(float(levels[-1]) for levels, _ in distributions)
    common = np.linspace(low, high, n_levels) if high > low else np.array([low])
    total = np.zeros_like(common)
    weights = np.ones(len(distributions)) if weights is None else np.asarray(weights, dtype=float)
    for (levels, duration), weight in zip(distributions, weights, strict=True):
        total += weight * np.interp(common, levels, duration, left=float(duration[0]), right=0.0)
    return common, total


def level_at_share(levels: np.ndarray, duration: np.ndarray, share: float) -> float | None:
    """Level exceeded ``share`` of the time of a load-duration distribution.

    Parameters
    ----------
    levels : numpy.ndarray
        Increasing levels [channel unit].
    duration : numpy.ndarray
        Time at or above each level, ``duration[0]`` the whole record [s].
    share : float
        Share of the record, e.g. 0.01 for the level exceeded 1 % of the time [-].

    Returns
    -------
    float or None
        The level, interpolated linearly [channel unit]; None for an empty or zero-length record.
    """
    if duration.size == 0 or duration[0] <= 0:
        return None
    target = share * float(duration[0])
    # duration decreases with level: interpolate the level on the reversed, increasing duration
    return float(np.interp(target, duration[::-1], levels[::-1]))


def job_distributions(ldd) -> dict[tuple[str, str], tuple[np.ndarray, np.ndarray]]:
    """Each job's and channel's load-duration distribution of an ``ldd`` (or ``event_ldd``) table.

    Parameters
    ----------
    ldd : pandas.DataFrame
        ``job_id``, ``channel``, ``level`` [channel unit], ``time_at_or_above`` [s]: one row per job and
        channel with both as lists (:data:`dlcrunner.results.LIST_COLUMNS`: ``dlc run`` from 2026-12-25 on), or
        one row per level, a distribution's rows consecutive (the layout of the folders before) [-].

    Returns
    -------
    dict of (str, str) to (numpy.ndarray, numpy.ndarray)
        ``(job_id, channel)`` to its levels [channel unit] and times at or above them [s], in table order [-].
    """
    jobs, channels = ldd["job_id"].to_numpy(object), ldd["channel"].to_numpy(object)
    levels, times = ldd["level"].to_numpy(), ldd["time_at_or_above"].to_numpy()
    if levels.dtype == object:  # lists: a row per distribution
        return {
            (job, channel): (np.asarray(level, dtype=float), np.asarray(time, dtype=float))
            for job, channel, level, time in zip(jobs, channels, levels, times, strict=True)
        }
    positions = ldd.groupby(["job_id", "channel"], sort=False).indices
    levels, times = levels.astype(float), times.astype(float)
    return {key: (levels[index], times[index]) for key, index in positions.items()}
