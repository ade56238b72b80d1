"""The ``dlc`` command line. Only this module prints or exits."""

from __future__ import annotations

import functools
import math
import sys
import time
from pathlib import Path

import click

from dlcrunner import __version__
from dlcrunner.config import CONTROLLER_NAMES, GEARBOX_NAMES, SimulationCase, parse_override
from dlcrunner.config.case import case_default
from dlcrunner.config.tolerances import ABSOLUTE_FLOOR_SHARE, envelope_tolerances
from dlcrunner.control.controllers import CONTROLLERS
from dlcrunner.errors import DlcError, InputError, SimulationError

EXIT_FAILED = 1
EXIT_BAD_INPUT = 2
EXIT_INTERRUPTED = 130

CONTROLLER_HELP = "Frequency-support controller: " + "; ".join(f"{c.name}: {c.summary}" for c in CONTROLLERS.values())


def _reports_errors(command):
    """Turn dlcrunner errors into one line on stderr and an exit code, never a traceback."""

    @functools.wraps(command)
    def wrapper(*args, **kwargs):
        try:
            return command(*args, **kwargs)
        except InputError as error:
            click.echo(f"error: {error}", err=True)
            sys.exit(EXIT_BAD_INPUT)
        except SimulationError as error:
            click.echo(f"error: simulation failed: {error}", err=True)
            sys.exit(EXIT_FAILED)
        except DlcError as error:
            click.echo(f"error: {error}", err=True)
            sys.exit(EXIT_FAILED)
        except KeyboardInterrupt:
            click.echo(
                "\ninterrupted: every job that had finished is kept; run the same command again to resume",
                err=True,
            )
            sys.exit(EXIT_INTERRUPTED)
        except OSError as error:  # a file or folder the command cannot write or read
            where = f"{error.filename}: " if error.filename else ""
            click.echo(f"error: {where}{error.strerror or error}", err=True)
            sys.exit(EXIT_FAILED)

    return wrapper


def _turbine_options(command):
    command = click.option(
        "--set",
        "overrides",
        multiple=True,
        metavar="SECTION.KEY=VALUE",
        help="Override any template parameter, in the template's units, e.g. "
        "--set control.inertial.H_wt=6 [s] or --set grid.M=10 [s]. Repeatable.",
    )(command)
    command = click.option(
        "--turbine",
        default="windpact_1.5mw",
        show_default=True,
        metavar="NAME|PATH",
        help="Bundled template name (windpact_1.5mw, nrel_5mw) or path to a template .toml file.",
    )(command)
    return command


_table_format_option = click.option(
    "--format",
    "output_format",
    type=click.Choice(["table", "csv"]),
    default="table",
    show_default=True,
    help="Output format.",
)


def _load(turbine: str, overrides: tuple[str, ...]):
    from dlcrunner.io.templates import load_turbine

    return load_turbine(turbine, [parse_override(text) for text in overrides])


def _format_frame(frame, output_format: str, units: dict[str, str]) -> str:
    """Frame as CSV or as an aligned table, each column headed ``name [unit]``."""
    labelled = frame.rename(columns=lambda c: f"{c} [{units.get(c, '-')}]")
    if output_format == "csv":
        return labelled.to_csv(index=False, float_format="%.6g")
    return labelled.to_string(index=False, float_format=lambda v: f"{v:.4g}") + "\n"


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="dlc")
def main():
    """dlcrunner: design-load-case campaigns for wind turbines giving grid frequency support.

    A co-simulation kernel couples a turbine (BEM rotor, torsional drivetrain, generator,
    torque and pitch control, frequency-support controllers) with a power-system frequency
    model. Units are SI unless an option says otherwise.
    """


