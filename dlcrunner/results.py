"""The campaign folder's schema: the files ``dlc run`` writes to OUTDIR, their kinds, columns and units.

Every module that writes or reads a campaign folder (:mod:`dlcrunner.campaign`, :mod:`dlcrunner.post`,
:mod:`dlcrunner.io`, :mod:`dlcrunner.report`, the command line) takes the names from here. This module
only names things: it imports nothing of dlcrunner and touches no file.

A campaign folder holds

* ``<kind>.parquet`` for every kind of :data:`RESULT_KINDS` (:func:`result_path`), long format; the
  Parquet metadata of each carries ``channel_units`` (channel → unit), ``kpi_units``
  (:data:`KPI_UNITS`), ``paired_kpi_units`` (:data:`PAIRED_KPI_UNITS`), ``dlcrunner_version`` and the
  command's ``tables``, ``turbine`` and ``overrides``;
* ``jobs/<job_id>.json`` (:data:`JOBS_FOLDER`, :func:`job_record_path`): the small record of every job as
  it finishes (status, fingerprint, error, wall time, the name and SHA-256 of its part file), so an
  interrupted campaign resumes;
* ``parts/<job_id>.arrow.zst`` (:mod:`dlcrunner.io.job_parts`): each finished job's reductions, a one-row
  Arrow IPC file (zstd-compressed) its worker wrote, read by the aggregation; an event job's part also
  carries ``kpi_series``, the
  :data:`KPI_SERIES_CHANNELS` over the event window at :data:`KPI_SERIES_STEP` as float32 base64
  (:func:`dlcrunner.post.paired_kpi.compact_series`), about 8 kB for the default 50 s window, and
  ``load_series``, the :data:`PAIRED_LOAD_CHANNELS` over the same window at the output step (about 14 kB
  a channel at 0.05 s);
* ``representative/<job_id>.parquet`` (:data:`REPRESENTATIVE_FOLDER`, :func:`representative_path`):
  a window around the event of the first seed of each event variant, for the report;
* ``timeseries/<name>_<job_id>.parquet`` (:data:`TIMESERIES_FOLDER`) with ``dlc run --timeseries``;
* ``wind_cache/`` (:data:`WIND_CACHE_FOLDER`): the turbulence boxes the variants of a case share
  (:mod:`dlcrunner.io.wind_cache`), when a job uses a 3-D wind model, unless ``--wind-cache DIR``
  puts them elsewhere or ``--wind-cache-size 0`` keeps none;
* ``.dlcrunner.lock`` (:data:`LOCK_FILE`) while a ``dlc run`` uses the folder: its holder's host, pid
  and start (:mod:`dlcrunner.io.outdir_lock`).

Columns of each kind ("channel unit": the unit of the row's channel):

* ``jobs``: one row per job, the job matrix of :func:`dlcrunner.campaign.tables.jobs_frame` (job_id,
  name, dlc, description, source, wind_speed [m/s], seed, seed_index (1 for the first seed), ti [-],
  event_size [pu], event_time [s], controller, gearbox, duration [s], transient [s], analysis, psf
  [-], probability, events_per_year, turbulence_class and a column per template key, dotted like
  ``control.inertial.H_wt``), then representative (whether the job keeps a series around its event),
  window_start and window_end (absolute bounds of the event window [s], NaN without an event),
  simulated_ti (σ/V of the wind the job simulated [-]: ``ti``, or the NTM of the template's class
  where ``ti`` is NaN), status (``"done"`` or ``"failed"``), error (the reason of a failure, empty when done) and
  wall_time [s];
* ``stats``, ``ldd``, ``del``, ``kpi``: the reductions of each done job, :data:`REDUCTION_COLUMNS`;
* ``lrd``, ``markov``, ``damage`` (:data:`LOAD_SPECTRUM_KINDS`): each done job's load-revolution
  distribution of the shaft torques, range–mean rainflow Markov matrix and S–N damage,
  :data:`REDUCTION_COLUMNS`;
* ``lifetime_damage``, ``lifetime_lrd``: channel, unit, [speed_channel], the lifetime's configuration
  (as ``lifetime``), then :data:`LIFETIME_DAMAGE_FIGURE_COLUMNS` or :data:`LIFETIME_LRD_FIGURE_COLUMNS`;
* ``extremes``: channel, unit, the variant columns (dlc, wind_speed, controller, gearbox, event_size,
  [ti, event_time, template keys]), then :data:`EXTREME_FIGURE_COLUMNS`;
* ``extreme_events``: channel, extreme (``max``/``min``), dlc, job_id, name, time [s] of the governing
  extreme of each channel and DLC, then the concurrent value of every channel at that instant, one
  column per channel [channel unit] (:mod:`dlcrunner.post.extreme_events`);
* ``lifetime``: channel, unit, m, controller, gearbox, event_size, [template keys], then
  :data:`LIFETIME_FIGURE_COLUMNS`;
* ``comparison``: channel, dlc, wind_speed [m/s], gearbox, event_size, controller, [template keys],
  window (``run`` or ``event``), then :data:`COMPARISON_FIGURE_COLUMNS`, one row per wind speed
  (never pooled over wind speeds); its ``metric`` is one of :data:`COMPARISON_METRICS`, with the Wöhler
  exponent ``m`` of a ``del`` row;
* ``paired_kpi``: job_id, baseline_job_id, then :data:`PAIRED_KPI_UNITS`, one row per done support
  event job paired with its same-seed baseline job;
* ``paired_loads``: :data:`PAIRED_LOAD_COLUMNS`, one row per done support event job paired with its
  same-seed baseline job and load channel of :data:`PAIRED_LOAD_CHANNELS`: the largest support − baseline
  over the event window [channel unit], its time after the event [s], the baseline's window mean
  [channel unit] and the peak relative to it [-] (:mod:`dlcrunner.post.paired_loads`);
* ``campbell``: gearbox, wind_speed [m/s], rotor_speed [rpm], mode, frequency [Hz]: the full-system modes
  of the campaign's turbine along its baseline operating curve, one row per gearbox model of the jobs,
  operating point and mode (``dlcrunner.campaign.aggregate.campbell_frame``);
* ``event_stats``, ``event_ldd``, ``event_del`` (:data:`REDUCTION_COLUMNS`) and ``event_extremes`` (the
  columns of ``extremes``): the reductions of the event window of each event job, the window's
  absolute bounds in ``jobs``' window_start and window_end [s] (NaN without an event).
"""

