"""Lifetime damage-equivalent loads: wind-speed distribution, occurrences and Miner's sum.

A campaign simulates a few periods (a 600 s normal-production record per wind speed and seed, one
grid event per seed...). Each job ``i`` stands for ``occurrences_i`` such periods in the turbine's
life, and its damage-equivalent load ``DEL_i`` at ``n_eq,i`` cycles carries the damage
``D_i ∝ n_eq,i DEL_i^m`` per period. The lifetime DEL at ``N_eq`` cycles is the constant range that
does the summed damage:

``DEL_life = (Σ_i occurrences_i · n_eq,i · DEL_i^m / N_eq)^{1/m}``.

Occurrences:

* normal production (share of the lifetime ``p_i``, job duration ``T_i``, ``n_seeds,i`` seeds of
  the same case sharing its time equally): ``occurrences_i = p_i · T_life / (T_i · n_seeds,i)``,
  where for a wind-speed bin ``p_i`` = probability of the bin × share of the time the turbine is in
  that DLC's state;
* events (``e_i`` events per year, ``Y`` years): ``occurrences_i = e_i · Y / n_seeds,i``.

``T_life = Y · 365 · 86 400 s`` (20 years = 6.3072e8 s by default; the caller passes ``Y``).

Assumptions: Palmgren–Miner linear damage accumulation; one S-N slope ``m`` per DEL (single-slope
Wöhler curve ``N = K S^{−m}``), no endurance limit, no mean-stress (Goodman) correction; cycles
closing across different jobs (the lifetime's largest "cycle of cycles") are not counted; every seed
of a case is equally likely. Wind speeds follow a Weibull distribution, Rayleigh (shape 2) with the
class mean ``V_ave = 0.2 V_ref`` by default, binned by CDF differences (the probability of the whole
bin, not the PDF at its centre).

References
----------
IEC 61400-1:2019, *Wind energy generation systems — Part 1: Design requirements*: Table 1 (V_ref of
the wind classes, V_ave = 0.2 V_ref), §6.3.2.1 Eq. (3) (Rayleigh distribution), Annex G (fatigue
analysis with Miner's rule, damage-equivalent loads).
H. J. Sutherland (1999), *On the Fatigue Analysis of Wind Turbines*, SAND99-0089, Sandia National
Laboratories (lifetime load spectra from binned wind speeds, Miner's rule).
"""

from __future__ import annotations

import math
import re

import numpy as np

SECONDS_PER_YEAR = 365.0 * 24.0 * 3600.0
"""Seconds in a 365-day year [s/year]."""

REFERENCE_WIND_SPEED_BY_CLASS = {"I": 50.0, "II": 42.5, "III": 37.5}
"""IEC 61400-1:2019 Table 1: reference wind speed V_ref of each wind turbine class [m/s]."""

_CLASS_PATTERN = re.compile(r"^(III|II|I)(A\+|A|B|C)?$")


def wind_class_mean_speed(turbine_class) -> float:
    """Annual mean wind speed at hub height of an IEC wind turbine class.

    Parameters
    ----------
    turbine_class : str or float
        ``"I"``, ``"II"`` or ``"III"`` (case-insensitive; a turbulence category may follow, e.g.
        ``"IIA"``, and is ignored), or a number, taken as the mean wind speed itself [- or m/s].

    Returns
    -------
    float
        V_ave [m/s].

    Notes
    -----
    IEC 61400-1:2019 Table 1: ``V_ave = 0.2 V_ref`` with ``V_ref`` = 50, 42.5, 37.5 m/s for
    classes I, II, III, i.e. ``V_ave`` = 10, 8.5, 7.5 m/s.
    """
    if isinstance(turbine_class, str):
        match = _CLASS_PATTERN.match(turbine_class.strip().upper())
        if match is None:
            raise ValueError(f"unknown wind turbine class {turbine_class!r}; allowed: I, II, III or a mean speed [m/s]")
        return 0.2 * REFERENCE_WIND_SPEED_BY_CLASS[match.group(1)]
    mean_speed = float(turbine_class)
    if not mean_speed > 0.0:
        raise ValueError(f"mean wind speed must be > 0 m/s, got {turbine_class}")
    return mean_speed


