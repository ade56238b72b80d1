"""The tune report's figure: benefit against cost in benefit–cost planes, the Pareto set filled (base64 PNG)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from matplotlib.figure import Figure

from dlcrunner.report.figures import FIGURE_WIDTH, PANEL_HEIGHT, figure_to_base64_png

__all__ = ["FrontPanel", "pareto_figure"]


@dataclass(frozen=True)
class FrontPanel:
    """One benefit–cost plane of the tune report: every trial, the Pareto set filled.

    Parameters
    ----------
    x_label, y_label : str
        Benefit and cost axis labels with their units [-].
    x, y : ndarray
        Benefit and cost of each finished trial [axis units].
    front : ndarray of bool
        Whether each trial is on the Pareto front of all the objectives [-].
    plane_front : ndarray of bool
        Whether each trial is non-dominated in this plane alone (joined by a line) [-].
    """

    x_label: str
    y_label: str
    x: np.ndarray
    y: np.ndarray
    front: np.ndarray
    plane_front: np.ndarray


def pareto_figure(panels: Sequence[FrontPanel], colour: np.ndarray, colour_label: str, numbers: Sequence[int]) -> str:
    """Benefit against cost in a grid of planes, each trial coloured by one parameter, as a base64 PNG.

    Parameters
    ----------
    panels : sequence of FrontPanel
        The planes, in rows of two [-].
    colour : ndarray
        The parameter colouring each trial (log colour scale when positive over a decade) [its unit].
    colour_label : str
        Its name and unit [-].
    numbers : sequence of int
        Trial numbers written beside the front's markers [-].
    """
    from matplotlib.colors import LogNorm, Normalize

    n_rows = (len(panels) + 1) // 2
    figure = Figure(figsize=(FIGURE_WIDTH, PANEL_HEIGHT * 1.25 * n_rows + 0.6), layout="constrained")
    axes_grid = figure.subplots(n_rows, 2, squeeze=False)
    low, high = float(np.nanmin(colour)), float(np.nanmax(colour))
    norm = LogNorm(low, high) if low > 0 and high / low >= 10 else Normalize(low, high)
    mappable = None
    for index, axes in enumerate(axes_grid.flat):
        if index >= len(panels):
            axes.set_visible(False)
            continue
        panel = panels[index]
        front = np.asarray(panel.front, dtype=bool)
        axes.axhline(0.0, color="#999999", linewidth=0.6)
        plane = np.asarray(panel.plane_front, dtype=bool)
        order = np.argsort(panel.x[plane])
        axes.plot(panel.x[plane][order], panel.y[plane][order], color="#d62728", linewidth=0.8, drawstyle="steps-pre",
                  label="front of this plane")  # fmt: skip
        axes.scatter(panel.x[~front], panel.y[~front], c=colour[~front], norm=norm, cmap="viridis", marker="o",
                     s=18, alpha=0.45, edgecolors="none")  # fmt: skip
        mappable = axes.scatter(panel.x[front], panel.y[front], c=colour[front], norm=norm, cmap="viridis",
                                marker="D", s=30, edgecolors="black", linewidths=0.6)  # fmt: skip
        for x, y, number in zip(panel.x[front], panel.y[front], np.asarray(numbers)[front], strict=True):
            axes.annotate(str(number), (x, y), fontsize=6, xytext=(3, 2), textcoords="offset points")
        axes.set_xlabel(panel.x_label, fontsize=7.5)
        axes.set_ylabel(panel.y_label, fontsize=7.5)
        axes.tick_params(labelsize=7)
        axes.grid(True, linewidth=0.3, color="#cccccc")
        if index == 0:
            axes.legend(fontsize=6, loc="best", frameon=False)
    if mappable is not None:
        bar = figure.colorbar(mappable, ax=axes_grid, location="right", shrink=0.8)
        bar.set_label(colour_label, fontsize=7.5)
        bar.ax.tick_params(labelsize=7)
    return figure_to_base64_png(figure)