from __future__ import annotations

from pathlib import Path

EVENT_PREFIX = "event_"
"""Start of the kinds reduced over the window around the event (``event_stats``, …) and of a record's keys."""

EVENT_WINDOW_KINDS = ("event_stats", "event_ldd", "event_del", "event_extremes")
"""The kinds of the event window: ``stats``, ``ldd``, ``del`` and ``extremes`` of the window
``[event_time + start, event_time + end]`` of each event job (template section ``[analysis]``)."""

LOAD_SPECTRUM_KINDS = ("lrd", "markov", "damage")
"""The load spectra of each done job's analysed run (not of the event window): the load-revolution
distribution of the shaft torques, the rainflow range–mean Markov matrix of the fatigue channels and
the Miner damage on the template's S–N curves."""

RESULT_KINDS = (
    "jobs",
    "stats",
    "ldd",
    "del",
    *LOAD_SPECTRUM_KINDS,
    "kpi",
    "lifetime",
    "lifetime_damage",
    "lifetime_lrd",
    "extremes",
    "extreme_events",
    "comparison",
    *EVENT_WINDOW_KINDS,
    "paired_kpi",
    "paired_loads",
    "campbell",
)
"""The Parquet tables of a campaign folder, in the order ``dlc run`` writes them (``OUTDIR/<kind>.parquet``)."""

CAMPBELL_HARMONICS = (1, 3, 6)
"""Rotor harmonics (1P, 3P, 6P) a Campbell diagram shows beside the modes [-]."""

WINDOWS = ("run", "event")
"""Values of the ``window`` column of ``comparison.parquet``: the whole analysed run, or the event window."""

RESULT_SUFFIX = ".parquet"
"""Suffix of every result table and kept series."""

JOBS_FOLDER = "jobs"
"""Folder of the job records, ``OUTDIR/jobs/<job_id>.json``."""
PARTS_FOLDER = "parts"
"""Folder of the job part files (each finished job's reductions), ``OUTDIR/parts/<job_id>.arrow.zst``."""
LOCK_FILE = ".dlcrunner.lock"
"""File of ``OUTDIR`` that the running ``dlc run`` holds locked (removed as it ends)."""
WIND_CACHE_FOLDER = "wind_cache"
"""Folder of the shared turbulence boxes, ``OUTDIR/wind_cache/``."""

