"""``dlc wind``: generate one turbulence box, write it (HAWC2 ``.bin`` set or TurbSim ``.bts``), print statistics."""

from __future__ import annotations

import math
import time
from pathlib import Path

import click

from dlcrunner.cli.app import FolderOrFile, load_model, main, reports_errors, turbine_options
from dlcrunner.config.case import case_default
from dlcrunner.errors import InputError


@main.command()
@turbine_options
@click.option("--wind-speed", type=float, required=True, help="Hub-height mean wind speed [m/s].")
@click.option("--ti", type=float, default=None, help="Turbulence intensity σ/V [-]; default: IEC NTM of the class.")
@click.option("--seed", type=int, default=1, show_default=True, help="Turbulence seed [-].")
@click.option("--model", type=click.Choice(["mann", "kaimal"]), default="mann", show_default=True, help="Box model.")
@click.option("--duration", type=float, default=case_default("duration"), show_default=True, help="Box period [s].")
@click.option(
    "--grid",
    "grid_text",
    default=None,
    metavar="NXxNYxNZ",
    help="Points along, across and up (e.g. 8192x32x32); default: the rule from the rotor and the duration.",
)
@click.option(
    "--format",
    "file_format",
    type=click.Choice(["hawc2", "turbsim"]),
    default="hawc2",
    show_default=True,
    help="hawc2: u.bin, v.bin, w.bin and box.json; turbsim: box.bts (mean wind and shear added).",
)
@click.option(
    "-o", "--output", type=FolderOrFile(file_okay=False, path_type=Path), required=True, help="Folder to write."
)
@reports_errors
def wind(turbine, overrides, wind_speed, ti, seed, model, duration, grid_text, file_format, output):
    """Generate a Mann or IEC Kaimal turbulence box for the turbine's rotor and print its statistics."""
    from dlcrunner.config import SimulationCase
    from dlcrunner.io.wind_boxes import write_hawc2_set, write_turbsim
    from dlcrunner.io.wind_cache import user_cache_folder
    from dlcrunner.wind.box import box_grid
    from dlcrunner.wind.generate import generate_box
    from dlcrunner.wind.shear import SHEAR_MODELS, shear_factor
    from dlcrunner.wind.turbulence import turbulence_sigma

    model_turbine = load_model(turbine, (f"wind.turbulence={model}", *overrides))  # the box made is --model's
    case = SimulationCase.from_dict(
        {"wind_speed": wind_speed, "ti": ti, "seed": seed, "duration": duration}, source="command line"
    )
    counts = _grid_counts(grid_text)
    rotor = model_turbine.rotor
    try:
        grid = box_grid(rotor.tip_radius, case.duration, case.wind_speed, nx=counts[0], ny=counts[1], nz=counts[2])
        sigma = turbulence_sigma(model_turbine, case)
        start = time.perf_counter()
        box = generate_box(
            model, grid, case.wind_speed, sigma, case.seed, rotor.hub_height, user_cache_folder(),
            kaimal_scaling=model_turbine.wind.kaimal_scaling,
            mann_high_frequency=model_turbine.wind.mann_high_frequency,
        )  # fmt: skip
        elapsed = time.perf_counter() - start
    except ValueError as error:
        raise InputError("command line", "--grid", str(error)) from error
    if file_format == "hawc2":
        written = write_hawc2_set(output, box, {"hub_height": rotor.hub_height, "turbine": model_turbine.meta.name})
    else:
        wind_room = model_turbine.wind

        def mean_speed(heights):
            return [
                case.wind_speed
                * shear_factor(
                    height, rotor.hub_height, SHEAR_MODELS[wind_room.shear_model],
                    wind_room.shear_exponent, wind_room.roughness_length,
                )
                for height in heights
            ]  # fmt: skip

        written = [write_turbsim(output / "box.bts", box, rotor.hub_height, mean_speed)]
    ny, nz = box.u.shape[1:]
    hub_u, hub_v, hub_w = (component[:, ny // 2, nz // 2] for component in (box.u, box.v, box.w))
    click.echo(
        f"{model} box {grid.nx} × {grid.ny} × {grid.nz}, Δx {grid.dx:.3g} m, Δy {grid.dy:.3g} m, Δz {grid.dz:.3g} m, "
        f"period {grid.nx * box.time_step:.1f} s ({box.time_step:.3g} s per plane), generated in {elapsed:.2f} s"
    )
    click.echo(
        f"target σ_u {sigma:.4g} m/s (TI {sigma / case.wind_speed:.4g}) at V {case.wind_speed:g} m/s, seed {seed}"
    )
    click.echo(
        f"near hub: σ_u {hub_u.std():.4g}, σ_v {hub_v.std():.4g}, σ_w {hub_w.std():.4g} m/s; "
        f"σ_v/σ_u {hub_v.std() / hub_u.std():.3f}, σ_w/σ_u {hub_w.std() / hub_u.std():.3f}, "
        f"ρ_uw {float((hub_u * hub_w).mean()) / (hub_u.std() * hub_w.std()):.3f}"
    )
    click.echo(
        f"whole box: σ_u {box.u.std():.4g}, σ_v {box.v.std():.4g}, σ_w {box.w.std():.4g} m/s, "
        f"min/max u {float(box.u.min()):.3g}/{float(box.u.max()):.3g} m/s"
    )
    for path in written:
        click.echo(f"wrote {path}")


def _grid_counts(text: str | None) -> tuple[int | None, int | None, int | None]:
    if text is None:
        return None, None, None
    parts = text.lower().split("x")
    try:
        counts = tuple(int(part) for part in parts)
    except ValueError:
        counts = ()
    if len(counts) != 3 or min(counts) < 2 or not all(math.isfinite(c) for c in counts):
        raise InputError("command line", "--grid", f"{text!r}: expected three point counts NXxNYxNZ, e.g. 8192x32x32")
    return counts
