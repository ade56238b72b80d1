"""Structural modes: the Campbell diagram of the campaign's turbine and its resonance margins.

``campbell.parquet`` holds the full-system modes (tower, blades in multi-blade coordinates, the
drivetrain) along the baseline operating curve, cut-in to rated, for each gearbox model of the
campaign (what ``dlc modes --campbell`` prints). The section draws them against the rotor
harmonics 1P, 3P and 6P and lists, per mode, its smallest margin to a harmonic over the operating
range: the designer's check that no mode is excited at a speed the turbine runs at for long
(a common criterion is ±10 %, e.g. DNV-ST-0437 / GL 2010 4.5.4; the margin is reported, not judged).
"""

from __future__ import annotations

import numpy as np

from dlcrunner.report import figures
from dlcrunner.report.context import ReportContext
from dlcrunner.report.document import Cell, Figure, Note, Section, Table
from dlcrunner.report.formatting import format_number, number_cell
from dlcrunner.results import CAMPBELL_HARMONICS, result_file_name

TITLE = "Structural modes (Campbell diagram)"
ANCHOR = "modes"
RESONANCE_MARGIN = 0.10
"""Relative distance of a mode from a harmonic below which its row is highlighted [-]."""


def harmonic_frequencies(rotor_speed_rpm: np.ndarray) -> dict[str, np.ndarray]:
    """The rotor harmonics at each rotor speed, ``nP = n Ω / 2π`` [Hz], by label."""
    return {f"{n}P": n * np.asarray(rotor_speed_rpm, dtype=float) / 60.0 for n in CAMPBELL_HARMONICS}


def closest_harmonic(frequency: np.ndarray, rotor_speed_rpm: np.ndarray, wind_speed: np.ndarray) -> tuple:
    """The harmonic a mode comes closest to over the operating points, relative to the harmonic.

    Parameters
    ----------
    frequency : numpy.ndarray
        The mode's frequency at each point [Hz].
    rotor_speed_rpm : numpy.ndarray
        Rotor speed at each point [rpm].
    wind_speed : numpy.ndarray
        Wind speed at each point [m/s].

    Returns
    -------
    tuple
        (label, margin ``|f − nP| / nP`` [-], wind speed [m/s], rotor speed [rpm]) of the closest
        approach; a mode crossing a harmonic between two points has margin 0 at the first of them.
    """
    best = ("", np.inf, np.nan, np.nan)
    for label, h in harmonic_frequencies(rotor_speed_rpm).items():
        margin = np.abs(frequency - h) / h
        sign = np.sign(frequency - h)
        crossing = np.flatnonzero(sign[:-1] * sign[1:] < 0)
        if crossing.size:
            margin[crossing] = 0.0
        i = int(np.argmin(margin))
        if margin[i] < best[1]:
            best = (label, float(margin[i]), float(wind_speed[i]), float(rotor_speed_rpm[i]))
    return best


LARGEST_MARGIN_SHOWN = 10.0
"""Margins above this (1000 %) are shown as the ratio of the mode to its harmonic: a gearbox mode at
1400 Hz is no 69 118 % "margin" to 6P, it is 692 × 6P [-]."""


def margin_text(margin: float, label: str) -> str:
    """A mode's margin to its closest harmonic in per cent, or far above it as ``f = 692 × 6P``."""
    if margin <= LARGEST_MARGIN_SHOWN:
        return f"{100.0 * margin:.1f}"
    return f"f = {1.0 + margin:.0f} × {label}"