JOB_RECORD_SUFFIX = ".json"
"""Suffix of a job record."""

REPRESENTATIVE_FOLDER = "representative"
"""Folder of the series kept around the event, ``OUTDIR/representative/<job_id>.parquet``."""

TIMESERIES_FOLDER = "timeseries"
"""Folder of the full series of ``dlc run --timeseries``, ``OUTDIR/timeseries/<name>_<job_id>.parquet``."""

LDD_LEVELS = 50
"""Levels of each job's load-duration distribution in ``ldd.parquet``, evenly spaced from min to max [-]."""

MARKOV_BINS = 32
"""Classes per axis of each job's range–mean Markov matrix in ``markov.parquet`` [-]."""

KPI_UNITS = {
    "frequency_nadir": "Hz",
    "nadir_time": "s",
    "max_rocof": "Hz/s",
    "steady_state_deviation": "Hz",
    "energy_delivered": "MWh",
    "min_rotor_speed": "rpm",
    "recovery_power_dip": "kW",
    "rocof_500ms": "Hz/s",
}
"""The frequency-support figures of :func:`dlcrunner.post.kpi.support_figures` and their units, in the
column order of ``kpi.parquet``."""

PAIRED_KPI_UNITS = {
    "delta_nadir": "Hz",
    "delta_rocof_500ms": "Hz/s",
    "delta_max_rocof": "Hz/s",
    "extra_energy": "kWh",
    "net_extra_energy": "kWh",
    "rotor_speed_dip": "rpm",
    "recovery_dip": "kW",
    "recovery_dip_time": "s",
}
"""The figures of a support job against its same-seed baseline job (:mod:`dlcrunner.post.paired_kpi`) and
their units, in the column order of ``paired_kpi.parquet`` after job_id and baseline_job_id."""

KPI_SERIES_CHANNELS = ("plant_power", "power_electric", "rotor_speed")
"""Channels of the compact event-window series each event job record carries (``kpi_series``) for the
paired figures [MW, kW, rpm]."""

KPI_SERIES_STEP = 0.1
"""Sample step of the compact series: the output decimated to 10 Hz [s]."""

PAIRED_LOAD_CHANNELS = (
    "lss_torque",
    "gen_torque",
    "tower_top_side_moment",
    "tower_top_fa_moment",
    "tower_base_ss_moment",
    "tower_base_fa_moment",
    "thrust",
)
"""Load channels of the event-window series each event job record carries at the output step
(``load_series``) for the support's load pulse (``paired_loads``) [channel units]: the fixed-frame
loads. No blade channel: once the support has slowed the rotor by a fraction of a per cent, the two
runs' azimuths drift apart and a blade's gravity-driven edge moment (±900 kN·m on the WindPACT) gives
a "pulse" of twice its amplitude that is phase, not load (1050 % of its window mean on the demo)."""

PAIRED_LOAD_COLUMNS = (
    "job_id",
    "baseline_job_id",
    "channel",
    "peak_increment",
    "time_of_peak_increment",
    "baseline_window_mean",
    "relative_peak_increment",
)
"""Columns of ``paired_loads.parquet`` (:mod:`dlcrunner.post.paired_loads`)."""

REDUCTION_COLUMNS = {
    "stats": ("job_id", "channel", "unit", "min", "max", "mean", "std"),
    "ldd": ("job_id", "channel", "level", "time_at_or_above"),
    "del": ("job_id", "channel", "m", "n_eq", "del"),
    "lrd": ("job_id", "channel", "speed_channel", "level", "revolutions", "record_time"),
    "markov": ("job_id", "channel", "range_low", "range_high", "mean_low", "mean_high", "cycles"),
    "damage": ("job_id", "channel", "damage", "record_time"),
    "kpi": ("job_id", *KPI_UNITS),
    "event_stats": ("job_id", "channel", "unit", "min", "max", "mean", "std"),
    "event_ldd": ("job_id", "channel", "level", "time_at_or_above"),
    "event_del": ("job_id", "channel", "m", "n_eq", "del"),
}
"""Columns of the kinds reduced from each done job: ``stats`` (min, max, mean, std [channel unit], after
the transient), ``ldd`` (level [channel unit], time_at_or_above it [s]: one row per job and channel,
both lists of :data:`LDD_LEVELS` values, :data:`LIST_COLUMNS`), ``del`` (Wöhler exponent m [-],
equivalent cycles n_eq = analysed duration [-], DEL [channel unit]), ``lrd`` (torque level [channel
unit], revolutions of the shaft at ``speed_channel`` at or above it [-], the analysed record_time [s]),
``markov`` (range and mean class edges [channel unit], cycles in the cell [-], non-empty cells only,
:data:`MARKOV_BINS` classes per axis), ``damage`` (Miner damage on the channel's ``[fatigue.sn_curves]``
curve [-], the analysed record_time [s]) and ``kpi`` (:data:`KPI_UNITS`, event jobs only); the
``event_`` kinds are the same reductions of the event window of each event job (n_eq = the window's
length [s])."""

