"""``dlc keys``, ``dlc templates`` and ``dlc examples``: what a template can say, and what is bundled."""

from __future__ import annotations

from pathlib import Path

import click

from dlcrunner.cli.app import (
    FolderOrFile,
    format_frame,
    json_frame,
    load_model,
    main,
    reports_errors,
    table_format_option,
    turbine_options,
)


@main.command()
@turbine_options
@table_format_option
@reports_errors
def keys(turbine, overrides, output_format):
    """Every template key with its unit, the turbine's value, default, allowed values and meaning."""
    import pandas as pd

    from dlcrunner.config import Turbine
    from dlcrunner.config.fields import field_rows

    model = load_model(turbine, overrides)
    if output_format == "table":
        click.echo(keys_text(field_rows(Turbine, model)), nl=False)
        return
    import json

    rows = field_rows(Turbine, model, full=True)  # every value whole: [17 values] is for reading only
    units = {column: "-" for column in rows[0]}
    if output_format == "json":
        click.echo(json.dumps({"units": units, "rows": rows}, indent=1, default=str))
        return
    as_text = {key: [json.dumps(row[key], default=str) if not isinstance(row[key], str) else row[key] for row in rows]
               for key in ("value", "default")}  # fmt: skip
    frame = pd.DataFrame(rows).assign(**as_text)  # a list or table as its JSON text in one cell
    click.echo(format_frame(frame, output_format, units), nl=False)


KEYS_WIDTH = 100
"""Width of the text of ``dlc keys`` [characters]."""


def keys_text(rows: list[dict], width: int = KEYS_WIDTH) -> str:
    """``dlc keys`` as text in ``width`` columns: per key a line ``key  type [unit] = value`` and, indented,
    its default, allowed values and meaning, wrapped."""
    import textwrap

    lines = []
    for row in rows:
        unit = f" [{row['unit']}]" if row["unit"] not in ("", "-") else ""
        value = f" = {row['value']}" if row["value"] != "" else ""
        lines.append(textwrap.shorten(f"{row['key']}  {row['type']}{unit}{value}", width, placeholder="..."))
        default = row["default"] if row["default"] != "" else '""'
        details = [f"default {default}"] + ([f"allowed {row['allowed']}"] if row["allowed"] else [])
        text = f"{row['description']} ({'; '.join(details)})"
        lines += textwrap.wrap(text, width, initial_indent="    ", subsequent_indent="    ")
    return "\n".join(lines) + "\n"


@main.command()
@table_format_option
@reports_errors
def templates(output_format):
    """The bundled turbine templates and the named grid sets (grid.preset)."""
    import pandas as pd

    from dlcrunner.grid.presets import GRID_PRESETS
    from dlcrunner.io.templates import available_templates, load_turbine

    turbines = []
    for name in available_templates():
        t = load_turbine(name)
        turbines.append(
            {
                "template": name,
                "turbine": t.meta.name,
                "rating": t.generator.apparent_power / 1e6,
                "rotor_diameter": 2.0 * t.rotor.tip_radius,
                "hub_height": t.rotor.hub_height,
                "grid_preset": t.grid.preset,
            }
        )
    grids = [
        {
            "grid_preset": p.name,
            "prime_mover": p.values["prime_mover"],
            "M": p.values["M"],
            "Kp": p.values["Kp"],
            "Ki": p.values["Ki"],
            "source": p.source,
        }
        for p in GRID_PRESETS.values()
    ]
    turbine_units = {"template": "-", "turbine": "-", "rating": "MVA", "rotor_diameter": "m", "hub_height": "m",
                     "grid_preset": "-"}  # fmt: skip
    grid_units = {"grid_preset": "-", "prime_mover": "-", "M": "s", "Kp": "pu/pu", "Ki": "pu/(pu s)", "source": "-"}
    tables = {"turbines": pd.DataFrame(turbines), "grids": pd.DataFrame(grids)}
    if output_format == "json":  # one document: {"turbines": {units, rows}, "grids": {units, rows}}
        import json

        data = {name: json_frame(frame, turbine_units | grid_units) for name, frame in tables.items()}
        click.echo(json.dumps(data, indent=1))
    elif output_format == "csv":  # one table, as pandas reads a stream: a `table` column tells the rows apart
        both = pd.concat([frame.assign(table=name) for name, frame in tables.items()], ignore_index=True)
        both = both[["table", *(c for c in both.columns if c != "table")]]
        click.echo(format_frame(both, "csv", {"table": "-"} | turbine_units | grid_units), nl=False)
    else:
        click.echo(format_frame(tables["turbines"], output_format, turbine_units))
        short = tables["grids"]["source"].map(lambda text: text if len(text) <= 60 else text[:57] + "...")
        click.echo(format_frame(tables["grids"].assign(source=short), output_format, grid_units), nl=False)


@main.command()
@click.option(
    "-o",
    "--output",
    "folder",
    type=FolderOrFile(file_okay=False, path_type=Path),
    default=Path("dlc_tables"),
    show_default=True,
    help="Folder to write the tables into (created when missing).",
)
@click.option("--force", is_flag=True, help="Replace a file of the same name that has other content.")
@reports_errors
def examples(folder, force):
    """Write the bundled load-case tables (smoke, demo, study, IEC DLC 1.2, frequency support) into a folder.

    Run one with ``dlc run FOLDER/smoke.csv -o out``; edit a copy to make your own campaign.
    """
    from dlcrunner.io.examples import available_examples, write_examples

    written = set(write_examples(folder, overwrite=force))
    for name in available_examples():
        path = folder / name
        state = "written" if path in written else "unchanged"
        click.echo(f"{path}  ({state})")
    click.echo(f"try: dlc run {folder / 'smoke.csv'} -o results/smoke", err=True)