@main.command()
@_turbine_options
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
@click.option(
    "--controller",
    type=click.Choice(CONTROLLER_NAMES),
    default=case_default("controller"),
    show_default=True,
    help=CONTROLLER_HELP,
)
@click.option(
    "--gearbox",
    type=click.Choice(GEARBOX_NAMES),
    default=case_default("gearbox"),
    show_default=True,
    help="Drivetrain torsional model.",
)
@click.option(
    "-o",
    "--output",
    type=click.Path(dir_okay=False, path_type=Path),
    default=Path("ts.parquet"),
    show_default=True,
    help="File to write, format by extension: .parquet, .csv (units in the header), OpenFAST .outb or .out, "
    "HAWC2 .sel (with its binary .dat).",
)
@click.option(
    "--names",
    type=click.Choice(["dlcrunner", "openfast"]),
    default="dlcrunner",
    show_default=True,
    help="Channel names: the glossary's, or OpenFAST's (GenTq, RotSpeed, …) in OpenFAST's units [N-m, N, W].",
)
@click.option(
    "--outb-format",
    type=click.Choice(["float64", "int16"]),
    default="float64",
    show_default=True,
    help=".outb channels: float64 (FileFmtID 3, exact) or int16 (FileFmtID 4, 1/65535 of each channel's range).",
)
@_reports_errors
def sim(turbine, overrides, output, names, outb_format, **options):
    """Simulate one case and write its time series (one column per channel), format by extension."""
    from dlcrunner.io.formats import WRITE_SUFFIXES, write_series
    from dlcrunner.io.formats.names import renamed
    from dlcrunner.simulation.run import simulate

    if output.suffix.lower() not in WRITE_SUFFIXES:
        allowed = ", ".join(WRITE_SUFFIXES)
        raise InputError(str(output), "extension", f"{output.suffix or '(none)'!r}: allowed {allowed}")
    model = _load(turbine, overrides)
    case = SimulationCase.from_dict(options, source="command line")  # the options are the case's keys
    if case.event_size != 0.0 and case.event_time > case.duration:
        at, end = options["event_time"], options["duration"]
        raise InputError("command line", "event_time", f"{at!r} s is after the end of the run ({end!r} s)")
    start = time.perf_counter()
    result = simulate(model, case)
    wall = time.perf_counter() - start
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
@_turbine_options
@click.option("--wind-step", type=float, default=1.0, show_default=True, help="Wind speed step of the curve [m/s].")
@click.option(
    "--controller",
    type=click.Choice(CONTROLLER_NAMES),
    default=case_default("controller"),
    show_default=True,
    help="Controller (deloaded shifts the curve).",
)
@_table_format_option
@_reports_errors
def steady(turbine, overrides, wind_step, controller, output_format):
    """Steady operating curve from cut-in to cut-out wind speed."""
    import numpy as np
    import pandas as pd

    from dlcrunner.control.operating_curve import steady_point

    model = _load(turbine, overrides)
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
    click.echo(_format_frame(frame, output_format, units), nl=False)


@main.command()
@_turbine_options
@click.option(
    "--gearbox",
    type=click.Choice(GEARBOX_NAMES),
    default=case_default("gearbox"),
    show_default=True,
    help="Drivetrain torsional model.",
)
@_table_format_option
@_reports_errors
def modes(turbine, overrides, gearbox, output_format):
    """Eigenfrequencies [Hz] and damping ratios of the linearised drivetrain and the tower's first modes."""
    import pandas as pd

    from dlcrunner.drivetrain import build_drivetrain
    from dlcrunner.drivetrain import modes as drivetrain_modes
    from dlcrunner.drivetrain.room import drivetrain_parameters
    from dlcrunner.structure.tower_modes import tower_mode

    model = _load(turbine, overrides)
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
        f = tower_mode(model.tower, model.tower.top_mass, direction).frequency
        rows.append(
            {
                "mode": f"tower 1st {label} (structural damping only)",
                "frequency": f,
                "damped_frequency": f * math.sqrt(1.0 - zeta**2),
                "damping_ratio": zeta,
            }
        )
    frame = pd.DataFrame(rows)
    units = {"mode": "-", "frequency": "Hz", "damped_frequency": "Hz", "damping_ratio": "-"}
    click.echo(_format_frame(frame, output_format, units), nl=False)


