"""Hub-height turbulence for the time-domain kernel (IEC 61400-1:2019 normal turbulence model).

The functions here turn the normal turbulence model (NTM) of IEC 61400-1 into a time series of
the longitudinal wind speed the rotor sees:

* :func:`normal_turbulence_sigma` -- the NTM standard deviation sigma_1 (§6.3.2.3, Eq. (10));
  :func:`turbulence_sigma` -- a case's sigma: its own turbulence intensity, else the NTM.
* :func:`turbulence_length_scale` -- the turbulence scale parameter Lambda_1 (§6.3.1, Eq. (5)).
* :func:`kaimal_spectrum` -- the longitudinal Kaimal spectrum (Annex C, Eq. (C.2)).
* :func:`rotor_averaging_factor` -- the spectral admittance of the rotor-disk average, from the
  exponential coherence model (Annex C, Eq. (C.4)).
* :func:`hub_point_wind_speed` and :func:`rotor_effective_wind_speed` -- time series synthesised
  by the inverse FFT with random phases (Veers 1988).

A later issue replaces the rotor-effective series by a Mann box sampled on the rotating blades;
:func:`rotor_effective_wind_speed` keeps the role "the function returning the wind the rotor
sees".

References
----------
IEC 61400-1:2019, *Wind energy generation systems - Part 1: Design requirements*, ed. 4.
§6.3.1 (turbulence scale parameter), §6.3.2.3 (normal turbulence model), Annex C
(Kaimal spectrum, Eq. (C.2); exponential coherence model, Eq. (C.4)).

P. S. Veers, *Three-dimensional wind simulation*, Sandia National Laboratories report
SAND88-0152, 1988.
"""

from __future__ import annotations

import math
import numbers

import numpy as np

__all__ = [
    "TURBULENCE_CLASSES",
    "KAIMAL_LENGTH_SCALE_FACTOR",
    "COHERENCE_DECAY",
    "COHERENCE_LENGTH_SCALE_FACTOR",
    "NORMAL_TURBULENCE_OFFSET",
    "normal_turbulence_sigma",
    "turbulence_sigma",
    "turbulence_length_scale",
    "kaimal_spectrum",
    "rotor_averaging_factor",
    "hub_point_wind_speed",
    "rotor_effective_wind_speed",
]

#: Reference turbulence intensity I_ref [-] per turbulence category, IEC 61400-1:2019 Table 1.
TURBULENCE_CLASSES = {"A+": 0.18, "A": 0.16, "B": 0.14, "C": 0.12}

#: The constant b of the normal turbulence model [m/s], IEC 61400-1:2019 §6.3.2.3 Eq. (10).
NORMAL_TURBULENCE_OFFSET = 5.6

#: Kaimal integral scale of the longitudinal component, L_u = 8.1 Lambda_1 [-], Annex C Table C.1.
KAIMAL_LENGTH_SCALE_FACTOR = 8.1

#: Coherence scale parameter, L_c = 8.1 Lambda_1 [-], Annex C Eq. (C.4).
COHERENCE_LENGTH_SCALE_FACTOR = 8.1

#: Decay constant of the exponential coherence model [-], Annex C Eq. (C.4).
COHERENCE_DECAY = 12.0

# Factor of the coherence model's frequency-independent term 0.12 r / L_c [-], Annex C Eq. (C.4).
_COHERENCE_OFFSET = 0.12


# --------------------------------------------------------------------------------------------
# Input checks
# --------------------------------------------------------------------------------------------
def _positive_float(value, name: str, unit: str) -> float:
    value = float(value)
    if not math.isfinite(value) or value <= 0.0:
        raise ValueError(f"{name} must be a finite number > 0 {unit}, got {value!r}")
    return value


def _non_negative_float(value, name: str, unit: str) -> float:
    value = float(value)
    if not math.isfinite(value) or value < 0.0:
        raise ValueError(f"{name} must be a finite number >= 0 {unit}, got {value!r}")
    return value


