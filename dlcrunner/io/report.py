"""Files of ``dlc report``: read a campaign folder and an envelope, write the report atomically.

This is the only module of the report that touches the file system; everything it reads ends up
in a :class:`dlcrunner.report.data.CampaignResults`.
"""

from __future__ import annotations

import os
from importlib.resources import files
from importlib.resources.abc import Traversable
from pathlib import Path

from dlcrunner.errors import InputError
from dlcrunner.io.atomic import write_atomically
from dlcrunner.io.campaign import read_result_tables
from dlcrunner.report.data import CampaignResults, RepresentativeSeries
from dlcrunner.results import REPRESENTATIVE_FOLDER, RESULT_KINDS, RESULT_SUFFIX

REPORT_TEMPLATE: Traversable = files("dlcrunner") / "templates" / "report.html"
"""The page template of the HTML report (``string.Template`` syntax), package data."""


def read_campaign_results(outdir: Path) -> CampaignResults:
    """Read every result table of a finished ``dlc run`` and its representative series.

    Parameters
    ----------
    outdir : Path
        Campaign folder written by ``dlc run`` [-].

    Returns
    -------
    CampaignResults
        The tables of :data:`dlcrunner.results.RESULT_KINDS`, the metadata of ``jobs.parquet``
        and the series under ``outdir/representative/`` of the jobs in the job matrix [-].

    Raises
    ------
    InputError
        A result table is missing (the message names the file) or unreadable.
    """
    from dlcrunner.io.timeseries import read_timeseries

    outdir = Path(outdir)
    tables = read_result_tables(outdir, RESULT_KINDS)
    frames = {kind: frame for kind, (frame, _) in tables.items()}
    metadata = tables["jobs"][1]
    if frames["jobs"].empty:
        raise InputError(str(outdir / "jobs.parquet"), "", "holds no job: nothing to report")
    job_ids = set(frames["jobs"]["job_id"].astype(str))
    representative = {}
    folder = outdir / REPRESENTATIVE_FOLDER
    if folder.is_dir():
        for path in sorted(folder.glob(f"*{RESULT_SUFFIX}")):
            if path.stem not in job_ids:
                continue
            try:
                frame, units, _ = read_timeseries(path)
            except (OSError, ValueError):
                continue  # an unreadable series shows as "no data" in its plot
            representative[path.stem] = RepresentativeSeries(path.stem, frame, units)
    return CampaignResults(str(outdir), frames, metadata, representative)


def read_report_template(path: Path | Traversable = REPORT_TEMPLATE) -> str:
    """The HTML page template (``string.Template`` placeholders such as ``$sections``).

    The default is the package's own template, read through :mod:`importlib.resources` so that an
    installed wheel finds it; ``path`` may also be a file path.
    """
    source = Path(path) if isinstance(path, str | os.PathLike) else path
    try:
        return source.read_text(encoding="utf-8")
    except OSError as error:
        raise InputError(str(path), "", f"cannot read the report template: {error.strerror}") from error


def write_text_atomic(path: Path, text: str) -> Path:
    """Write ``text`` (UTF-8) to ``path`` through a temporary file in the same folder, then rename.

    Parameters
    ----------
    path : Path
        File to write; its folder is created when missing [-].
    text : str
        Content; a lone surrogate left in it (a file name that is not UTF-8) is written as its
        ``\\udcff`` escape instead of failing [-].
    """
    path = Path(path)
    write_atomically(path, text.encode("utf-8", errors="backslashreplace"))
    return path