def _expand(tables):
    from dlcrunner.campaign.tables import expand_tables

    return expand_tables([Path(t) for t in tables])


@main.command()
@click.argument("tables", nargs=-1, required=True, type=click.Path(dir_okay=False))
@click.option(
    "--format",
    "output_format",
    type=click.Choice(["table", "csv", "parquet"]),
    default="table",
    show_default=True,
    help="Output format.",
)
@click.option(
    "-o",
    "--output",
    type=click.Path(dir_okay=False, path_type=Path),
    default=None,
    help="File to write (default: print; parquet needs -o).",
)
@_reports_errors
def expand(tables, output_format, output):
    """Expand load-case tables into the job matrix (one row per simulation)."""
    from dlcrunner.campaign.tables import jobs_frame

    frame = jobs_frame(_expand(tables))
    if output_format == "parquet":
        if output is None:
            raise InputError("command line", "--output", "--format parquet needs -o FILE")
        from dlcrunner.io.campaign import write_frame

        write_frame(frame, output, {"tables": list(tables)})
        click.echo(f"wrote {output} ({len(frame)} jobs)")
        return
    text = frame.to_csv(index=False) if output_format == "csv" else frame.to_string(index=False) + "\n"
    if output is None:
        click.echo(text, nl=False)
    else:
        output.write_text(text)
        click.echo(f"wrote {output} ({len(frame)} jobs)")


