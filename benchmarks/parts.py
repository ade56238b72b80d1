"""`python benchmarks/parts.py [N]`: the columnar engines on N synthetic part files (default 10 000).

Issue 21's choice of the engine that builds the long tables from the workers' part files
(:mod:`dlcrunner.io.job_parts`). N parts are written by the real writer (:func:`write_part`) from
two reductions of synthetic series (every glossary channel at 10 Hz for 120 s, one with an event:
``reduce_simulation``, no simulation), alternately; then each engine, in a fresh process, builds
``stats`` and ``ldd`` (the largest table: 50 levels a channel) in the layout of ``stats.parquet``
and ``ldd.parquet``:

* ``python``: today's path, :func:`dlcrunner.io.job_parts.job_contents` (read, check the checksum and
  the values, one part at a time) into :func:`dlcrunner.campaign.aggregate.campaign_frames`'s columns;
* ``pyarrow``: a ``pyarrow.dataset`` of the parts (IPC format), the nested columns flattened in Arrow;
* ``duckdb``: DuckDB's ``unnest`` over the same ``pyarrow.dataset`` (DuckDB reads no Arrow IPC file
  itself without an extension); needs ``duckdb`` importable (``DLC_BENCH_DUCKDB_PATH`` is put on
  ``sys.path``, so an evaluation copy need not be installed).

Printed: wall time [s] and the process's peak resident set [MB] (``ru_maxrss``) of each engine.
"""

from __future__ import annotations

import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
import types
from pathlib import Path

import numpy as np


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
    from dlcrunner.io.job_parts import CHECKSUM_KEY, PART_KEY, part_path, write_part

    reductions = synthetic_reductions()
    records = []
    for index in range(n_jobs):
        job_id = f"job{index:07d}"
        path = part_path(folder, job_id)
        checksum = write_part(path, {"job_id": job_id, **reductions[index % 2]})
        records.append({"job_id": job_id, "status": "done", PART_KEY: path.name, CHECKSUM_KEY: checksum})
    (folder / "records.json").write_text(json.dumps(records))
    return records


def engine_python(folder: Path) -> dict[str, int]:
    from dlcrunner.campaign.aggregate import _Columns, add_reductions
    from dlcrunner.io.job_parts import job_contents
    from dlcrunner.results import REDUCTION_COLUMNS

    records = json.loads((folder / "records.json").read_text())
    kinds = {kind: _Columns(columns) for kind, columns in REDUCTION_COLUMNS.items()}
    for record in job_contents(folder, records):
        add_reductions(kinds, record)
    return {kind: len(kinds[kind].frame()) for kind in ("stats", "ldd")}


def part_dataset(folder: Path):
    import pyarrow as pa
    import pyarrow.dataset as ds

    from dlcrunner.io.job_parts import PARTS_FOLDER

    paths = sorted(str(p) for p in (folder / PARTS_FOLDER).iterdir())
    first = pa.ipc.open_file(paths[0]).schema  # stats and ldd: the same type in every part
    schema = pa.schema([first.field("job_id"), first.field("stats"), first.field("ldd")])
    return ds.dataset(paths, format="ipc", schema=schema)


def engine_pyarrow(folder: Path) -> dict[str, int]:
    import pyarrow as pa
    import pyarrow.compute as pc

    table = part_dataset(folder).to_table()
    rows = {}
    for kind in ("stats", "ldd"):
        column = table.column(kind).combine_chunks()
        jobs = table.column("job_id").combine_chunks().take(pc.list_parent_indices(column))
        items = pc.list_flatten(column)
        if kind == "stats":
            fields = {name: items.field(name) for name in ("channel", "unit", "min", "max", "mean", "std")}
            out = pa.table({"job_id": jobs, **fields})
        else:
            levels = items.field("level")
            parents = pc.list_parent_indices(levels)
            out = pa.table(
                {
                    "job_id": jobs.take(parents),
                    "channel": items.field("channel").take(parents),
                    "level": pc.list_flatten(levels),
                    "time_at_or_above": pc.list_flatten(items.field("time_at_or_above")),
                }
            )
        rows[kind] = len(out.to_pandas())
    return rows


def engine_duckdb(folder: Path) -> dict[str, int]:
    sys.path.insert(0, os.environ.get("DLC_BENCH_DUCKDB_PATH", ""))
    import duckdb

    dataset = part_dataset(folder)  # noqa: F841  (DuckDB finds it by its name)
    stats = duckdb.sql("SELECT job_id, unnest(stats, recursive := true) FROM dataset").df()
    ldd = duckdb.sql(
        "SELECT job_id, row.channel AS channel, unnest(row.level) AS level, "
        "unnest(row.time_at_or_above) AS time_at_or_above FROM (SELECT job_id, unnest(ldd) AS row FROM dataset)"
    ).df()
    return {"stats": len(stats), "ldd": len(ldd)}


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
            command = [sys.executable, __file__, "measure", engine, str(folder)]
            done = subprocess.run(command, capture_output=True, text=True)
            if done.returncode != 0:
                print(f"{engine:>8}  failed: {done.stderr.strip().splitlines()[-1]}")
                continue
            row = json.loads(done.stdout.strip().splitlines()[-1])
            print(f"{engine:>8}{row['wall']:>10.1f}{row['peak'] / 1e6:>15.0f}  {row['rows']}")
    finally:
        shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    main()
