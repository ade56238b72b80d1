"""Load-envelope regression for CI: freeze the extremes and lifetime DELs, compare a new run.

An envelope is a long table ``kind, channel, key, unit, value``: ``kind`` is ``extreme_max`` or
``extreme_min`` (the design extreme with PSF, per channel and load-case group) or ``lifetime_del``
(per channel, Wöhler exponent and group); ``key`` names the group, e.g.
``dlc=1.2|controller=inertial|event_size=0.08|gearbox=2dof``.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from dlcrunner.results import (  # noqa: F401  (the statuses are the result registry's, named here too)
    ENVELOPE_STATUSES,
    EXTREME_FIGURE_COLUMNS,
    FAILING_STATUSES,
    LIFETIME_FIGURE_COLUMNS,
)

ENVELOPE_COLUMNS = ["kind", "channel", "key", "unit", "value"]
"""Columns of an envelope table."""



def _group_key(frame: pd.DataFrame, columns: list[str]) -> pd.Series:
    if not columns or frame.empty:
        return pd.Series([""] * len(frame), index=frame.index, dtype=object)
    parts = [frame[c].map(lambda v, c=c: f"{c}={v:g}" if isinstance(v, float) else f"{c}={v}") for c in columns]
    key = parts[0]
    for part in parts[1:]:
        key = key + "|" + part
    return key


def _figures(table: pd.DataFrame, kind: str, value: str, figure_columns) -> pd.DataFrame:
    groups = [c for c in table.columns if c not in ("channel", "unit", *figure_columns)]
    return pd.DataFrame(
        {
            "kind": kind,
            "channel": table["channel"].to_numpy(),
            "key": _group_key(table, groups).to_numpy(),
            "unit": table["unit"].to_numpy(),
            "value": table[value].to_numpy(dtype=float),
        }
    )


def campaign_envelope(extremes: pd.DataFrame, lifetime: pd.DataFrame) -> pd.DataFrame:
    """Freeze a campaign's design extremes and lifetime DELs into an envelope table.

    Parameters
    ----------
    extremes : DataFrame
        ``extremes.parquet`` of a campaign: ``design_max``/``design_min`` (with PSF) per channel and group [-].
    lifetime : DataFrame
        ``lifetime.parquet``: ``lifetime_del`` per channel, Wöhler exponent ``m`` and group [-].

    Returns
    -------
    DataFrame
        ``ENVELOPE_COLUMNS``; kinds ``extreme_max``, ``extreme_min``, ``lifetime_del``; the group key
        is built from every column that is not a figure (``EXTREME_FIGURE_COLUMNS``,
        ``LIFETIME_FIGURE_COLUMNS``); figures that are NaN (e.g. a lifetime without enough wind bins)
        are left out.
    """
    parts = [
        _figures(extremes, "extreme_max", "design_max", EXTREME_FIGURE_COLUMNS),
        _figures(extremes, "extreme_min", "design_min", EXTREME_FIGURE_COLUMNS),
        _figures(lifetime, "lifetime_del", "lifetime_del", LIFETIME_FIGURE_COLUMNS),
    ]
    parts = [part for part in parts if len(part)]
    if not parts:
        return pd.DataFrame(columns=ENVELOPE_COLUMNS)
    envelope = pd.concat(parts, ignore_index=True)
    return envelope[envelope["value"].notna()].reset_index(drop=True)[ENVELOPE_COLUMNS]


def compare_envelopes(
    current: pd.DataFrame,
    baseline: pd.DataFrame,
    rtol: float,
    floor: float = 0.0,
    atol: dict[str, float] | None = None,
) -> pd.DataFrame:
    """Compare a new envelope with a frozen one.

    Parameters
    ----------
    current, baseline : DataFrame
        Envelope tables (``ENVELOPE_COLUMNS``) [-].
    rtol : float
        Allowed relative change |value/baseline − 1| [-].
    floor : float
        Absolute floor as a share of the channel's scale in the frozen envelope: the largest |baseline|
        of its extremes (max and min together) for an extreme, of its lifetime DELs for a DEL [-]; 0 for
        none.
    atol : dict of float, optional
        Absolute floor per channel, replacing ``floor``'s for that channel [channel unit].

    Returns
    -------
    DataFrame
        One row per baseline figure and per new one: ``kind, channel, key, unit, baseline, value,
        relative_change, tolerance, status`` with status ``pass`` (within tolerance), ``fail`` (outside
        it), ``missing`` (in the baseline, not computed now; a failure) or ``new`` (not in the
        baseline; informative), sorted worst first.

    Notes
    -----
    A figure passes when ``|value − baseline| <= tolerance = max(rtol |baseline|, floor_abs)``, with
    ``floor_abs = atol[channel]`` when given, else ``floor`` × the channel's scale:
    a figure near zero (a support torque's minimum of −0.07 kNm beside maxima of tens of kNm) is held
    to an absolute change, where a relative one means nothing.
    """
    merged = baseline.merge(
        current, on=["kind", "channel", "key"], how="outer", suffixes=("_baseline", ""), indicator=True
    )
    merged["unit"] = merged["unit"].fillna(merged["unit_baseline"])
    merged = merged.rename(columns={"value_baseline": "baseline"})
    reference = merged["baseline"].to_numpy(dtype=float)
    scale = np.abs(reference)
    family = merged["kind"].astype(str).map(lambda kind: "extreme" if kind.startswith("extreme") else kind)
    channel_scale = pd.Series(scale).groupby([family, merged["channel"]]).transform("max").to_numpy(float)
    absolute = np.nan_to_num(floor * channel_scale)
    for channel, value in (atol or {}).items():
        absolute = np.where(merged["channel"].to_numpy() == channel, float(value), absolute)
    difference = merged["value"].to_numpy(dtype=float) - reference
    with np.errstate(divide="ignore", invalid="ignore"):
        relative = np.where(scale > 0.0, difference / scale, np.where(difference == 0.0, 0.0, np.inf))
    tolerance = np.maximum(rtol * scale, absolute)
    merged["relative_change"] = relative
    merged["tolerance"] = tolerance
    status = np.where(np.abs(difference) <= tolerance, "pass", "fail")
    status = np.where(merged["_merge"] == "left_only", "missing", status)
    status = np.where(merged["_merge"] == "right_only", "new", status)
    merged["status"] = status
    order = np.argsort(-np.nan_to_num(np.abs(relative), nan=np.inf), kind="stable")
    columns = ["kind", "channel", "key", "unit", "baseline", "value", "relative_change", "tolerance", "status"]
    return merged.iloc[order][columns].reset_index(drop=True)


def baseline_figures(comparison: pd.DataFrame) -> int:
    """How many figures of the frozen envelope the comparison checked (every status but ``new``)."""
    return int((comparison["status"] != "new").sum())


def check_failed(comparison: pd.DataFrame) -> bool:
    """Whether any figure is outside tolerance or missing, or the frozen envelope held no figure.

    An empty envelope checks nothing, so it never passes a check: a gate that cannot fail is no gate.
    """
    return baseline_figures(comparison) == 0 or bool(comparison["status"].isin(FAILING_STATUSES).any())


def read_campaign_envelope(outdir) -> pd.DataFrame:
    """The envelope of the campaign in ``outdir`` (:func:`campaign_envelope` of its extremes and lifetime
    tables, read by :func:`dlcrunner.io.campaign.read_result_tables`)."""
    from dlcrunner.io.campaign import read_result_tables

    tables = read_result_tables(outdir, ("extremes", "lifetime"))
    return campaign_envelope(tables["extremes"][0], tables["lifetime"][0])
