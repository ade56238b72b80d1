"""Compare the Parquet result files of two campaign folders, column by column.

Usage::

    python tools/compare_results.py BEFORE_DIR AFTER_DIR [--rtol 1e-12]

For every ``*.parquet`` file of BEFORE_DIR (and the representative event windows under
``representative/``) it prints whether AFTER_DIR's file is bit-identical, else the largest
relative difference of each numeric column (``|a − b| / max(|a|, |b|)``, NaN equal to NaN) and
whether non-numeric columns are equal. ``jobs.parquet``'s ``wall_time`` is a measurement and is
skipped. Exit status 0 when every file is within ``--rtol``, 1 otherwise.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import pandas as pd

SKIPPED_COLUMNS = {"jobs.parquet": {"wall_time"}}


def column_difference(a: pd.Series, b: pd.Series) -> float:
    """Largest relative difference of two numeric columns (0 when equal, inf when NaN patterns differ)."""
    x = a.to_numpy(dtype=float)
    y = b.to_numpy(dtype=float)
    if not np.array_equal(np.isnan(x), np.isnan(y)):
        return float("inf")
    valid = ~np.isnan(x)
    x, y = x[valid], y[valid]
    scale = np.maximum(np.abs(x), np.abs(y))
    with np.errstate(invalid="ignore", divide="ignore"):
        relative = np.where(scale > 0.0, np.abs(x - y) / scale, 0.0)
    return float(relative.max()) if relative.size else 0.0


def compare_file(before: Path, after: Path, skipped: set[str]) -> tuple[str, float]:
    """(verdict text, worst relative difference) of one pair of Parquet files."""
    if not after.exists():
        return "missing", float("inf")
    a = pd.read_parquet(before).drop(columns=list(skipped), errors="ignore")
    b = pd.read_parquet(after).drop(columns=list(skipped), errors="ignore")
    if list(a.columns) != list(b.columns) or len(a) != len(b):
        return f"shape differs: {a.shape} vs {b.shape}", float("inf")
    if a.equals(b):
        return "bit-identical", 0.0
    worst, details = 0.0, []
    for column in a.columns:
        if pd.api.types.is_numeric_dtype(a[column]) and pd.api.types.is_numeric_dtype(b[column]):
            difference = column_difference(a[column], b[column])
        else:
            difference = 0.0 if a[column].equals(b[column]) else float("inf")
        if difference > 0.0:
            details.append(f"{column} {difference:.1e}")
        worst = max(worst, difference)
    return "max rel. diff " + ", ".join(details), worst


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("before", type=Path)
    parser.add_argument("after", type=Path)
    parser.add_argument("--rtol", type=float, default=1e-12)
    options = parser.parse_args(argv)
    files = sorted(options.before.glob("*.parquet")) + sorted(options.before.glob("representative/*.parquet"))
    if not files:
        print(f"no Parquet files in {options.before}", file=sys.stderr)
        return 2
    worst = 0.0
    for path in files:
        relative = path.relative_to(options.before)
        verdict, difference = compare_file(path, options.after / relative, SKIPPED_COLUMNS.get(path.name, set()))
        worst = max(worst, difference)
        print(f"{str(relative):<48} {verdict}")
    print(f"worst relative difference {worst:.1e} (tolerance {options.rtol:g})")
    return 0 if worst <= options.rtol else 1


if __name__ == "__main__":
    sys.exit(main())
