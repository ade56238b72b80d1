"""Every Parquet file dlcrunner writes stores its floats as byte streams: smaller, and read back bit for bit."""

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

from dlcrunner.io.timeseries import parquet_options, write_table_atomic


def _table():
    rng = np.random.default_rng(7)
    values = np.concatenate([rng.normal(size=997), [-0.0, np.nan, np.inf]])
    levels = [np.linspace(lo, lo + 3.0, 50) for lo in rng.normal(size=200)]
    return pa.table(
        {
            "job_id": [f"job{k % 7}" for k in range(1000)],
            "count": np.arange(1000, dtype=np.int64),
            "value": values,
            "level": pa.array([list(levels[k % 200]) for k in range(1000)], type=pa.list_(pa.float64())),
        }
    )


def test_floats_and_lists_of_floats_are_byte_stream_split_and_the_rest_dictionary_encoded(tmp_path):
    table = _table()
    write_table_atomic(table, tmp_path / "t.parquet")
    row_group = pq.ParquetFile(tmp_path / "t.parquet").metadata.row_group(0)
    encodings = {row_group.column(k).path_in_schema: row_group.column(k).encodings for k in range(4)}
    assert "BYTE_STREAM_SPLIT" in encodings["value"] and "RLE_DICTIONARY" not in encodings["value"]
    assert "BYTE_STREAM_SPLIT" in encodings["level.list.element"]
    assert "RLE_DICTIONARY" in encodings["job_id"] and "RLE_DICTIONARY" in encodings["count"]


def test_the_values_read_back_bit_for_bit(tmp_path):
    table = _table()
    write_table_atomic(table, tmp_path / "t.parquet")
    back = pq.read_table(tmp_path / "t.parquet")
    for name in ("job_id", "count"):
        assert back.column(name).equals(table.column(name))
    for name in ("value", "level"):  # the bits: -0.0 and NaN, which == cannot tell
        written, read = (pa.chunked_array(t.column(name)).combine_chunks() for t in (table, back))
        if name == "level":
            assert read.offsets.equals(written.offsets)
            written, read = written.flatten(), read.flatten()
        assert np.array_equal(read.to_numpy().view(np.int64), written.to_numpy().view(np.int64))


def test_the_split_floats_take_less_room_than_the_default_dictionary_encoding(tmp_path):
    table = _table()
    pq.write_table(table, tmp_path / "default.parquet", compression="zstd")
    pq.write_table(table, tmp_path / "split.parquet", **parquet_options(table.schema))
    assert (tmp_path / "split.parquet").stat().st_size < 0.9 * (tmp_path / "default.parquet").stat().st_size