LIST_COLUMNS = {"ldd": ("level", "time_at_or_above"), "event_ldd": ("level", "time_at_or_above")}
"""Kinds of :data:`REDUCTION_COLUMNS` written one row per job and channel with these columns as lists (a
distribution's :data:`LDD_LEVELS` levels [channel unit] and times [s], in order): ``ldd.parquet`` and
``event_ldd.parquet``. A row per level (the layout before) repeated the job id and channel 50 times, 95 %
of a campaign's result rows; ``pandas.DataFrame.explode`` of both columns gives that long layout back.
Readers take either (:func:`dlcrunner.post.ldd.job_distributions`)."""

LIFETIME_DAMAGE_FIGURE_COLUMNS = ("lifetime_damage", "lifetime_years", "n_jobs", "n_failed_jobs")
"""Columns of ``lifetime_damage.parquet`` after channel and the configuration: Miner's lifetime damage
``Σ_i o_i D_i`` [-], years [year], done and failed jobs [-]."""

LIFETIME_LRD_FIGURE_COLUMNS = ("level", "revolutions", "lifetime_years", "n_jobs", "n_failed_jobs")
"""Columns of ``lifetime_lrd.parquet`` after channel, speed_channel and the configuration: torque level
[channel unit], lifetime revolutions at or above it ``Σ_i o_i R_i(level)`` [-], years [year], done and
failed jobs [-]."""

ENVELOPE_STATUSES = ("pass", "fail", "missing", "new")
"""Status of a figure in :func:`dlcrunner.post.envelope.compare_envelopes`, in the order a summary lists them."""

FAILING_STATUSES = ("fail", "missing")
"""Statuses that fail an envelope check (``dlc check``, its JUnit report :mod:`dlcrunner.io.junit`)."""

EXTREME_FIGURE_COLUMNS = (
    "analysis",
    "psf",
    "n_seeds",
    "rule",
    "characteristic_max",
    "design_max",
    "largest_max",
    "max_job_id",
    "max_name",
    "characteristic_min",
    "design_min",
    "smallest_min",
    "min_job_id",
    "min_name",
)
"""Columns of ``extremes.parquet`` that hold figures, not the group they belong to (every other column
but channel and unit names the group, e.g. in a load envelope) [-, -, -, -, channel unit …]."""

LIFETIME_FIGURE_COLUMNS = (
    "lifetime_del",
    "lifetime_equivalent_cycles",
    "lifetime_years",
    "mean_speed",
    "binned_wind_probability",
    "n_jobs",
    "n_failed_jobs",
)
"""Columns of ``lifetime.parquet`` that hold figures: lifetime DEL [channel unit], N_eq [-], years
[year], annual mean wind speed [m/s], summed wind-bin probability [-], done and failed jobs [-]."""

PAIRED_COLUMNS = (
    "paired_mean_change",
    "paired_ci_low",
    "paired_ci_high",
    "paired_mean_increment",
    "paired_increment_ci_low",
    "paired_increment_ci_high",
    "paired_p90_change",
    "paired_p90_increment",
    "share_above_threshold",
)
"""The columns of ``comparison.parquet`` over the seeds paired one by one
(:func:`dlcrunner.post.paired_stats.paired_changes`), in order."""