def _frequency_array(frequency) -> np.ndarray:
    frequency = np.asarray(frequency, dtype=float)
    if not np.all(np.isfinite(frequency)) or np.any(frequency < 0.0):
        raise ValueError("frequency must be finite and >= 0 [Hz] (the spectra here are one-sided)")
    return frequency


# --------------------------------------------------------------------------------------------
# IEC 61400-1 normal turbulence model
# --------------------------------------------------------------------------------------------
def normal_turbulence_sigma(wind_speed: float, turbulence_class: str) -> float:
    """Standard deviation of the longitudinal wind speed of the normal turbulence model.

    Parameters
    ----------
    wind_speed : float
        Hub-height mean (10-minute) wind speed V_hub [m/s].
    turbulence_class : str
        Turbulence category, one of the keys of :data:`TURBULENCE_CLASSES`
        (``"A+"``, ``"A"``, ``"B"``, ``"C"``; case-sensitive) [-].

    Returns
    -------
    float
        Longitudinal turbulence standard deviation sigma_1 [m/s] (the 90 % quantile of the
        10-minute standard deviation at this wind speed).

    Raises
    ------
    ValueError
        If ``turbulence_class`` is not one of the allowed categories (the message names the
        value and the allowed ones), or if ``wind_speed`` is negative or not finite.

    Notes
    -----
    IEC 61400-1:2019 §6.3.2.3, Eq. (10):

    .. math:: \\sigma_1 = I_{ref} (0.75 V_{hub} + b), \\qquad b = 5.6\\ \\mathrm{m/s},

    with I_ref from Table 1 (:data:`TURBULENCE_CLASSES`). The user-specified category "S" is not
    supported; pass the site's sigma_1 directly to the synthesis functions instead.

    References
    ----------
    IEC 61400-1:2019, §6.2 Table 1 and §6.3.2.3.

    Examples
    --------
    >>> round(normal_turbulence_sigma(15.0, "A"), 6)
    2.696
    """
    if not isinstance(turbulence_class, str) or turbulence_class not in TURBULENCE_CLASSES:
        allowed = ", ".join(repr(key) for key in TURBULENCE_CLASSES)
        raise ValueError(f"unknown turbulence class {turbulence_class!r}; allowed classes are {allowed}")
    wind_speed = _non_negative_float(wind_speed, "wind_speed", "[m/s]")
    reference_intensity = TURBULENCE_CLASSES[turbulence_class]
    return float(reference_intensity * (0.75 * wind_speed + NORMAL_TURBULENCE_OFFSET))


def turbulence_sigma(turbine, case) -> float:
    """Standard deviation of the longitudinal wind [m/s]: ``ti × V`` or the IEC NTM of the template's class."""
    if case.ti is not None:
        return case.ti * case.wind_speed
    return normal_turbulence_sigma(case.wind_speed, turbine.wind.turbulence_class)


def turbulence_length_scale(hub_height: float) -> float:
    """Longitudinal turbulence scale parameter Lambda_1 at hub height.

    Parameters
    ----------
    hub_height : float
        Hub height z above ground [m].

    Returns
    -------
    float
        Turbulence scale parameter Lambda_1 [m].

    Notes
    -----
    IEC 61400-1:2019 §6.3.1, Eq. (5):

    .. math:: \\Lambda_1 = 0.7 z \\ \\text{for}\\ z \\le 60\\ \\mathrm{m},
              \\qquad \\Lambda_1 = 42\\ \\mathrm{m} \\ \\text{for}\\ z > 60\\ \\mathrm{m}.

    The two branches meet at z = 60 m (0.7 * 60 = 42), so the function is continuous.

    References
    ----------
    IEC 61400-1:2019, §6.3.1.
    """
    hub_height = _positive_float(hub_height, "hub_height", "[m]")
    return 0.7 * hub_height if hub_height <= 60.0 else 42.0


