"""IEC Kaimal boxes against the IEC Kaimal spectra, the IEC coherence and the rotor-averaged spectrum.

Box: the NREL 5 MW rotor's grid rule with 16 × 16 points (9.24 m), 600 s at 10 m/s
(1024 planes of 0.586 s), σ_1 = 1 m/s, z_hub = 90 m, 12 seeds. Spectra compared in log bands from
0.005 Hz to the box's Nyquist frequency; tolerances stated per test.
"""

import math

import numpy as np
import pytest

from dlcrunner.wind.box import box_grid, rotor_effective_series
from dlcrunner.wind.kaimal_box import SIGMA_RATIOS, iec_coherence, kaimal_box, kaimal_parameters
from dlcrunner.wind.turbulence import kaimal_spectrum, rotor_averaging_factor, rotor_effective_wind_speed

SPEED, SIGMA, HUB, RADIUS, DURATION = 10.0, 1.0, 90.0, 63.0, 600.0
GRID = box_grid(RADIUS, DURATION, SPEED, n_lateral=16)
SEEDS = range(1, 13)
SEPARATIONS = (1, 2, 4)


@pytest.fixture(scope="module")
def statistics():
    parameters = kaimal_parameters(HUB)
    step = GRID.dx / SPEED
    frequency = np.fft.rfftfreq(GRID.nx, step)[1:]
    density = 2.0 * step / GRID.nx  # |FFT|² → one-sided density per Hz
    point = np.zeros(frequency.size)
    disk = np.zeros(frequency.size)
    series = np.zeros(frequency.size)
    cross = {s: np.zeros(frequency.size, dtype=complex) for s in SEPARATIONS}
    power = np.zeros(frequency.size)
    hub, variances = [], np.zeros(4)
    for seed in SEEDS:
        box = kaimal_box(GRID, parameters, SPEED, SIGMA, seed)
        hub.append(float(np.std(box.u[:, 8, 8])))
        variances += [np.var(box.u), np.var(box.v), np.var(box.w), np.mean(box.u * box.w)]
        u = np.fft.rfft(box.u.astype(np.float64), axis=0)[1:]
        point += np.mean(np.abs(u) ** 2, axis=(1, 2)) * density
        power += np.mean(np.abs(u) ** 2, axis=(1, 2))
        for s in SEPARATIONS:
            cross[s] += np.mean(u[:, :-s] * np.conj(u[:, s:]), axis=(1, 2))
        average = rotor_effective_series(box, RADIUS, SPEED, step, GRID.nx - 1) - SPEED
        disk += np.abs(np.fft.rfft(average)[1:]) ** 2 * density
        today = rotor_effective_wind_speed(SPEED, SIGMA, HUB, RADIUS, DURATION - step, step, seed) - SPEED
        series += np.abs(np.fft.rfft(today)[1:]) ** 2 * density
    edges = np.geomspace(0.005, frequency[-1], 10)
    bands = [(frequency >= a) & (frequency < b) for a, b in zip(edges[:-1], edges[1:], strict=True)]

    def banded(values):
        return np.array([values[band].mean() for band in bands])

    kaimal = kaimal_spectrum(frequency, SPEED, SIGMA, HUB)  # the box's target in every bin (TurbSim's scaling)
    n = len(SEEDS)
    return {
        "centres": np.sqrt(edges[1:] * edges[:-1]),
        "parameters": parameters,
        "hub": np.array(hub),
        "held_sigma": math.sqrt(kaimal.sum() * frequency[0]),  # σ of the spectrum above 1/T [m/s]
        "variances": variances / n,
        "point": banded(point / n),
        "kaimal": banded(kaimal),
        "disk": banded(disk / n),
        "closed_form": banded(kaimal * rotor_averaging_factor(frequency, SPEED, RADIUS, HUB)),
        "series": banded(series / n),
        "coherence": {s: banded(np.abs(cross[s]) ** 2 / power**2) for s in SEPARATIONS},
        "iec": {
            s: banded(iec_coherence(s * GRID.dy, frequency, SPEED, parameters.coherence_scale) ** 2)
            for s in SEPARATIONS
        },
    }


def test_hub_sigma_over_seeds_is_the_spectrums_above_one_over_t(statistics):
    # 0.93 σ for 600 s at 10 m/s: the IEC spectrum below 1/T (and above Nyquist) is not in the box
    assert statistics["held_sigma"] == pytest.approx(0.93, abs=0.01)
    assert np.mean(statistics["hub"]) == pytest.approx(statistics["held_sigma"], rel=0.05)


