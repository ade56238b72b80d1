"""Report figures: matplotlib (Agg) grids of panels, returned as base64 PNG strings, never files.

One colour per controller (:data:`CONTROLLER_COLOURS`), one line style per gearbox model
(:data:`GEARBOX_LINE_STYLES`) and one marker per set of template keys, in every figure, so a
line reads the same everywhere in the report. Figures are 7 in wide, the text width of an A4 page.
"""

from __future__ import annotations

import base64
import io
import textwrap
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.ticker import NullFormatter

FIGURE_WIDTH = 7.0  # [in], the text width of an A4 page with 15 mm margins
PANEL_HEIGHT = 2.1  # [in] per row of panels
LEGEND_HEIGHT = 0.45  # [in] per row of legend entries
RESOLUTION = 150  # [dpi]
MAX_PANEL_COLUMNS = 3

CONTROLLER_COLOURS = {
    "baseline": "#222222",
    "inertial": "#1f77b4",
    "inertial_comp": "#17becf",
    "droop": "#2ca02c",
    "power_setpoint": "#ff7f0e",
    "deloaded": "#9467bd",
}
"""Colour of each frequency-support controller, the same in every plot."""

SPARE_COLOURS = ("#d62728", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22")
"""Colours of controllers not in :data:`CONTROLLER_COLOURS`, in order of appearance."""

GEARBOX_LINE_STYLES = {"2dof": "-", "4dof": "--", "rigid": ":"}
"""Line style of each drivetrain model, the same in every plot."""

SPARE_LINE_STYLES = ("-.", (0, (5, 1, 1, 1)), (0, (1, 2)))

TEMPLATE_SETTING_MARKERS = ("o", "s", "^", "D", "v", "P", "X", "*", "<", ">", "h", "p", "d", "8", "H")
"""Markers of the distinct sets of template keys (no marker for jobs that set none)."""

MARKERS_PER_LINE = 8
LEGEND_ENTRIES_PER_LINE_AT_MOST = 6
"""Above this many variants the legend lists colours, line styles and markers apart instead of each line."""
NEUTRAL_COLOUR = "#555555"


@dataclass(frozen=True)
class LineStyle:
    """How one variant is drawn.

    Parameters
    ----------
    colour : str
        Matplotlib colour of the controller [-].
    line_style : str or tuple
        Matplotlib line style of the gearbox model [-].
    marker : str or None
        Marker of the set of template keys, None when the job sets none [-].
    """

    colour: str
    line_style: str | tuple
    marker: str | None = None


@dataclass(frozen=True)
class PlotLine:
    """One curve of a panel.

    Parameters
    ----------
    label : str
        Legend text of the variant [-].
    style : LineStyle
        Colour, line style and marker [-].
    x, y : numpy.ndarray
        Abscissae and ordinates, in the panel's axis units [axis units].
    controller, gearbox, settings : str
        The variant's parts, for a legend of colours, line styles and markers apart; empty
        ``settings`` when the job sets no template key [-].
    dots : bool
        Draw every point as a small dot without a line (one per seed), not a curve [-].
    """

    label: str
    style: LineStyle
    x: np.ndarray
    y: np.ndarray
    controller: str = ""
    gearbox: str = ""
    settings: str = ""
    dots: bool = False


@dataclass(frozen=True)
class Panel:
    """One set of axes.

    Parameters
    ----------
    title : str
        Title above the axes, e.g. ``"7.5 m/s"`` [-].
    lines : tuple of PlotLine
        Curves to draw [-].
    missing : tuple of str
        One short "no data" message per variant that should be here but has no data
        (failed job, missing series) [-].
    """

    title: str
    lines: tuple[PlotLine, ...] = ()
    missing: tuple[str, ...] = field(default_factory=tuple)


def controller_colour(controller: str, known: Sequence[str] = ()) -> str:
    """Colour of ``controller``: the fixed one, else a spare colour by its rank in ``known``."""
    if controller in CONTROLLER_COLOURS:
        return CONTROLLER_COLOURS[controller]
    others = [name for name in known if name not in CONTROLLER_COLOURS]
    index = others.index(controller) if controller in others else len(others)
    return SPARE_COLOURS[index % len(SPARE_COLOURS)]


def gearbox_line_style(gearbox: str, known: Sequence[str] = ()) -> str | tuple:
    """Line style of ``gearbox``: the fixed one, else a spare style by its rank in ``known``."""
    if gearbox in GEARBOX_LINE_STYLES:
        return GEARBOX_LINE_STYLES[gearbox]
    others = [name for name in known if name not in GEARBOX_LINE_STYLES]
    index = others.index(gearbox) if gearbox in others else len(others)
    return SPARE_LINE_STYLES[index % len(SPARE_LINE_STYLES)]


def figure_to_base64_png(figure: Figure) -> str:
    """Render ``figure`` with Agg to PNG and return it base64-encoded (ASCII) [-]."""
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=RESOLUTION, metadata={"Software": None})
    return base64.b64encode(buffer.getvalue()).decode("ascii")


