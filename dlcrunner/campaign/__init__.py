"""Load-case campaigns: IEC-style tables expanded into a matrix of simulation jobs."""

from dlcrunner.campaign.jobs import Job, jobs_frame, turbulence_seed
from dlcrunner.campaign.tables import ANALYSIS_TYPES, OPTIONAL_COLUMNS, REQUIRED_COLUMNS, expand_tables, read_table

__all__ = [
    "ANALYSIS_TYPES",
    "OPTIONAL_COLUMNS",
    "REQUIRED_COLUMNS",
    "Job",
    "expand_tables",
    "jobs_frame",
    "read_table",
    "turbulence_seed",
]
