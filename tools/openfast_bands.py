"""The band amplitudes of an OpenFAST run's tower-top and shaft channels, for tests/data/openfast_reference.

Usage (from the worktree; the run's text output as OpenFAST writes it)::

    PYTHONPATH=$PWD /work/main/.venv/bin/python tools/openfast_bands.py RUN.out --case turbulent_8 \
        --start 60 --end 660 -o tests/data/openfast_reference/turbulent_8_bands.csv

For each channel of :data:`CHANNELS` and each band of :data:`BANDS` (rotor harmonics at the
8 m/s run's 9.15 rpm, 1P = 0.153 Hz; the 1st side-to-side tower mode near 0.31 Hz; the edge
whirl and the drivetrain modes), the standard deviation within the band over the window
(:func:`dlcrunner.post.bands.band_amplitudes`), in OpenFAST's units. ``LSSYaws`` is derived: the
low-speed shaft's bending moment at its gauge turned into the non-rotating shaft frame,
``LSSGagMya sin ψ + LSSGagMza cos ψ`` (ψ = ``Azimuth``), the rotor's yaw moment about the hub's
z axis, which the shaft tilt turns into the tower top's roll (docs/openfast-reference.md).
"""

from __future__ import annotations

import argparse
import csv
from pathlib import Path

import numpy as np

from dlcrunner.io.formats import read_series
from dlcrunner.post.bands import band_amplitudes

BANDS = [
    ("below_1P", 0.0, 0.12),
    ("1P", 0.12, 0.20),
    ("tower_ss1", 0.25, 0.37),
    ("3P", 0.40, 0.52),
    ("3P_to_6P", 0.52, 0.85),
    ("6P", 0.85, 0.98),
    ("edge", 0.98, 1.30),
    ("9P", 1.30, 1.45),
    ("drivetrain", 1.80, 2.40),
]
"""(name, f_lo, f_hi [Hz])."""
CHANNELS = ["YawBrMxp", "TwrBsMxt", "YawBrFyp", "RotTorq", "LSSYaws"]


def _channel(series, name):
    if name != "LSSYaws":
        return series.channels[name], series.units[name]
    azimuth = np.radians(series.channels["Azimuth"])
    moment = series.channels["LSSGagMya"] * np.sin(azimuth) + series.channels["LSSGagMza"] * np.cos(azimuth)
    return moment, series.units["LSSGagMya"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", type=Path)
    parser.add_argument("--case", required=True)
    parser.add_argument("--start", type=float, required=True)
    parser.add_argument("--end", type=float, required=True)
    parser.add_argument("-o", "--output", type=Path, required=True)
    args = parser.parse_args()
    series = read_series(args.run)
    time = series.channels["Time"]
    keep = (time >= args.start) & (time <= args.end)
    rate = 1.0 / float(np.median(np.diff(time)))
    with args.output.open("w", newline="") as handle:
        handle.write(f"# {args.case}: band amplitudes over {args.start:g}-{args.end:g} s (tools/openfast_bands.py)\n")
        writer = csv.writer(handle)
        writer.writerow(["case", "channel", "unit", "band", "f_low", "f_high", "amplitude"])
        for name in CHANNELS:
            values, unit = _channel(series, name)
            amplitudes = band_amplitudes(values[keep], rate, [(low, high) for _, low, high in BANDS])
            for (band, low, high), amplitude in zip(BANDS, amplitudes, strict=True):
                writer.writerow([args.case, name, unit, band, low, high, f"{amplitude:.4g}"])


if __name__ == "__main__":
    main()
