"""CCBlade on the bundled iea_3.4mw rotor: writes tests/data/iea_3.4mw/ccblade_template_rotor.csv.

An independent implementation of the steady BEM for ``tests/aero/test_coned_bem.py`` and the
IEA-3.4 template tests. It reads the template TOML itself (no dlcrunner import) and runs CCBlade
(WISDEM 4.2.9, ``wisdem.ccblade``; Ning 2014) at every row of the published performance table
``tests/data/iea_3.4mw/performance_ccblade.dat`` (its rotor speed and pitch), with:

- the template's stations r = hub_radius + span, chord, twist, the airfoil tables (alpha, cl, cd),
  hub and tip radius, 3 blades, air density;
- ``planar``: precone = tilt = shear = 0; ``coned``: precone = −rotor.precone, tilt = −rotor.shaft_tilt
  (ElastoDyn's signs), shearExp = wind.shear_exponent, hubHt = rotor.hub_height, nSector = 8;
- ``usecd=False`` (drag not in the induction, dlcrunner's and AeroDyn's default), tip and hub loss on;
- ``linear``: the airfoil tables interpolated linearly in the angle of attack (dlcrunner's polars), and the
  root and tip stations (where Prandtl's factor is zero) left out, so that CCBlade's quadrature over
  [Rhub, r_1 … r_n−1, Rtip] with zero end loads is the trapezoidal rule on the template's stations;
- ``spline``: CCBlade's own CCAirfoil (a smoothing bicubic spline, s = 0.01 on cl, 0.001 on cd) and
  all stations (CCBlade moves the first and last inward), as WISDEM made the published table;
- ``curved``: the coned rotor with the blade's prebend, CCBlade's ``precurve`` = the template's
  blade.precurve (AeroDyn BlCrvAC, positive downwind; ``precurveTip`` its tip value), as WISDEM passes
  the blade reference axis' x to CCBlade.

Run it in a scratch environment (CCBlade is not a dependency of dlcrunner)::

    python3 -m venv /tmp/ccvenv && /tmp/ccvenv/bin/pip install --no-deps wisdem==4.2.9 numpy scipy
    /tmp/ccvenv/bin/python tools/ccblade_reference.py > tests/data/iea_3.4mw/ccblade_template_rotor.csv

``wisdem/__init__.py`` imports OpenMDAO; only ``wisdem.ccblade`` is loaded here, past that import.
"""

from __future__ import annotations

import importlib.util
import math
import sys
import tomllib
import types
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
TEMPLATE = ROOT / "dlcrunner" / "templates" / "iea_3.4mw.toml"
TABLE = ROOT / "tests" / "data" / "iea_3.4mw" / "performance_ccblade.dat"


def _ccblade():
    """wisdem.ccblade.ccblade without wisdem/__init__.py (which needs OpenMDAO)."""
    spec = importlib.util.find_spec("wisdem")
    if spec is None or not spec.submodule_search_locations:
        sys.exit("needs wisdem 4.2.9 (pip install --no-deps wisdem==4.2.9 numpy scipy)")
    folder = list(spec.submodule_search_locations)[0]
    for name, path in (("wisdem", folder), ("wisdem.ccblade", folder + "/ccblade")):
        module = types.ModuleType(name)
        module.__path__ = [path]
        sys.modules[name] = module
    from wisdem.ccblade import ccblade

    return ccblade


class LinearAirfoil:
    """An airfoil table interpolated linearly in the angle of attack (CCAirfoil's evaluate interface)."""

    def __init__(self, alpha_deg, cl, cd):
        self.alpha = np.radians(np.asarray(alpha_deg, dtype=float))
        self.cl = np.asarray(cl, dtype=float)
        self.cd = np.asarray(cd, dtype=float)

    def evaluate(self, alpha, reynolds, return_cm=False):
        return np.interp(alpha, self.alpha, self.cl), np.interp(alpha, self.alpha, self.cd)


def main() -> None:
    ccblade = _ccblade()
    template = tomllib.loads(TEMPLATE.read_text())
    rotor, blade, wind = template["rotor"], template["blade"], template["wind"]
    radius = rotor["hub_radius"] + np.asarray(blade["span"])
    chord = np.asarray(blade["chord"])
    twist = np.asarray(blade["twist"])
    tables = [template["airfoils"][name] for name in blade["airfoil"]]
    linear = [LinearAirfoil(t["alpha"], t["cl"], t["cd"]) for t in tables]
    spline = [ccblade.CCAirfoil(np.asarray(t["alpha"]), [], np.asarray(t["cl"]), np.asarray(t["cd"])) for t in tables]
    rho, tip, hub = wind["air_density"], rotor["tip_radius"], rotor["hub_radius"]
    coned = dict(precone=-rotor["precone"], tilt=-rotor["shaft_tilt"], shearExp=wind["shear_exponent"])
    planar = dict(precone=0.0, tilt=0.0, shearExp=0.0)
    inner = slice(1, -1)

    precurve = np.asarray(blade.get("precurve", np.zeros(radius.size)), dtype=float)

    def model(airfoils, stations, geometry, curved=False):
        curve = dict(precurve=precurve[stations], precurveTip=precurve[-1]) if curved else {}
        return ccblade.CCBlade(
            radius[stations], chord[stations], twist[stations], airfoils[stations], hub, tip, B=rotor["n_blades"],
            rho=rho, hubHt=rotor["hub_height"], nSector=8, usecd=False, tiploss=True, hubloss=True, **geometry,
            **curve,
        )  # fmt: skip

    models = {
        "planar_linear": model(linear, inner, planar),
        "coned_linear": model(linear, inner, coned),
        "planar_spline": model(spline, slice(None), planar),
        "coned_spline": model(spline, slice(None), coned),
        "curved_linear": model(linear, inner, coned, curved=True),
        "curved_spline": model(spline, slice(None), coned, curved=True),
    }
    area = math.pi * tip**2
    columns = ["wind_speed", "rotor_speed", "pitch", "tip_speed_ratio"]
    columns += [f"{quantity}_{name}" for name in models for quantity in ("cp", "ct")]
    print("# CCBlade (WISDEM 4.2.9) on the bundled iea_3.4mw rotor at the rows of performance_ccblade.dat; "
          "tools/ccblade_reference.py")  # fmt: skip
    print("# units: m/s, rpm, deg, -; cp = P/(0.5 rho pi R^2 V^3), ct = T/(0.5 rho pi R^2 V^2), R = tip_radius")
    print(",".join(columns))
    for wind_speed, rpm, pitch in np.loadtxt(TABLE)[:, :3]:
        row = [wind_speed, rpm, pitch, rpm * math.pi / 30.0 * tip / wind_speed]
        for rotor_model in models.values():
            out = rotor_model.evaluate([wind_speed], [rpm], [pitch])
            out = out[0] if isinstance(out, tuple) else out
            row += [out["P"][0] / (0.5 * rho * area * wind_speed**3), out["T"][0] / (0.5 * rho * area * wind_speed**2)]
        print(",".join(f"{value:.8g}" for value in row))


if __name__ == "__main__":
    main()
