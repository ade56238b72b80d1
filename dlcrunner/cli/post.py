"""``dlc stats``, ``dlc envelope``, ``dlc check`` and ``dlc report``: post-processing of series and campaigns."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import click

from dlcrunner.cli.app import (
    EXIT_FAILED,
    format_frame,
    json_frame,
    main,
    reports_errors,
    table_format_option,
)
from dlcrunner.config.tolerances import ABSOLUTE_FLOOR_SHARE, envelope_tolerances
from dlcrunner.errors import InputError


def file_channel_names(series, channels: str | None, names: str, file) -> str | None:
    """``--channels`` in the file's own names: each may be given by the file's name or by its ``--names`` one."""
    from dlcrunner.io.formats.names import renamed

    if channels is None or names == "file":
        return channels
    new_names = renamed(series.channels, series.units, names, str(file))[0]
    back = dict(zip(new_names, series.channels, strict=True))
    return ",".join(back.get(name.strip(), name.strip()) for name in channels.split(","))


@main.command()
@click.argument("files", nargs=-1, required=True)
@click.option(
    "--channels",
    multiple=True,
    help="Comma-separated channels, by the file's names or those of --names (default: every numeric column but "
    "the time); repeatable, the lists joined.",
)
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
    help="Write stats/ldd/del/lrd/markov.parquet here instead of printing.",
)
@table_format_option
@reports_errors
def stats(files, channels, exponents, time_column, transient, n_eq, names, outdir, output_format):
    """Stats, LDD and DEL of time-series files (globs allowed), one row group per file.

    Reads Parquet, CSV (units in the header or a units row), OpenFAST .out/.outb and HAWC2 .sel/.dat.
    """
    import pandas as pd

    from dlcrunner.campaign.aggregate import record_frames
    from dlcrunner.campaign.reduce import analysis_duration, reduce_channels
    from dlcrunner.io.formats import expand_paths, path_text, read_series
    from dlcrunner.io.formats.names import renamed
    from dlcrunner.io.formats.series import analysed_series

    try:
        m_values = tuple(float(v) for v in exponents.split(",") if v.strip())
    except ValueError as error:
        raise InputError("command line", "--m", f"{exponents!r}: expected numbers like 3,4,10") from error
    if not m_values or not all(math.isfinite(m) and m > 0 for m in m_values):
        raise InputError("command line", "--m", f"{exponents!r}: exponents must be finite numbers > 0")
    if len(set(m_values)) != len(m_values):
        raise InputError("command line", "--m", f"{exponents!r}: each exponent once (one DEL per exponent)")
    if n_eq is not None and not (math.isfinite(n_eq) and n_eq > 0):
        raise InputError("command line", "--n-eq", f"{n_eq!r} must be a number > 0")
    channels = ",".join(channels) if channels else None  # --channels a --channels b: both
    kinds = ("stats", "ldd", "del", "lrd", "markov")
    tables, file_units = {kind: [] for kind in kinds}, {}
    for file in expand_paths(list(files)):
        raw = read_series(file)
        series = analysed_series(raw, str(file), time_column, file_channel_names(raw, channels, names, file), transient)
        kept = {c: v for c, v in series.channels.items() if c != "time"}
        values, units = renamed(kept, series.units, names, str(file))
        values = {"time": series.channels["time"], **values}
        chosen = [c for c in values if c != "time"]
        n_cycles = analysis_duration(values["time"]) if n_eq is None else n_eq
        reduced = reduce_channels(values, units, {c: m_values for c in chosen}, n_cycles)
        frames = record_frames([{"job_id": path_text(file.stem), "status": "done", **reduced}])
        for kind in kinds:
            tables[kind].append(frames[kind].assign(file=path_text(file))[["file", *frames[kind].columns]])
        file_units[path_text(file)] = {c: units.get(c, "") for c in chosen}
    tables = {kind: pd.concat(parts, ignore_index=True) for kind, parts in tables.items()}
    if outdir is None:
        shown = {k: t if len(file_units) > 1 else t.drop(columns="file") for k, t in tables.items()}
        units = {"m": "-", "n_eq": "-", "min": "channel unit", "max": "channel unit", "mean": "channel unit"}
        units.update(std="channel unit", **{"del": "channel unit"})
        if output_format == "json":
            import json

            data = {kind: json_frame(shown[kind], units) for kind in ("stats", "del")}
            click.echo(json.dumps({**data, "channel_units": file_units}, indent=1))
        elif output_format == "csv":  # one table, as pandas reads a stream: a `table` column tells the rows apart
            keys = [c for c in ("file", "job_id", "channel") if c in shown["del"].columns]
            dels = shown["del"].merge(shown["stats"][[*keys, "unit"]], on=keys, how="left")  # each row its unit
            both = pd.concat([shown["stats"].assign(table="stats"), dels.assign(table="del")], ignore_index=True)
            both = both[["table", *(c for c in both.columns if c != "table")]]
            click.echo(format_frame(both, "csv", units), nl=False)
        else:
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
@reports_errors
def envelope(outdir, output):
    """Freeze a campaign's design extremes (with PSF) and lifetime DELs as a load envelope."""
    from dlcrunner.io.campaign import write_frame
    from dlcrunner.post.envelope import read_campaign_envelope

    table = read_campaign_envelope(outdir)
    if table.empty:
        raise InputError(str(outdir), "", "no design extreme or lifetime DEL to freeze (did every job fail?)")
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
@table_format_option
@reports_errors
def check(outdir, baseline, rtol, floor, atol, junit, show, show_all, output_format):
    """Check a campaign against a frozen envelope: exit 0 within tolerance, 1 otherwise."""
    from dlcrunner.io.campaign import read_envelope
    from dlcrunner.post.envelope import (
        FAILING_STATUSES,
        baseline_figures,
        check_failed,
        compare_envelopes,
        read_campaign_envelope,
    )
    from dlcrunner.report.sections.envelope import readable_envelope_key

    tolerances = envelope_tolerances(rtol, floor, atol)
    comparison = compare_envelopes(read_campaign_envelope(outdir), read_envelope(baseline), **tolerances)
    if baseline_figures(comparison) == 0:
        click.echo(f"error: {baseline}: the envelope holds no figures, so nothing is checked: FAILED", err=True)
        sys.exit(EXIT_FAILED)
    if junit is not None:
        from dlcrunner.io.junit import write_junit

        write_junit(comparison, junit, rtol)
    failed = check_failed(comparison)
    counts = comparison["status"].value_counts().to_dict()
    shown = comparison if show_all else comparison[comparison["status"].isin(FAILING_STATUSES)]
    shown = shown.assign(key=shown["key"].map(readable_envelope_key))  # no unset (nan) parts
    if output_format != "table":
        figures = shown if output_format == "csv" else shown.head(show) if not show_all else shown
        if output_format == "json":
            import json

            units = {"baseline": "channel unit", "value": "channel unit", "tolerance": "channel unit"}
            summary = {status: int(counts.get(status, 0)) for status in ("pass", "fail", "missing", "new")}
            data = {"rtol": rtol, "floor": floor, "counts": summary, "passed": not failed}
            click.echo(json.dumps({**data, "figures": json_frame(figures, units)}, indent=1))
        else:
            click.echo(figures.to_csv(index=False, float_format="%.6g"), nl=False)
        if failed:
            sys.exit(EXIT_FAILED)
        return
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
@reports_errors
def report(outdir, output, markdown, baseline, threshold, rtol, floor, atol):
    """Write a self-contained HTML report of a campaign (plots embedded, no network) and a Markdown summary."""
    from dlcrunner.io.campaign import read_envelope
    from dlcrunner.io.paths import path_text
    from dlcrunner.io.report import read_campaign_results, read_report_template, write_text_atomic
    from dlcrunner.post.envelope import check_failed, compare_envelopes, read_campaign_envelope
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
        baseline_name=path_text(baseline) if baseline is not None else None,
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
