"""Every atomic writer leaves a file with the mode the umask gives (0644 under 022), not mkstemp's 0600."""

import os
import stat

import numpy as np
import pandas as pd
import pytest

from dlcrunner.io.campaign import write_frame, write_job_record
from dlcrunner.io.formats.series import write_bytes_atomic
from dlcrunner.io.report import write_text_atomic
from dlcrunner.io.timeseries import write_timeseries


@pytest.fixture(params=[0o022, 0o002, 0o077])
def umask(request):
    previous = os.umask(request.param)
    yield request.param
    os.umask(previous)


WRITERS = {
    "job record": lambda path: write_job_record(path, {"status": "done"}),
    "frame": lambda path: write_frame(pd.DataFrame({"a": [1.0]}), path),
    "time series": lambda path: write_timeseries(path, {"time": np.arange(3.0)}, {"time": "s"}, {}),
    "report": lambda path: write_text_atomic(path, "<html></html>"),
    "bytes": lambda path: write_bytes_atomic(path, b"1,2\n"),
}


@pytest.mark.parametrize("writer", WRITERS)
def test_written_files_respect_the_umask(tmp_path, umask, writer):
    path = tmp_path / "sub" / "result.out"
    WRITERS[writer](path)
    assert stat.S_IMODE(path.stat().st_mode) == 0o666 & ~umask
    assert [p.name for p in path.parent.iterdir()] == ["result.out"]  # no temporary file left


@pytest.mark.parametrize(
    "write",
    [
        lambda path: write_timeseries(path, {"time": np.arange(3.0)}, {"time": "s"}, {}),  # replacing, streamed
        lambda path: write_text_atomic(path, "text"),  # write_atomically, in one call
    ],
    ids=["replacing", "write_atomically"],
)
def test_a_refused_write_names_the_target_not_the_temporary_file(tmp_path, monkeypatch, write):
    from dlcrunner.io import atomic

    opened = os.open

    def refuse(name, flags, mode=0o777, **kwargs):
        if str(name).endswith(atomic.TEMPORARY_SUFFIX):
            raise PermissionError(13, "Permission denied", str(name))
        return opened(name, flags, mode, **kwargs)

    monkeypatch.setattr(atomic.os, "open", refuse)
    with pytest.raises(PermissionError) as error:
        write(tmp_path / "result.out")
    assert error.value.filename == str(tmp_path / "result.out")
    assert list(tmp_path.iterdir()) == []


def test_a_one_call_write_replaces_the_old_file_whole(tmp_path):
    from dlcrunner.io.atomic import write_atomically

    target = tmp_path / "record.json"
    target.write_bytes(b"old")
    write_atomically(target, b"new content")
    assert target.read_bytes() == b"new content"
    assert [p.name for p in tmp_path.iterdir()] == ["record.json"]


def test_a_one_call_write_makes_its_folder_but_names_the_target_when_it_cannot(tmp_path):
    from dlcrunner.io.atomic import write_atomically

    write_atomically(tmp_path / "a" / "b" / "part.bin", b"x")
    assert (tmp_path / "a" / "b" / "part.bin").read_bytes() == b"x"
    (tmp_path / "file").write_text("not a folder")
    with pytest.raises(OSError) as error:
        write_atomically(tmp_path / "file" / "part.bin", b"x")
    assert error.value.filename == str(tmp_path / "file" / "part.bin")


def test_a_one_call_write_interrupted_leaves_the_old_file_and_no_temporary(tmp_path, monkeypatch):
    from dlcrunner.io import atomic

    target = tmp_path / "record.json"
    target.write_bytes(b"old")

    def interrupted(handle, data):
        raise KeyboardInterrupt

    monkeypatch.setattr(atomic.os, "write", interrupted)
    with pytest.raises(KeyboardInterrupt):
        atomic.write_atomically(target, b"new")
    assert target.read_bytes() == b"old"
    assert [p.name for p in tmp_path.iterdir()] == ["record.json"]


def test_a_taken_temporary_name_is_not_overwritten(tmp_path, monkeypatch):
    from dlcrunner.io import atomic

    names = iter([bytes(6), bytes(6), b"\x01" * 6])
    monkeypatch.setattr(atomic.os, "urandom", lambda n: next(names))
    taken = tmp_path / f".record.json.{bytes(6).hex()}{atomic.TEMPORARY_SUFFIX}"
    taken.write_bytes(b"another writer's")
    atomic.write_atomically(tmp_path / "record.json", b"mine")
    assert taken.read_bytes() == b"another writer's"
    assert (tmp_path / "record.json").read_bytes() == b"mine"


def test_a_full_disk_names_the_target_and_leaves_no_temporary_file(tmp_path):
    import errno

    from dlcrunner.io.atomic import replacing

    target = tmp_path / "record.json"
    with pytest.raises(OSError) as error, replacing(target):
        raise OSError(errno.ENOSPC, "No space left on device")  # what a write to a full disk raises
    assert (error.value.errno, error.value.filename) == (errno.ENOSPC, str(target))
    assert list(tmp_path.iterdir()) == []
