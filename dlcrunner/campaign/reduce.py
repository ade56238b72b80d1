"""Reduce one simulation to the small results a campaign keeps: stats, LDD, DEL and KPIs, of the run and
of the window around the event.

Runs in the worker, so only these reductions travel back to the parent, never the time series.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from dlcrunner.channels import CHANNEL_UNITS
from dlcrunner.post.event_window import DEFAULT_EVENT_WINDOW, cut_to_window, event_window_bounds
from dlcrunner.post.extreme_events import concurrent_values
from dlcrunner.post.fatigue import damage_equivalent_load
from dlcrunner.post.kpi import support_figures
from dlcrunner.post.ldd import load_duration
from dlcrunner.post.lrd import LRD_CHANNELS, load_revolution
from dlcrunner.post.markov import markov_cells
from dlcrunner.post.paired_kpi import compact_series
from dlcrunner.post.sn_curve import SNCurve, as_sn_curve, signal_damage
from dlcrunner.post.stats import channel_statistics
from dlcrunner.results import EVENT_PREFIX, LDD_LEVELS, LOAD_SPECTRUM_KINDS, MARKOV_BINS, PAIRED_LOAD_CHANNELS


def analysed_channels(channels: dict[str, np.ndarray]) -> list[str]:
    """Every channel except ``time``, in glossary order."""
    return [name for name in channels if name != "time"]


def analysis_duration(time) -> float:
    """Length of an analysed series, t_last − t_first [s]: its 1 Hz equivalent cycle count n_eq."""
    return float(time[-1] - time[0])


def reduce_channels(
    channels: dict[str, np.ndarray],
    units: dict[str, str],
    wohler_exponents: dict[str, tuple[float, ...]],
    analysis_duration: float,
    sn_curves: dict[str, SNCurve] | None = None,
    spectra: bool = True,
) -> dict[str, Any]:
    """Stats, LDD and DEL of every channel of an (already transient-free) time series, and its load spectra.

    Parameters
    ----------
    channels : dict of ndarray
        Channels including ``time`` [channel units].
    units : dict of str
        Unit of each channel [-].
    wohler_exponents : dict
        S-N slopes per channel; channels absent get no DEL [-].
    analysis_duration : float
        Length of the analysed series, the 1 Hz equivalent cycle count n_eq [s].
    sn_curves : dict of SNCurve, optional
        S-N curve per channel for the Miner damage [-, -, channel unit].
    spectra : bool
        Also the load spectra (:data:`dlcrunner.results.LOAD_SPECTRUM_KINDS`): the LRD of the torque
        channels of :data:`dlcrunner.post.lrd.LRD_CHANNELS` whose shaft speed is there, the range–mean
        Markov matrix of every channel with a DEL or an S-N curve, the damage on each S-N curve [-].
    """
    sn_curves = sn_curves or {}
    time = channels["time"]
    time_step = float(time[1] - time[0])
    reduced: dict[str, list] = {kind: [] for kind in ("stats", "ldd", "del", *(LOAD_SPECTRUM_KINDS if spectra else ()))}
    for name in analysed_channels(channels):
        values = np.asarray(channels[name], dtype=float)
        reduced["stats"].append({"channel": name, "unit": units.get(name, ""), **channel_statistics(values)})
        levels, duration = load_duration(values, time_step, n_levels=LDD_LEVELS)
        reduced["ldd"].append(
            {"channel": name, "level": np.asarray(levels).tolist(), "time_at_or_above": np.asarray(duration).tolist()}
        )
        for m in wohler_exponents.get(name, ()):
            value = damage_equivalent_load(values, m, analysis_duration)
            row = {"channel": name, "m": float(m), "n_eq": float(analysis_duration), "del": float(value)}
            reduced["del"].append(row)
        if not spectra:
            continue
        speed = LRD_CHANNELS.get(name)
        if speed in channels:
            levels, revolutions = load_revolution(values, channels[speed], time_step, n_levels=LDD_LEVELS)
            reduced["lrd"].append(
                {
                    "channel": name,
                    "speed_channel": speed,
                    "level": levels.tolist(),
                    "revolutions": revolutions.tolist(),
                    "record_time": float(analysis_duration),
                }
            )
        if name in wohler_exponents or name in sn_curves:
            reduced["markov"].append({"channel": name, **markov_cells(values, MARKOV_BINS)})
        if name in sn_curves:
            damage = signal_damage(values, as_sn_curve(sn_curves[name]))
            reduced["damage"].append({"channel": name, "damage": damage, "record_time": float(analysis_duration)})
    return reduced


def reduce_simulation(
    result,
    transient: float,
    event_time: float,
    event_size: float,
    wohler_exponents,
    f0: float,
    event_window: tuple[float, float] = DEFAULT_EVENT_WINDOW,
    sn_curves=None,
):
    """Discard the transient, then reduce; KPIs and the event-window reductions only when there is an event.

    Parameters
    ----------
    result : SimulationResult
        Channels of one run [channel units].
    transient : float
        Initial time discarded from every statistic [s].
    event_time : float
        Time of the event [s].
    event_size : float
        Event size [pu]; 0 gives no KPIs and no event window.
    wohler_exponents : dict
        S-N slopes per channel [-].
    f0 : float
        Nominal grid frequency [Hz].
    event_window : tuple of float
        Start and end of the event window relative to ``event_time`` [s].
    sn_curves : dict, optional
        S-N curve per channel (fields of :class:`dlcrunner.post.sn_curve.SNCurve`) [-, -, channel unit].

    Returns
    -------
    dict
        ``stats``, ``ldd``, ``del``, the load spectra (``lrd``, ``markov``, ``damage``) of the analysed
        run, ``extreme_events`` (each channel's extremes in the run with the concurrent values of
        ``extreme_event_channels``), ``simulated_ti`` (σ/V of the wind simulated [-]: the case's ti or
        the NTM of the template's class) and ``kpi`` (None without an event); for an event also
        ``event_stats``, ``event_ldd``, ``event_del`` of the window (DEL at n_eq = its length),
        ``event_window``, its absolute bounds [s], and ``kpi_series``, the compact series of
        :func:`dlcrunner.post.paired_kpi.compact_series` for the pairing with the baseline, and
        ``load_series``, the load channels of :data:`dlcrunner.results.PAIRED_LOAD_CHANNELS` over the
        window at the output step, for the support's load pulse (:mod:`dlcrunner.post.paired_loads`).
    """
    channels = result.channels
    keep = channels["time"] >= transient - 1e-9
    kept = {name: np.asarray(values)[keep] for name, values in channels.items()}
    reduced = reduce_channels(kept, result.units, wohler_exponents, analysis_duration(kept["time"]), sn_curves)
    kpi = None
    if event_size != 0.0:
        kpi = support_figures(
            kept["time"],
            kept["grid_frequency"],
            kept["plant_power"],
            kept["power_electric"],
            kept["rotor_speed"],
            event_time,
            f0,
        )
        bounds = event_window_bounds(kept["time"], event_time, *event_window)
        window = cut_to_window(kept, bounds)
        around = reduce_channels(
            window, result.units, wohler_exponents, analysis_duration(window["time"]), spectra=False
        )
        reduced.update({f"{EVENT_PREFIX}{kind}": rows for kind, rows in around.items()})
        reduced["event_window"] = list(bounds)
        reduced["kpi_series"] = compact_series(kept, bounds)
        reduced["load_series"] = compact_series(kept, bounds, step=0.0, names=PAIRED_LOAD_CHANNELS)
    reduced["kpi"] = kpi
    reduced["extreme_events"] = concurrent_values(kept)
    reduced["extreme_event_channels"] = analysed_channels(kept)
    # the turbulence intensity the wind had: the row's ti, or the NTM of the template's class (ti None)
    derived, case = getattr(result, "derived", None) or {}, getattr(result, "case", None) or {}
    reduced["simulated_ti"] = float(derived.get("turbulence_sigma", float("nan"))) / float(
        case.get("wind_speed", float("nan"))
    )
    return reduced


__all__ = ["CHANNEL_UNITS", "LDD_LEVELS", "reduce_channels", "reduce_simulation"]
