"""What a report is made of: the campaign's result tables as read from OUTDIR.

Only :mod:`dlcrunner.io.report` fills these containers from files; the rest of
:mod:`dlcrunner.report` computes from them and never touches a file.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import pandas as pd

from dlcrunner.channels import CHANNEL_UNITS
from dlcrunner.results import KPI_UNITS, PAIRED_KPI_UNITS


@dataclass(frozen=True)
class RepresentativeSeries:
    """The short series kept around the event of one representative job.

    Parameters
    ----------
    job_id : str
        Job the series belongs to [-].
    frame : pandas.DataFrame
        One column per channel, ``time`` absolute (the event is at the job's ``event_time``)
        [channel units].
    units : dict of str
        Unit of each column [-].
    """

    job_id: str
    frame: pd.DataFrame
    units: dict[str, str]


@dataclass(frozen=True)
class CampaignResults:
    """Everything a report reads from one campaign folder.

    Parameters
    ----------
    outdir : str
        The campaign folder, as given on the command line [-].
    frames : dict of pandas.DataFrame
        One table per kind of :data:`dlcrunner.results.RESULT_KINDS` [column units].
    metadata : dict
        dlcrunner metadata of ``jobs.parquet``: ``channel_units``, ``kpi_units``,
        ``dlcrunner_version``, ``tables``, ``turbine``, ``overrides`` [-].
    representative : dict of RepresentativeSeries
        Kept series by job id; jobs without a readable file are absent [-].
    """

    outdir: str
    frames: dict[str, pd.DataFrame]
    metadata: dict[str, Any] = field(default_factory=dict)
    representative: dict[str, RepresentativeSeries] = field(default_factory=dict)

    @property
    def jobs(self) -> pd.DataFrame:
        """The job matrix with status, error and wall time of every job [column units]."""
        return self.frames["jobs"]

    def channel_unit(self, channel: str) -> str:
        """Unit of ``channel`` from the campaign metadata, else the channel glossary [-]."""
        units = self.metadata.get("channel_units") or {}
        return units.get(channel) or CHANNEL_UNITS.get(channel, "-")

    def kpi_unit(self, kpi: str) -> str:
        """Unit of a frequency-support figure from the campaign metadata, else the KPI schema [-]."""
        units = self.metadata.get("kpi_units") or {}
        return units.get(kpi) or KPI_UNITS.get(kpi, "-")

    def paired_kpi_unit(self, name: str) -> str:
        """Unit of a paired support figure from the campaign metadata, else the schema [-]."""
        units = self.metadata.get("paired_kpi_units") or {}
        return units.get(name) or PAIRED_KPI_UNITS.get(name, "-")