def _draw_line(axes, line: PlotLine, log_x: bool) -> None:
    x, y = np.asarray(line.x, dtype=float), np.asarray(line.y, dtype=float)
    if log_x:
        keep = x > 0.0
        x, y = x[keep], y[keep]
    if line.dots:
        axes.plot(x, y, color=line.style.colour, linestyle="none", marker=line.style.marker or "o", markersize=2.5)
        return
    marker_every = max(1, len(x) // MARKERS_PER_LINE)
    axes.plot(
        x,
        y,
        color=line.style.colour,
        linestyle=line.style.line_style,
        marker=line.style.marker,
        markevery=marker_every,
        markersize=3.5,
        linewidth=1.1,
        label=line.label,
    )


def _show_missing(axes, panel: Panel) -> None:
    if not panel.missing:
        return
    wrapped = ["\n".join(textwrap.wrap(message, 60)) for message in panel.missing]
    if panel.lines:
        text = "no data: " + "; ".join(wrapped)
        axes.text(0.02, 0.03, text, transform=axes.transAxes, fontsize=6, color="#a00000", va="bottom", ha="left")
    else:
        axes.text(
            0.5,
            0.5,
            "no data\n" + "\n".join(wrapped),
            transform=axes.transAxes,
            fontsize=7,
            color="#a00000",
            ha="center",
            va="center",
        )
        axes.set_xticks([])
        axes.set_yticks([])


def _legend_handle(label: str, colour: str, line_style, marker) -> Line2D:
    return Line2D([], [], color=colour, linestyle=line_style, marker=marker, markersize=3.5, linewidth=1.1, label=label)


HIDDEN_SHARE = 0.005
"""A curve lies under another when it differs from it by less than this share of the panel's y range at
every sample [-]."""


def hidden_lines(grid: Sequence[Sequence[Panel | None]]) -> dict[str, str]:
    """Labels of the curves that lie under a curve drawn later (on top) in every panel they are in.

    Returns
    -------
    dict
        Hidden label → the label of the curve on top of it (the first such, in drawing order) [-].
    """
    hidden: dict[str, str] = {}
    seen: set[str] = set()
    for row in grid:
        for panel in row:
            if panel is None:
                continue
            values = [np.asarray(line.y, dtype=float) for line in panel.lines]
            finite = np.concatenate([v[np.isfinite(v)] for v in values] or [np.zeros(1)])
            span = float(np.ptp(finite)) if finite.size else 0.0
            for index, line in enumerate(panel.lines):
                over = None
                for later in panel.lines[index + 1 :]:
                    a, b = np.asarray(line.y, dtype=float), np.asarray(later.y, dtype=float)
                    same_x = len(line.x) == len(later.x) and np.allclose(line.x, later.x)
                    if same_x and a.shape == b.shape and np.nanmax(np.abs(a - b), initial=0.0) <= HIDDEN_SHARE * span:
                        over = later.label
                        break
                if line.label not in seen:
                    seen.add(line.label)
                    if over is not None:
                        hidden[line.label] = over
                elif over is None:
                    hidden.pop(line.label, None)
    return hidden


def _legend_handles(grid: Sequence[Sequence[Panel | None]]) -> list[Line2D]:
    """One entry per variant, or, with many variants, one per controller, gearbox and template-key set; a
    variant whose curve lies under another's everywhere says so (``2dof (under 4dof)``)."""
    lines = {}
    for row in grid:
        for panel in row:
            for line in panel.lines if panel else ():
                lines.setdefault(line.label, line)
    factorable = all(line.controller and line.gearbox for line in lines.values())
    if len(lines) <= LEGEND_ENTRIES_PER_LINE_AT_MOST or not factorable:
        hidden = hidden_lines(grid)
        return [
            _legend_handle(f"{label} (under {hidden[label]})" if label in hidden else label, *_style_parts(line.style))
            for label, line in lines.items()
        ]
    controllers, gearboxes, settings = {}, {}, {}
    for line in lines.values():
        controllers.setdefault(line.controller, line.style.colour)
        gearboxes.setdefault(line.gearbox, line.style.line_style)
        if line.settings:
            settings.setdefault(line.settings, line.style.marker)
    handles = [_legend_handle(name, colour, "-", None) for name, colour in controllers.items()]
    if len(gearboxes) > 1:
        handles += [_legend_handle(name, NEUTRAL_COLOUR, style, None) for name, style in gearboxes.items()]
    handles += [_legend_handle(name, NEUTRAL_COLOUR, "none", marker) for name, marker in settings.items()]
    return handles


def _style_parts(style: LineStyle) -> tuple:
    return style.colour, style.line_style, style.marker


def panel_grid_figure(
    grid: Sequence[Sequence[Panel | None]],
    x_label: str,
    y_labels: Sequence[str],
    *,
    log_x: bool = False,
    share_x: bool = True,
    share_y_in_rows: bool = False,
) -> str:
    """A grid of panels with one shared legend below, as a base64 PNG.

    Parameters
    ----------
    grid : sequence of sequence of Panel or None
        Rows of panels; None leaves a slot empty [-].
    x_label : str
        Label of every x axis, with its unit, e.g. ``"time after the event [s]"`` [-].
    y_labels : sequence of str
        Label of the y axis of each row, with its unit [-].
    log_x : bool
        Logarithmic x axis (non-positive abscissae are left out) [-].
    share_x : bool
        Same x range in every panel [-].
    share_y_in_rows : bool
        Same y range in the panels of a row (one quantity per row) [-].

    Returns
    -------
    str
        The PNG, base64-encoded [-].
    """
    n_rows = max(1, len(grid))
    n_columns = max(1, max((len(row) for row in grid), default=1))
    handles = _legend_handles(grid)
    legend_columns = min(3, max(1, len(handles)))
    legend_rows = -(-len(handles) // legend_columns) if handles else 0
    height = PANEL_HEIGHT * n_rows + LEGEND_HEIGHT * max(1, legend_rows) * 0.6 + 0.3
    figure = Figure(figsize=(FIGURE_WIDTH, height), layout="constrained")
    axes_grid = figure.subplots(
        n_rows, n_columns, squeeze=False, sharex=share_x, sharey="row" if share_y_in_rows else False
    )
    for row_index in range(n_rows):
        row = grid[row_index] if row_index < len(grid) else ()
        for column_index in range(n_columns):
            axes = axes_grid[row_index][column_index]
            panel = row[column_index] if column_index < len(row) else None
            if panel is None:
                axes.set_visible(False)
                continue
            for line in panel.lines:
                _draw_line(axes, line, log_x)
            if log_x and panel.lines:
                axes.set_xscale("log")
                axes.xaxis.set_minor_formatter(NullFormatter())
            axes.set_title(panel.title, fontsize=8)
            axes.tick_params(labelsize=7)
            axes.grid(True, linewidth=0.3, color="#cccccc")
            axes.tick_params(axis="x", labelbottom=True)
            if column_index == 0:
                axes.set_ylabel(y_labels[row_index] if row_index < len(y_labels) else "", fontsize=7.5)
            below = grid[row_index + 1] if row_index + 1 < len(grid) else ()
            if column_index >= len(below) or below[column_index] is None:
                axes.set_xlabel(x_label, fontsize=7.5)
            _show_missing(axes, panel)
    if handles:
        figure.legend(
            handles=handles,
            loc="outside lower center",
            ncols=legend_columns,
            fontsize=7,
            frameon=False,
        )
    return figure_to_base64_png(figure)


def panels_in_rows(panels: Sequence[Panel], n_columns: int = MAX_PANEL_COLUMNS) -> list[list[Panel]]:
    """Arrange ``panels`` in rows of at most ``n_columns`` (fewer when there are fewer panels)."""
    width = max(1, min(n_columns, len(panels)))
    return [list(panels[start : start + width]) for start in range(0, len(panels), width)]


@dataclass(frozen=True)
class Point:
    """One marker of a trade-off panel: a controller setting on one gearbox model.

    Parameters
    ----------
    label : str
        Legend text (controller with its template keys) [-].
    colour : str
        Colour of the controller [-].
    marker : str
        Marker of the controller's template-key set [-].
    fill : str
        Matplotlib fill style of the gearbox model: ``full``, ``none`` (open), ``left``, … in the
        campaign's gearbox order (:data:`GEARBOX_FILL_STYLES`) [-].
    x, y : float
        Benefit and cost, in the panel's axis units [axis units].
    rank : int
        Rank of the gearbox model: each further model is drawn a size larger, so that an open marker
        rings a filled one at the same place [-].
    y_interval : tuple of float or None
        Confidence interval of ``y``, drawn as a vertical bar (the paired interval over the seeds) [axis units].
    """

    label: str
    colour: str
    marker: str
    fill: str
    x: float
    y: float
    rank: int = 0
    y_interval: tuple[float, float] | None = None


GEARBOX_FILL_STYLES = ("full", "none", "left", "bottom", "right", "top")
"""Marker fill of each gearbox model in a trade-off plot, in the campaign's gearbox order."""


def scatter_grid_figure(
    panels: Sequence[tuple[str, Sequence[Point]]], x_label: str, y_label: str, gearboxes: Sequence[str] = ()
) -> str:
    """Trade-off panels (benefit on x, cost on y, zero lines drawn) with one legend below, as a base64 PNG.

    Parameters
    ----------
    panels : sequence of (str, sequence of Point)
        Title and points of each panel, in rows of at most :data:`MAX_PANEL_COLUMNS` [-].
    x_label, y_label : str
        Axis labels with their units [-].
    gearboxes : sequence of str
        Gearbox models in the order of :data:`GEARBOX_FILL_STYLES`, listed in the legend when several [-].
    """
    rows = panels_in_rows(list(panels))
    n_columns = max(len(row) for row in rows) if rows else 1
    height = PANEL_HEIGHT * max(1, len(rows)) * 1.15 + LEGEND_HEIGHT + 0.3
    figure = Figure(figsize=(FIGURE_WIDTH, height), layout="constrained")
    axes_grid = figure.subplots(max(1, len(rows)), n_columns, squeeze=False)
    handles: dict[str, Line2D] = {}
    for row_index, row in enumerate(rows):
        for column_index in range(n_columns):
            axes = axes_grid[row_index][column_index]
            if column_index >= len(row):
                axes.set_visible(False)
                continue
            title, points = row[column_index]
            axes.axhline(0.0, color="#999999", linewidth=0.6)
            axes.axvline(0.0, color="#999999", linewidth=0.6)
            for point in sorted(points, key=lambda p: -p.rank):
                if point.y_interval is not None:
                    axes.vlines(point.x, *point.y_interval, color=point.colour, linewidth=0.8, alpha=0.6)
                axes.plot(
                    [point.x],
                    [point.y],
                    linestyle="none",
                    marker=point.marker,
                    markersize=5.5 + 3.0 * point.rank,
                    markeredgecolor=point.colour,
                    markerfacecolor=point.colour,
                    fillstyle=point.fill,
                )
                handles.setdefault(point.label, _legend_handle(point.label, point.colour, "none", point.marker))
            if not points:
                axes.text(0.5, 0.5, "no pairs", transform=axes.transAxes, ha="center", va="center", fontsize=7)
            axes.set_title(title, fontsize=8)
            axes.tick_params(labelsize=7)
            axes.grid(True, linewidth=0.3, color="#cccccc")
            axes.set_xlabel(x_label, fontsize=7.5)
            if column_index == 0:
                axes.set_ylabel(y_label, fontsize=7.5)
    legend = list(handles.values())
    if len(gearboxes) > 1:
        for gearbox, fill in zip(gearboxes, GEARBOX_FILL_STYLES, strict=False):
            handle = _legend_handle(gearbox, NEUTRAL_COLOUR, "none", "o")
            handle.set_fillstyle(fill)
            legend.append(handle)
    if legend:
        figure.legend(handles=legend, loc="outside lower center", ncols=min(3, len(legend)), fontsize=7, frameon=False)
    return figure_to_base64_png(figure)


CAMPBELL_FAMILY_COLOURS = {"tower": "#555555", "drivetrain": "#d62728", "blade 1st flap": "#1f77b4",
                           "blade 2nd flap": "#17becf", "blade 1st edge": "#2ca02c"}  # fmt: skip
"""Colour of each family of modes in the Campbell figure (by the start of the mode's name)."""


CAMPBELL_HIGH_MODE_FACTOR = 10.0
"""A mode whose highest frequency is above this multiple of the highest rotor harmonic drawn goes to the
Campbell figure's second panel, on a log axis (a geared drivetrain's modes at hundreds of Hz would squash
the tower and blade modes against the harmonics to the axis) [-]."""


def campbell_figure(
    rotor_speed: Sequence[float],
    frequencies: dict[str, Sequence[float]],
    harmonics: dict[str, Sequence[float]],
    title: str = "",
) -> str:
    """Campbell diagram: mode frequencies [Hz] against rotor speed [rpm], with the rotor harmonics.

    Parameters
    ----------
    rotor_speed : sequence of float
        Rotor speed of each operating point [rpm].
    frequencies : dict
        Mode name to its frequency at each point [Hz] (NaN where absent).
    harmonics : dict
        Label (``"1P"``, ``"3P"``, …) to the harmonic's frequency at each point [Hz].
    title : str
        Figure title [-].

    Returns
    -------
    str
        Base64 PNG (see :func:`figure_to_base64_png`).

    Notes
    -----
    The modes up to :data:`CAMPBELL_HIGH_MODE_FACTOR` × the highest harmonic are drawn on a linear
    axis with the harmonics; higher ones (gearbox stages) in a second panel on a log axis.
    """
    x = np.asarray(rotor_speed, dtype=float)
    highest_harmonic = max((float(np.nanmax(np.asarray(v, dtype=float))) for v in harmonics.values()), default=np.inf)
    low = {
        n: v
        for n, v in frequencies.items()
        if np.nanmax(np.asarray(v, float)) <= CAMPBELL_HIGH_MODE_FACTOR * highest_harmonic
    }
    high = {n: v for n, v in frequencies.items() if n not in low}
    panels = [(low, False)] + ([(high, True)] if high else [])
    figure = Figure(figsize=(FIGURE_WIDTH, 3 * PANEL_HEIGHT * (1 if not high else 1.6)))
    markers = iter(TEMPLATE_SETTING_MARKERS * 8)
    for index, (modes, logarithmic) in enumerate(panels):
        axes = figure.add_subplot(len(panels), 1, index + 1)
        for name, values in modes.items():
            family = next((f for f in CAMPBELL_FAMILY_COLOURS if name.startswith(f)), None)
            colour = CAMPBELL_FAMILY_COLOURS.get(family, NEUTRAL_COLOUR)
            axes.plot(x, np.asarray(values, dtype=float), color=colour, marker=next(markers), markersize=3,
                      linewidth=1.0, label=name)  # fmt: skip
        if logarithmic:
            axes.set_yscale("log")
            axes.set_title("drivetrain modes above the harmonics (log axis)", fontsize=8)
        else:
            for label, values in harmonics.items():
                y = np.asarray(values, dtype=float)
                axes.plot(x, y, color="#999999", linestyle=":", linewidth=0.8)
                axes.annotate(label, (x[-1], y[-1]), fontsize=7, color="#777777", xytext=(2, 0),
                              textcoords="offset points")  # fmt: skip
            if title:
                axes.set_title(title, fontsize=9)
        axes.set_xlabel("rotor speed [rpm]")
        axes.set_ylabel("frequency [Hz]")
        axes.grid(True, linewidth=0.3, which="both" if logarithmic else "major")
        if modes:  # beside the axes: no line hidden under the legend
            axes.legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    figure.tight_layout()
    return figure_to_base64_png(figure)


@dataclass(frozen=True)
class LeverLine:
    """One line of a lever figure: a figure of one gearbox model against the lever's values.

    Parameters
    ----------
    label : str
        Legend text [-].
    colour : str
        Matplotlib colour [-].
    line_style : str or tuple
        Matplotlib line style [-].
    x, y : sequence of float
        The lever's values [its unit] and the figure at each [the row's unit].
    """

    label: str
    colour: str
    line_style: str | tuple
    x: Sequence[float]
    y: Sequence[float]


def lever_figure(
    columns: Sequence[str], rows: Sequence[str], lines: dict[tuple[int, int], Sequence[LeverLine]], x_label: str
) -> str:
    """Figures along a design lever: one column of panels per wind speed, one row per figure.

    Parameters
    ----------
    columns : sequence of str
        Column titles (wind speeds) [-].
    rows : sequence of str
        Y-axis label of each row with its unit [-].
    lines : dict
        ``(row index, column index)`` → the lines of that panel [-].
    x_label : str
        The lever with its unit [-].

    Returns
    -------
    str
        Base64 PNG, the legend below the panels naming every line (none hidden under another: markers
        and line styles differ per gearbox).
    """
    figure = Figure(figsize=(FIGURE_WIDTH, PANEL_HEIGHT * len(rows) + LEGEND_HEIGHT), layout="constrained")
    grid = figure.subplots(len(rows), len(columns), squeeze=False, sharex=True)
    handles: dict[str, Line2D] = {}
    markers = TEMPLATE_SETTING_MARKERS
    for (row, column), panel in lines.items():
        axes = grid[row][column]
        for index, line in enumerate(panel):
            marker = markers[index % len(markers)]
            axes.plot(line.x, line.y, color=line.colour, linestyle=line.line_style, marker=marker, markersize=4,
                      linewidth=1.0, markerfacecolor="none" if index % 2 else line.colour)  # fmt: skip
            handle = _legend_handle(line.label, line.colour, line.line_style, marker)
            handle.set_markerfacecolor("none" if index % 2 else line.colour)
            handles.setdefault(line.label, handle)
    for row, label in enumerate(rows):
        for column, title in enumerate(columns):
            axes = grid[row][column]
            axes.grid(True, linewidth=0.3, color="#cccccc")
            axes.tick_params(labelsize=7)
            axes.axhline(0.0, color="#999999", linewidth=0.6)
            if row == 0:
                axes.set_title(title, fontsize=8)
            if column == 0:
                axes.set_ylabel(label, fontsize=7)
            if row == len(rows) - 1:
                axes.set_xlabel(x_label, fontsize=7.5)
    if handles:
        figure.legend(handles=list(handles.values()), loc="outside lower center", ncols=min(4, len(handles)),
                      fontsize=7, frameon=False)  # fmt: skip
    return figure_to_base64_png(figure)
