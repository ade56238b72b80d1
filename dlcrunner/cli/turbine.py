"""``dlc turbine import`` and ``dlc turbine show``: bring a turbine in from an OpenFAST deck, and look at one."""

from __future__ import annotations

from pathlib import Path

import click

from dlcrunner.cli.app import format_frame, load_model, main, reports_errors, table_format_option
from dlcrunner.config import parse_override


@main.group()
def turbine():
    """Import a turbine from an OpenFAST deck or a windIO file, or show a template's key figures."""


@turbine.command(name="import")
@click.argument("source", type=click.Path(path_type=Path, dir_okay=False))
@click.option("-o", "--output", type=click.Path(path_type=Path, dir_okay=False), required=True,
              help="Template file to write (NAME.toml); then use it with --turbine NAME.toml.")  # fmt: skip
@click.option("--name", help="[meta] name of the template (default: the deck's file name).")
@click.option("--set", "overrides", multiple=True, metavar="SECTION.KEY=VALUE",
              help="Set a template value after the import, in the template's units; recorded in the "
                   "provenance. Repeatable.")  # fmt: skip
@click.option("--note", "notes", multiple=True, metavar="TEXT",
              help="Why the --set values were chosen (their source), for the provenance. Repeatable.")  # fmt: skip
@click.option("--structure-from", metavar="NAME|PATH",
              help="windIO only: template (bundled name or .toml) giving what the windIO file lacks: blade beam "
                   "properties, hub and nacelle masses, drivetrain stiffness, generator, site.")  # fmt: skip
@click.option("--force", is_flag=True, help="Overwrite an existing output file.")
@reports_errors
def import_(source, output, name, overrides, notes, structure_from, force):
    """Write a template from an OpenFAST .fst deck (ElastoDyn, AeroDyn 15, ServoDyn, ROSCO DISCON.IN)
    or a windIO 2.x .yaml file (IEA Wind Task 37 ontology).

    What the deck lacks (gearbox stages, DFIG data, frequency support, grid) comes from the bundled
    nrel_5mw template, what a windIO file lacks from --structure-from; each is listed as a warning.
    The template is validated before it is written.
    """
    from dlcrunner.errors import InputError
    from dlcrunner.io.paths import file_problem
    from dlcrunner.io.turbine_import import import_turbine, write_template

    problem = file_problem(source)
    if problem is not None:
        raise InputError(str(source), "", problem)
    if output.exists() and not force:
        raise InputError(str(output), "", "exists; give --force to overwrite it")
    if output.suffix != ".toml":
        raise InputError(str(output), "", "the template must be a .toml file")
    result = import_turbine(source, [parse_override(text) for text in overrides], name=name or output.stem,
                            notes=notes, output=str(output), structure_from=structure_from)  # fmt: skip
    for warning in result.warnings:
        click.echo(f"warning: {warning}", err=True)
    write_template(output, result.text)
    t = result.turbine
    click.echo(
        f"wrote {output}: {t.meta.name}, {t.generator.rated_power / 1e6:.4g} MW, rotor {2 * t.rotor.tip_radius:.4g} m, "
        f"hub {t.rotor.hub_height:.4g} m; use it with --turbine {output}"
    )


@turbine.command()
@click.argument("template", metavar="NAME|PATH")
@click.option("--provenance", is_flag=True, help="Also print the template's [meta] provenance text.")
@table_format_option
@reports_errors
def show(template, provenance, output_format):
    """Key figures of a turbine template (bundled name or .toml path), validated as --turbine loads it."""
    import pandas as pd

    model = load_model(template, ())
    rows = key_figures(model)
    frame = pd.DataFrame(rows, columns=["quantity", "value", "unit"])
    if output_format == "table":
        click.echo(f"{model.meta.name}\n{model.meta.description}\n")
        click.echo(frame.to_string(index=False, formatters={"value": lambda v: f"{v:.6g}"}))
    else:
        click.echo(format_frame(frame, output_format, {"quantity": "-", "value": "unit column", "unit": "-"}), nl=False)
    if provenance:
        click.echo("\n" + model.meta.provenance)


def key_figures(model) -> list[tuple[str, float, str]]:
    """(quantity, value, unit) of a turbine: rating, rotor, tower, drivetrain and the torque law's speeds."""
    r, c, d = model.rotor, model.control, model.drivetrain
    return [
        ("rated electrical power", model.generator.rated_power / 1e6, "MW"),
        ("rotor diameter", 2.0 * r.tip_radius, "m"),
        ("hub height", r.hub_height, "m"),
        ("blades", r.n_blades, "-"),
        ("blade mass", model.blade.mass, "kg"),
        ("rotor inertia", r.inertia, "kg m^2"),
        ("tower height", model.tower.height, "m"),
        ("tower-top mass", model.tower.top_mass, "kg"),
        ("gear ratio", d.gear_ratio, "-"),
        ("generator inertia (HSS)", d.generator_inertia, "kg m^2"),
        ("shaft stiffness (LSS)", d.lss_stiffness, "N m/rad"),
        ("minimum rotor speed", c.region15_generator_speed / d.gear_ratio, "rpm"),
        ("rated rotor speed", (c.pitch_reference_generator_speed or c.rated_generator_speed) / d.gear_ratio, "rpm"),
        ("rated generator torque", c.rated_generator_torque, "N m"),
        ("region-2 gain", c.region2_gain, "N m/(rad/s)^2"),
        ("cut-in wind speed", c.cut_in_wind_speed, "m/s"),
        ("cut-out wind speed", c.cut_out_wind_speed, "m/s"),
        ("airfoils", len(model.airfoils), "-"),
    ]
