"""Rainflow Markov matrices of signals whose cycles are known by hand (ASTM E1049-85's example)."""

import numpy as np
import pytest

from dlcrunner.post.fatigue import rainflow_ranges
from dlcrunner.post.markov import batch_cell_edges, cell_edges, markov_cells, markov_matrix

ASTM = np.array([-2.0, 1.0, -3.0, 5.0, -1.0, 3.0, -4.0, 4.0, -2.0])


def cells(matrix, first, second):
    return {
        (round(low, 9), round(low2, 9)): count
        for low, low2, count in zip(matrix[f"{first}_low"], matrix[f"{second}_low"], matrix["cycles"], strict=True)
    }


def test_range_mean_matrix_of_the_astm_example():
    # ASTM E1049-85 §5.4.4 with the residue as half cycles, (range, mean: count):
    # A-B (3, −0.5: ½), B-C (4, −1: ½), E-F (4, 1: 1), C-D (8, 1: ½), G-H (8, 0: ½), D-G (9, 0.5: ½), H-I (6, 1: ½)
    # 9 classes: ranges 0..9 of width 1 (9 falls in the last class, with 8); means −1..1 of width 2/9
    matrix = markov_matrix(ASTM, n_bins=9, kind="range_mean")
    width = 2.0 / 9.0
    mean_low = {2: -1 + 2 * width, 0: -1.0, 8: -1 + 8 * width, 4: -1 + 4 * width, 6: -1 + 6 * width}
    expected = {
        (3.0, mean_low[2]): 0.5,
        (4.0, mean_low[0]): 0.5,
        (4.0, mean_low[8]): 1.0,
        (8.0, mean_low[8]): 0.5,
        (8.0, mean_low[4]): 0.5,
        (8.0, mean_low[6]): 0.5,
        (6.0, mean_low[8]): 0.5,
    }
    assert cells(matrix, "range", "mean") == pytest.approx({(r, round(m, 9)): n for (r, m), n in expected.items()})
    assert matrix["range_high"].max() == 9.0 and matrix["mean_high"].max() == pytest.approx(1.0)
    assert np.all(matrix["range_high"] - matrix["range_low"] == pytest.approx(1.0))


def test_the_matrix_holds_every_counted_cycle():
    rng = np.random.default_rng(3)
    values = np.cumsum(rng.normal(size=2000))
    _, counts = rainflow_ranges(values)
    for kind in ("range_mean", "from_to"):
        assert markov_matrix(values, 16, kind)["cycles"].sum() == pytest.approx(counts.sum(), rel=1e-12)


def test_from_to_matrix_of_one_excursion():
    # 0 → 2 → 0: the residue, two half cycles 0→2 and 2→0; classes [0, 1) and [1, 2]
    matrix = markov_matrix([0.0, 2.0, 0.0], n_bins=2, kind="from_to")
    assert cells(matrix, "from", "to") == {(0.0, 1.0): 0.5, (1.0, 0.0): 0.5}


def test_a_constant_signal_has_an_empty_matrix():
    assert markov_matrix(np.full(10, 3.0))["cycles"].size == 0


def test_an_unknown_matrix_is_refused():
    with pytest.raises(ValueError, match="range_mean, from_to"):
        markov_matrix(ASTM, kind="mean_range")


def test_the_cells_of_many_rows_at_once_have_the_edges_of_each_row_bit_for_bit():
    rng = np.random.default_rng(7)
    signals = [rng.normal(size=400).cumsum() for _ in range(6)] + [np.full(50, 2.5), np.r_[0.0, 1e-300, 0.0]]
    rows = [markov_cells(values, n_bins, kind) for values in signals for n_bins in (9, 32)
            for kind in ("range_mean",)]  # fmt: skip
    rows.append({**rows[0], "spans": [1.0, 1.0, -2.0, 3.0]})  # a zero span on one axis only
    batch = {
        "spans": np.array([row["spans"] for row in rows]),
        "n_bins": np.array([row["n_bins"] for row in rows]),
        "first": np.concatenate([row["first"] for row in rows]),
        "second": np.concatenate([row["second"] for row in rows]),
        "cycles": np.concatenate([row["cycles"] for row in rows]),
        "parents": np.concatenate([np.full(len(row["cycles"]), index) for index, row in enumerate(rows)]),
    }
    got = batch_cell_edges(batch)
    expected = [cell_edges(row) for row in rows]
    assert sum(len(row["cycles"]) for row in expected) > 100
    for name in got:
        want = np.concatenate([row[name] for row in expected])
        assert got[name].dtype == want.dtype
        assert np.array_equal(got[name].view(np.int64), want.view(np.int64)), name  # the same bits


@pytest.mark.parametrize("n_edges", [1, 2, 3, 50])
def test_class_edges_are_np_linspace_of_each_row_bit_for_bit_zero_spans_and_tiny_steps_included(n_edges):
    from dlcrunner.post.markov import class_edges

    ends = [0.0, -0.0, 1.5, -2.25, 1e-300, 5e-324, -5e-324, 3.0, float(np.nextafter(3.0, 4.0))]
    pairs = [(low, high) for low in ends for high in ends if high >= low]  # constant channels, subnormal steps
    pairs += list(zip(*np.sort(np.random.default_rng(1).normal(size=(2, 200)), axis=0), strict=True))
    lows, highs = np.array([p[0] for p in pairs]), np.array([p[1] for p in pairs])
    expected = np.array([np.linspace(low, high, n_edges) for low, high in pairs])
    assert np.array_equal(class_edges(lows, highs, n_edges).view(np.int64), expected.view(np.int64))