def campbell_section(context: ReportContext) -> Section:
    """Section: the Campbell figure per gearbox model and each mode's margin to the rotor harmonics."""
    frame = context.results.frames.get("campbell")
    if frame is None or frame.empty:
        return Section(ANCHOR, TITLE, "No Campbell diagram for this turbine.", (Note("No data."),))
    blocks, near = [], []
    turbine = context.results.metadata.get("turbine", "")
    for gearbox, part in frame.groupby("gearbox", sort=True):
        points = part.drop_duplicates("wind_speed").sort_values("wind_speed")
        wind, rpm = points["wind_speed"].to_numpy(float), points["rotor_speed"].to_numpy(float)
        modes = {}
        for mode, rows in part.groupby("mode", sort=False):
            by_wind = dict(zip(rows["wind_speed"], rows["frequency"], strict=True))
            modes[mode] = np.array([by_wind.get(v, np.nan) for v in wind])
        order = sorted(modes, key=lambda m: np.nanmean(modes[m]))
        png = figures.campbell_figure(rpm, {m: modes[m] for m in order}, harmonic_frequencies(rpm),
                                      title=f"{turbine} · {gearbox} drivetrain")  # fmt: skip
        caption = (
            f"Full-system natural frequencies (tower, blades in multi-blade coordinates, drivetrain; "
            f"undamped, in vacuum) along the baseline operating curve, {format_number(wind[0])}–"
            f"{format_number(wind[-1])} m/s, against the rotor harmonics (dotted); {gearbox} drivetrain "
            f"({result_file_name('campbell')})."
        )
        blocks.append(Figure(png, caption))
        rows = []
        for mode in order:
            finite = np.isfinite(modes[mode])
            label, margin, v, speed = closest_harmonic(modes[mode][finite], rpm[finite], wind[finite])
            flagged = margin < RESONANCE_MARGIN
            if flagged:
                near.append((mode, label, gearbox))
            rows.append(
                (
                    Cell(mode),
                    number_cell(float(np.nanmin(modes[mode]))),
                    number_cell(float(np.nanmax(modes[mode]))),
                    Cell(label),
                    Cell(margin_text(margin, label), "number exceeds" if flagged else "number"),
                    number_cell(v),
                    number_cell(speed),
                )
            )
        header = ("mode", "lowest [Hz]", "highest [Hz]", "closest harmonic", "margin [%]", "at wind speed [m/s]",
                  "at rotor speed [rpm]")  # fmt: skip
        note = (
            f"Margin |f − nP| / nP; highlighted below {100 * RESONANCE_MARGIN:.0f} % (0 where the mode crosses); "
            f"above {100 * LARGEST_MARGIN_SHOWN:.0f} % the mode's ratio to the harmonic instead."
        )
        blocks.append(Table(f"Each mode's closest approach to 1P, 3P or 6P ({gearbox} drivetrain)", header,
                            tuple(rows), note=note))  # fmt: skip
    n_modes = frame["mode"].nunique()
    return Section(ANCHOR, TITLE, near_harmonics_reading(n_modes, near, frame["gearbox"].nunique()), tuple(blocks))


def near_harmonics_reading(n_modes: int, near: list[tuple[str, str, str]], n_gearboxes: int) -> str:
    """The section's headline: how many modes come near a harmonic, each once with its drivetrains.

    Parameters
    ----------
    n_modes : int
        Modes of the diagram [-].
    near : list of (mode, harmonic, gearbox)
        The modes within :data:`RESONANCE_MARGIN` of a harmonic [-].
    n_gearboxes : int
        Drivetrain models of the campaign [-].
    """
    margin = f"{100 * RESONANCE_MARGIN:.0f} %"
    if not near:
        return f"{n_modes} modes from cut-in to rated; none within {margin} of 1P, 3P or 6P."
    by_mode: dict[tuple[str, str], list[str]] = {}
    for mode, harmonic, gearbox in near:
        by_mode.setdefault((mode, harmonic), []).append(gearbox)
    items = []
    for (mode, harmonic), gearboxes in by_mode.items():
        where = "every drivetrain" if len(gearboxes) == n_gearboxes > 1 else ", ".join(gearboxes)
        items.append(f"{mode} near {harmonic} ({where})")
    return (
        f"{n_modes} modes from cut-in to rated; {len(by_mode)} come within {margin} of a rotor harmonic "
        f"(highlighted in the tables): " + "; ".join(items) + "."
    )
