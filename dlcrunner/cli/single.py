"""``dlc sim``, ``dlc steady`` and ``dlc modes``: one turbine, one case or its steady curve and modes."""

from __future__ import annotations

import math
import time
from pathlib import Path

import click

from dlcrunner import __version__
from dlcrunner.cli.app import (
    FolderOrFile,
    controller_option,
    explaining_compiles,
    format_frame,
    gearbox_option,
    load_model,
    main,
    reports_errors,
    table_format_option,
    turbine_options,
)
from dlcrunner.config import SimulationCase
from dlcrunner.config.case import case_default
from dlcrunner.errors import InputError, SimulationError

OPENFAST_SUFFIXES = (".outb", ".out")
"""Files ``dlc sim`` writes with OpenFAST's channel names unless ``--names`` says otherwise."""


@main.command()
@turbine_options
@click.option("--wind-speed", type=float, required=True, help="Hub-height mean wind speed [m/s].")
@click.option(
    "--ti",
    type=float,
    default=None,
    help="Turbulence intensity σ/V [-]; default: IEC NTM of the template's class; 0 = steady wind.",
)
@click.option("--seed", type=int, default=1, show_default=True, help="Turbulence seed [-].")
@click.option("--duration", type=float, default=case_default("duration"), show_default=True, help="Simulated time [s].")
@click.option(
    "--event-time",
    type=float,
    default=case_default("event_time"),
    show_default=True,
    help="Time of the generation loss [s].",
)
@click.option(
    "--event-size",
    type=float,
    default=0.0,
    show_default=True,
    help="Generation lost [pu of the system base grid.S_base].",
)
@controller_option()
@gearbox_option
@click.option(
    "-o",
    "--output",
    type=FolderOrFile(dir_okay=False, path_type=Path),
    default=Path("ts.parquet"),
    show_default=True,
    help="File to write, format by extension: .parquet, .csv (units in the header), OpenFAST .outb or .out, "
    "HAWC2 .sel (with its binary .dat).",
)
@click.option(
    "--names",
    type=click.Choice(["dlcrunner", "openfast"]),
    default=None,
    help="Channel names: the glossary's, or OpenFAST's (GenTq, RotSpeed, …) in OpenFAST's units [N-m, N, W], "
    "ten-character ones (GridFreq, …) for the channels OpenFAST lacks. Default: openfast for .outb and .out "
    "(what OpenFAST's readers expect), dlcrunner otherwise.",
)
@click.option(
    "--outb-format",
    type=click.Choice(["int16", "float64"]),
    default="int16",
    show_default=True,
    help=".outb channels: int16 (FileFmtID 4, as OpenFAST writes it, 1/65535 of each channel's range; every reader "
    "opens it) or float64 (FileFmtID 3, exact, names of 10 characters; weio/pyDatView need use_buffer=True).",
)
@reports_errors
def sim(turbine, overrides, output, names, outb_format, **options):
    """Simulate one case and write its time series (one column per channel), format by extension."""
    from dlcrunner.io.formats import WRITE_SUFFIXES, write_series
    from dlcrunner.io.formats.names import renamed
    from dlcrunner.simulation.run import simulate

    if output.suffix.lower() not in WRITE_SUFFIXES:
        allowed = ", ".join(WRITE_SUFFIXES)
        raise InputError(str(output), "extension", f"{output.suffix or '(none)'!r}: allowed {allowed}")
    model = load_model(turbine, overrides)
    from dlcrunner.simulation.setup import check_turbine

    case = SimulationCase.from_dict(options, source="command line")  # the options are the case's keys
    given = click.get_current_context().get_parameter_source("event_time") is not click.core.ParameterSource.DEFAULT
    if (case.event_size != 0.0 or given) and case.event_time >= case.duration:  # the default needs no event
        at, end = options["event_time"], options["duration"]
        raise InputError(
            "command line", "--event-time", f"{at!r} s must be < --duration ({end!r} s): the event would not happen"
        )
    from dlcrunner.campaign.runner import check_wind_speed

    check_wind_speed(model, case.wind_speed, "command line: --wind-speed")
    start = time.perf_counter()
    with explaining_compiles():  # first: designing the controller compiles too
        check_turbine(model, "--set" if overrides else "--turbine")  # bad input, exit 2, as dlc run says it
        result = simulate(model, case)
    wall = time.perf_counter() - start
    if names is None:
        names = "openfast" if output.suffix.lower() in OPENFAST_SUFFIXES else "dlcrunner"
    written, units = renamed(result.channels, result.units, names, "simulation")
    text = (
        f"dlcrunner sim: turbine {turbine}, wind {case.wind_speed} m/s, ti {case.ti}, seed {case.seed}, "
        f"controller {case.controller}, gearbox {case.gearbox}, event {case.event_size} pu at {case.event_time} s"
    )
    program, metadata = f"dlcrunner {__version__}", {**result.metadata(), "units": units}
    write_series(output, written, units, metadata, text, program, compressed=outb_format == "int16")
    channels = result.channels
    frequency = channels["grid_frequency"]
    click.echo(f"wrote {output} ({len(channels['time'])} samples, {len(channels)} channels) in {wall:.2f} s")
    click.echo(
        f"  rotor speed {channels['rotor_speed'].min():.2f}..{channels['rotor_speed'].max():.2f} rpm, "
        f"max LSS torque {channels['lss_torque'].max():.1f} kNm, "
        f"mean power {channels['power_electric'].mean():.1f} kW"
    )
    if case.event_size != 0.0:
        i = int(frequency.argmin())
        click.echo(f"  frequency nadir {frequency[i]:.4f} Hz at t = {channels['time'][i]:.2f} s")