COMPARISON_FIGURE_COLUMNS = (
    "metric",
    "m",
    "baseline",
    "value",
    "relative_change",
    "absolute_change",
    *PAIRED_COLUMNS,
    "n_pairs",
    "near_zero_floor",
    "unit",
)
"""Columns of ``comparison.parquet`` after the group and its ``window`` (:data:`WINDOWS`): the metric
(:data:`COMPARISON_METRICS`), the Wöhler exponent of a ``del`` row (NaN for the others) [-], the
baseline's and the variant's pooled figure [channel unit], value / baseline − 1 [-] (NaN below the
near-zero floor) and value − baseline [channel unit]; over the seeds paired one by one
(:mod:`dlcrunner.post.paired_stats`) the mean relative change with its 90 % Student-t interval [-] (NaN
below the floor), the mean increment with its interval [channel unit] and the share of seeds whose change
exceeds the threshold [-]; the pairs of jobs behind the row [-], the near-zero floor [channel unit] and
the unit."""

PAIRED_CONFIDENCE = 0.90
"""Two-sided confidence level of the paired intervals of ``comparison.parquet`` [-]."""

PAIRED_THRESHOLD = 0.05
"""Relative change of one pair above which it counts in ``share_above_threshold`` [-]."""

NEAR_ZERO_SHARE = 0.05
"""A figure whose magnitude is below this share of its channel's scale (the largest magnitude of the same
family of figures of the channel in the table: the extremes together, or the DELs of one exponent) is near
zero: it gets no relative change, only the absolute one [-]."""

_PAIRED_INTERVAL = f"two-sided {PAIRED_CONFIDENCE:.0%} Student-t confidence interval over the seeds (n_pairs − 1 dof)"
COLUMN_DESCRIPTIONS = {
    "relative_change": "value / baseline − 1 of the pooled figures; NaN where |baseline| < near_zero_floor",
    "absolute_change": "value − baseline of the pooled figures",
    "paired_mean_change": "mean over the seeds of (support / baseline − 1) of the same seed's figures; NaN "
    "where a baseline figure is below near_zero_floor",
    "paired_ci_low": f"lower bound of paired_mean_change, {_PAIRED_INTERVAL}",
    "paired_ci_high": f"upper bound of paired_mean_change, {_PAIRED_INTERVAL}",
    "paired_mean_increment": "mean over the seeds of support − baseline of the same seed's figures",
    "paired_increment_ci_low": f"lower bound of paired_mean_increment, {_PAIRED_INTERVAL}",
    "paired_increment_ci_high": f"upper bound of paired_mean_increment, {_PAIRED_INTERVAL}",
    "paired_p90_change": "90th percentile over the seeds of (support / baseline − 1) of the same seed's figures "
    "(linear interpolation between order statistics); NaN where a baseline figure is below near_zero_floor",
    "paired_p90_increment": "90th percentile over the seeds of support − baseline of the same seed's figures",
    "share_above_threshold": f"share of the seeds whose change exceeds {PAIRED_THRESHOLD:.0%} (below the floor: "
    f"whose increment exceeds {PAIRED_THRESHOLD:.0%} of near_zero_floor)",
    "near_zero_floor": f"{NEAR_ZERO_SHARE:.0%} of the largest |figure| of the channel's extremes (or DELs of one m) "
    "in the table: below it a figure is near zero and gets no relative change",
}
"""What a result column holds where its name and unit do not say it all (in the Parquet field metadata as
``description``)."""

JOB_COLUMNS = (
    "job_id",
    "name",
    "dlc",
    "wind_speed",
    "seed",
    "controller",
    "gearbox",
    "event_size",
    "analysis",
    "status",
)
"""Columns of ``jobs.parquet`` every reader relies on (the job matrix has more) [-]."""

EXTREME_METRICS = ("extreme_max", "extreme_min")
"""Comparison metrics of the governing design maximum and minimum (with PSF), named as the envelope's
kinds."""

DEL_METRIC = "del"
"""Comparison metric of the pooled DEL; its Wöhler exponent is the row's ``m``."""

LARGEST_MAX = "largest_max"
"""Comparison metric of the largest maximum over the paired seeds (its paired columns: each seed's maximum)."""

SMALLEST_MIN = "smallest_min"
"""Comparison metric of the smallest minimum over the paired seeds."""

COMPARISON_METRICS = (LARGEST_MAX, SMALLEST_MIN, *EXTREME_METRICS, DEL_METRIC)
"""Values of ``comparison.metric``: the largest seed maximum and smallest minimum, the design extremes and
the pooled DEL."""

