"""A campaign folder's result files are one set: a mix of two campaigns is refused, a kill leaves old or new."""

import shutil
from pathlib import Path

import pytest
from click.testing import CliRunner

from dlcrunner.cli import main
from dlcrunner.errors import InputError
from dlcrunner.io import campaign as campaign_io
from dlcrunner.results import RESULT_KINDS

TABLE = """dlc,wind_speed,seeds,duration,transient,event_time,event_size,controller,gearbox,analysis,probability
1.2-FS,8,1,30,5,10,0.08,baseline;inertial,2dof,ultimate,1/year
"""
OTHER = TABLE.replace(",8,1,30,", ",12,1,30,")


def dlc(*args):
    result = CliRunner().invoke(main, [str(a) for a in args])
    return result.exit_code, result.output


def result_bytes(outdir: Path) -> dict[str, bytes]:
    return {kind: (outdir / f"{kind}.parquet").read_bytes() for kind in RESULT_KINDS}


@pytest.fixture(scope="module")
def campaigns(tmp_path_factory):
    """Two campaigns of different tables, each with its envelope."""
    folder = tmp_path_factory.mktemp("sets")
    outs = []
    for name, text in (("a", TABLE), ("b", OTHER)):
        (folder / f"{name}.csv").write_text(text)
        code, output = dlc("run", folder / f"{name}.csv", "-o", folder / name, "-j", 1)
        assert code == 0, output
        outs.append(folder / name)
    code, output = dlc("envelope", outs[0], "-o", folder / "envelope.parquet")
    assert code == 0, output
    return outs[0], outs[1], folder / "envelope.parquet"


@pytest.mark.parametrize("kind", ["extremes", "lifetime", "stats"])
def test_every_reader_refuses_a_set_mixed_from_two_campaigns(campaigns, tmp_path, kind):
    first, second, envelope = campaigns
    mixed = tmp_path / "mixed"
    shutil.copytree(first, mixed)
    shutil.copy(second / f"{kind}.parquet", mixed / f"{kind}.parquet")  # what a kill mid-aggregation left
    for command in (
        ("report", mixed, "-o", tmp_path / "r.html"),
        ("envelope", mixed, "-o", tmp_path / "e.parquet"),
        ("check", mixed, "--baseline", envelope),
    ):
        if kind == "stats" and command[0] != "report":
            continue  # envelope and check read extremes and lifetime only
        code, output = dlc(*command)
        assert code == 2, (command, output)
        assert "campaign_id" in output and "two campaigns" in output, output
        assert len(output.strip().splitlines()) == 1


def test_the_same_campaign_gets_the_same_id_and_another_table_another(campaigns):
    first, second, _ = campaigns
    ids = [campaign_io.read_frame(folder / "stats.parquet")[1]["campaign_id"] for folder in (first, second)]
    assert ids[0] != ids[1]
    records, _ = campaign_io.read_frame(first / "jobs.parquet")
    assert campaign_io.read_frame(first / "lifetime.parquet")[1]["campaign_id"] == ids[0]


class Killed(BaseException):
    """Stands for SIGKILL: nothing after it runs."""


def staged_write_of(second: Path):
    frames = {kind: campaign_io.read_frame(second / f"{kind}.parquet")[0] for kind in RESULT_KINDS}
    metadata = campaign_io.read_frame(second / "jobs.parquet")[1]
    return frames, metadata


