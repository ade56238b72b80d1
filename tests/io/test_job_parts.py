"""Part files: a worker's reductions come back from their binary part exactly, and a damaged part is never read."""

import math

import numpy as np
import pytest

from dlcrunner.campaign.runner import CampaignOptions, job_fingerprint, job_payload, validate_jobs
from dlcrunner.campaign.tables import expand_tables
from dlcrunner.campaign.worker import execute_job
from dlcrunner.io.job_parts import CHECKSUM_KEY, PART_KEY, part_path, read_part, record_part, write_part
from dlcrunner.io.templates import template_digest

TABLE = (
    "dlc,wind_speed,seeds,duration,transient,event_time,event_size,controller,gearbox,analysis,probability\n"
    "1.2-FS,8,1,8,1,4,0.05,inertial,2dof,ultimate,1/year\n"
    "1.2,10,1,8,1,4,0,baseline,2dof,fatigue,1.0\n"
)


@pytest.fixture(scope="module")
def reduced_records(tmp_path_factory):
    """The in-memory records (reductions included) of an event job and a fatigue job of the table rotor."""
    folder = tmp_path_factory.mktemp("parts")
    table = folder / "table.csv"
    table.write_text(TABLE)
    jobs = expand_tables([table])
    options = CampaignOptions(turbine="windpact_1.5mw", overrides=(("rotor.model", "table"),))
    turbines = validate_jobs(jobs, options)
    records = []
    for job in jobs:
        (turbine,) = turbines.values()
        payload = job_payload(job, options, job_fingerprint(job, options, template_digest(options.turbine)), turbine)
        record = execute_job(payload)  # no outdir: the reductions stay in the record
        assert record["status"] == "done", record["error"]
        records.append(record)
    return records


def same(a, b, where="") -> None:
    """``a`` and ``b`` equal with the same Python types at every level (a float that came back an int fails)."""
    assert type(a) is type(b), (where, type(a), type(b))
    if isinstance(a, dict):
        assert list(a) == list(b) or sorted(a) == sorted(b), (where, sorted(a), sorted(b))
        for key in a:
            same(a[key], b[key], f"{where}.{key}")
    elif isinstance(a, list):
        assert len(a) == len(b), where
        for index, (x, y) in enumerate(zip(a, b, strict=True)):
            same(x, y, f"{where}[{index}]")
    elif isinstance(a, float):
        assert math.copysign(1, a) == math.copysign(1, b) and (a == b or (math.isnan(a) and math.isnan(b))), where
    else:
        assert a == b, where


REDUCTION_SKIP = ("version", "job_id", "fingerprint", "status", "error", "wall_time")


def float32_extremes(content: dict) -> dict:
    """``content`` with its extreme events' concurrent values rounded to float32 but each row's own value."""
    names = content["extreme_event_channels"]
    rows = []
    for row in content["extreme_events"]:
        values = [float(np.float32(value)) for value in row["values"]]
        own = names.index(row["channel"])
        values[own] = row["values"][own]
        rows.append({**row, "values": values})
    return {**content, "extreme_events": rows}


def test_a_part_gives_back_the_reductions_bit_for_bit(reduced_records, tmp_path):
    """Every value bit for bit, but the extreme events' concurrent values: float32 of them (format 9), each
    row's own extreme exact."""
    for record in reduced_records:
        content = {key: value for key, value in record.items() if key not in REDUCTION_SKIP}
        path = part_path(tmp_path, record["job_id"])
        checksum = write_part(path, content)
        back, problem = read_part(path, checksum)
        assert problem is None
        same(float32_extremes(content), back)
        rounded = [
            value != original
            for row, read in zip(content["extreme_events"], back["extreme_events"], strict=True)
            for value, original in zip(read["values"], row["values"], strict=True)
        ]
        assert any(rounded)  # fails before format 9: every value came back whole
        worst = max(
            abs(value - original) / abs(original)
            for row, read in zip(content["extreme_events"], back["extreme_events"], strict=True)
            for value, original in zip(read["values"], row["values"], strict=True)
            if original
        )
        assert worst <= 2.0**-24
    assert sorted(p.name for p in path.parent.iterdir()) == sorted(f"{r['job_id']}.arrow.zst" for r in reduced_records)


