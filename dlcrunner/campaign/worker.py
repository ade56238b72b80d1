"""A campaign's worker side: one job's payload in, its record out (:func:`execute_job`). Never raises.

Runs in a loky or Dask worker process (or in the ``dlc`` process with ``-j 1``): it imports the
kernel, the reductions and the writers of its own files (its part file, :mod:`dlcrunner.io.job_parts`,
and its series, :mod:`dlcrunner.io.timeseries`: pyarrow), never the campaign tables
(``tests/campaign/test_worker_imports.py``), and nothing of the runner, which imports it.
"""

from __future__ import annotations

import time
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

from dlcrunner.campaign.records import RESULT_VERSION, WARNINGS_KEY, WRITTEN_KEY
from dlcrunner.errors import DlcError, SimulationError

REPRESENTATIVE_CHANNELS = (
    "time",
    "wind_speed",
    "rotor_speed",
    "generator_speed",
    "pitch",
    "aero_torque",
    "lss_torque",
    "gen_torque",
    "support_torque",
    "power_electric",
    "thrust",
    "tower_top_side_moment",
    "tower_base_fa_moment",
    "tower_base_ss_moment",
    "grid_frequency",
    "plant_power",
)


def representative_window(channels, event_time: float, event_window: tuple[float, float]):
    """The report's series of a few channels over the event window (``[analysis]``, relative to the event) [s]."""
    import numpy as np

    time = np.asarray(channels["time"])
    keep = (time >= event_time + event_window[0] - 1e-9) & (time <= event_time + event_window[1] + 1e-9)
    return {name: np.asarray(channels[name])[keep] for name in REPRESENTATIVE_CHANNELS}


_TURBINES: dict[str, Any] = {}
"""A worker's turbines by :attr:`ResolvedTurbine.key`: each is validated once per process, not per job."""


def payload_turbine(payload: dict[str, Any]):
    """The turbine of a payload, built once per worker process from its plain data."""
    from dlcrunner.config import Turbine

    key = payload["turbine_key"]
    if key not in _TURBINES:
        if len(_TURBINES) >= 16:
            _TURBINES.clear()
        _TURBINES[key] = Turbine.from_dict(payload["turbine"], source=f"job {payload['job_id']}")
    return _TURBINES[key]


def execute_job(payload: dict[str, Any]) -> dict[str, Any]:
    """Worker entry point: rebuild the turbine and case, simulate, reduce, write the job's files. Never raises.

    With ``payload["outdir"]`` the worker writes the job's series (``payload["series_paths"]``:
    ``representative``, the window around the event; ``timeseries``, every channel with
    ``--timeseries``), then its reductions as the part file ``OUTDIR/parts/<job_id>.arrow.zst``
    (:func:`dlcrunner.io.job_parts.write_part`) and last its job record (:func:`write_record`), each
    atomically, and returns only the small status record; without it (the warm-up) nothing is written
    and the reductions are returned in the record.

    Returns
    -------
    dict
        ``version``, ``job_id``, ``fingerprint``, ``status`` (``"done"`` or ``"failed"``), ``error`` (the
        reason or None), ``wall_time`` [s] and, when done, ``part`` (the part file's name) and
        ``part_sha256`` (the SHA-256 of its bytes), or the reductions of
        :func:`dlcrunner.campaign.reduce.reduce_simulation` without ``outdir``; under :data:`WARNINGS_KEY`
        the lines the ``dlc`` process reports; under :data:`WRITTEN_KEY` whether the job record is on disk.
    """
    from dlcrunner.campaign.reduce import reduce_simulation
    from dlcrunner.config import SimulationCase
    from dlcrunner.simulation.run import simulate

    start = time.perf_counter()
    record: dict[str, Any] = {
        "version": RESULT_VERSION,
        "job_id": payload["job_id"],
        "fingerprint": payload["fingerprint"],
        "status": "failed",
        "error": None,
    }
    try:
        turbine = payload_turbine(payload)
        case = SimulationCase.from_dict(payload["case"], source=payload["source"])
        from dlcrunner.wind.generate import box_cache  # boxes are generated once per case, not per variant

        with box_cache(payload.get("wind_cache"), payload.get("wind_cache_size")), reported_warnings() as lines:
            result = simulate(turbine, case)
        if lines:
            record[WARNINGS_KEY] = lines
        event_window = (turbine.analysis.event_window_start, turbine.analysis.event_window_end)
        reduced = reduce_simulation(
            result,
            payload["transient"],
            case.event_time,
            case.event_size,
            dict(turbine.fatigue.wohler_exponents),
            turbine.grid.f0,
            event_window,
            sn_curves=dict(turbine.fatigue.sn_curves),
        )
        from dlcrunner.io.job_records import record_content_problem

        problem = record_content_problem(reduced)
        if problem is not None:  # NaN or infinity from the run: no table may take it as a maximum
            raise SimulationError(f"the reductions hold a value the result tables cannot use: {problem}")
        if payload.get("outdir") is None:
            record.update(status="done", **reduced)
        else:
            write_series(payload, result, case, event_window)
            record.update(status="done", **write_reductions(payload, reduced))
    except DlcError as error:
        record["error"] = str(error)
    except Exception as error:  # a job must never stop the campaign: record why it failed
        record["error"] = f"{type(error).__name__}: {error}"
    record["wall_time"] = time.perf_counter() - start
    if payload.get("outdir") is not None:
        record[WRITTEN_KEY] = write_record(payload, record)
    return record


