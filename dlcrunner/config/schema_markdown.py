"""The reference of every template key as Markdown, generated from the field definitions.

``python tools/generated_docs.py`` writes it to ``docs/template-keys.md``; a test checks that the committed
file is what the fields give, so the reference cannot drift from the code. The same rows feed ``dlc keys``
(:func:`dlcrunner.config.fields.field_rows`).
"""

from __future__ import annotations

from dlcrunner.config.fields import field_rows

HEADER = """# Template keys (generated)

Generated from the field definitions (`dlcrunner/config/turbine.py`) by `python tools/generated_docs.py`;
do not edit. `dlc keys [--turbine T]` prints the same with a turbine's values. The meaning of each section,
the conventions and the provenance are in the [template schema](template-schema.md). Keys are set in a
template `.toml`, with `--set section.key=value` or as a load-case table column named like the key.
`<channel>` stands for a channel of the [glossary](channels.md).
"""


def _cell(text) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def schema_markdown() -> str:
    """Every template key, one table per top-level section: key, type, unit, default, allowed, meaning."""
    from dlcrunner.config.turbine import Turbine

    lines = [HEADER]
    section = None
    for row in field_rows(Turbine):
        top = row["key"].split(".", 1)[0]
        if top != section:
            section = top
            lines += ["", f"## [{section}]", "", "| key | type | unit | default | allowed | meaning |"]
            lines.append("|---|---|---|---|---|---|")
        cells = (f"`{row['key']}`", row["type"], row["unit"], row["default"], row["allowed"], row["description"])
        lines.append("| " + " | ".join(_cell(cell) for cell in cells) + " |")
    return "\n".join(lines) + "\n"
