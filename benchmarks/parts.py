"""`python benchmarks/parts.py [N]`: the columnar engines on N synthetic part files (default 10 000).

Issue 21's choice of the engine that builds the long tables from the workers' part files
(:mod:`dlcrunner.io.job_parts`). N parts are written by the real writer (:func:`write_part`) from
two reductions of synthetic series (every glossary channel at 10 Hz for 120 s, one with an event:
``reduce_simulation``, no simulation), alternately; then each engine, in a fresh process, builds
``stats`` (in memory, as a pandas frame) and ``ldd`` (the largest table, 50 levels a channel: written
to a Parquet file, never whole in memory) in the layout of ``stats.parquet`` and ``ldd.parquet``:

* ``python``: the aggregation's path, :func:`dlcrunner.io.job_parts.job_contents` (read, check the
  checksum and the values, one part at a time) into the columns of
  :func:`dlcrunner.campaign.aggregate.campaign_tables`, ``ldd`` written :data:`BATCH` parts at a time;
* ``pyarrow``: a ``pyarrow.dataset`` of the parts (uncompressed copies: a dataset reads IPC files, not a
  zstd frame around one), the nested columns flattened in Arrow,
  ``ldd`` written batch by batch from ``to_batches``;
* ``duckdb``: DuckDB's ``unnest`` over the same ``pyarrow.dataset``, ``ldd`` by ``COPY … TO`` a Parquet
  file (DuckDB's own streaming); DuckDB reads no Arrow IPC file
  itself without an extension); needs ``duckdb`` importable (``DLC_BENCH_DUCKDB_PATH`` is put on
  ``sys.path``, so an evaluation copy need not be installed).

Printed: wall time [s] and the process's peak resident set [MB] (``ru_maxrss``) of each engine.
"""

from __future__ import annotations

import json
import os
import resource
import shutil
import sys
import tempfile
import time
import types
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from child import ChildFailed, child_measurement  # noqa: E402


def synthetic_reductions() -> list[dict]:
    """The reductions of two synthetic runs (no event, event), as a worker makes them."""
    from dlcrunner.campaign.reduce import reduce_simulation
    from dlcrunner.channels import CHANNELS
    from dlcrunner.io.templates import load_turbine

    turbine = load_turbine("windpact_1.5mw")
    reduced = []
    for event in (False, True):
        rng = np.random.default_rng(1)
        t = np.arange(0.0, 120.0 + 1e-9, 0.1)
        channels = {"time": t}
        for index, channel in enumerate(c for c in CHANNELS if c.name != "time"):
            channels[channel.name] = 100.0 + index + 10.0 * np.sin(0.3 * t + index) + rng.normal(0.0, 1.0, t.size)
        channels["grid_frequency"] = 50.0 - (0.2 * (t >= 60.0) if event else 0.0) + 0.001 * rng.normal(size=t.size)
        result = types.SimpleNamespace(
            channels=channels,
            units={c.name: c.unit for c in CHANNELS},
            derived={"turbulence_sigma": 1.0},
            case={"wind_speed": 8.0},
        )
        exponents = dict(turbine.fatigue.wohler_exponents)
        reduced.append(reduce_simulation(result, 10.0, 60.0, 0.08 if event else 0.0, exponents, 50.0))
    return reduced


def write_parts(folder: Path, n_jobs: int) -> list[dict]:
    """Write ``n_jobs`` parts and their small records under ``folder``; the records, in order."""
    import pyarrow as pa
    import pyarrow.ipc

    from dlcrunner.io.job_parts import CHECKSUM_KEY, PART_KEY, part_path, write_part

    reductions = synthetic_reductions()
    records = []
    (folder / "ipc").mkdir(parents=True, exist_ok=True)
    for index in range(n_jobs):
        job_id = f"job{index:07d}"
        path = part_path(folder, job_id)
        content = {"job_id": job_id, **reductions[index % 2]}
        checksum = write_part(path, content)
        table = pa.Table.from_pylist([content])  # the same, uncompressed: what a pyarrow.dataset reads
        with pa.ipc.new_file(folder / "ipc" / f"{job_id}.arrow", table.schema) as writer:
            writer.write_table(table)
        records.append({"job_id": job_id, "status": "done", PART_KEY: path.name, CHECKSUM_KEY: checksum})
    (folder / "records.json").write_text(json.dumps(records))
    return records


BATCH = 500
"""Parts per batch of the streamed ``ldd`` table, as in the aggregation (``aggregate.BATCH_JOBS``)."""


def engine_python(folder: Path) -> dict[str, int]:
    import pyarrow as pa
    import pyarrow.parquet as pq

    from dlcrunner.campaign.aggregate import LARGE_KINDS, _Columns, add_reductions
    from dlcrunner.io.job_parts import job_contents
    from dlcrunner.results import REDUCTION_COLUMNS

    records = json.loads((folder / "records.json").read_text())
    kinds = {kind: _Columns(columns) for kind, columns in REDUCTION_COLUMNS.items()}
    writer, rows = None, 0
    for index, record in enumerate(job_contents(folder, records)):
        add_reductions(kinds, record)
        if (index + 1) % BATCH == 0 or index + 1 == len(records):
            table = pa.Table.from_pandas(kinds["ldd"].frame(), preserve_index=False)
            writer = writer or pq.ParquetWriter(folder / "ldd-python.parquet", table.schema, compression="zstd")
            writer.write_table(table)
            rows += table.num_rows
            for kind in LARGE_KINDS:  # the largest streamed kinds never held whole (stats is counted whole)
                kinds[kind] = _Columns(REDUCTION_COLUMNS[kind])
    writer.close()
    return {"stats": len(kinds["stats"].frame()), "ldd": rows}


