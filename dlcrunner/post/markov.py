"""Rainflow Markov matrices: the counted cycles of a signal binned by range and mean, or by from and to.

A Markov matrix keeps what a DEL throws away: which ranges occur at which mean load (the input of a
mean-stress correction, a Goodman diagram or a gearbox's load spectrum), or from which level to which
level each cycle goes. The cycles are those of :func:`dlcrunner.post.fatigue.rainflow_cycles` (exact
turning points, the residue as half cycles), so the counts of a matrix add up to the cycles behind the
DEL of the same signal.

Bins: ``n_bins`` equal classes per axis. Range–mean: ranges from 0 to the largest range, means from the
smallest to the largest cycle mean. From–to: both axes from the smallest to the largest reversal. A
value on an inner edge belongs to the class above it, the largest value to the last class. Only the
cells that hold cycles are returned (a sparse, long table), each with its class edges.

References
----------
ASTM E1049-85 (reapproved 2017), *Standard Practices for Cycle Counting in Fatigue Analysis*, §5.4.4.
IEC 61400-4:2012, *Wind turbines — Part 4: Design requirements for wind turbine gearboxes*, §6.3
(load spectra: Markov matrices and load-revolution distributions).
"""

from __future__ import annotations

import numpy as np

from dlcrunner.post.fatigue import rainflow_cycles

MARKOV_KINDS = ("range_mean", "from_to")
"""The two matrices: cycles by (range, mean) or by (from, to) [-]."""

MARKOV_AXES = {"range_mean": ("range", "mean"), "from_to": ("from", "to")}
"""The two axes of each matrix, the start of their ``_low``/``_high`` edge columns [-]."""


def class_index(values: np.ndarray, low: float, high: float, n_bins: int) -> np.ndarray:
    """Class of each value among ``n_bins`` equal classes from ``low`` to ``high``.

    Parameters
    ----------
    values : numpy.ndarray
        Values inside [low, high] [unit of the values].
    low, high : float
        Edges of the first and the last class [unit of the values].
    n_bins : int
        Number of classes [-].

    Returns
    -------
    numpy.ndarray of int
        ``floor((v − low) / Δ)`` with ``Δ = (high − low) / n_bins``, the largest value in the last
        class; all 0 when ``high == low`` [-].
    """
    if high <= low:
        return np.zeros(values.shape, dtype=int)
    width = (high - low) / n_bins
    return np.clip(np.floor((values - low) / width).astype(int), 0, n_bins - 1)


def markov_cells(values, n_bins: int = 32, kind: str = "range_mean") -> dict:
    """The non-empty cells of a signal's rainflow Markov matrix, by class index (compact, for job records).

    Parameters
    ----------
    values : array_like
        Channel samples, finite [channel unit].
    n_bins : int
        Classes per axis [-].
    kind : str
        ``"range_mean"`` or ``"from_to"`` (:data:`MARKOV_KINDS`) [-].

    Returns
    -------
    dict
        ``spans``: low and high edge of the first and of the second axis [channel unit]; ``first``,
        ``second``: class indices of each non-empty cell (row-major order) [-]; ``cycles``: the
        cycles in it (full cycles count 1, half cycles 0.5) [-]; ``n_bins`` [-]. Empty lists for a
        constant signal.

    Notes
    -----
    With the cycles ``(s_k, e_k, n_k)`` of :func:`dlcrunner.post.fatigue.rainflow_cycles`:
    range ``|e_k − s_k|``, mean ``(s_k + e_k) / 2``; the cell (i, j) holds ``Σ n_k`` over the cycles
    whose first coordinate is in class i and whose second is in class j (:func:`class_index`).
    """
    if kind not in MARKOV_KINDS:
        raise ValueError(f"unknown Markov matrix {kind!r}; allowed: {', '.join(MARKOV_KINDS)}")
    if int(n_bins) < 1:
        raise ValueError(f"n_bins must be >= 1, got {n_bins}")
    n_bins = int(n_bins)
    start, end, counts = rainflow_cycles(values)
    if counts.size == 0:
        return {"spans": [0.0, 0.0, 0.0, 0.0], "first": [], "second": [], "cycles": [], "n_bins": n_bins}
    if kind == "range_mean":
        first, second = np.abs(end - start), 0.5 * (start + end)
        first_span, second_span = (0.0, float(first.max())), (float(second.min()), float(second.max()))
    else:
        first, second = start, end
        first_span = second_span = (float(min(start.min(), end.min())), float(max(start.max(), end.max())))
    cells = np.zeros((n_bins, n_bins))
    np.add.at(cells, (class_index(first, *first_span, n_bins), class_index(second, *second_span, n_bins)), counts)
    rows, cols = np.nonzero(cells)
    return {
        "spans": [*first_span, *second_span],
        "first": rows.tolist(),
        "second": cols.tolist(),
        "cycles": cells[rows, cols].tolist(),
        "n_bins": n_bins,
    }


