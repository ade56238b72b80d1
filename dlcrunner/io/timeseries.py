"""Time series as Parquet: one column per channel, units and the resolved case in the metadata."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

from dlcrunner.errors import InputError
from dlcrunner.io.atomic import replacing

METADATA_KEY = b"dlcrunner"


def timeseries_table(channels: dict[str, np.ndarray], units: dict[str, str], metadata: dict[str, Any]) -> pa.Table:
    """Arrow table of ``channels``; each field carries its unit, the schema the whole metadata."""
    fields = [pa.field(name, pa.float64(), metadata={b"unit": units.get(name, "").encode()}) for name in channels]
    table = pa.Table.from_arrays(
        [pa.array(np.asarray(v, dtype=np.float64)) for v in channels.values()], schema=pa.schema(fields)
    )
    return table.replace_schema_metadata({METADATA_KEY: json.dumps(metadata, sort_keys=True).encode()})


def write_table_atomic(table: pa.Table, path: Path) -> Path:
    """Write ``table`` to ``path`` through a temporary file in the same folder, then rename."""
    path = Path(path)
    with replacing(path) as temporary:
        pq.write_table(table, str(temporary), compression="zstd")
    return path


def write_timeseries(path: Path, channels, units, metadata) -> Path:
    """Write one simulation's channels to ``path`` atomically."""
    return write_table_atomic(timeseries_table(channels, units, metadata), path)


def read_parquet_table(path: Path) -> pa.Table:
    """Read a Parquet file; a missing or unreadable file is bad input naming it.

    Raises
    ------
    InputError
        The file cannot be opened or is not Parquet.
    """
    try:
        return pq.read_table(path)
    except (OSError, ValueError) as error:  # pyarrow's ArrowInvalid is a ValueError
        raise InputError(str(path), "", f"not a readable Parquet file: {error}") from error


def read_timeseries(path: Path):
    """Read a time series: ``(pandas.DataFrame, units dict, metadata dict)``."""
    table = read_parquet_table(path)
    metadata = json.loads((table.schema.metadata or {}).get(METADATA_KEY, b"{}"))
    units = {f.name: (f.metadata or {}).get(b"unit", b"").decode() for f in table.schema}
    return table.to_pandas(), units, metadata