def write_record(payload: dict[str, Any], record: dict[str, Any]) -> bool:
    """Write the job record (``record`` without the keys for the ``dlc`` process alone) to ``OUTDIR/jobs/``, after
    the job's part, so a record on disk means its part is complete; whether it was written.

    The ``dlc`` process writes the records its workers could not (a full disk, a read-only folder), and
    so stops the campaign with the reason; written here, a record costs it nothing (issue 21: the JSON
    encoding, the file and its rename were a tenth of its CPU per job of a campaign of short jobs).
    """
    from dlcrunner.io.job_records import job_record_path, write_job_record

    kept = {key: value for key, value in record.items() if key not in (WARNINGS_KEY, WRITTEN_KEY)}
    try:
        write_job_record(job_record_path(payload["outdir"], payload["job_id"]), kept)
    except OSError:
        return False
    return True


def write_series(payload: dict[str, Any], result, case, event_window: tuple[float, float]) -> None:
    """Write the job's series files named in ``payload["series_paths"]`` (before its part: a part on disk
    means the job's series are complete)."""
    from dlcrunner.io.timeseries import write_timeseries

    paths = payload.get("series_paths") or {}
    if "timeseries" in paths:
        write_timeseries(paths["timeseries"], result.channels, result.units, result.metadata())
    if "representative" in paths:
        metadata = {"units": result.units, "case": case.to_dict(), "job_id": payload["job_id"], "name": payload["name"]}
        window = representative_window(result.channels, case.event_time, event_window)
        write_timeseries(paths["representative"], window, result.units, metadata)


def write_reductions(payload: dict[str, Any], reduced: dict[str, Any]) -> dict[str, str]:
    """Write ``reduced`` (with the ``job_id``, so a dataset of parts names its rows) as the job's part file;
    the record's ``part`` and ``part_sha256``."""
    from dlcrunner.io.job_parts import CHECKSUM_KEY, PART_KEY, part_path, write_part

    path = part_path(payload["outdir"], payload["job_id"])
    return {PART_KEY: path.name, CHECKSUM_KEY: write_part(path, {"job_id": payload["job_id"], **reduced})}


@contextmanager
def reported_warnings() -> Iterator[list[str]]:
    """Within the block, collect the :class:`dlcrunner.io.wind_cache.CacheEntryWarning` lines (for the
    record, so the ``dlc`` process reports them wherever the job ran); other warnings go on as usual."""
    import warnings

    from dlcrunner.io.wind_cache import CacheEntryWarning

    lines: list[str] = []
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", CacheEntryWarning)
        try:
            yield lines
        finally:
            for item in caught:
                if issubclass(item.category, CacheEntryWarning):
                    if str(item.message) not in lines:  # an entry is read twice: before and within its claim
                        lines.append(str(item.message))
                else:
                    warnings.showwarning(item.message, item.category, item.filename, item.lineno)