def weibull_cumulative_probability(wind_speed, mean_speed: float, shape: float = 2.0) -> np.ndarray:
    """Weibull cumulative distribution of the 10-min mean wind speed with a given mean.

    Parameters
    ----------
    wind_speed : array_like
        Wind speeds V; values below 0 give 0 [m/s].
    mean_speed : float
        Mean wind speed V_ave [m/s].
    shape : float
        Weibull shape k; 2 gives the Rayleigh distribution [-].

    Returns
    -------
    numpy.ndarray
        P(V' < V) [-].

    Notes
    -----
    ``P(V) = 1 − exp(−(V/c)^k)`` with the scale ``c = V_ave / Γ(1 + 1/k)``; for ``k = 2``,
    ``c = 2 V_ave/√π`` and ``P(V) = 1 − exp(−π (V / (2 V_ave))²)``, IEC 61400-1:2019 §6.3.2.1 Eq. (3).
    """
    if not mean_speed > 0.0:
        raise ValueError(f"mean_speed must be > 0 m/s, got {mean_speed}")
    if not shape > 0.0:
        raise ValueError(f"shape must be > 0, got {shape}")
    scale = mean_speed / math.gamma(1.0 + 1.0 / shape)
    speed = np.clip(np.asarray(wind_speed, dtype=float), 0.0, None)
    return -np.expm1(-((speed / scale) ** shape))


def wind_bin_edges(bin_centres) -> np.ndarray:
    """Edges of wind-speed bins around increasing centres: midpoints, half spacings at the ends.

    Parameters
    ----------
    bin_centres : array_like
        Strictly increasing bin centres, at least two [m/s].

    Returns
    -------
    numpy.ndarray
        ``len(bin_centres) + 1`` edges: ``centre_0 − (centre_1 − centre_0)/2``, the midpoints,
        ``centre_{n−1} + (centre_{n−1} − centre_{n−2})/2`` [m/s].
    """
    centres = np.asarray(bin_centres, dtype=float).ravel()
    if centres.size < 2:
        raise ValueError("wind bins need at least two centres to define their edges")
    if np.any(np.diff(centres) <= 0.0):
        raise ValueError(f"wind bin centres must be strictly increasing, got {centres.tolist()}")
    midpoints = 0.5 * (centres[1:] + centres[:-1])
    first = centres[0] - 0.5 * (centres[1] - centres[0])
    last = centres[-1] + 0.5 * (centres[-1] - centres[-2])
    return np.concatenate(([first], midpoints, [last]))


def weibull_bin_probabilities(bin_centres, mean_speed: float, shape: float = 2.0) -> np.ndarray:
    """Probability of each wind-speed bin, by differences of the Weibull CDF at the bin edges.

    Parameters
    ----------
    bin_centres : array_like
        Distinct bin centres, at least two, in any order [m/s].
    mean_speed : float
        Mean wind speed V_ave, e.g. :func:`wind_class_mean_speed` [m/s].
    shape : float
        Weibull shape k; 2 (default) is the IEC Rayleigh distribution [-].

    Returns
    -------
    numpy.ndarray
        ``P(edge_{j+1}) − P(edge_j)`` of each bin, in the order of ``bin_centres`` [-].

    Notes
    -----
    Edges (after sorting the centres): the midpoints between neighbouring centres, the first edge
    half the first spacing below the first centre (clipped at 0 m/s by the CDF), the last edge half
    the last spacing above the last centre; see :func:`wind_bin_edges` and
    :func:`weibull_cumulative_probability`. The probabilities sum to
    ``P(last edge) − P(first edge)``, less than one: wind outside the bins is not represented.
    These are bin probabilities, not PDF samples ``f(V_j) ΔV``; the two differ by ``O(ΔV³ f'')``.
    """
    centres = np.asarray(bin_centres, dtype=float).ravel()
    order = np.argsort(centres, kind="stable")
    edges = wind_bin_edges(centres[order])
    sorted_probabilities = np.diff(weibull_cumulative_probability(edges, mean_speed, shape))
    probabilities = np.empty_like(sorted_probabilities)
    probabilities[order] = sorted_probabilities
    return probabilities