def kaimal_spectrum(frequency, wind_speed: float, sigma: float, hub_height: float) -> np.ndarray:
    """One-sided Kaimal spectrum of the longitudinal wind speed at hub height.

    Parameters
    ----------
    frequency : array_like
        Frequencies f >= 0 [Hz].
    wind_speed : float
        Hub-height mean wind speed V_hub [m/s], > 0.
    sigma : float
        Longitudinal turbulence standard deviation sigma_1 [m/s], >= 0.
    hub_height : float
        Hub height z [m]; sets the length scale through :func:`turbulence_length_scale`.

    Returns
    -------
    numpy.ndarray
        One-sided power spectral density S_u(f) [m^2/s^2/Hz], same shape as ``frequency``.

    Notes
    -----
    IEC 61400-1:2019 Annex C, Eq. (C.2), longitudinal component:

    .. math:: S_u(f) = \\frac{4 \\sigma^2 L_u / V_{hub}}{(1 + 6 f L_u / V_{hub})^{5/3}},
              \\qquad L_u = 8.1 \\Lambda_1 .

    It is normalised so that :math:`\\int_0^\\infty S_u\\,df = \\sigma^2`; the part above a
    frequency f_c is :math:`\\sigma^2 (1 + 6 f_c L_u/V_{hub})^{-2/3}`.

    References
    ----------
    IEC 61400-1:2019, Annex C, Eq. (C.2) and Table C.1.
    """
    frequency = _frequency_array(frequency)
    wind_speed = _positive_float(wind_speed, "wind_speed", "[m/s]")
    sigma = _non_negative_float(sigma, "sigma", "[m/s]")
    length_scale = KAIMAL_LENGTH_SCALE_FACTOR * turbulence_length_scale(hub_height)
    time_scale = length_scale / wind_speed
    return 4.0 * sigma**2 * time_scale / (1.0 + 6.0 * frequency * time_scale) ** (5.0 / 3.0)


# --------------------------------------------------------------------------------------------
# Rotor-disk averaging
# --------------------------------------------------------------------------------------------
def _disk_separation_rule(nodes_per_panel: int = 10, smallest_angle: float = 1e-8) -> tuple[np.ndarray, np.ndarray]:
    """Quadrature rule for averages over the separation of two random points in a unit disk.

    Returns nodes ``u = r / (2 R)`` in (0, 1) and positive weights summing to 1 such that
    ``sum(weights * g(u))`` approximates ``E[g(r / 2R)]`` for two points drawn independently and
    uniformly on a disk of radius R. The density of u is

        p(u) = (16 u / pi) (arccos u - u sqrt(1 - u^2)),   0 <= u <= 1.

    With u = sin(psi) the integrand p(u) du is analytic in psi on [0, pi/2]. Panels are graded
    geometrically towards psi = 0 (halving down to ``smallest_angle``), with Gauss-Legendre nodes
    in each, so that exp(-kappa u) is resolved for kappa from 0 to about 1 / smallest_angle.
    """
    panel_count = math.ceil(math.log2((0.5 * math.pi) / smallest_angle))
    edges = np.concatenate([[0.0], 0.5 * math.pi * 2.0 ** -np.arange(panel_count, -1, -1, dtype=float)])
    reference_nodes, reference_weights = np.polynomial.legendre.leggauss(nodes_per_panel)
    lower, upper = edges[:-1, None], edges[1:, None]
    angle = (0.5 * (upper - lower) * reference_nodes + 0.5 * (upper + lower)).ravel()
    angle_weight = (0.5 * (upper - lower) * reference_weights).ravel()
    u = np.sin(angle)
    density = (16.0 / math.pi) * (u * (0.5 * math.pi - angle) - u * u * np.cos(angle))
    weights = angle_weight * density * np.cos(angle)  # du = cos(psi) dpsi
    return u, weights / weights.sum()


