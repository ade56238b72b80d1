"""The campaign's result set: its identity, the Campbell table, and the writing of every table.

Moved out of :mod:`dlcrunner.campaign.aggregate` unchanged.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import pandas as pd

from dlcrunner import __version__
from dlcrunner.channels import CHANNEL_UNITS
from dlcrunner.results import KPI_UNITS, PAIRED_KPI_UNITS, RESULT_KINDS

CAMPBELL_COLUMNS = ("gearbox", "wind_speed", "rotor_speed", "mode", "frequency")
"""Columns of ``campbell.parquet``: drivetrain model [-], wind speed [m/s], steady rotor speed [rpm],
mode name [-], its undamped natural frequency [Hz]."""


def campbell_frame(turbine, gearboxes: Sequence[str]) -> pd.DataFrame:
    """The Campbell diagram of the campaign's turbine with each of its gearbox models, long format.

    The full-system modes along the baseline operating curve, cut-in to rated in 1 m/s steps
    (:func:`dlcrunner.structure.campbell.baseline_campbell_diagram`, what ``dlc modes --campbell`` prints),
    so the report can draw them against the rotor harmonics. A turbine the full-system model does
    not cover (not three blades) gives an empty table.

    Parameters
    ----------
    turbine : Turbine
        The campaign's base turbine [-].
    gearboxes : sequence of str
        Drivetrain models of the campaign's jobs [-].

    Returns
    -------
    pandas.DataFrame
        :data:`CAMPBELL_COLUMNS`, one row per gearbox, operating point and mode.
    """
    from dlcrunner.structure.campbell import baseline_campbell_diagram

    rows = []
    for gearbox in gearboxes:
        try:
            diagram = baseline_campbell_diagram(turbine, gearbox)  # cached by content, in memory and on disk
        except ValueError:
            continue
        rows += [
            (gearbox, float(v), float(omega * 30.0 / math.pi), name, float(f))
            for v, omega, frequencies in zip(diagram.wind_speed, diagram.rotor_speed, diagram.frequency, strict=True)
            for name, f in zip(diagram.names, frequencies, strict=True)
            if math.isfinite(f)
        ]
    frame = pd.DataFrame(rows, columns=list(CAMPBELL_COLUMNS))
    return frame.astype({"gearbox": str, "wind_speed": float, "rotor_speed": float, "mode": str, "frequency": float})


def campaign_id(records: Sequence[dict[str, Any]], context: dict[str, Any]) -> str:
    """Identity of a result set: a digest of the command's context and each job's id, fingerprint and status.

    The same campaign aggregated twice gets the same id (the files stay bit-identical); another
    table, template, override or outcome of any job gets another, so the readers can tell the
    files of two campaigns apart.
    """
    import hashlib
    import json

    jobs = [[r["job_id"], r.get("fingerprint"), r["status"], r.get("error")] for r in records]
    text = json.dumps({"context": context, "jobs": jobs}, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def write_campaign(outdir: Path, frames, context: dict[str, Any], records=()) -> list[Path]:
    """Write every table of :data:`dlcrunner.results.RESULT_KINDS` to ``outdir/<kind>.parquet`` with channel
    and KPI units and the campaign id (:func:`campaign_id` of ``records``) in the metadata, as one set
    that a kill leaves old or new (:func:`dlcrunner.io.campaign.write_result_set`).

    ``frames`` is a dict of frames by kind, or :func:`campaign_tables`' ``(kind, frame)`` pairs, written
    as they come (the streamed kinds batch by batch). ``records`` is the jobs' records, or a callable that
    gives them once the last of ``frames`` is written (the records of jobs still running while the tables
    are written: :func:`dlcrunner.campaign.streamed_run.run_and_aggregate`).
    """
    from dlcrunner.io.campaign import CAMPAIGN_ID_KEY, write_result_set

    def metadata() -> dict[str, Any]:
        return {
            "channel_units": CHANNEL_UNITS,
            "kpi_units": KPI_UNITS,
            "paired_kpi_units": PAIRED_KPI_UNITS,
            "dlcrunner_version": __version__,
            **context,
            CAMPAIGN_ID_KEY: campaign_id(records() if callable(records) else records, context),
        }

    if isinstance(frames, dict):
        frames = {kind: frames[kind] for kind in RESULT_KINDS}
    else:
        frames = ((kind, frame) for kind, frame in frames if kind in RESULT_KINDS)
    return write_result_set(outdir, frames, metadata)