def occurrences(
    share_or_events_per_year,
    duration,
    seed_count,
    is_event,
    lifetime_years: float = 20.0,
) -> np.ndarray:
    """How many times each job's simulated period happens in the turbine's life.

    Parameters
    ----------
    share_or_events_per_year : array_like
        For normal production, the share of the lifetime the job's case stands for (wind-bin
        probability × DLC time share) [-]; for an event, the events per year [1/year].
    duration : array_like
        Duration T_i of the period one job represents, its analysed length; unused for events [s].
    seed_count : array_like
        Number of seeds n_seeds,i sharing the case [-].
    is_event : array_like of bool
        True for events [-].
    lifetime_years : float
        Design lifetime Y [year].

    Returns
    -------
    numpy.ndarray
        Occurrences of each job in the lifetime [-].

    Notes
    -----
    Normal production: ``p_i · T_life / (T_i · n_seeds,i)`` with ``T_life = Y · 365 · 86 400 s``.
    Events: ``e_i · Y / n_seeds,i``. See the module docstring.
    """
    weight = np.asarray(share_or_events_per_year, dtype=float)
    duration = np.asarray(duration, dtype=float)
    seed_count = np.asarray(seed_count, dtype=float)
    is_event = np.asarray(is_event, dtype=bool)
    if np.any(seed_count <= 0):
        raise ValueError("seed_count must be >= 1")
    if np.any(weight < 0):
        raise ValueError("shares and events per year must be >= 0")
    if not lifetime_years > 0.0:
        raise ValueError(f"lifetime_years must be > 0, got {lifetime_years}")
    lifetime_seconds = lifetime_years * SECONDS_PER_YEAR
    if np.any(~is_event & ~(duration > 0)):
        raise ValueError("normal-production jobs need a duration > 0 s")
    with np.errstate(divide="ignore", invalid="ignore"):
        normal = weight * lifetime_seconds / (duration * seed_count)
    event = weight * lifetime_years / seed_count
    return np.where(is_event, event, normal)


def lifetime_damage_equivalent_load(
    dels,
    equivalent_cycles,
    occurrences,
    wohler_exponent: float,
    lifetime_equivalent_cycles: float = 1e7,
) -> float:
    """Lifetime damage-equivalent load from the DELs of the jobs and their occurrences.

    Parameters
    ----------
    dels : array_like
        DEL of each job at its own ``equivalent_cycles`` [channel unit].
    equivalent_cycles : array_like or float
        Equivalent cycles n_eq,i of each job's DEL, its analysis duration in s for 1 Hz DELs [-].
    occurrences : array_like
        Times each job's period happens in the lifetime, e.g. from :func:`occurrences` [-].
    wohler_exponent : float
        S-N slope m [-].
    lifetime_equivalent_cycles : float
        Equivalent cycles N_eq of the lifetime DEL [-].

    Returns
    -------
    float
        DEL_life [channel unit].

    Notes
    -----
    ``DEL_life = (Σ_i occurrences_i · n_eq,i · DEL_i^m / N_eq)^{1/m}`` (Miner's rule, one slope, no
    endurance limit; module docstring). Evaluated relative to the largest DEL, so it cannot overflow.
    """
    dels = np.asarray(dels, dtype=float).ravel()
    equivalent_cycles = np.broadcast_to(np.asarray(equivalent_cycles, dtype=float), dels.shape)
    occurrences = np.broadcast_to(np.asarray(occurrences, dtype=float), dels.shape)
    if not wohler_exponent > 0.0:
        raise ValueError(f"wohler_exponent must be > 0, got {wohler_exponent}")
    if not lifetime_equivalent_cycles > 0.0:
        raise ValueError(f"lifetime_equivalent_cycles must be > 0, got {lifetime_equivalent_cycles}")
    if np.any(dels < 0) or np.any(equivalent_cycles < 0) or np.any(occurrences < 0):
        raise ValueError("DELs, equivalent cycles and occurrences must be >= 0")
    if dels.size == 0 or dels.max() == 0.0:
        return 0.0
    largest = dels.max()
    m = float(wohler_exponent)
    damage_sum = np.sum(occurrences * equivalent_cycles * (dels / largest) ** m)
    return float(largest * (damage_sum / lifetime_equivalent_cycles) ** (1.0 / m))


def pooled_damage_equivalent_load(dels, equivalent_cycles, wohler_exponent: float) -> float:
    """DEL of several records taken together at their summed equivalent cycles (Miner, equal weights).

    Parameters
    ----------
    dels : array_like
        DEL of each record at its own ``equivalent_cycles`` [channel unit].
    equivalent_cycles : array_like
        Equivalent cycles n_eq,j of each record, its analysed duration in s for 1 Hz DELs [-].
    wohler_exponent : float
        S-N slope m [-].

    Returns
    -------
    float
        ``(Σ_j n_eq,j DEL_j^m / Σ_j n_eq,j)^{1/m}`` [channel unit]; NaN without any cycle
        (``Σ_j n_eq,j = 0``, e.g. no record).

    Notes
    -----
    :func:`lifetime_damage_equivalent_load` with every occurrence 1 and ``N_eq = Σ_j n_eq,j``: the
    pooled DEL of the seeds of a case (``comparison.parquet``, the report's DEL table), not a
    lifetime weighting.
    """
    total = float(np.sum(equivalent_cycles))
    if not total > 0.0:
        return float("nan")
    return lifetime_damage_equivalent_load(dels, equivalent_cycles, 1.0, wohler_exponent, total)
