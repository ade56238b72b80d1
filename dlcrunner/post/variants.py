"""The job table as the campaign's result tables read it: which jobs count, what a variant is.

Input schemas of :mod:`dlcrunner.post.extremes`, :mod:`dlcrunner.post.lifetime_table` and
:mod:`dlcrunner.post.comparison` (one row per job; per job and channel; per job, channel and S-N slope;
the campaign folder's files in :mod:`dlcrunner.results`):

* ``jobs``: job_id, name, dlc, wind_speed [m/s], seed, seed_index, controller, gearbox,
  event_size [pu], analysis ("fatigue" or "ultimate"), psf [-], probability [-],
  events_per_year, duration [s], transient [s], status ("done"/"failed"); optionally ti [-],
  event_time [s] and template-key columns (dotted names such as ``control.inertial.H_wt``, NaN where
  a job does not set the key), as :func:`dlcrunner.campaign.tables.jobs_frame` writes them.
  ``events_per_year`` is either a flag (bool: ``probability`` is then a number of events per year,
  the campaign tables' convention) or the number of events per year itself (numeric: the jobs with
  ``event_size != 0`` are the events);
* ``stats``: job_id, channel, unit, min, max, mean, std [channel unit];
* ``dels``: job_id, channel, m [-], n_eq [-], del [channel unit].

Only jobs with ``status == "done"`` enter any figure. The *variant* of a job is what it simulates
apart from its turbulence realisation: :func:`variant_columns`, i.e. dlc, wind_speed, controller,
gearbox, event_size and, where present, ti, event_time and every template-key column; the seeds of
a variant are pooled.
"""

from __future__ import annotations

import pandas as pd

from dlcrunner.config.case import BASELINE

CASE_COLUMNS = ("dlc", "wind_speed", "controller", "gearbox", "event_size")
"""Variant columns every ``jobs`` frame has."""

OPTIONAL_CASE_COLUMNS = ("ti", "event_time")
"""Variant columns used when present."""

SUMMARY_COLUMNS = ("dlc", "gearbox", "event_size", "controller")
"""Columns of a DLC-level row, over wind speeds (governing extremes), before the template keys."""

COMPARISON_COLUMNS = ("dlc", "wind_speed", "gearbox", "event_size", "controller")
"""Columns of a row of ``comparison.parquet`` before the template keys: one wind speed each, so a
comparison never pools wind speeds whose changes may have opposite signs."""

EVENT_TIME_SPREAD = "event_time_spread"
"""Column of ``jobs`` naming the event-time spread a job's event time was drawn from (text; a fixed
event time's value for the other jobs); present only when some row draws its event times."""

BASELINE_CONTROLLER = BASELINE
"""The reference controller every other controller is compared with (the registry's)."""


def template_key_columns(jobs: pd.DataFrame) -> list[str]:
    """Template-key columns of a ``jobs`` frame: the dotted names (``section.key``), in order.

    Parameters
    ----------
    jobs : pandas.DataFrame
        One row per job [column units].

    Returns
    -------
    list of str
        Column names containing a ``.`` [-].
    """
    return [column for column in jobs.columns if "." in str(column)]


def variant_columns(jobs: pd.DataFrame) -> list[str]:
    """Columns that define what a job simulates apart from its seed.

    Parameters
    ----------
    jobs : pandas.DataFrame
        One row per job [column units].

    Returns
    -------
    list of str
        dlc, wind_speed, controller, gearbox, event_size, then ti and event_time when present
        (``event_time_spread`` in its place when the jobs have it: the seeds of a row whose event
        times are drawn from a spread are one variant), then the template-key columns [-].
    """
    optional = [column for column in OPTIONAL_CASE_COLUMNS if column in jobs.columns]
    if EVENT_TIME_SPREAD in jobs.columns:  # seeds drawn over a spread of event times are one variant
        optional = [EVENT_TIME_SPREAD if column == "event_time" else column for column in optional]
    return [*CASE_COLUMNS, *optional, *template_key_columns(jobs)]


def done_jobs(jobs: pd.DataFrame) -> pd.DataFrame:
    """The rows of ``jobs`` whose ``status`` is ``"done"``, the only ones that enter a figure.

    Parameters
    ----------
    jobs : pandas.DataFrame
        One row per job [column units].
    """
    return jobs[jobs["status"] == "done"]


def job_attributes(jobs: pd.DataFrame) -> list[str]:
    """Columns of ``jobs`` a per-job table is merged with: job_id, name, the variant columns, analysis, psf.

    Parameters
    ----------
    jobs : pandas.DataFrame
        One row per job [column units].
    """
    return ["job_id", "name", *variant_columns(jobs), "analysis", "psf"]


def key_dict(keys, key) -> dict:
    """A ``groupby`` key as ``{column: value}``, for messages and rows.

    Parameters
    ----------
    keys : sequence of str
        The grouping columns [-].
    key : object or tuple
        The group's key, a scalar for a single column [column units].
    """
    return dict(zip(keys, key if isinstance(key, tuple) else (key,), strict=True))
