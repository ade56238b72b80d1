#!/usr/bin/env python3
"""Write the documentation pages generated from the code: ``docs/template-keys.md`` (every template key,
from the field definitions), ``docs/channels.md`` (the channel glossary, from ``dlcrunner/channels.py``)
``docs/iea-3.4mw-performance.md`` (the published IEA-3.4 table beside ``dlc steady``) and
``docs/openfast-steady-generated.md`` (the OpenFAST reference statistics beside a fresh run), both from
the tests' data by ``tools/verification_tables.py``.

Usage::

    python tools/generated_docs.py [--check]

``--check`` writes nothing and exits 1 when a committed page differs from what the code gives
(``make docs`` runs it before ``mkdocs build --strict``; tests check the same).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

REPOSITORY = Path(__file__).resolve().parents[1]
if str(REPOSITORY) not in sys.path:
    sys.path.insert(0, str(REPOSITORY))  # dlcrunner from this checkout, installed or not

from dlcrunner.config.schema_markdown import schema_markdown  # noqa: E402
from dlcrunner.glossary_markdown import glossary_markdown  # noqa: E402
from tools.verification_tables import openfast_markdown, performance_markdown  # noqa: E402

DOCS = REPOSITORY / "docs"
PAGES = {DOCS / "template-keys.md": schema_markdown, DOCS / "channels.md": glossary_markdown,
         DOCS / "iea-3.4mw-performance.md": performance_markdown,
         DOCS / "openfast-steady-generated.md": openfast_markdown}  # fmt: skip


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="exit 1 when a committed page is not current")
    arguments = parser.parse_args()
    stale = []
    for target, generate in PAGES.items():
        text = generate()
        if arguments.check:
            if not target.is_file() or target.read_text(encoding="utf-8") != text:
                stale.append(target)
            continue
        target.write_text(text, encoding="utf-8")
        print(f"wrote {target}")
    for target in stale:
        print(f"{target} is not current: run python tools/generated_docs.py", file=sys.stderr)
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main())