def part_dataset(folder: Path):
    import pyarrow as pa
    import pyarrow.dataset as ds

    paths = sorted(str(p) for p in (folder / "ipc").iterdir())
    first = pa.ipc.open_file(paths[0]).schema  # stats and ldd: the same type in every part
    schema = pa.schema([first.field("job_id"), first.field("stats"), first.field("ldd")])
    return ds.dataset(paths, format="ipc", schema=schema)


def flat_ldd(table):
    """The ``ldd`` long table (job_id, channel, level, time_at_or_above) of a table of parts, in Arrow."""
    import pyarrow as pa
    import pyarrow.compute as pc

    column = table.column("ldd").combine_chunks()
    jobs = table.column("job_id").combine_chunks().take(pc.list_parent_indices(column))
    items = pc.list_flatten(column)
    levels = items.field("level")
    parents = pc.list_parent_indices(levels)
    return pa.table(
        {
            "job_id": jobs.take(parents),
            "channel": items.field("channel").take(parents),
            "level": pc.list_flatten(levels),
            "time_at_or_above": pc.list_flatten(items.field("time_at_or_above")),
        }
    )


def engine_pyarrow(folder: Path) -> dict[str, int]:
    import pyarrow as pa
    import pyarrow.compute as pc
    import pyarrow.parquet as pq

    dataset = part_dataset(folder)
    stats = dataset.to_table(columns=["job_id", "stats"])
    column = stats.column("stats").combine_chunks()
    items = pc.list_flatten(column)
    frame = pa.table(
        {
            "job_id": stats.column("job_id").combine_chunks().take(pc.list_parent_indices(column)),
            **{name: items.field(name) for name in ("channel", "unit", "min", "max", "mean", "std")},
        }
    ).to_pandas()
    writer, rows = None, 0
    for batch in dataset.to_batches(columns=["job_id", "ldd"], batch_size=BATCH):
        table = flat_ldd(pa.Table.from_batches([batch]))
        writer = writer or pq.ParquetWriter(folder / "ldd-pyarrow.parquet", table.schema, compression="zstd")
        writer.write_table(table)
        rows += table.num_rows
    writer.close()
    return {"stats": len(frame), "ldd": rows}


def engine_duckdb(folder: Path) -> dict[str, int]:
    sys.path.insert(0, os.environ.get("DLC_BENCH_DUCKDB_PATH", ""))
    import duckdb

    dataset = part_dataset(folder)  # noqa: F841  (DuckDB finds it by its name)
    stats = duckdb.sql("SELECT job_id, unnest(stats, recursive := true) FROM dataset").df()
    target = folder / "ldd-duckdb.parquet"
    duckdb.sql(
        "COPY (SELECT job_id, row.channel AS channel, unnest(row.level) AS level, "
        "unnest(row.time_at_or_above) AS time_at_or_above FROM (SELECT job_id, unnest(ldd) AS row FROM dataset)) "
        f"TO '{target}' (FORMAT parquet, COMPRESSION zstd)"
    )
    rows = duckdb.sql(f"SELECT count(*) FROM '{target}'").fetchall()[0][0]
    return {"stats": len(stats), "ldd": rows}


ENGINES = {"python": engine_python, "pyarrow": engine_pyarrow, "duckdb": engine_duckdb}


def measure(engine: str, folder: Path) -> None:
    start = time.perf_counter()
    rows = ENGINES[engine](folder)
    wall = time.perf_counter() - start
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
    print(json.dumps({"engine": engine, "wall": wall, "peak": peak, "rows": rows}))


def main() -> None:
    if len(sys.argv) == 4 and sys.argv[1] == "measure":
        measure(sys.argv[2], Path(sys.argv[3]))
        return
    n_jobs = int(sys.argv[1]) if len(sys.argv) > 1 else 10_000
    folder = Path(tempfile.mkdtemp(prefix="dlc-bench-parts-"))
    try:
        start = time.perf_counter()
        write_parts(folder, n_jobs)
        size = sum(p.stat().st_size for p in (folder / "parts").iterdir())
        print(f"{n_jobs} parts written in {time.perf_counter() - start:.1f} s, {size / n_jobs / 1e3:.1f} kB a part")
        print(f"{'engine':>8}{'wall [s]':>10}{'peak RSS [MB]':>15}  rows")
        for engine in ENGINES:
            try:
                row = child_measurement(__file__, "measure", engine, str(folder))
            except ChildFailed as failure:
                print(f"{engine:>8}  failed: {(str(failure).splitlines() or [''])[-1]}")
                continue
            print(f"{engine:>8}{row['wall']:>10.1f}{row['peak'] / 1e6:>15.0f}  {row['rows']}")
    finally:
        shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    main()