DEL_METRIC_PREFIX = "del_m"
"""Start of the key of a pooled DEL at one exponent inside the report (``del_m4``)."""


def del_metric(wohler_exponent: float) -> str:
    """Key of the pooled DEL at one Wöhler exponent, e.g. ``del_m4`` (a row's ``metric`` and ``m`` in one).

    Parameters
    ----------
    wohler_exponent : float
        S-N slope m [-].
    """
    return f"{DEL_METRIC_PREFIX}{wohler_exponent:g}"


def metric_key(metric: str, wohler_exponent: float | None = None) -> str:
    """One key of a comparison row's ``metric`` and ``m``: ``del_m4`` for a DEL, else the metric itself.

    Parameters
    ----------
    metric : str
        One of :data:`COMPARISON_METRICS` [-].
    wohler_exponent : float or None
        The row's ``m`` (DEL rows) [-].
    """
    return del_metric(wohler_exponent) if metric == DEL_METRIC else metric


def result_file_name(kind: str) -> str:
    """File name of a result table, e.g. ``stats.parquet``.

    Parameters
    ----------
    kind : str
        One of :data:`RESULT_KINDS` (or ``stats``, ``ldd``, ``del`` of ``dlc stats``) [-].
    """
    return f"{kind}{RESULT_SUFFIX}"


def result_path(outdir: Path, kind: str) -> Path:
    """Where the result table of ``kind`` lives in the campaign folder ``outdir``."""
    return Path(outdir) / result_file_name(kind)


def job_record_path(outdir: Path, job_id: str) -> Path:
    """Where the record of ``job_id`` lives in the campaign folder ``outdir``."""
    return Path(outdir) / JOBS_FOLDER / f"{job_id}{JOB_RECORD_SUFFIX}"


def representative_path(outdir: Path, job_id: str) -> Path:
    """Where the representative series of ``job_id`` lives in the campaign folder ``outdir``."""
    return Path(outdir) / REPRESENTATIVE_FOLDER / f"{job_id}{RESULT_SUFFIX}"


def required_columns(kind: str) -> tuple[str, ...]:
    """The columns a reader needs in ``<kind>.parquet`` (a table written by ``dlc run`` has them all).

    Parameters
    ----------
    kind : str
        One of :data:`RESULT_KINDS` [-].

    Returns
    -------
    tuple of str
        The kind's fixed columns; the group columns that vary with the campaign (template keys) are
        not among them [-].
    """
    if kind in REDUCTION_COLUMNS:
        return REDUCTION_COLUMNS[kind]
    return {
        "jobs": JOB_COLUMNS,
        "extremes": ("channel", "unit", *EXTREME_FIGURE_COLUMNS),
        "event_extremes": ("channel", "unit", *EXTREME_FIGURE_COLUMNS),
        "lifetime": ("channel", "unit", "m", *LIFETIME_FIGURE_COLUMNS),
        "extreme_events": ("channel", "extreme", "dlc", "job_id", "name", "time"),
        "lifetime_damage": ("channel", "unit", *LIFETIME_DAMAGE_FIGURE_COLUMNS),
        "lifetime_lrd": ("channel", "unit", "speed_channel", *LIFETIME_LRD_FIGURE_COLUMNS),
        "comparison": ("channel", "window", *COMPARISON_FIGURE_COLUMNS),
        "paired_kpi": ("job_id", "baseline_job_id", *PAIRED_KPI_UNITS),
        "paired_loads": PAIRED_LOAD_COLUMNS,
        "campbell": ("gearbox", "wind_speed", "rotor_speed", "mode", "frequency"),
    }.get(kind, ())


TUNE_BENEFITS = {"nadir_lift": "Hz", "rocof_500ms": "Hz/s", "energy_to_nadir": "kWh"}
"""``dlc tune``'s benefits (larger is better), each the mean over the seeds of a paired figure of
:data:`PAIRED_KPI_UNITS`: ``delta_nadir``, ``delta_rocof_500ms``, ``extra_energy``."""

TUNE_COSTS = {"lss_torque_max": "kNm", "tower_top_side_moment_max": "kNm", "rotor_speed_dip": "rpm"}
"""``dlc tune``'s costs (smaller is better), each the mean over the seeds of a paired change: the event
window's maximum of the channel less the baseline's, and the rotor-speed dip ``−rotor_speed_dip``."""