_SEPARATION_NODES, _SEPARATION_WEIGHTS = _disk_separation_rule()


def rotor_averaging_factor(frequency, wind_speed: float, rotor_radius: float, hub_height: float) -> np.ndarray:
    """Spectral admittance of the rotor-disk-averaged longitudinal wind speed.

    Parameters
    ----------
    frequency : array_like
        Frequencies f >= 0 [Hz].
    wind_speed : float
        Hub-height mean wind speed V_hub [m/s], > 0.
    rotor_radius : float
        Rotor radius R [m], >= 0 (0 gives the point value, a factor of 1).
    hub_height : float
        Hub height z [m]; sets the coherence scale through :func:`turbulence_length_scale`.

    Returns
    -------
    numpy.ndarray
        Admittance |F(f)|^2 in (0, 1] [-], same shape as ``frequency``: the spectrum of the
        disk-averaged wind is ``rotor_averaging_factor(...) * kaimal_spectrum(...)``.
        Non-increasing in frequency and in rotor radius.

    Notes
    -----
    The disk average :math:`\\bar u = (\\pi R^2)^{-1} \\int_{disk} u\\,dA` of a homogeneous field
    with point spectrum S_u and coherence Coh(r, f) (taken as real co-coherence, zero phase, as in
    Veers 1988) has the spectrum :math:`S_u(f) |F(f)|^2` with

    .. math:: |F(f)|^2 = \\frac{1}{(\\pi R^2)^2} \\iint Coh(|x_1 - x_2|, f)\\,dA_1\\,dA_2
                       = \\int_0^{2R} p(r)\\,Coh(r, f)\\,dr ,

    where p(r) is the density of the distance between two random points of the disk,
    :math:`p(r) = \\frac{4 r}{\\pi R^2} [\\arccos\\frac{r}{2R} - \\frac{r}{2R}
    \\sqrt{1 - (\\frac{r}{2R})^2}]`. IEC 61400-1:2019 Annex C, Eq. (C.4) gives

    .. math:: Coh(r, f) = \\exp\\left(-12 \\sqrt{(f r / V_{hub})^2 + (0.12 r / L_c)^2}\\right)
                        = \\exp(-a(f)\\, r), \\qquad
              a(f) = 12 \\sqrt{(f / V_{hub})^2 + (0.12 / L_c)^2}, \\quad L_c = 8.1 \\Lambda_1 ,

    so |F|^2 depends only on :math:`\\kappa = 2 R a(f)`: :math:`|F|^2 = \\int_0^1 p(u)
    e^{-\\kappa u} du` with u = r / 2R. The integral is evaluated with a fixed composite
    Gauss-Legendre rule (290 nodes, graded towards u = 0), accurate to about 1e-14 relative for
    kappa up to 1e6 (the large-kappa limit is 8 / kappa^2).

    **The factor is below 1 at f = 0.** Because the IEC model keeps the frequency-independent
    term 0.12 r / L_c, the coherence does not tend to 1 as f -> 0, so even the slowest
    fluctuations are partly averaged out over the disk (0.79 for R = 63 m, z = 90 m; 0.88 for
    R = 35 m, z = 84.3 m).
    It tends to 1 only as R -> 0. A coherence model without that term would give 1 at f = 0.

    References
    ----------
    IEC 61400-1:2019, Annex C, Eq. (C.4).
    P. S. Veers, *Three-dimensional wind simulation*, SAND88-0152, 1988.
    """
    frequency = _frequency_array(frequency)
    wind_speed = _positive_float(wind_speed, "wind_speed", "[m/s]")
    rotor_radius = _non_negative_float(rotor_radius, "rotor_radius", "[m]")
    coherence_scale = COHERENCE_LENGTH_SCALE_FACTOR * turbulence_length_scale(hub_height)
    if rotor_radius == 0.0:
        return np.ones_like(frequency)
    decay_rate = COHERENCE_DECAY * np.hypot(frequency / wind_speed, _COHERENCE_OFFSET / coherence_scale)  # a(f) [1/m]
    kappa = 2.0 * rotor_radius * decay_rate
    factor = np.zeros_like(kappa)
    for node, weight in zip(_SEPARATION_NODES, _SEPARATION_WEIGHTS, strict=True):
        factor += weight * np.exp(-kappa * node)
    return factor


