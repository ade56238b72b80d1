"""CCBlade as WISDEM made the IEA-3.4's published table, on the decks of 2020 and of today.

Writes ``tests/data/iea_3.4mw/ccblade_published_decks.csv``: CCBlade (WISDEM 4.2.9, ``wisdem.ccblade``;
Ning 2014) at every row of ``tests/data/iea_3.4mw/performance_ccblade.dat`` (its wind speed, rotor speed
and pitch), with WISDEM's RotorSE defaults (``usecd=True``, ``nSector=4``, tip and hub loss, wake
rotation, CCBlade's smoothing-spline ``CCAirfoil``) and the rotor of an IEA-3.4-130-RWT OpenFAST deck:
TipRad, HubRad, PreCone, ShftTilt of ElastoDyn, hub height TowerHt + Twr2Shft − OverHang sin(ShftTilt),
BlSpn, BlCrvAC (CCBlade's ``precurve``), BlTwist, BlChord, BlAFID of the AeroDyn blade file, the first
table of each polar file; air density 1.225 kg/m^3, shear exponent 0.2. Columns per deck: the aerodynamic
power P [W] and thrust T [N] with the prebend (``curved``) and without (``straight``).

The table (commit d0e12b2, 23-Sep-2020) was made by a WISDEM run whose script is not in the repository;
``2020`` is the deck at the table's own commit (d0e12b2; its blade and polar files last changed in
9516602, 7-Jul-2020: TipRad 65 m), ``2023`` the deck the bundled template was imported from (c036f78:
TipRad 64.909 m, other polars). Export each ``openfast/`` folder with
``git -C IEA-3.4-130-RWT archive <commit> openfast | tar -x -C DIR`` and run, in a scratch environment
(CCBlade is not a dependency of dlcrunner)::

    /tmp/ccvenv/bin/python tools/ccblade_published_table.py DIR2020/openfast DIR2023/openfast \\
        > tests/data/iea_3.4mw/ccblade_published_decks.csv
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from ccblade_reference import TABLE, _ccblade  # noqa: E402

NAME = "IEA-3.4-130-RWT"


def _labels(path: Path) -> dict[str, str]:
    """``value  LABEL - text`` lines of an OpenFAST input file."""
    return {
        fields[1]: fields[0] for fields in (line.split() for line in path.read_text().splitlines()) if len(fields) > 1
    }


def _polar(path: Path) -> np.ndarray:
    """(alpha [deg], cl, cd) of the first table of an AeroDyn 15 polar file."""
    lines = path.read_text().splitlines()
    row = next(i for i, line in enumerate(lines) if "NumAlf" in line)
    count = int(lines[row].split()[0])
    return np.array([[float(v) for v in line.split()[:3]] for line in lines[row + 3 : row + 3 + count]])


def rotor(ccblade, deck: Path, curved: bool):
    """The deck's CCBlade rotor with WISDEM's RotorSE defaults."""
    ed = _labels(deck / f"{NAME}_ElastoDyn.dat")
    tip, hub = float(ed["TipRad"]), float(ed["HubRad"])
    tilt, overhang = float(ed["ShftTilt"]), float(ed["OverHang"])
    hub_height = float(ed["TowerHt"]) + float(ed["Twr2Shft"]) + overhang * math.sin(math.radians(tilt))
    blade = np.loadtxt(deck / f"{NAME}_AeroDyn15_blade.dat", skiprows=6)
    polars = [_polar(deck / "Airfoils" / f"{NAME}_AeroDyn15_Polar_{i - 1:02d}.dat") for i in blade[:, 6].astype(int)]
    airfoils = [ccblade.CCAirfoil(p[:, 0], [], p[:, 1], p[:, 2]) for p in polars]
    curve = dict(precurve=blade[:, 1], precurveTip=blade[-1, 1]) if curved else {}
    return ccblade.CCBlade(
        hub + blade[:, 0], blade[:, 5], blade[:, 4], airfoils, hub, tip, B=3, rho=1.225, hubHt=hub_height,
        precone=-float(ed["PreCone(1)"]), tilt=-tilt, shearExp=0.2, nSector=4, usecd=True, tiploss=True,
        hubloss=True, wakerotation=True, **curve,
    )  # fmt: skip


def main() -> None:
    ccblade = _ccblade()
    decks = {"2020": Path(sys.argv[1]), "2023": Path(sys.argv[2])}
    models = {f"{year}_{kind}": rotor(ccblade, deck, kind == "curved")
              for year, deck in decks.items() for kind in ("curved", "straight")}  # fmt: skip
    print("# CCBlade (WISDEM 4.2.9, RotorSE defaults) on the IEA-3.4-130-RWT decks of 2020 (d0e12b2) and 2023 "
          "(c036f78) at the rows of performance_ccblade.dat; tools/ccblade_published_table.py")  # fmt: skip
    print("# units: m/s, rpm, deg, W, N; P aerodynamic power, T rotor thrust")
    print(",".join(["wind_speed", "rotor_speed", "pitch"] + [f"{q}_{name}" for name in models for q in ("P", "T")]))
    for wind_speed, rpm, pitch in np.loadtxt(TABLE)[:, :3]:
        row = [wind_speed, rpm, pitch]
        for model in models.values():
            out = model.evaluate([wind_speed], [rpm], [pitch])
            out = out[0] if isinstance(out, tuple) else out
            row += [out["P"][0], out["T"][0]]
        print(",".join(f"{value:.9g}" for value in row))


if __name__ == "__main__":
    main()
