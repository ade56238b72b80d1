#!/usr/bin/env python3
"""Convert the public reference turbine data into dlcrunner turbine templates.

Reads the OpenFAST/FAST input files collected in ``turbine-data/`` (see its ``PROVENANCE.md``)
for the NREL WindPACT 1.5 MW baseline and the NREL 5 MW land-based baseline and writes
``dlcrunner/templates/windpact_1.5mw.toml`` and ``dlcrunner/templates/nrel_5mw.toml`` following
``docs/template-schema.md``. Every number in the templates comes from the source files, from the
constants in ``tools/turbine_data/constants.py`` (each with its reference) or from a rule stated
in the template's ``[meta] provenance``; this converter is therefore the provenance of the
templates. The work is done by the package ``tools/turbine_data/``, one module per template part.

Usage::

    python tools/convert_turbine_data.py [--data DATA] [--out OUT]

DATA defaults to ``../shared/turbine-data`` next to the repository, OUT to the package's
``dlcrunner/templates``. The TOML is formatted by hand (no dependency); the result is checked by
reading it back with ``tomllib``.
"""

from __future__ import annotations

import argparse
import sys
import tomllib
from pathlib import Path

REPOSITORY = Path(__file__).resolve().parents[1]
if str(REPOSITORY) not in sys.path:
    sys.path.insert(0, str(REPOSITORY))  # dlcrunner from this checkout, installed or not

from turbine_data.sources import NREL_5MW, WINDPACT  # noqa: E402
from turbine_data.template import template_text  # noqa: E402

DEFAULT_DATA = REPOSITORY.parent / "shared" / "turbine-data"
DEFAULT_OUTPUT = REPOSITORY / "dlcrunner" / "templates"


def parse_arguments(argv: list[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--data", type=Path, default=DEFAULT_DATA, help="folder of the source data (default: %(default)s)"
    )
    parser.add_argument(
        "--out", type=Path, default=DEFAULT_OUTPUT, help="folder to write the templates to (default: %(default)s)"
    )
    args = parser.parse_args(argv)
    if not (args.data / "PROVENANCE.md").is_file():
        parser.error(f"{args.data} is not the turbine data folder (no PROVENANCE.md); give it with --data")
    return args


def main(argv: list[str] | None = None) -> int:
    args = parse_arguments(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    for turbine in (WINDPACT, NREL_5MW):
        text, figures = template_text(turbine, args.data)
        tomllib.loads(text)  # must parse
        path = args.out / f"{turbine.key}.toml"
        path.write_text(text, encoding="utf-8")
        modes = [(round(float(f), 2), round(float(z), 4)) for f, z in figures["modes"]]
        print(
            f"wrote {path}: Cp,max {figures['cp_max']:.4f} at TSR {figures['tsr_opt']:.2f}; "
            f"drivetrain modes {modes}; "
            f"rated wind {figures['rated_wind']} m/s; Cp at cut-in {figures['cut_in_cp']:.3f} "
            f"(TSR {figures['cut_in_tsr']:.2f})"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
