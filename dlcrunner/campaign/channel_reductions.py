"""The reductions over all jobs of a campaign, from the aggregation's spool, a run of channels at a time.

The characteristic extremes, the comparison and the lifetime tables need every job's rows of a
channel, and only after the pass over the parts (:mod:`dlcrunner.campaign.aggregate`); they read the
spooled per-job tables (:class:`dlcrunner.io.spool.TableSpool`) back a run of whole channels at a time.
Moved out of :mod:`dlcrunner.campaign.aggregate` unchanged.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence

import pandas as pd

from dlcrunner.campaign.part_columns import CHANNEL_KINDS, LRD_KIND, tables_frame
from dlcrunner.post.comparison import comparison_table, pair_with_baseline
from dlcrunner.post.extremes import characteristic_extremes, done_attributes
from dlcrunner.post.lifetime import wind_class_mean_speed
from dlcrunner.post.lifetime_spectra import lifetime_damage_table, lifetime_lrd_table
from dlcrunner.post.lifetime_table import lifetime_table, weighted_jobs

EVENT_ANALYSES = ("fatigue", "ultimate")
"""Analyses whose events per year enter the lifetime: an event classed ``ultimate`` for its extremes still
does its fatigue damage N times a year; the lifetime's event groups (with the normal production of the same
controller and gearbox) tell what the support costs against the same events without it."""

WEIBULL_SHAPE = 2.0
"""Weibull shape of the lifetimes' wind-speed distribution (Rayleigh, the lifetime tables' default) [-]."""


def channel_reductions(
    job_table: pd.DataFrame, spool, turbine, chunk_rows: int | None = None
) -> dict[str, pd.DataFrame]:
    """The reductions over all jobs of the spooled per-job tables, computed a few channels at a time.

    Every one of them groups by channel first and sorts its groups (``extremes``, ``event_extremes``,
    ``lifetime``, ``lifetime_damage``, ``lifetime_lrd``, ``comparison`` of each window), so it is the
    concatenation, over consecutive runs of channels in sorted order (:func:`channel_chunks`), of the
    same function of each run's rows: the same frame as of all rows at once
    (``tests/campaign/test_channel_reductions.py``), with about ``chunk_rows`` rows in memory at a time.

    Parameters
    ----------
    job_table : pandas.DataFrame
        The ``jobs`` table [column units].
    spool : TableSpool
        The per-job tables of :data:`CHANNEL_KINDS` and :data:`LRD_KIND` under ``(kind, channel)`` [-].
    turbine : Turbine
        The campaign's base turbine, for the fatigue assumptions [-].
    chunk_rows : int, optional
        Spooled rows per run of channels; None: :data:`CHUNK_ROWS` [-].
    """
    lifetime = {
        "mean_speed": wind_class_mean_speed(turbine.fatigue.wind_class),
        "lifetime_years": turbine.fatigue.lifetime_years,
        "combine_with_normal_production": True,
        "event_analyses": EVENT_ANALYSES,
        "shape": WEIBULL_SHAPE,
    }
    cycles = turbine.fatigue.lifetime_equivalent_cycles
    attributes = done_attributes(job_table)  # the same jobs for every run: made once, not per run and window
    pairs = pair_with_baseline(job_table)
    weighting = (lifetime["mean_speed"], lifetime["shape"], lifetime["event_analyses"])
    lifetime["weighted"] = weighted_jobs(job_table, *weighting)  # likewise the lifetimes' job weights

    def reductions(of):
        """The reductions of one channel's frames (``of(kind)``), in the order of their result kinds."""
        extremes = characteristic_extremes(job_table, of("stats"), attributes)
        event_extremes = characteristic_extremes(job_table, of("event_stats"), attributes)
        shared = {"pairs": pairs, "attributes": attributes}
        return {
            "extremes": extremes,
            "event_extremes": event_extremes,
            "lifetime": lifetime_table(job_table, of("del"), lifetime_equivalent_cycles=cycles, **lifetime),
            "lifetime_damage": lifetime_damage_table(job_table, of("damage"), **lifetime),
            "lifetime_lrd": lifetime_lrd_table(job_table, of(LRD_KIND), **lifetime),
            "run": comparison_table(job_table, of("stats"), of("del"), extremes, window="run", **shared),
            "event": comparison_table(
                job_table, of("event_stats"), of("event_del"), event_extremes, window="event", **shared
            ),
        }

    kinds = (*CHANNEL_KINDS, LRD_KIND)
    empty = {kind: tables_frame(kind, []) for kind in kinds}
    parts: dict[str, list[pd.DataFrame]] = {}
    for chunk in channel_chunks(spool, kinds, chunk_rows or CHUNK_ROWS):
        frames = {kind: tables_frame(kind, chunk.pop(kind)) for kind in kinds}  # the Arrow tables freed
        for name, frame in reductions(frames.__getitem__).items():
            parts.setdefault(name, []).append(frame)
    if not parts:  # no channel of any job: the reductions of the empty tables
        parts = {name: [frame] for name, frame in reductions(empty.__getitem__).items()}
    out = {name: _joined(frames) for name, frames in parts.items()}
    comparisons = [out.pop("run"), out.pop("event")]
    out["comparison"] = pd.concat([c for c in comparisons if not c.empty] or comparisons[:1], ignore_index=True)
    return out


CHUNK_ROWS = 100_000
"""Spooled rows (of every kind of :data:`CHANNEL_KINDS` and the LRDs together) the final reductions take
at once, a run of whole channels (:func:`channel_chunks`; a channel is never split): a 100 000-job
campaign of the table rotor has 8.45 million, 44 runs (a channel each). Fewer calls of the reductions
cost less (each merges the job table); fewer rows, less memory. At 100 000 synthetic parts, runs of
1 000 000 rows peaked at 1.35 GB, 450 MB above the pass; of 250 000 rows at 1 053 MB, 215 MB above it;
of 100 000 rows, with Arrow's jemalloc pool (:func:`dlcrunner.campaign.aggregate_batches.use_jemalloc_pool`),
at 922-992 MB. Their CPU there: 20.7 s in runs of 250 000 rows, 23.7 s in runs of 100 000 (best of 2) [-]."""


def channel_chunks(spool, kinds: Sequence[str], chunk_rows: int) -> Iterator[dict[str, list]]:
    """The spooled tables of runs of consecutive channels (sorted), each run about ``chunk_rows`` rows.

    A channel is never split; a run ends at the first channel that takes it to ``chunk_rows`` rows or more.

    Yields
    ------
    dict of list of pyarrow.Table
        Per kind, the run's channels' tables in channel order (those with rows) [-].
    """
    chunk: dict[str, list] = {kind: [] for kind in kinds}
    rows = 0
    for channel in sorted({channel for _, channel in spool.keys()}):
        for kind in kinds:
            table = spool.read((kind, channel))
            if table is not None:
                chunk[kind].append(table)
                rows += table.num_rows
        if rows >= chunk_rows:
            yield chunk
            chunk, rows = {kind: [] for kind in kinds}, 0
    if any(chunk.values()):
        yield chunk


def _joined(frames: list[pd.DataFrame]) -> pd.DataFrame:
    """The channels' frames of one reduction, one after the other (the first when none has rows)."""
    full = [frame for frame in frames if not frame.empty]
    if not full:
        return frames[0]
    return full[0] if len(full) == 1 else pd.concat(full, ignore_index=True)