@pytest.mark.parametrize("files_written", [0, 3, "all"])
def test_a_kill_while_staging_leaves_the_old_set(campaigns, tmp_path, monkeypatch, files_written):
    first, second, _ = campaigns
    out = tmp_path / "out"
    shutil.copytree(first, out)
    before = result_bytes(out)
    frames, metadata = staged_write_of(second)
    real_table, count = campaign_io.frame_table, []

    def write_then_die(frame, meta=None):  # each staged table is made (then written) in turn
        if len(count) == files_written:
            raise Killed
        count.append(frame)
        return real_table(frame, meta)

    def die(path):  # every table staged, killed writing COMMIT
        raise Killed

    monkeypatch.setattr(campaign_io, "frame_table", write_then_die)
    if files_written == "all":
        monkeypatch.setattr(campaign_io, "replacing", die)
    with pytest.raises(Killed):
        campaign_io.write_result_set(out, frames, metadata)
    monkeypatch.undo()
    assert len(count) == (len(RESULT_KINDS) if files_written == "all" else files_written)
    assert result_bytes(out) == before
    campaign_io.read_result_tables(out, RESULT_KINDS)  # the old set, whole
    assert campaign_io.recover_result_set(out) == "discarded"
    assert result_bytes(out) == before and not (out / campaign_io.STAGING_FOLDER).exists()


def test_a_kill_while_moving_the_set_in_is_refused_then_completed(campaigns, tmp_path, monkeypatch):
    import os

    first, second, _ = campaigns
    out = tmp_path / "out"
    shutil.copytree(first, out)
    frames, metadata = staged_write_of(second)
    real_replace, moved = os.replace, []

    def replace_then_die(source, target):  # os.replace of every atomic write; die at the 5th move into out
        if Path(target).parent == out:
            if len(moved) == 4:
                raise Killed
            moved.append(target)
        return real_replace(source, target)

    monkeypatch.setattr(campaign_io.os, "replace", replace_then_die)
    with pytest.raises(Killed):
        campaign_io.write_result_set(out, frames, metadata)
    monkeypatch.undo()
    with pytest.raises(InputError, match="killed while writing"):
        campaign_io.read_result_tables(out, RESULT_KINDS)
    assert campaign_io.recover_result_set(out) == "completed"
    assert result_bytes(out) == result_bytes(second)
    campaign_io.read_result_tables(out, RESULT_KINDS)


def test_dlc_run_completes_a_set_its_killed_predecessor_had_begun_moving_in(campaigns, tmp_path, monkeypatch):
    first, second, _ = campaigns
    out = tmp_path / "out"
    shutil.copytree(second, out)
    staging = out / campaign_io.STAGING_FOLDER
    staging.mkdir()
    (staging / "stats.parquet").write_bytes(b"half a file")  # no COMMIT: an incomplete staging folder
    code, output = dlc("run", second.parent / "b.csv", "-o", out, "-j", 1)
    assert code == 0, output
    assert "discarded" in output and "2 skipped" in output
    assert result_bytes(out) == result_bytes(second) and not staging.exists()


def test_metadata_known_only_after_the_last_table_gives_the_bytes_of_metadata_known_at_the_start(campaigns, tmp_path):
    """The footer written at the close (``store_schema=False``, the schema and keys added then) against
    pyarrow's own writer opened with the metadata: the same file, byte for byte, row groups and all."""
    import pyarrow.parquet as pq

    _, second, _ = campaigns
    frames, metadata = staged_write_of(second)
    stats = frames["stats"]
    halves = [("stats", stats.iloc[: len(stats) // 2]), ("stats", stats.iloc[len(stats) // 2 :].reset_index(drop=True))]
    calls = []

    def pairs():  # stats in two row groups, then every other kind
        yield from halves
        yield from ((kind, frame) for kind, frame in frames.items() if kind != "stats")
        calls.append("frames done")

    def late():
        calls.append("metadata")
        return metadata

    out = tmp_path / "out"
    out.mkdir()
    campaign_io.write_result_set(out, pairs(), late)
    assert calls == ["frames done", "metadata"]
    for kind, frame in frames.items():
        expected = tmp_path / f"{kind}.expected.parquet"
        parts = [part for name, part in halves] if kind == "stats" else [frame]
        first = campaign_io.frame_table(parts[0], metadata)
        with pq.ParquetWriter(expected, first.schema, **campaign_io.parquet_options(first.schema)) as writer:
            for part in parts:
                writer.write_table(campaign_io.frame_table(part, metadata).cast(first.schema))
        assert (out / f"{kind}.parquet").read_bytes() == expected.read_bytes(), kind
    assert campaign_io.read_frame(out / "stats.parquet")[1] == metadata
