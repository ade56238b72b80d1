"""The ``dlc`` command group, its error handling and the options every command shares."""

from __future__ import annotations

import functools
import importlib
import os
import signal
import sys
from contextlib import contextmanager

import click

from dlcrunner import __version__
from dlcrunner.config import CONTROLLER_NAMES, GEARBOX_NAMES, parse_override
from dlcrunner.config.case import case_default
from dlcrunner.control.controllers import CONTROLLERS
from dlcrunner.errors import DlcError, InputError, SimulationError

EXIT_FAILED = 1
EXIT_BAD_INPUT = 2
EXIT_INTERRUPTED = 130

CONTROLLER_HELP = "Frequency-support controller: " + "; ".join(f"{c.name}: {c.summary}" for c in CONTROLLERS.values())


STOP_SIGNALS = (signal.SIGTERM, signal.SIGHUP)
"""Signals that stop a command as Ctrl-C does (``kill``, a closed terminal, a batch system's time limit)."""


class Terminated(KeyboardInterrupt):
    """A stop signal (:data:`STOP_SIGNALS`) turned into an interruption of the main thread.

    A ``KeyboardInterrupt`` so that everything that cleans up after Ctrl-C does it here too (joblib
    aborts its loky workers, the Dask cluster shuts down, a half-written file is removed), and so that
    no ``except Exception`` in a job swallows it.
    """

    def __init__(self, signum: int):
        super().__init__(signum)
        self.signum = signum


@contextmanager
def stopping_on_signals():
    """Within the block, SIGTERM and SIGHUP raise :class:`Terminated` in the main thread; restored after.

    Python's default for SIGTERM ends the process at once: the workers then notice their parent's
    death on their own (within ``executors.PARENT_POLL``) and the resource trackers complain of leaked
    objects. Raised as an interruption instead, the executor is stopped by the ``dlc`` process itself
    and the command ends with the interrupted message and exit ``128 + signal``.
    """

    def handler(signum, frame):
        raise Terminated(signum)

    try:
        previous = {number: signal.signal(number, handler) for number in STOP_SIGNALS}
    except ValueError:  # not the main thread (an embedding program): leave its signals alone
        yield
        return
    try:
        yield
    finally:
        for number, action in previous.items():
            signal.signal(number, action)


def reports_errors(command):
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
        except KeyboardInterrupt as error:
            signum = error.signum if isinstance(error, Terminated) else signal.SIGINT
            what = "interrupted" if signum == signal.SIGINT else f"stopped by {signal.Signals(signum).name}"
            click.echo(
                f"\n{what}: every job that had finished is kept; run the same command again to resume",
                err=True,
            )
            sys.exit(EXIT_INTERRUPTED if signum == signal.SIGINT else 128 + signum)
        except BrokenPipeError:  # the reader went away (dlc keys | head): nothing to say
            sys.stderr = open(os.devnull, "w")  # noqa: SIM115 (silence the flush at exit)
            sys.exit(0)
        except OSError as error:  # a file or folder the command cannot write or read
            where = f"{error.filename}: " if error.filename else ""
            click.echo(f"error: {where}{error.strerror or error}", err=True)
            sys.exit(EXIT_FAILED)

    return wrapper


COMPILE_NOTICE = "compiling the simulation kernel for this machine, once: about a minute"
"""What a command says on stderr when the numba kernel is not in the cache yet (a new machine or kernel source)."""


@contextmanager
def explaining_compiles(announce_early: bool = True):
    """Within the block, a compile of the numba kernel is announced on stderr, with its progress.

    The notice (:data:`COMPILE_NOTICE`) comes at once when ``announce_early`` and the cache index
    shows that the kernel is not compiled (``simulation.compiled.kernel_compiled``), else at the first
    compile numba reports in this process; then what is being compiled every few seconds, and the
    count and time when it is done. With a warm cache nothing is printed.

    Parameters
    ----------
    announce_early : bool
        Check the cache before anything runs (false when the kernel runs elsewhere, on a Dask
        cluster) [-].
    """
    from dlcrunner._kernel_cache import CompileWatch, cache_folder
    from dlcrunner.simulation.compiled import kernel_compiled

    interactive = sys.stderr.isatty()
    said, width = [], [0]  # the notice given; the longest progress line (overwritten in place on a terminal)

    def announce():
        if not said:
            said.append(True)
            click.echo(f"{COMPILE_NOTICE} (cache: {cache_folder()})", err=True)

    def progress(functions: int, elapsed: float, name: str):
        line = f"  compiling: {functions} functions done, now {name}, {elapsed:.0f} s"
        click.echo(("\r" + line.ljust(width[0])) if interactive else line, err=True, nl=not interactive)
        width[0] = max(width[0], len(line))

    def done(functions: int, elapsed: float):
        line = f"  compiled {functions} functions in {elapsed:.0f} s; later runs load them from the cache"
        click.echo(("\r" + line.ljust(width[0])) if interactive else line, err=True)
        width[0] = 0

    if announce_early and kernel_compiled() is False:
        announce()
    with CompileWatch(announce, progress, done, interval=2.0 if interactive else 10.0):
        yield


def turbine_options(command):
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
        help="Bundled template name (windpact_1.5mw, nrel_5mw, iea_3.4mw) or path to a template .toml file.",
    )(command)
    return command


def controller_option(help_text: str = CONTROLLER_HELP):
    """``--controller``: the registry's names, the case's default."""
    return click.option(
        "--controller",
        type=click.Choice(CONTROLLER_NAMES),
        default=case_default("controller"),
        show_default=True,
        help=help_text,
    )


