"""``dlc tune``: search a support law's parameters for the Pareto front of benefit against cost."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import click

from dlcrunner.campaign.tune import SEARCH_SPACES
from dlcrunner.cli.app import (
    EXIT_FAILED,
    FolderOrFile,
    gearbox_option,
    main,
    reports_errors,
    stopping_on_signals,
    turbine_options,
)
from dlcrunner.config import parse_override
from dlcrunner.errors import InputError
from dlcrunner.results import TUNE_BENEFITS, TUNE_CONSTRAINTS, TUNE_COSTS, TUNE_UNITS


def _pairs(texts, option):
    pairs = []
    for text in texts:
        key, sep, value = text.partition("=")
        if not sep or not key.strip() or not value.strip():
            raise InputError("command line", option, f"{text!r}: use {option} KEY=VALUE")
        pairs.append((key.strip(), value.strip()))
    return pairs


def _constraints(texts):
    limits = []
    for name, value in _pairs(texts, "--constraint"):
        if name not in TUNE_CONSTRAINTS:
            raise InputError("--constraint", name, f"unknown constraint; allowed: {', '.join(TUNE_CONSTRAINTS)}")
        try:
            limit = float(value)
        except ValueError:
            raise InputError("--constraint", name, f"{value!r} is not a number [{TUNE_CONSTRAINTS[name]}]") from None
        unit = TUNE_CONSTRAINTS[name]
        if not math.isfinite(limit):
            raise InputError("--constraint", name, f"{value!r}: a limit is a finite number [{unit}]")
        if limit < 0.0 and name != "max_load_increase":  # a load may be asked to fall, not a speed or a torque
            raise InputError("--constraint", name, f"{value!r}: a limit is a number >= 0 [{unit}]")
        if name in dict(limits):
            raise InputError("--constraint", name, f"{value!r}: given twice; give each constraint once")
        limits.append((name, limit))
    return tuple(limits)


@main.command()
@click.option(
    "--controller",
    type=click.Choice(tuple(SEARCH_SPACES)),
    required=True,
    help="Support law whose parameters are searched.",
)
@turbine_options
@click.option(
    "--param",
    "params",
    multiple=True,
    metavar="KEY=LOW:HIGH|VALUE",
    help="Search a template key between bounds, or fix it (e.g. --param control.inertial.H_wt=1:8 [s]). "
    "Repeatable; default: the controller's gains, filter and limits (docs/tune.md).",
)
@click.option(
    "--constraint",
    "constraints",
    multiple=True,
    metavar="NAME=LIMIT",
    help="min_rotor_speed=RPM, max_torque=kNm (LSS, event window), max_load_increase=% (paired, mean). Repeatable.",
)
@click.option("--wind-speed", type=float, required=True, help="Hub-height mean wind speed [m/s].")
@click.option("--ti", type=float, default=None, help="Turbulence intensity σ/V [-]; default: the template's NTM class.")
@click.option("--seeds", type=int, default=2, show_default=True, help="Turbulence seeds per trial (paired) [-].")
@click.option("--duration", type=float, default=60.0, show_default=True, help="Simulated time of a job [s].")
@click.option("--event-time", type=float, default=20.0, show_default=True, help="Time of the event [s].")
@click.option("--event-size", type=float, default=0.08, show_default=True, help="Generation lost [pu of grid.S_base].")
@gearbox_option
@click.option("--trials", type=int, default=12, show_default=True, help="Trials to finish (a resumed study goes on).")
@click.option("--batch", type=int, default=2, show_default=True, help="Trials asked and run together [-].")
@click.option("--seed", "sampler_seed", type=int, default=1, show_default=True, help="Seed of the sampler [-].")
@click.option("-o", "--output", type=FolderOrFile(file_okay=False, path_type=Path), required=True, help="Tune folder.")
@click.option("-j", "--jobs", "n_workers", type=int, default=None, help="Parallel workers (as dlc run).")
@click.option("--backend", type=click.Choice(["loky", "dask"]), default="loky", show_default=True, help="As dlc run.")
@reports_errors
def tune(controller, turbine, overrides, params, constraints, output, n_workers, backend, sampler_seed, **case):
    """Search a support law's parameters for the Pareto front of benefit (nadir lift, ΔRoCoF 500 ms, energy to
    the nadir) against cost (paired change of the event-window maxima of LSS torque and tower-top side
    moment, rotor-speed dip); write OUTDIR/trials.parquet and OUTDIR/pareto.parquet. Killed, the same
    command resumes."""
    from dlcrunner.campaign.jobs import MAX_JOBS
    from dlcrunner.campaign.runner import CampaignOptions, run_campaign
    from dlcrunner.campaign.tune import TuneSpec, check_case, run_tune, search_space
    from dlcrunner.config.fields import describe
    from dlcrunner.config.turbine import Turbine
    from dlcrunner.io.campaign import write_frame
    from dlcrunner.io.outdir_lock import outdir_lock
    from dlcrunner.io.templates import load_turbine

    for name in ("seeds", "trials", "batch"):
        if case[name] < 1:
            raise InputError("command line", f"--{name}", f"{case[name]!r}: use a count >= 1")
    if case["batch"] * case["seeds"] > MAX_JOBS:  # every job of a batch is built, and its trials stored, at once
        jobs = f"--batch {case['batch']} x --seeds {case['seeds']}"
        raise InputError("command line", jobs, f"more than {MAX_JOBS} jobs at once; use a smaller batch or fewer "
                         "seeds (the trials run batch after batch)")  # fmt: skip
    keys = {key: type_name for key, type_name, _, _ in describe(Turbine)}
    units = {key: unit for key, _, unit, _ in describe(Turbine)}
    parameters, fixed = search_space(controller, _pairs(params, "--param"), keys)
    parsed = tuple(parse_override(text) for text in overrides)
    searched = {parameter.key: parameter for parameter in parameters}
    for key, value in parsed:  # each trial sets its searched keys, a fixed --param comes after --set: --set lost
        if key in searched:
            bounds = f"{searched[key].low:g} to {searched[key].high:g} {units[key]}"
            raise InputError("--set", key, f"{value!r}: this key is searched ({bounds}); fix it with --param "
                             f"{key}={value}, or search other bounds with --param {key}=LOW:HIGH")  # fmt: skip
        if key in dict(fixed):
            raise InputError("--set", key, f"{value!r}: also fixed by --param {key}={dict(fixed)[key]:g}; give it once")
    for key, value in fixed:  # a fixed value is checked alone, before it is named in another key's bound check
        try:
            load_turbine(turbine, [*parsed, (key, value)])
        except InputError as error:
            raise InputError("--param", key, error.message) from None
    parsed += fixed
    for parameter in parameters:  # both bounds must be values the template accepts
        for value in (parameter.low, parameter.high):
            try:
                load_turbine(turbine, [*parsed, (parameter.key, value)])
            except InputError as error:
                raise InputError("--param", parameter.key, f"bound {value!r}: {error.message}") from None
    from dlcrunner.campaign.runner import check_wind_speed

    check_wind_speed(load_turbine(turbine, parsed), case["wind_speed"], "--wind-speed")
    spec = TuneSpec(
        controller=controller, parameters=parameters, constraints=_constraints(constraints), seed=sampler_seed,
        overrides=parsed, **case,
    )  # fmt: skip
    options = CampaignOptions(turbine=turbine, overrides=parsed)

    def run_jobs(jobs, folder):  # a batch's records with their reductions (few jobs: all in memory)
        from dlcrunner.io.job_parts import job_contents

        records = run_campaign(
            jobs, folder, options, n_workers=n_workers, backend=backend, resume=True,
            on_warning=lambda line: click.echo(f"warning: {line}", err=True),
        )  # fmt: skip
        return list(job_contents(folder, records))

    def show(number, state, figures, error):
        if figures is None:
            click.echo(f"trial {number}: failed: {error}", err=True)
            return
        text = ", ".join(
            f"{name} {figures[f'{kind}.{name}']:.4g} {TUNE_UNITS[f'{kind}.{name}']}"
            for kind, names in (("benefit", TUNE_BENEFITS), ("cost", TUNE_COSTS))
            for name in names
        )
        click.echo(f"trial {number}: {text}", err=True)

    metadata = {"spec": spec.identity(), "units": TUNE_UNITS}

    def write_tables(trials, pareto):  # after every batch: the files follow the study
        write_frame(trials, output / "trials.parquet", metadata)
        write_frame(pareto, output / "pareto.parquet", metadata)

    check_case(spec)  # refused before the folder exists, as the lock below makes it
    with stopping_on_signals(), outdir_lock(output, command="dlc tune"):  # one study per folder at a time
        trials, pareto = run_tune(spec, output, run_jobs, on_trial=show, on_batch=write_tables)
        write_tables(trials, pareto)
    from dlcrunner.io.report import read_report_template, write_text_atomic
    from dlcrunner.report import render_html
    from dlcrunner.report.sections.tune import tune_report

    document = tune_report(trials, pareto, spec.identity(), units, str(output))
    write_text_atomic(output / "report.html", render_html(document, read_report_template()))
    failed = int((trials["state"] == "failed").sum())
    click.echo(
        f"{len(trials)} trials ({failed} failed, {int(trials['feasible'].sum())} feasible), "
        f"{len(pareto)} on the Pareto front; results and report.html in {output}/"
    )
    if failed == len(trials):
        sys.exit(EXIT_FAILED)
