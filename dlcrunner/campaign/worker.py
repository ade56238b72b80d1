"""A campaign's worker side: one job's payload in, its record out (:func:`execute_job`). Never raises.

Runs in a loky or Dask worker process (or in the ``dlc`` process with ``-j 1``): it imports the
kernel and the reductions, never pandas or pyarrow (``tests/campaign/test_worker_imports.py``),
and nothing of the runner, which imports it.
"""

from __future__ import annotations

import time
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

from dlcrunner.campaign.records import RESULT_VERSION, SERIES_KEY, TEXT_KEY, WARNINGS_KEY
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
    """Worker entry point: rebuild the turbine and case, simulate, reduce. Never raises.

    Returns
    -------
    dict
        ``job_id``, ``status`` (``"done"`` or ``"failed"``), ``error`` (the reason or None),
        ``wall_time`` [s] and, when done, the reductions of :func:`dlcrunner.campaign.reduce.reduce_simulation`
        and, under :data:`SERIES_KEY`, the series the client writes (``representative``: the
        window around the event; ``timeseries``: every channel with ``--timeseries``), each as
        ``{"channels": {name: array}, "units": …, "metadata": …}``; under :data:`TEXT_KEY` the record
        (without the series) as the JSON text of its file.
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
        series = {}
        if payload["keep_timeseries"]:
            series["timeseries"] = {"channels": result.channels, "units": result.units, "metadata": result.metadata()}
        if payload["representative"]:
            metadata = {
                "units": result.units,
                "case": case.to_dict(),
                "job_id": payload["job_id"],
                "name": payload["name"],
            }
            window = representative_window(result.channels, case.event_time, event_window)
            series["representative"] = {"channels": window, "units": result.units, "metadata": metadata}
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
        record.update(status="done", **reduced)
        if series:
            record[SERIES_KEY] = series
    except DlcError as error:
        record["error"] = str(error)
    except Exception as error:  # a job must never stop the campaign: record why it failed
        record["error"] = f"{type(error).__name__}: {error}"
    record["wall_time"] = time.perf_counter() - start
    from dlcrunner.io.job_records import job_record_text

    record[TEXT_KEY] = job_record_text(
        {key: value for key, value in record.items() if key not in (SERIES_KEY, WARNINGS_KEY)}
    )
    return record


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