gearbox_option = click.option(
    "--gearbox",
    type=click.Choice(GEARBOX_NAMES),
    default=case_default("gearbox"),
    show_default=True,
    help="Drivetrain torsional model.",
)
"""``--gearbox``: the drivetrain registry's names, the case's default."""

OUTPUT_FORMATS = ("table", "csv", "json")
"""What a command that prints a table can print: aligned text, CSV with ``name [unit]`` headers, or JSON
(``{"units": {column: unit}, "rows": [{column: value}, …]}``, NaN as null) for scripts."""

table_format_option = click.option(
    "--format",
    "output_format",
    type=click.Choice(OUTPUT_FORMATS),
    default="table",
    show_default=True,
    help="Output format: an aligned table, CSV with units in the header, or JSON for scripts.",
)


def load_model(turbine: str, overrides: tuple[str, ...]):
    from dlcrunner.io.templates import load_turbine

    return load_turbine(turbine, [parse_override(text) for text in overrides])


def json_frame(frame, units: dict[str, str]) -> dict:
    """A frame as plain data: ``{"units": {column: unit}, "rows": [...]}``, NaN and inf as null."""
    import math

    def plain(value):
        value = value.item() if hasattr(value, "item") else value  # numpy scalars, exactly
        if isinstance(value, float) and not math.isfinite(value):
            return None
        return value if value is None or isinstance(value, bool | int | float | str) else str(value)

    rows = [{str(k): plain(v) for k, v in row.items()} for row in frame.to_dict("records")]
    return {"units": {str(c): units.get(c, "-") for c in frame.columns}, "rows": rows}


def format_frame(frame, output_format: str, units: dict[str, str]) -> str:
    """Frame as CSV, JSON (:func:`json_frame`) or an aligned table, each column headed ``name [unit]``."""
    if output_format == "json":
        import json

        return json.dumps(json_frame(frame, units), indent=1) + "\n"
    labelled = frame.rename(columns=lambda c: f"{c} [{units.get(c, '-')}]")
    if output_format == "csv":
        return labelled.to_csv(index=False)  # full precision: the shortest text of each float64 that reads back exact
    return labelled.to_string(index=False, float_format=lambda v: f"{v:.4g}") + "\n"


_NO_ARGS_IS_HELP = getattr(click.exceptions, "NoArgsIsHelpError", ())  # click >= 8.2 raises it for plain ``dlc``


COMMAND_MODULES = {
    "sim": "single",
    "steady": "single",
    "modes": "single",
    "keys": "info",
    "templates": "info",
    "examples": "info",
    "expand": "campaign",
    "run": "campaign",
    "stats": "post",
    "envelope": "post",
    "check": "post",
    "report": "post",
    "wind": "wind",
    "turbine": "turbine",
    "tune": "tune",
}
"""Which module of :mod:`dlcrunner.cli` registers each command: a command's module (and what it imports) is
loaded only when that command runs or is listed (``dlc --help``, shell completion)."""


class FolderOrFile(click.Path):
    """``click.Path`` that refuses an empty name: ``Path("")`` is ``.``, so ``-o ""`` wrote into the current folder."""

    def convert(self, value, param, ctx):
        if isinstance(value, str) and not value.strip():
            self.fail(f"{value!r}: an empty path; name a {'folder' if not self.file_okay else 'file'}", param, ctx)
        return super().convert(value, param, ctx)


UTF8 = ("utf-8", "utf8")
"""Encodings of an output stream whose error handler ``dlc`` sets to ``surrogateescape``."""


class OneLineErrors(click.Group):
    """The ``dlc`` group: a usage error (unknown option, bad choice, missing file) is one line, exit 2.

    Commands load lazily (:data:`COMMAND_MODULES`): ``dlc sim`` imports neither the campaign nor the
    post-processing commands.
    """

    def list_commands(self, ctx):
        return sorted(set(super().list_commands(ctx)) | set(COMMAND_MODULES))

    def get_command(self, ctx, name):
        if name not in self.commands and name in COMMAND_MODULES:
            importlib.import_module(f"dlcrunner.cli.{COMMAND_MODULES[name]}")  # registers it on ``main``
        return super().get_command(ctx, name)

    def main(self, *args, **kwargs):
        standalone = kwargs.pop("standalone_mode", True)
        for stream in (sys.stdout, sys.stderr):
            # a file name that is not UTF-8 reaches every message as lone surrogates: print its own
            # bytes again (as Python does in the C locale) instead of a UnicodeEncodeError traceback
            if callable(getattr(stream, "reconfigure", None)) and getattr(stream, "encoding", "").lower() in UTF8:
                stream.reconfigure(errors="surrogateescape")
        try:
            result = super().main(*args, standalone_mode=False, **kwargs)
        except _NO_ARGS_IS_HELP as error:  # plain ``dlc``: the help, as asked
            click.echo(error.format_message())
            sys.exit(0)
        except click.UsageError as error:
            command = f"{error.ctx.command_path}: " if error.ctx is not None else ""
            click.echo(f"error: {command}{error.format_message()}", err=True)
            sys.exit(EXIT_BAD_INPUT)
        except click.Abort:
            click.echo("\ninterrupted", err=True)
            sys.exit(EXIT_INTERRUPTED)
        if standalone:
            sys.exit(result if isinstance(result, int) else 0)
        return result


@click.group(cls=OneLineErrors, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="dlc")
def main():
    """dlcrunner: design-load-case campaigns for wind turbines giving grid frequency support.

    A co-simulation kernel couples a turbine (BEM rotor, torsional drivetrain, generator,
    torque and pitch control, frequency-support controllers) with a power-system frequency
    model. Units are SI unless an option says otherwise.
    """
