"""The ``dlc tune`` report: the Pareto front of a support law's benefit against its cost.

Built from ``trials.parquet`` and ``pareto.parquet`` (:mod:`dlcrunner.campaign.tune`): four
benefit–cost planes with every finished trial (the Pareto set filled and numbered, each trial
coloured by the searched parameter the spec lists second, the filter time constant of the inertial
law), the front as a table, and one reading line: the front's largest nadir lift with its LSS torque
cost, and the largest at no LSS torque increase.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import pandas as pd

from dlcrunner.post.pareto import non_dominated
from dlcrunner.report import pareto_figure
from dlcrunner.report.document import NUMBER, Cell, Figure, Note, Report, Section, Table
from dlcrunner.report.formatting import format_number
from dlcrunner.results import TUNE_BENEFITS, TUNE_COSTS, TUNE_PARAMS_PREFIX, TUNE_UNITS

__all__ = ["tune_report", "tune_section"]

LABELS = {
    "benefit.nadir_lift": "nadir lift",
    "benefit.rocof_500ms": "ΔRoCoF 500 ms",
    "benefit.energy_to_nadir": "energy to the nadir",
    "cost.lss_torque_max": "Δ max LSS torque",
    "cost.tower_top_side_moment_max": "Δ max tower-top side moment",
    "cost.rotor_speed_dip": "rotor-speed dip",
}
"""Axis and column label of each benefit and cost (the unit is added from :data:`TUNE_UNITS`)."""

PLANES = (
    ("benefit.nadir_lift", "cost.lss_torque_max"),
    ("benefit.nadir_lift", "cost.tower_top_side_moment_max"),
    ("benefit.rocof_500ms", "cost.lss_torque_max"),
    ("benefit.energy_to_nadir", "cost.rotor_speed_dip"),
)
"""The benefit–cost planes drawn, in order."""


def _label(column: str, units: Mapping[str, str]) -> str:
    if column.startswith(TUNE_PARAMS_PREFIX):
        key = column.removeprefix(TUNE_PARAMS_PREFIX)
        return f"{key} [{units.get(key, '-')}]"
    return f"{LABELS[column]} [{TUNE_UNITS[column]}]"


def _lift_reading(pareto: pd.DataFrame) -> str:
    """The front's largest nadir lift with its LSS torque cost, and the largest at no LSS torque increase.

    No ratio of lift to cost: near a zero cost it says nothing (a cost of 0.1 kN·m is seed noise).
    """
    lift, cost = pareto["benefit.nadir_lift"].to_numpy(float), pareto["cost.lss_torque_max"].to_numpy(float)
    best = int(np.argmax(lift))
    text = (
        f"; the largest nadir lift is trial {int(pareto['trial'].iloc[best])}, {1e3 * lift[best]:.3g} mHz "
        f"at {cost[best]:+.3g} kN·m of LSS torque"
    )
    free = np.flatnonzero(cost <= 0.0)
    if free.size:
        index = free[np.argmax(lift[free])]
        text += f", the largest without LSS torque increase trial {int(pareto['trial'].iloc[index])}, "
        text += f"{1e3 * lift[index]:.3g} mHz"
    return text


def tune_section(trials: pd.DataFrame, pareto: pd.DataFrame, spec: Mapping[str, Any], units: Mapping[str, str]):
    """The section of the front.

    Parameters
    ----------
    trials, pareto : pandas.DataFrame
        ``trials.parquet`` and ``pareto.parquet`` [their units].
    spec : mapping
        The study's settings (:meth:`dlcrunner.campaign.tune.TuneSpec.identity`) [-].
    units : mapping
        Unit of each template key [-].
    """
    params = [column for column in trials.columns if column.startswith(TUNE_PARAMS_PREFIX)]
    done = trials[trials["state"] == "complete"]
    case = (
        f"{spec.get('controller')} at {spec.get('wind_speed')} m/s, {spec.get('seeds')} paired seeds of "
        f"{spec.get('duration')} s, event {spec.get('event_size')} pu at {spec.get('event_time')} s"
    )
    if done.empty:
        return Section("tune", "Pareto front", f"{case}: no finished trial", (Note("no trial finished", "failed"),))
    colour_column = params[1] if len(params) > 1 else params[0]
    feasible = done["feasible"].to_numpy(bool)
    panels = []
    for x, y in PLANES:
        benefit, cost = done[x].to_numpy(float), done[y].to_numpy(float)
        plane = np.zeros(len(done), dtype=bool)
        plane[feasible] = non_dominated(benefit[feasible, None], cost[feasible, None])
        panels.append(
            pareto_figure.FrontPanel(
                _label(x, units), _label(y, units), benefit, cost, done["pareto"].to_numpy(bool), plane
            )
        )
    png = pareto_figure.pareto_figure(
        panels, done[colour_column].to_numpy(float), _label(colour_column, units), done["trial"].tolist()
    )
    header = ("trial", *(_label(c, units) for c in params), *(_label(f"benefit.{n}", units) for n in TUNE_BENEFITS))
    header += tuple(_label(f"cost.{n}", units) for n in TUNE_COSTS)
    columns = [*params, *(f"benefit.{n}" for n in TUNE_BENEFITS), *(f"cost.{n}" for n in TUNE_COSTS)]
    rows = tuple(
        (Cell(str(int(row["trial"])), NUMBER), *(Cell(format_number(row[c], 3), NUMBER) for c in columns))
        for _, row in pareto.iterrows()
    )
    reading = f"{case}: {len(done)} trials finished, {len(pareto)} on the Pareto front of the six objectives"
    reading += _lift_reading(pareto) if not pareto.empty else ""
    blocks = (
        Figure(
            png,
            "Benefit (x) against cost (y) of every finished trial, each the mean over the paired seeds; diamonds: "
            f"the Pareto front of all six objectives (numbered), dots: dominated or infeasible; red line: the "
            f"front of the plane alone; colour: {_label(colour_column, units)}.",
        ),
        Table("The Pareto front (non-dominated feasible trials)", header, rows),
    )
    return Section("tune", "Pareto front", reading, blocks)


def tune_report(trials: pd.DataFrame, pareto: pd.DataFrame, spec: Mapping[str, Any], units, folder: str) -> Report:
    """A one-section report of a tune folder (rendered by :func:`dlcrunner.report.render_html`).

    Parameters
    ----------
    trials, pareto, spec, units
        As :func:`tune_section` [-].
    folder : str
        The tune folder, for the subtitle [-].
    """
    section = tune_section(trials, pareto, spec, units)
    return Report(f"dlc tune: {spec.get('controller')}", f"Tune folder {folder}", (section,))