def cell_edges(cells: dict, kind: str = "range_mean") -> dict[str, np.ndarray]:
    """Class edges and cycles of the cells of :func:`markov_cells`, the columns of a Markov table.

    Parameters
    ----------
    cells : dict
        The compact cells (``spans``, ``first``, ``second``, ``cycles``, ``n_bins``) [channel unit, -].
    kind : str
        ``"range_mean"`` or ``"from_to"`` [-].

    Returns
    -------
    dict of numpy.ndarray
        ``<a>_low``, ``<a>_high``, ``<b>_low``, ``<b>_high`` [channel unit] for the axes ``a, b`` of
        :data:`MARKOV_AXES` and ``cycles`` [-], one entry per cell.
    """
    first_name, second_name = MARKOV_AXES[kind]
    n_bins = int(cells["n_bins"])
    low1, high1, low2, high2 = cells["spans"]
    first_edges = np.linspace(low1, high1, n_bins + 1)
    second_edges = np.linspace(low2, high2, n_bins + 1)
    rows, cols = np.asarray(cells["first"], dtype=int), np.asarray(cells["second"], dtype=int)
    return {
        f"{first_name}_low": first_edges[rows],
        f"{first_name}_high": first_edges[rows + 1],
        f"{second_name}_low": second_edges[cols],
        f"{second_name}_high": second_edges[cols + 1],
        "cycles": np.asarray(cells["cycles"], dtype=float),
    }


def class_edges(lows: np.ndarray, highs: np.ndarray, n_edges: int) -> np.ndarray:
    """``np.linspace(low, high, n_edges)`` of each row at once, bit for bit, one row per (low, high).

    ``np.linspace`` of arrays evaluates ``start + i · (stop − start)/(n − 1)`` per element as it does for
    scalars, unless any step is zero, when it switches every row to ``(i/(n − 1)) · delta``; the rows
    with a zero step are therefore made apart, so each row is what :func:`cell_edges` makes: those of no
    span (``delta = 0``, a constant channel: ``start + 0`` then ``stop``) at once, others one at a time.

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


def batch_cell_edges(cells: dict, kind: str = "range_mean") -> dict[str, np.ndarray]:
    """:func:`cell_edges` of many channel rows' cells at once, one after the other, bit for bit.

    Parameters
    ----------
    cells : dict
        ``spans`` ``(n_rows, 4)``, ``n_bins`` ``(n_rows,)``; ``first``, ``second``, ``cycles`` of every
        row's cells one after the other and ``parents``, the row of each cell [channel unit, -].
    kind : str
        ``"range_mean"`` or ``"from_to"`` [-].

    Returns
    -------
    dict of numpy.ndarray
        The columns of :func:`cell_edges`, the rows' cells one after the other [channel unit, -].

    Notes
    -----
    The class edges of a row with ``n`` bins are ``linspace(low, high, n + 1)`` of each axis
    (:func:`class_edges`); a cell in classes ``(i, j)`` has the edges ``i``, ``i + 1`` and ``j``, ``j + 1``.
    """
    first_name, second_name = MARKOV_AXES[kind]
    spans = np.asarray(cells["spans"], dtype=float).reshape(-1, 4)
    n_bins = np.asarray(cells["n_bins"], dtype=int)
    first, second = np.asarray(cells["first"], dtype=int), np.asarray(cells["second"], dtype=int)
    parents = np.asarray(cells["parents"], dtype=int)
    columns = [f"{first_name}_low", f"{first_name}_high", f"{second_name}_low", f"{second_name}_high"]
    out = {name: np.empty(parents.size) for name in columns}
    for bins in np.unique(n_bins):
        rows = np.flatnonzero(n_bins == bins)
        local = np.zeros(n_bins.size, dtype=int)
        local[rows] = np.arange(rows.size)
        mask = n_bins[parents] == bins
        at = local[parents[mask]]
        for axis, (index, low, high) in enumerate(((first, 0, 1), (second, 2, 3))):
            edges = class_edges(spans[rows, low], spans[rows, high], int(bins) + 1)
            out[columns[2 * axis]][mask] = edges[at, index[mask]]
            out[columns[2 * axis + 1]][mask] = edges[at, index[mask] + 1]
    out["cycles"] = np.asarray(cells["cycles"], dtype=float)
    return out


def markov_matrix(values, n_bins: int = 32, kind: str = "range_mean") -> dict[str, np.ndarray]:
    """Rainflow Markov matrix of one signal, as the list of its non-empty cells with their class edges.

    Parameters
    ----------
    values, n_bins, kind
        As :func:`markov_cells` [channel unit, -, -].

    Returns
    -------
    dict of numpy.ndarray
        The columns of :func:`cell_edges` for :func:`markov_cells` [channel unit, -].
    """
    return cell_edges(markov_cells(values, n_bins, kind), kind)