@main.command()
@turbine_options
@click.option("--wind-step", type=float, default=1.0, show_default=True, help="Wind speed step of the curve [m/s].")
@controller_option("Controller (deloaded shifts the curve).")
@table_format_option
@reports_errors
def steady(turbine, overrides, wind_step, controller, output_format):
    """Steady operating curve from cut-in to cut-out wind speed."""
    import numpy as np
    import pandas as pd

    from dlcrunner.control.operating_curve import steady_point

    model = load_model(turbine, overrides)
    if not wind_step > 0:
        raise InputError("command line", "wind_step", f"{wind_step!r} m/s must be > 0")
    c = model.control
    rows = []
    for v in np.arange(c.cut_in_wind_speed, c.cut_out_wind_speed + 1e-9, wind_step):
        try:
            p = steady_point(model, float(v), controller)
        except ValueError as error:
            raise SimulationError(str(error)) from error
        rows.append(
            {
                "wind_speed": p.wind_speed,
                "rotor_speed": p.rotor_speed * 30.0 / math.pi,
                "pitch": math.degrees(p.pitch),
                "power": p.aero_power * model.generator.efficiency * 1e-3,
                "aero_power": p.aero_power * 1e-3,
                "thrust": p.thrust * 1e-3,
                "cp": p.power_coefficient,
                "ct": p.thrust_coefficient,
                "tsr": p.tip_speed_ratio,
                "region": p.region,
            }
        )
    frame = pd.DataFrame(rows)
    units = {
        "wind_speed": "m/s",
        "rotor_speed": "rpm",
        "pitch": "deg",
        "power": "kW",
        "aero_power": "kW",
        "thrust": "kN",
        "cp": "-",
        "ct": "-",
        "tsr": "-",
        "region": "-",
    }
    click.echo(format_frame(frame, output_format, units), nl=False)