TUNE_CONSTRAINTS = {"min_rotor_speed": "rpm", "max_torque": "kNm", "max_load_increase": "%"}
"""``dlc tune``'s constraints: the support jobs' lowest rotor speed after the event at least, their largest
event-window LSS torque at most, the mean paired relative increase of each cost channel's window maximum
at most; ``constraint.<name>`` in ``trials.parquet`` is the violation (the figure beyond the limit, <= 0
when met) in the same unit."""

TUNE_KINDS = ("trials", "pareto")
"""``dlc tune``'s tables in its folder: every finished trial, and the non-dominated feasible ones."""

TUNE_UNITS = {
    "trial": "-",
    "state": "-",
    "feasible": "-",
    "pareto": "-",
    **{f"benefit.{name}": unit for name, unit in TUNE_BENEFITS.items()},
    **{f"cost.{name}": unit for name, unit in TUNE_COSTS.items()},
    **{f"constraint.{name}": unit for name, unit in TUNE_CONSTRAINTS.items()},
}
"""Units of the columns of ``trials.parquet`` and ``pareto.parquet`` beside ``params.<template key>``
(whose unit is its key's)."""

TUNE_PARAMS_PREFIX = "params."
"""Start of the column of a searched template key in ``trials.parquet`` (``params.control.inertial.H_wt``)."""


CHANNEL_UNIT = "channel unit"
"""Field unit of a column measured in the unit of its row's channel (long format): the field's metadata
then also carries ``unit_key = channel``, and the file-level ``channel_units`` gives each channel's unit
(``stats`` and ``comparison`` rows also name it in their ``unit`` column)."""

_IN_CHANNEL_UNIT = (
    "min", "max", "mean", "std", "level", "del", "range_low", "range_high", "mean_low", "mean_high",
    "from_low", "from_high", "to_low", "to_high", "characteristic_max", "design_max", "largest_max",
    "characteristic_min", "design_min", "smallest_min", "lifetime_del", "baseline", "value", "absolute_change",
    "paired_mean_increment", "paired_increment_ci_low", "paired_increment_ci_high", "near_zero_floor",
    "peak_increment", "baseline_window_mean", "paired_p90_increment",
)  # fmt: skip
_DIMENSIONLESS = (
    "job_id", "name", "dlc", "description", "source", "seed", "seed_index", "ti", "simulated_ti", "controller",
    "gearbox", "analysis", "psf", "probability", "events_per_year", "turbulence_class", "representative",
    "status", "error", "channel", "unit", "m", "n_eq", "speed_channel", "revolutions", "cycles", "damage",
    "n_seeds", "rule", "max_job_id", "max_name", "min_job_id", "min_name", "lifetime_equivalent_cycles",
    "binned_wind_probability", "n_jobs", "n_failed_jobs", "lifetime_damage", "metric", "relative_change",
    "n_pairs", "window", "baseline_job_id", "paired_mean_change", "paired_ci_low", "paired_ci_high",
    "share_above_threshold", "relative_peak_increment", "paired_p90_change", "file", "kind", "key",
)  # fmt: skip
COLUMN_UNITS = {
    **dict.fromkeys(_DIMENSIONLESS, "-"),
    **dict.fromkeys(_IN_CHANNEL_UNIT, CHANNEL_UNIT),
    "wind_speed": "m/s",
    "mean_speed": "m/s",
    "event_size": "pu",
    "event_time": "s",
    "duration": "s",
    "transient": "s",
    "window_start": "s",
    "window_end": "s",
    "wall_time": "s",
    "time_of_peak_increment": "s",
    "time": "s",
    "extreme": "-",
    "mode": "-",
    "rotor_speed": "rpm",
    "frequency": "Hz",
    "time_at_or_above": "s",
    "record_time": "s",
    "lifetime_years": "year",
    **KPI_UNITS,
    **PAIRED_KPI_UNITS,
    **TUNE_UNITS,
}
"""Unit of every column of the result tables by name (one unit per name across all kinds, so a join
keeps its meaning); template-key columns take their field's unit from the template schema. ``-`` for
dimensionless numbers and labels, :data:`CHANNEL_UNIT` for figures in the row's channel unit."""
