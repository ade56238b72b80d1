"""Codecs of the values a part file holds compactly: the float32 samples of a compact series as byte planes,
and levels on an ``np.linspace`` grid rebuilt from their first and last.

Pure functions of arrays (no file is touched here): the worker's writer and the readers of a part
(:mod:`dlcrunner.io.job_parts`, :mod:`dlcrunner.campaign.part_columns`) and the reductions that make or read
the same values (:mod:`dlcrunner.post.markov`'s class edges, :mod:`dlcrunner.post.paired_kpi`'s series) share
them, so the part's bits and the reductions' are the same by construction. Moved here from ``post``
unchanged, so that ``io`` imports nothing of ``post``.
"""

from __future__ import annotations

import base64

import numpy as np


def class_edges(lows: np.ndarray, highs: np.ndarray, n_edges: int) -> np.ndarray:
    """``np.linspace(low, high, n_edges)`` of each row at once, bit for bit, one row per (low, high).

    ``np.linspace`` of arrays evaluates ``start + i · (stop − start)/(n − 1)`` per element as it does for
    scalars, unless any step is zero, when it switches every row to ``(i/(n − 1)) · delta``; the rows
    with a zero step are therefore made apart, so each row is what :func:`dlcrunner.post.markov.cell_edges`
    makes: those of no span (``delta = 0``, a constant channel: ``start + 0`` then ``stop``) at once, others
    one at a time.

    Parameters
    ----------
    lows, highs : numpy.ndarray
        The first and last edge of each row [channel unit].
    n_edges : int
        Edges per row [-].

    Returns
    -------
    numpy.ndarray
        ``(len(lows), n_edges)`` edges [channel unit].
    """
    lows, highs = np.asarray(lows, dtype=float), np.asarray(highs, dtype=float)
    edges = np.empty((lows.size, n_edges))
    delta = highs - lows
    zero = delta / max(n_edges - 1, 1) == 0.0
    if (~zero).any():
        edges[~zero] = np.linspace(lows[~zero], highs[~zero], n_edges, axis=1)
    span = zero & (delta == 0.0)  # no span (a constant channel): np.linspace gives start + (i/(n-1))·0, then stop
    if span.any() and n_edges > 1:
        edges[span] = lows[span, None] + np.zeros(n_edges)
        edges[span, -1] = highs[span]
    elif span.any():
        edges[span] = np.linspace(lows[span], highs[span], n_edges, axis=1)
    for row in np.flatnonzero(zero & ~span):  # a step below the smallest float of a non-zero span
        edges[row] = np.linspace(lows[row], highs[row], n_edges)
    return edges


def byte_planes(text: str) -> bytes:
    """The float32 samples of a compact series' channel (base64 ``text``) as byte planes.

    Parameters
    ----------
    text : str
        Base64 of the little-endian float32 samples [-].

    Returns
    -------
    bytes
        The samples' first bytes, then their second, third and fourth bytes (a byte shuffle, as Parquet's
        ``BYTE_STREAM_SPLIT``): the same bytes reordered, which zstd compresses by about a third more
        than the samples in order, and a quarter fewer than the base64 text [-].

    Notes
    -----
    Sample ``k``'s byte ``j`` is at ``j · n + k`` of ``n`` samples; :func:`series_samples` puts it back.
    """
    samples = np.frombuffer(base64.b64decode(text), dtype=np.uint8)
    return samples.reshape(-1, 4).T.tobytes()


def series_samples(value: str | bytes) -> np.ndarray:
    """The float32 samples [channel unit] of a compact channel: base64 text, or :func:`byte_planes` bytes."""
    if isinstance(value, str):
        return np.frombuffer(base64.b64decode(value), dtype="<f4")
    planes = np.frombuffer(value, dtype=np.uint8).reshape(4, -1)
    return np.ascontiguousarray(planes.T).view("<f4").ravel()


def series_text(value: bytes) -> str:
    """The base64 text of a compact series' channel from its :func:`byte_planes` bytes [-]."""
    return base64.b64encode(series_samples(value).tobytes()).decode("ascii")


COUNT_DIVISORS = 8
"""Sample counts tried for the last value of a load-duration row when its time step is looked for
(:func:`sample_counts`): the samples at or above the top level, one when the maximum is unique [-]."""


def sample_counts(times) -> tuple[np.ndarray, float] | None:
    """A load-duration row's times as whole sample counts and one time step, when they give its bits back.

    Parameters
    ----------
    times : array_like
        Time at or above each level, ``samples · time_step`` (:func:`dlcrunner.post.ldd.load_duration`) [s].

    Returns
    -------
    (numpy.ndarray of int64, float) or None
        ``counts`` [-] and ``step`` [s] with ``times_of(counts, step)`` equal to ``times`` bit for bit;
        None when no step tried does (the row is then kept as it is).

    Notes
    -----
    The step is not stored with the reductions; it is looked for as ``times[-1] / c`` for ``c`` = 1 …
    :data:`COUNT_DIVISORS` (the last level is the maximum, reached by few samples), the counts are
    ``rint(times / step)``, and the pair is kept only when ``counts · step`` (float64) is every value's bits.
    So a step that only nearly fits, or times that are not multiples of one step, keep the row whole.
    """
    times = np.asarray(times, dtype=float)
    if times.size == 0 or not np.all(np.isfinite(times)) or not times[-1] > 0.0:
        return None
    for divisor in range(1, COUNT_DIVISORS + 1):
        step = float(times[-1] / divisor)
        counts = np.rint(times / step)
        if not np.all((counts >= 0) & (counts < 2**53)):
            return None
        counts = counts.astype(np.int64)
        if np.array_equal(times_of(counts, step).view(np.int64), times.view(np.int64)):
            return counts, step
    return None


def times_of(counts, step) -> np.ndarray:
    """``counts · step`` in float64, what :func:`dlcrunner.post.ldd.load_duration` computes [s].

    Parameters
    ----------
    counts : array_like of int
        Samples at or above each level [-].
    step : float or array_like
        The time step (one per count, or one for all) [s].
    """
    return np.asarray(counts, dtype=np.int64).astype(float) * step