def test_a_part_cut_short_or_altered_is_refused_by_its_checksum(reduced_records, tmp_path):
    record = reduced_records[0]
    content = {key: value for key, value in record.items() if key not in REDUCTION_SKIP}
    path = part_path(tmp_path, record["job_id"])
    checksum = write_part(path, content)
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])  # a kill in the middle of a write that was not atomic
    assert read_part(path, checksum) == (None, f"its part file {path} does not match the record's checksum")
    altered = bytearray(data)
    altered[len(data) // 2] ^= 0x01
    path.write_bytes(bytes(altered))
    assert read_part(path, checksum)[1] == f"its part file {path} does not match the record's checksum"
    path.unlink()
    assert read_part(path, checksum) == (None, f"its part file {path} is missing")


def test_a_part_whose_checksum_matches_but_holds_nan_is_refused_naming_the_value(reduced_records, tmp_path):
    record = reduced_records[0]
    content = {key: value for key, value in record.items() if key not in REDUCTION_SKIP}
    content["stats"][0] = {**content["stats"][0], "max": float("nan")}
    path = part_path(tmp_path, record["job_id"])
    small = {"status": "done", PART_KEY: path.name, CHECKSUM_KEY: write_part(path, content)}
    assert record_part(tmp_path, small) == (
        None,
        f"a finished job record the tables cannot use: stats[0] (channel {content['stats'][0]['channel']!r}) "
        "max: nan, expected a finite number",
    )


def part_schema(path):
    import pyarrow as pa
    import pyarrow.ipc

    data = pa.CompressedInputStream(pa.BufferReader(path.read_bytes()), "zstd").read()
    return pa.ipc.open_file(data).schema


def test_a_part_holds_linspace_levels_as_their_range_and_other_levels_whole(reduced_records, tmp_path):

    event = next(record for record in reduced_records if record.get("event_ldd"))
    content = {key: value for key, value in event.items() if key not in REDUCTION_SKIP}
    path = part_path(tmp_path, event["job_id"])
    read_back = read_part(path, write_part(path, content))[0]
    same(float32_extremes(content), read_back)
    for kind in ("ldd", "event_ldd", "lrd"):  # every level rebuilt by np.linspace: only the range is stored
        fields = [field.name for field in part_schema(path).field(kind).type.value_type]
        assert "level" not in fields and {"level_low", "level_high"} <= set(fields), (kind, fields)
    # a row whose levels are not np.linspace of their ends (one level one ulp off) keeps them all
    _assert_kept_whole_one_ulp_off(content, path, "level", 3)


def _assert_kept_whole_one_ulp_off(content, path, field, index):
    """Move ``field``'s value ``index`` of the second ``ldd`` row one ulp up: the part keeps that field whole."""
    import numpy as np

    values = content["ldd"][1][field]
    values[index] = float(np.nextafter(values[index], np.inf))
    checksum = write_part(path, content)
    assert field in [item.name for item in part_schema(path).field("ldd").type.value_type]
    same(float32_extremes(content), read_part(path, checksum)[0])


def test_a_part_holds_load_duration_times_as_sample_counts_and_off_grid_times_whole(reduced_records, tmp_path):
    import pyarrow as pa
    import pyarrow.ipc

    event = next(record for record in reduced_records if record.get("event_ldd"))
    content = {key: value for key, value in event.items() if key not in REDUCTION_SKIP}
    path = part_path(tmp_path, event["job_id"])
    same(float32_extremes(content), read_part(path, write_part(path, content))[0])
    for kind in ("ldd", "event_ldd"):  # samples · step of the reduction: counts and one step stored
        fields = {field.name: field.type for field in part_schema(path).field(kind).type.value_type}
        assert "time_at_or_above" not in fields and pa.types.is_integer(fields["time_samples"].value_type), kind
    table = pa.ipc.open_file(pa.CompressedInputStream(pa.BufferReader(path.read_bytes()), "zstd").read()).read_all()
    row = table.column("ldd")[0][0].as_py()
    assert row["time_step"] > 0 and all(isinstance(n, int) for n in row["time_samples"])
    # a row whose times are not counts of one step (one value one ulp off) keeps them as they are
    _assert_kept_whole_one_ulp_off(content, path, "time_at_or_above", 5)


def test_a_part_holds_the_compact_series_as_byte_planes_decoded_to_the_same_samples(reduced_records, tmp_path):
    import numpy as np

    from dlcrunner.io.job_parts import TABLE_KEY, job_contents
    from dlcrunner.post.paired_kpi import decode_series

    event = next(record for record in reduced_records if record.get("load_series"))
    content = {key: value for key, value in event.items() if key not in REDUCTION_SKIP}
    path = part_path(tmp_path, event["job_id"])
    small = {"status": "done", PART_KEY: path.name, CHECKSUM_KEY: write_part(path, content)}
    for key in ("kpi_series", "load_series"):
        channels = part_schema(path).field(key).type.field("channels").type
        assert all(str(field.type) == "binary" for field in channels), channels
    (read,) = job_contents(tmp_path, [small], tables=True)  # the aggregation's path: the bytes kept
    assert TABLE_KEY in read and isinstance(next(iter(read["load_series"]["channels"].values())), bytes)
    for key in ("kpi_series", "load_series"):
        time, channels = decode_series(content[key])
        time_read, channels_read = decode_series(read[key])
        assert time.tobytes() == time_read.tobytes()
        assert sorted(channels) == sorted(channels_read)
        for name, values in channels.items():
            assert values.dtype == channels_read[name].dtype == np.float64
            assert values.tobytes() == channels_read[name].tobytes(), (key, name)