def _progress_printer(total_width: int = 30):
    interactive = sys.stderr.isatty()
    state = {"last": -1}

    def show(progress):
        finished = progress.finished
        if (
            not interactive
            and finished not in (0, progress.total)
            and finished - state["last"] < max(1, progress.total // 10)
        ):
            return
        state["last"] = finished
        ran = progress.done + progress.failed
        remaining = progress.total - finished
        eta = progress.elapsed / ran * remaining if ran else float("nan")
        filled = int(total_width * finished / max(progress.total, 1))
        bar = "#" * filled + "-" * (total_width - filled)
        eta_text = "--:--" if math.isnan(eta) else f"{int(eta // 60):02d}:{int(eta % 60):02d}"
        line = (
            f"[{bar}] {finished}/{progress.total} jobs: done {progress.done}, failed {progress.failed}, "
            f"skipped {progress.skipped}, ETA {eta_text}"
        )
        click.echo(("\r" + line) if interactive else line, err=True, nl=not interactive)
        if interactive and finished == progress.total:
            click.echo("", err=True)

    return show


@main.command()
@click.argument("tables", nargs=-1, required=True, type=click.Path(dir_okay=False))
@click.option(
    "-o",
    "--outdir",
    type=click.Path(file_okay=False, path_type=Path),
    required=True,
    help="Campaign folder for the results.",
)
@click.option(
    "-j", "--jobs", "n_workers", type=int, default=-1, show_default=True, help="Parallel workers (-1: all cores)."
)
@_turbine_options
@click.option("--timeseries", is_flag=True, help="Also keep every job's full time series under OUTDIR/timeseries/.")
@click.option("--resume/--no-resume", default=True, show_default=True, help="Skip jobs already finished in OUTDIR.")
@_reports_errors
def run(tables, outdir, n_workers, turbine, overrides, timeseries, resume):
    """Run load-case tables as a campaign and write the aggregated Parquet results to OUTDIR."""
    from dlcrunner.campaign.aggregate import campaign_frames, write_campaign
    from dlcrunner.campaign.runner import CampaignOptions, run_campaign

    jobs = _expand(tables)
    from dlcrunner.io.templates import load_turbine

    parsed = tuple(parse_override(text) for text in overrides)
    base = load_turbine(turbine, parsed)
    options = CampaignOptions(turbine=turbine, overrides=parsed, keep_timeseries=timeseries)
    if n_workers == 0 or n_workers < -1:
        raise InputError("command line", "--jobs", f"{n_workers!r}: use a positive count or -1 for all cores")
    start = time.perf_counter()
    records = run_campaign(jobs, outdir, options, n_workers=n_workers, resume=resume, on_progress=_progress_printer())
    frames = campaign_frames(jobs, records, base)
    context = {"tables": [str(t) for t in tables], "turbine": turbine, "overrides": [list(o) for o in parsed]}
    write_campaign(outdir, frames, context)
    failed = [(job, record) for job, record in zip(jobs, records, strict=True) if record["status"] != "done"]
    click.echo(
        f"{len(jobs)} jobs: {len(jobs) - len(failed)} done, {len(failed)} failed "
        f"({time.perf_counter() - start:.1f} s); results in {outdir}/"
    )
    if failed:
        click.echo("failed jobs:", err=True)
        for job, record in failed:
            click.echo(f"  {job.name} ({job.job_id}, {job.source}): {record['error']}", err=True)
        sys.exit(EXIT_FAILED)


@main.command()
@click.argument("files", nargs=-1, required=True)
@click.option("--channels", default=None, help="Comma-separated channels (default: every numeric column but the time).")
@click.option(
    "--m", "exponents", default="3,4,10", show_default=True, help="Comma-separated Wöhler exponents for the DEL [-]."
)
@click.option("--time-column", default=None, help="Name of the time column [s] (default: the column named time or t).")
@click.option("--transient", type=float, default=0.0, show_default=True, help="Discard samples before this time [s].")
@click.option(
    "--n-eq", type=float, default=None, help="Equivalent cycles of the DEL [-] (default: record length in s)."
)
@click.option(
    "--names",
    type=click.Choice(["file", "dlcrunner", "openfast"]),
    default="file",
    show_default=True,
    help="Channel names of the results: the file's, the glossary's or OpenFAST's (values in that name's unit).",
)
@click.option(
    "-o",
    "--outdir",
    type=click.Path(file_okay=False, path_type=Path),
    default=None,
    help="Write stats/ldd/del.parquet here instead of printing.",
)
@_reports_errors
def stats(files, channels, exponents, time_column, transient, n_eq, names, outdir):
    """Stats, LDD and DEL of time-series files (globs allowed), one row group per file.

    Reads Parquet, CSV (units in the header or a units row), OpenFAST .out/.outb and HAWC2 .sel/.dat.
    """
    import pandas as pd

    from dlcrunner.campaign.aggregate import record_frames
    from dlcrunner.campaign.reduce import analysis_duration, reduce_channels
    from dlcrunner.io.formats import expand_paths, read_series
    from dlcrunner.io.formats.names import renamed
    from dlcrunner.io.formats.series import analysed_series

    try:
        m_values = tuple(float(v) for v in exponents.split(",") if v.strip())
    except ValueError as error:
        raise InputError("command line", "--m", f"{exponents!r}: expected numbers like 3,4,10") from error
    if not m_values or any(m <= 0 for m in m_values):
        raise InputError("command line", "--m", f"{exponents!r}: exponents must be > 0")
    if n_eq is not None and not (math.isfinite(n_eq) and n_eq > 0):
        raise InputError("command line", "--n-eq", f"{n_eq!r} must be a number > 0")
    kinds = ("stats", "ldd", "del")
    tables, file_units = {kind: [] for kind in kinds}, {}
    for file in expand_paths(list(files)):
        series = analysed_series(read_series(file), str(file), time_column, channels, transient)
        kept = {c: v for c, v in series.channels.items() if c != "time"}
        values, units = renamed(kept, series.units, names, str(file))
        values = {"time": series.channels["time"], **values}
        chosen = [c for c in values if c != "time"]
        n_cycles = analysis_duration(values["time"]) if n_eq is None else n_eq
        reduced = reduce_channels(values, units, {c: m_values for c in chosen}, n_cycles)
        frames = record_frames([{"job_id": file.stem, "status": "done", **reduced}])
        for kind in kinds:
            tables[kind].append(frames[kind].assign(file=str(file))[["file", *frames[kind].columns]])
        file_units[str(file)] = {c: units.get(c, "") for c in chosen}
    tables = {kind: pd.concat(parts, ignore_index=True) for kind, parts in tables.items()}
    if outdir is None:
        shown = {k: t if len(file_units) > 1 else t.drop(columns="file") for k, t in tables.items()}
        click.echo(shown["stats"].to_string(index=False, float_format=lambda v: f"{v:.5g}") + "\n")
        click.echo(shown["del"].to_string(index=False, float_format=lambda v: f"{v:.5g}"))
        return
    from dlcrunner.io.campaign import write_frame
    from dlcrunner.results import result_file_name, result_path

    merged = pd.DataFrame([(c, u) for units in file_units.values() for c, u in units.items()]).drop_duplicates()
    single = merged.drop_duplicates(0, keep=False)  # channels with one unit in every file
    sources = list(file_units)
    metadata = {"channel_units": dict(single.itertuples(index=False)), "file_channel_units": file_units}
    metadata["source"] = sources[0] if len(sources) == 1 else sources
    for kind, table in tables.items():
        write_frame(table, result_path(outdir, kind), metadata)
    written = ", ".join(map(result_file_name, tables))
    click.echo(f"wrote {outdir}/{written} ({len(sources)} files, {len(merged)} channels)")


@main.command()
@click.argument("outdir", type=click.Path(exists=True, file_okay=False, path_type=Path))
@click.option(
    "-o",
    "--output",
    type=click.Path(dir_okay=False, path_type=Path),
    required=True,
    help="Envelope Parquet file to write.",
)
@_reports_errors
def envelope(outdir, output):
    """Freeze a campaign's design extremes (with PSF) and lifetime DELs as a load envelope."""
    from dlcrunner.io.campaign import read_campaign_envelope, write_frame

    table = read_campaign_envelope(outdir)
    write_frame(table, output, {"campaign": str(outdir)})
    click.echo(
        f"wrote {output}: {len(table)} figures ({(table['kind'] != 'lifetime_del').sum()} extremes, "
        f"{(table['kind'] == 'lifetime_del').sum()} lifetime DELs)"
    )


def _floor_options(command):
    command = click.option(
        "--atol",
        multiple=True,
        metavar="CHANNEL=VALUE",
        help="Absolute floor of one channel in its unit, replacing --floor's, e.g. --atol support_torque=0.5 "
        "[kNm]. Repeatable.",
    )(command)
    command = click.option(
        "--floor",
        type=float,
        default=ABSOLUTE_FLOOR_SHARE,
        show_default=True,
        help="Absolute floor of each figure's tolerance as a share of its channel's largest |extreme| (or |lifetime "
        "DEL|) in the envelope: a figure passes when |change| <= max(rtol |envelope|, floor x that) [-].",
    )(command)
    return command


@main.command()
@click.argument("outdir", type=click.Path(exists=True, file_okay=False, path_type=Path))
@click.option(
    "--baseline",
    type=click.Path(exists=True, dir_okay=False, path_type=Path),
    required=True,
    help="Envelope file from `dlc envelope`.",
)
@click.option("--rtol", type=float, default=0.02, show_default=True, help="Allowed relative change of each figure [-].")
@_floor_options
@click.option(
    "--junit", type=click.Path(dir_okay=False, path_type=Path), default=None, help="Also write a JUnit XML report."
)
@click.option("--show", type=int, default=15, show_default=True, help="Rows of figures to print at the most.")
@click.option(
    "--all", "show_all", is_flag=True, help="Print the largest changes of every figure, not only the failures."
)
@_reports_errors
def check(outdir, baseline, rtol, floor, atol, junit, show, show_all):
    """Check a campaign against a frozen envelope: exit 0 within tolerance, 1 otherwise."""
    from dlcrunner.io.campaign import read_campaign_envelope, read_envelope
    from dlcrunner.post.envelope import FAILING_STATUSES, check_failed, compare_envelopes

    tolerances = envelope_tolerances(rtol, floor, atol)
    comparison = compare_envelopes(read_campaign_envelope(outdir), read_envelope(baseline), **tolerances)
    if junit is not None:
        from dlcrunner.io.junit import write_junit

        write_junit(comparison, junit, rtol)
    failed = check_failed(comparison)
    counts = comparison["status"].value_counts().to_dict()
    shown = comparison if show_all else comparison[comparison["status"].isin(FAILING_STATUSES)]
    if shown.empty:
        click.echo("no figure outside tolerance (--all prints the largest changes)")
    else:
        worst = shown.head(show).copy()
        worst["relative_change"] = worst["relative_change"].map(lambda v: f"{v:+.2%}")
        click.echo(worst.to_string(index=False, float_format=lambda v: f"{v:.5g}"))
        if len(shown) > len(worst):
            click.echo(f"… {len(shown) - len(worst)} more (--show N prints more)")
    summary = ", ".join(f"{counts.get(k, 0)} {k}" for k in ("pass", "fail", "missing", "new"))
    click.echo(f"envelope check (rtol {rtol:.2%}, floor {floor:g}): {summary} -> {'FAILED' if failed else 'passed'}")
    if failed:
        sys.exit(EXIT_FAILED)


@main.command()
@click.argument("outdir", type=click.Path(exists=True, file_okay=False, path_type=Path))
@click.option(
    "-o",
    "--output",
    type=click.Path(dir_okay=False, path_type=Path),
    default=None,
    help="HTML report to write (default: OUTDIR/report.html).",
)
@click.option(
    "--markdown",
    type=click.Path(dir_okay=False, path_type=Path),
    default=None,
    help="Also write a short Markdown summary for a pull-request comment (< 65 000 characters).",
)
@click.option(
    "--baseline",
    type=click.Path(exists=True, dir_okay=False, path_type=Path),
    default=None,
    help="Envelope file from `dlc envelope`: add the envelope check of `dlc check`.",
)
@click.option(
    "--threshold",
    type=float,
    default=0.05,
    show_default=True,
    help="Relative change versus the baseline controller highlighted above it [-].",
)
@click.option(
    "--rtol", type=float, default=0.02, show_default=True, help="Tolerance of the envelope check, as `dlc check` [-]."
)
@_floor_options
@_reports_errors
def report(outdir, output, markdown, baseline, threshold, rtol, floor, atol):
    """Write a self-contained HTML report of a campaign (plots embedded, no network) and a Markdown summary."""
    from dlcrunner.io.campaign import read_campaign_envelope, read_envelope
    from dlcrunner.io.report import read_campaign_results, read_report_template, write_text_atomic
    from dlcrunner.post.envelope import check_failed, compare_envelopes
    from dlcrunner.report import build_report, render_html, render_markdown
    from dlcrunner.report.document import Figure

    if not (math.isfinite(threshold) and threshold >= 0):
        raise InputError("command line", "--threshold", f"{threshold!r} must be a number >= 0")
    tolerances = envelope_tolerances(rtol, floor, atol)
    results = read_campaign_results(outdir)
    envelope_check = None
    if baseline is not None:
        envelope_check = compare_envelopes(read_campaign_envelope(outdir), read_envelope(baseline), **tolerances)
    document = build_report(
        results,
        threshold=threshold,
        envelope_check=envelope_check,
        rtol=rtol,
        baseline_name=str(baseline) if baseline is not None else None,
    )
    output = output if output is not None else outdir / "report.html"
    write_text_atomic(output, render_html(document, read_report_template()))
    n_figures = sum(isinstance(block, Figure) for section in document.sections for block in section.blocks)
    click.echo(f"wrote {output} ({len(document.sections)} sections, {n_figures} figures)")
    if markdown is not None:
        text = render_markdown(document.summary)
        write_text_atomic(markdown, text)
        click.echo(f"wrote {markdown} ({len(text)} characters)")
    if envelope_check is not None:
        click.echo(f"envelope check: {'FAILED' if check_failed(envelope_check) else 'passed'} (see the report)")


if __name__ == "__main__":  # pragma: no cover
    main()