@main.command()
@turbine_options
@controller_option("Controller of the operating curve of --campbell (deloaded shifts it).")
@gearbox_option
@click.option(
    "--locked-generator",
    is_flag=True,
    help="Hold the generator fixed to the nacelle (no generator DOF), as Jonkman 2009 Table 9-1.",
)
@click.option(
    "--campbell",
    is_flag=True,
    help="Campbell table: each mode's frequency along the operating curve, cut-in to rated, with 1P, 3P, 6P.",
)
@click.option("--wind-step", type=float, default=1.0, show_default=True, help="Wind speed step of --campbell [m/s].")
@click.option(
    "--decoupled",
    is_flag=True,
    help="Each subsystem alone: the drivetrain model's torsional modes and the tower's first modes with the "
    "rotor-nacelle mass on top (what the time loop rings at with rigid blades).",
)
@table_format_option
@reports_errors
def modes(turbine, overrides, controller, gearbox, locked_generator, campbell, wind_step, decoupled, output_format):
    """Natural frequencies [Hz] and damping of the full system (tower, blades, rotor, drivetrain), parked by default."""
    from dlcrunner.structure.system_modes import N_BLADES

    model = load_model(turbine, overrides)
    if not decoupled and model.rotor.n_blades != N_BLADES:
        allowed = f"the full-system model needs {N_BLADES} blades (--decoupled takes any)"
        raise InputError("turbine", "rotor.n_blades", f"{model.rotor.n_blades!r}: {allowed}")
    if decoupled:
        frame, units = _decoupled_modes(model, gearbox)
    elif campbell:
        frame, units = _campbell_table(model, controller, gearbox, locked_generator, wind_step)
    else:
        frame, units = _system_modes_table(model, gearbox, locked_generator)
    click.echo(format_frame(frame, output_format, units), nl=False)


def _system_modes_table(model, gearbox, locked_generator):
    import pandas as pd

    from dlcrunner.structure.system_modes import system_modes

    found = system_modes(model, 0.0, gearbox=gearbox, locked_generator=locked_generator)
    rows = [
        {
            "mode": m.name,
            "frequency": m.frequency,
            "damped_frequency": m.damped_frequency,
            "damping_ratio": m.damping_ratio,
            "participation": ", ".join(
                f"{group} {share:.2f}"
                for group, share in sorted(m.participation.items(), key=lambda item: -item[1])[:3]
                if share >= 0.05
            ),
        }
        for m in found
    ]
    units = {"mode": "-", "frequency": "Hz", "damped_frequency": "Hz", "damping_ratio": "-", "participation": "-"}
    return pd.DataFrame(rows), units


def _campbell_table(model, controller, gearbox, locked_generator, wind_step):
    import pandas as pd

    from dlcrunner.structure.campbell import HARMONICS, campbell_diagram, operating_rotor_speeds

    if not wind_step > 0:
        raise InputError("command line", "wind_step", f"{wind_step!r} m/s must be > 0")
    try:
        winds, speeds = operating_rotor_speeds(model, controller, wind_step)
        diagram = campbell_diagram(model, winds, speeds, gearbox=gearbox, locked_generator=locked_generator)
    except ValueError as error:
        raise SimulationError(str(error)) from error
    columns = {"wind_speed": diagram.wind_speed, "rotor_speed": diagram.rotor_speed * 30.0 / math.pi}
    columns.update({f"{n}P": diagram.harmonic(n) for n in HARMONICS})
    columns.update({name: diagram.frequency[:, j] for j, name in enumerate(diagram.names)})
    units = {name: "Hz" for name in columns} | {"wind_speed": "m/s", "rotor_speed": "rpm"}
    return pd.DataFrame(columns), units


def _decoupled_modes(model, gearbox):
    import pandas as pd

    from dlcrunner.drivetrain import build_drivetrain
    from dlcrunner.drivetrain import modes as drivetrain_modes
    from dlcrunner.drivetrain.room import drivetrain_parameters
    from dlcrunner.structure.tower_shapes import tower_shapes

    linear = build_drivetrain(gearbox, drivetrain_parameters(model))
    rows = [
        {
            "mode": m.name,
            "frequency": m.frequency,
            "damped_frequency": m.damped_frequency,
            "damping_ratio": m.damping_ratio,
        }
        for m in drivetrain_modes(linear)
    ]
    zeta = model.tower.damping_ratio
    for direction, label in (("fore_aft", "fore-aft"), ("side_side", "side-to-side")):
        f = float(tower_shapes(model.tower, model.tower.top_mass, direction).frequency[0])
        rows.append(
            {
                "mode": f"tower 1st {label} (structural damping only)",
                "frequency": f,
                "damped_frequency": f * math.sqrt(1.0 - zeta**2),
                "damping_ratio": zeta,
            }
        )
    units = {"mode": "-", "frequency": "Hz", "damped_frequency": "Hz", "damping_ratio": "-"}
    return pd.DataFrame(rows), units