# --------------------------------------------------------------------------------------------
# Time-series synthesis
# --------------------------------------------------------------------------------------------
def _sample_count(duration: float, time_step: float) -> int:
    return int(round(duration / time_step)) + 1


def _synthesis_length(sample_count: int) -> int:
    """Smallest even 5-smooth integer (2^a 3^b 5^c, a >= 1) >= sample_count, and >= 4.

    A 5-smooth length keeps ``numpy.fft.irfft`` fast while wasting at most a few per cent beyond
    the requested window (a power of two can waste up to half of it). Computed here rather than
    with ``scipy.fft.next_fast_len`` so that the length, and hence the series for a given seed,
    cannot change with the SciPy version.
    """
    target = max(4, sample_count)
    best = None
    power_of_five = 1
    while power_of_five < 2 * target:
        power_of_three = power_of_five
        while power_of_three < 2 * target:
            length = 2 * power_of_three
            while length < target:
                length *= 2
            if best is None or length < best:
                best = length
            power_of_three *= 3
        power_of_five *= 5
    return best


def _synthesise(
    mean_wind_speed: float,
    sigma: float,
    hub_height: float,
    rotor_radius: float | None,
    duration: float,
    time_step: float,
    seed: int,
    scale_to_sigma: bool,
) -> np.ndarray:
    """Shared code path of :func:`hub_point_wind_speed` and :func:`rotor_effective_wind_speed`."""
    mean_wind_speed = _positive_float(mean_wind_speed, "mean_wind_speed", "[m/s]")
    sigma = _non_negative_float(sigma, "sigma", "[m/s]")
    hub_height = _positive_float(hub_height, "hub_height", "[m]")
    duration = _non_negative_float(duration, "duration", "[s]")
    time_step = _positive_float(time_step, "time_step", "[s]")
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")

    sample_count = _sample_count(duration, time_step)
    synthesis_length = _synthesis_length(sample_count)
    frequency_step = 1.0 / (synthesis_length * time_step)
    # Bins k = 1 .. N/2 - 1 carry the fluctuation; the DC bin carries the mean and the Nyquist
    # bin is left at zero (a real Nyquist term cannot take a random phase).
    frequency = frequency_step * np.arange(1, synthesis_length // 2)

    # Variance per bin for unit sigma.
    bin_variance = kaimal_spectrum(frequency, mean_wind_speed, 1.0, hub_height) * frequency_step
    if scale_to_sigma:
        bin_variance /= bin_variance.sum()  # hub-point variance over the period is exactly sigma^2
    if rotor_radius is not None:
        bin_variance *= rotor_averaging_factor(frequency, mean_wind_speed, rotor_radius, hub_height)
    # A cosine of amplitude A has variance A^2 / 2; irfft divides by N and doubles bins 1..N/2-1.
    amplitude = sigma * np.sqrt(2.0 * bin_variance)

    generator = np.random.Generator(np.random.PCG64(seed))
    phase = 2.0 * math.pi * generator.random(frequency.size)

    spectrum = np.zeros(synthesis_length // 2 + 1, dtype=complex)
    spectrum[1:-1] = 0.5 * synthesis_length * amplitude * np.exp(1j * phase)
    fluctuation = np.fft.irfft(spectrum, n=synthesis_length)[:sample_count]
    # Remove the window's own sample mean so that the returned series has exactly the requested
    # mean (the synthesis period's mean is zero, a window's is not).
    fluctuation -= fluctuation.mean()
    return mean_wind_speed + fluctuation


_SYNTHESIS_NOTES = """
    The series is synthesised on N samples, N = the smallest even 5-smooth integer >= n
    (period N * time_step >= duration; 60 750 samples = 607.5 s for 600 s at 0.01 s), by the
    inverse real FFT (``numpy.fft.irfft``) of Fourier coefficients at
    f_k = k / (N dt), k = 1 .. N/2 - 1, each with a **deterministic amplitude** and a **random
    phase** uniform on [0, 2 pi) drawn from ``numpy.random.Generator(numpy.random.PCG64(seed))``
    (Veers 1988). Deterministic amplitudes make the variance over the synthesis period equal
    the target exactly (Parseval), independent of the seed, so every seed realises the
    prescribed sigma_1 -- which the standard defines as the (90 % quantile) 10-minute standard
    deviation, i.e. a given of the load case, not a quantity to be scattered again. Random
    complex-Gaussian amplitudes would add a seed-to-seed scatter of the 10-minute standard
    deviation of about 9 % (15 m/s) to 13 % (7.5 m/s), because the variance sits in a few
    low-frequency bins.
    With many bins the phase randomisation still gives an (asymptotically) Gaussian process.

    With ``scale_to_sigma=True`` (default) the Kaimal bin variances are normalised to sum to
    sigma^2 (the hub-point spectrum's normalisation, also applied to the rotor-effective one).
    The Kaimal spectrum integrates to sigma^2 only over 0 .. infinity; a finite record loses
    the part below about half its lowest frequency bin (and above Nyquist): 7 % of the
    variance at 15 m/s and 13 % at 7.5 m/s for a 607.5 s period, which would leave the realised
    10-minute standard deviation below sigma_1. This is the choice of TurbSim's
    ``ScaleIEC = 1`` option and of scaling a Mann box to the target standard deviation. With
    ``scale_to_sigma=False`` the bin variances are the plain S_u(f_k) * df.

    The first n = round(duration / time_step) + 1 samples, at t = 0, dt, 2 dt, ..., are
    returned, shifted so that their mean is exactly ``mean_wind_speed`` (up to rounding,
    ~1e-15 relative). The synthesis period is periodic; the returned window is periodic only
    when n equals N. Over the window the variance scatters slightly from seed to seed around
    a value just below the period's (600 s of a 607.5 s period: mean 0.9996 sigma^2, standard
    deviation 1.4 % of sigma^2, skewed low).

    Negative wind speeds are possible in principle and are returned as synthesised (not
    clipped); the time-domain kernel clips at 0.

    Bit-identical output for the same seed is guaranteed for the same NumPy version and
    platform (NumPy does not promise to keep Generator streams or FFT rounding identical
    across versions).

"""


def _with_synthesis_notes(function):
    """Insert the shared synthesis notes into a docstring (no-op when docstrings are stripped)."""
    if function.__doc__ is not None:
        function.__doc__ = function.__doc__.replace("    <synthesis notes>\n", _SYNTHESIS_NOTES)
    return function


@_with_synthesis_notes
def hub_point_wind_speed(
    mean_wind_speed: float,
    sigma: float,
    hub_height: float,
    duration: float,
    time_step: float,
    seed: int,
    *,
    scale_to_sigma: bool = True,
) -> np.ndarray:
    """Time series of the longitudinal wind speed at the hub point (no rotor averaging).

    Parameters
    ----------
    mean_wind_speed : float
        Hub-height mean wind speed V_hub [m/s], > 0.
    sigma : float
        Longitudinal turbulence standard deviation sigma_1 [m/s], >= 0, e.g. from
        :func:`normal_turbulence_sigma`.
    hub_height : float
        Hub height z [m] (sets the Kaimal length scale).
    duration : float
        Length of the returned series [s], >= 0.
    time_step : float
        Sampling interval dt [s], > 0.
    seed : int
        Seed of the random phases [-], a non-negative integer.
    scale_to_sigma : bool, optional
        Normalise the discrete spectrum so that the variance over the synthesis period is
        exactly sigma^2 (default ``True``); see Notes [-].

    Returns
    -------
    numpy.ndarray
        Wind speed [m/s] at t = 0, dt, 2 dt, ..., shape ``(round(duration / time_step) + 1,)``,
        mean exactly ``mean_wind_speed``.

    Raises
    ------
    ValueError
        For non-finite or out-of-range arguments or a negative / non-integer seed.

    Notes
    -----
    Target one-sided spectrum: the Kaimal spectrum S_u(f) of :func:`kaimal_spectrum`
    (IEC 61400-1:2019 Annex C, Eq. (C.2)).
    <synthesis notes>
    References
    ----------
    IEC 61400-1:2019, §6.3.2.3 and Annex C.
    P. S. Veers, *Three-dimensional wind simulation*, SAND88-0152, 1988.
    """
    return _synthesise(mean_wind_speed, sigma, hub_height, None, duration, time_step, seed, scale_to_sigma)


@_with_synthesis_notes
def rotor_effective_wind_speed(
    mean_wind_speed: float,
    sigma: float,
    hub_height: float,
    rotor_radius: float,
    duration: float,
    time_step: float,
    seed: int,
    *,
    scale_to_sigma: bool = True,
) -> np.ndarray:
    """Time series of the rotor-effective (disk-averaged) longitudinal wind speed.

    Parameters
    ----------
    mean_wind_speed : float
        Hub-height mean wind speed V_hub [m/s], > 0.
    sigma : float
        Longitudinal turbulence standard deviation sigma_1 at the hub point [m/s], >= 0, e.g.
        from :func:`normal_turbulence_sigma`.
    hub_height : float
        Hub height z [m] (sets the Kaimal length scale and the coherence scale).
    rotor_radius : float
        Rotor radius R [m], >= 0 (0 gives the hub-point series).
    duration : float
        Length of the returned series [s], >= 0.
    time_step : float
        Sampling interval dt [s], > 0.
    seed : int
        Seed of the random phases [-], a non-negative integer.
    scale_to_sigma : bool, optional
        Normalise the discrete point spectrum so that the hub-point variance over the synthesis
        period would be exactly sigma^2 (default ``True``); see Notes [-].

    Returns
    -------
    numpy.ndarray
        Rotor-effective wind speed [m/s] at t = 0, dt, 2 dt, ..., shape
        ``(round(duration / time_step) + 1,)``, mean exactly ``mean_wind_speed``. Its standard
        deviation is below ``sigma`` (rotor averaging).

    Raises
    ------
    ValueError
        For non-finite or out-of-range arguments or a negative / non-integer seed.

    Notes
    -----
    Target one-sided spectrum: :math:`S_u(f)\\,|F(f)|^2`, the Kaimal spectrum
    (:func:`kaimal_spectrum`) times the rotor-averaging admittance
    (:func:`rotor_averaging_factor`, from the IEC exponential coherence model, Annex C
    Eq. (C.4)). The wind field is taken as homogeneous over the disk (no shear, no rotational
    sampling). For the same seed the phases are those of :func:`hub_point_wind_speed`, so the
    rotor-effective series is the hub-point series passed through the real, zero-phase filter
    |F(f)|.
    <synthesis notes>
    References
    ----------
    IEC 61400-1:2019, §6.3.2.3 and Annex C.
    P. S. Veers, *Three-dimensional wind simulation*, SAND88-0152, 1988.
    """
    rotor_radius = _non_negative_float(rotor_radius, "rotor_radius", "[m]")
    return _synthesise(mean_wind_speed, sigma, hub_height, rotor_radius, duration, time_step, seed, scale_to_sigma)
