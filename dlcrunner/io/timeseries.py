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


def float64_array(values) -> pa.Array:
    """A float64 Arrow array of ``values`` (NaN stays a value, no nulls), exactly ``pa.array`` of the same numbers.

    Built from the numpy buffer: ``pa.array`` of an ndarray imports pandas (about 0.4 s) to look for
    pandas types, which ``dlc sim`` and a campaign worker's series do not need.
    """
    data = np.ascontiguousarray(values, dtype=np.float64)
    return pa.Array.from_buffers(pa.float64(), len(data), [None, pa.py_buffer(data)])


def timeseries_table(channels: dict[str, np.ndarray], units: dict[str, str], metadata: dict[str, Any]) -> pa.Table:
    """Arrow table of ``channels``; each field carries its unit, the schema the whole metadata."""
    fields = [pa.field(name, pa.float64(), metadata={b"unit": units.get(name, "").encode()}) for name in channels]
    table = pa.Table.from_arrays([float64_array(v) for v in channels.values()], schema=pa.schema(fields))
    return table.replace_schema_metadata({METADATA_KEY: json.dumps(metadata, sort_keys=True).encode()})


PARQUET_COMPRESSION_LEVEL = 3
"""zstd level of every Parquet file dlcrunner writes [-] (see :func:`parquet_options`)."""


def parquet_options(schema: pa.Schema) -> dict[str, Any]:
    """The write options of a Parquet file of ``schema``: zstd, the float columns split into byte streams.

    Returns
    -------
    dict
        Keyword arguments of ``pyarrow.parquet.write_table`` and ``ParquetWriter``: zstd at
        :data:`PARQUET_COMPRESSION_LEVEL`; each floating-point column, and each list of floats (its
        ``name.list.element``), encoded ``BYTE_STREAM_SPLIT``, without a dictionary; every other column
        dictionary-encoded, as by default [-].

    Notes
    -----
    ``BYTE_STREAM_SPLIT`` stores the k-th byte of every value together, so the sign, exponent and high
    mantissa bytes of a column's floats, alike from value to value, compress well; the values read back
    bit for bit. On a 2 000-job campaign of the table rotor, the five largest tables (``ldd``,
    ``event_ldd``, ``markov``, ``lrd``, ``stats``: 43.8 MB as before, dictionaries and zstd level 1) took
    34.4 MB, in about the same CPU time (0.79 s against 0.73 s); at level 1 38.2 MB (the encoding: Apache Parquet,
    https://parquet.apache.org/docs/file-format/data-pages/encodings/).
    """
    floats, others = [], []
    for field in schema:
        kind = field.type
        if pa.types.is_list(kind) or pa.types.is_large_list(kind):
            (floats if pa.types.is_floating(kind.value_type) else others).append(f"{field.name}.list.element")
        else:
            (floats if pa.types.is_floating(kind) else others).append(field.name)
    return {
        "compression": "zstd",
        "compression_level": PARQUET_COMPRESSION_LEVEL,
        "use_dictionary": others,
        "column_encoding": dict.fromkeys(floats, "BYTE_STREAM_SPLIT"),
    }


def write_table_atomic(table: pa.Table, path: Path) -> Path:
    """Write ``table`` to ``path`` through a temporary file in the same folder, then rename."""
    path = Path(path)
    with replacing(path) as temporary, open(temporary, "wb") as stream:
        # a Python file, not the path: Arrow cannot encode a file name that is not UTF-8 (surrogates)
        pq.write_table(table, stream, **parquet_options(table.schema))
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
        with open(path, "rb") as stream:  # a Python file: Arrow cannot encode a file name that is not UTF-8
            return pq.read_table(stream)
    except (OSError, ValueError) as error:  # pyarrow's ArrowInvalid is a ValueError
        raise InputError(str(path), "", f"not a readable Parquet file: {error}") from error


def table_metadata(table: pa.Table, path: Path) -> dict[str, Any]:
    """dlcrunner's metadata of a Parquet table (the ``dlcrunner`` schema key), ``{}`` when there is none.

    Raises
    ------
    InputError
        The key holds something else than a JSON object in UTF-8 (a file written by another tool).
    """
    raw = (table.schema.metadata or {}).get(METADATA_KEY)
    if raw is None:
        return {}
    try:
        metadata = json.loads(raw.decode("utf-8"))
    except (UnicodeDecodeError, ValueError) as error:
        raise InputError(str(path), METADATA_KEY.decode(), f"the metadata key is not JSON ({error})") from None
    if not isinstance(metadata, dict):
        kind = type(metadata).__name__
        raise InputError(str(path), METADATA_KEY.decode(), f"the metadata key holds a JSON {kind}, not an object")
    return metadata


def field_units(table: pa.Table, path: Path) -> dict[str, str]:
    """The ``unit`` of each field of a Parquet table, ``""`` where a field has none.

    Raises
    ------
    InputError
        A unit that is not UTF-8 text, naming the field.
    """
    units = {}
    for field in table.schema:
        raw = (field.metadata or {}).get(b"unit", b"")
        try:
            units[field.name] = raw.decode("utf-8")
        except UnicodeDecodeError:
            raise InputError(str(path), field.name, f"its unit metadata {raw[:20]!r} is not UTF-8 text") from None
    return units


def read_timeseries(path: Path):
    """Read a time series: ``(pandas.DataFrame, units dict, metadata dict)`` (``InputError`` when unusable)."""
    table = read_parquet_table(path)
    return table.to_pandas(), field_units(table, path), table_metadata(table, path)