def test_variance_scaling_meets_sigma_and_lifts_every_band_by_the_same_factor():
    """``wind.kaimal_scaling = variance``: bins normalised to σ² (the only scaling before)."""
    parameters = kaimal_parameters(HUB)
    spectrum = kaimal_box(GRID, parameters, SPEED, SIGMA, 1, "spectrum")
    variance = kaimal_box(GRID, parameters, SPEED, SIGMA, 1, "variance")
    # the same phases, every bin scaled by σ² / Σ S Δf: the whole box by one factor
    factor = np.std(variance.u) / np.std(spectrum.u)
    step = GRID.dx / SPEED
    frequency = np.fft.rfftfreq(GRID.nx, step)[1 : GRID.nx // 2]
    held = kaimal_spectrum(frequency, SPEED, SIGMA, HUB).sum() * frequency[0]
    assert factor == pytest.approx(SIGMA / math.sqrt(held), rel=1e-4)
    np.testing.assert_allclose(variance.u, factor * spectrum.u, rtol=1e-3, atol=1e-5)
    with pytest.raises(ValueError, match="allowed: 'spectrum', 'variance'"):
        kaimal_box(GRID, parameters, SPEED, SIGMA, 1, "other")


def test_component_sigmas_follow_iec_table_c1(statistics):
    uu, vv, ww, uw = statistics["variances"]
    assert math.sqrt(vv / uu) == pytest.approx(SIGMA_RATIOS[1], rel=0.04)
    assert math.sqrt(ww / uu) == pytest.approx(SIGMA_RATIOS[2], rel=0.04)
    assert abs(uw) / math.sqrt(uu * ww) < 0.03  # IEC Kaimal: no u-w correlation


def test_point_u_spectrum_against_the_iec_kaimal_spectrum(statistics):
    ratio = statistics["point"] / statistics["kaimal"]
    np.testing.assert_allclose(ratio[1:], 1.0, atol=0.12)  # the first band holds 3 bins: ±25 %
    assert ratio[0] == pytest.approx(1.0, abs=0.25)


@pytest.mark.parametrize("cells", SEPARATIONS)
def test_u_coherence_against_the_iec_exponential_model(statistics, cells):
    np.testing.assert_allclose(statistics["coherence"][cells], statistics["iec"][cells], atol=0.1)


def test_rotor_averaged_spectrum_against_the_closed_form_and_todays_series(statistics):
    # up to 0.17 Hz; above, the 16 × 16 grid's discrete disk average no longer resolves the
    # coherence length V / (12 f) and stays above the continuous admittance
    resolved = statistics["centres"] < 0.2
    np.testing.assert_allclose((statistics["disk"] / statistics["closed_form"])[resolved], 1.0, atol=0.27)
    np.testing.assert_allclose((statistics["disk"] / statistics["series"])[resolved], 1.0, atol=0.27)
    assert np.mean(statistics["disk"][resolved] / statistics["closed_form"][resolved]) == pytest.approx(1.0, abs=0.1)


def _banded_point_ratio(boxes, edges) -> np.ndarray:
    """Mean u periodogram over the boxes' points and the boxes, over IEC's Kaimal spectrum, per band."""
    step = boxes[0].time_step
    nx = boxes[0].u.shape[0]
    frequency = np.fft.rfftfreq(nx, step)[1:]
    density = 2.0 * step / nx  # |FFT|² → one-sided density per Hz
    point = sum(np.mean(np.abs(np.fft.rfft(b.u.astype(np.float64), axis=0)[1:]) ** 2, axis=(1, 2)) for b in boxes)
    ratio = point * density / len(boxes) / kaimal_spectrum(frequency, SPEED, SIGMA, HUB)
    bands = [(frequency >= a) & (frequency < b) for a, b in zip(edges[:-1], edges[1:], strict=True)]
    return np.array([ratio[band].mean() for band in bands])


def test_default_kaimal_box_matches_iec_within_10_percent_in_the_lowest_bands_above_one_over_t():
    # issue 19: the template's default scaling (TurbSim's: IEC's spectrum in every bin above 1/T).
    # The bands 1/T .. 128/T (the Nyquist of a 4 × 4 grid's 256 planes), 400 seeds: the lowest band
    # holds 3 bins, so the many seeds (a standard error of about 3 %), not the points, give its precision
    from dlcrunner.io.templates import load_turbine

    scaling = load_turbine("nrel_5mw", [("wind.turbulence", "kaimal")]).wind.kaimal_scaling
    assert scaling == "spectrum"
    grid = box_grid(RADIUS, DURATION, SPEED, n_lateral=4)
    boxes = [kaimal_box(grid, kaimal_parameters(HUB), SPEED, SIGMA, seed, scaling) for seed in range(400)]
    edges = np.array([1.0, 4.0, 16.0, 64.0, 128.0]) / DURATION
    np.testing.assert_allclose(_banded_point_ratio(boxes, edges), 1.0, atol=0.10)


def test_default_kaimal_box_of_the_template_matches_iec_within_10_percent_up_to_its_nyquist():
    # the box a campaign uses (the template's 32 × 32 grid, 2048 planes, Nyquist 1.7 Hz), 4 seeds,
    # the bands 64/T .. the Nyquist (0.107 .. 1.7 Hz, 920 bins × 1024 points each)
    from dlcrunner.config import SimulationCase
    from dlcrunner.io.templates import load_turbine
    from dlcrunner.wind.generate import generated_box

    turbine = load_turbine("nrel_5mw", [("wind.turbulence", "kaimal")])
    cases = [SimulationCase.from_dict({"wind_speed": SPEED, "ti": SIGMA / SPEED, "seed": s}) for s in range(1, 5)]
    boxes = [generated_box("kaimal", turbine, case) for case in cases]
    assert boxes[0].u.shape == (2048, 32, 32) and boxes[0].metadata["scaling"] == "spectrum"
    nyquist = 0.5 / boxes[0].time_step
    edges = np.geomspace(64.0 / DURATION, nyquist, 5)
    np.testing.assert_allclose(_banded_point_ratio(boxes, edges), 1.0, atol=0.10)
