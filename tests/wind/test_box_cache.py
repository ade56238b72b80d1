"""Box reuse: one box per key under the campaign folder, whole or not at all, identical when regenerated."""

import multiprocessing
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest

from dlcrunner.config import SimulationCase
from dlcrunner.io import wind_cache
from dlcrunner.io.templates import load_turbine
from dlcrunner.wind import generate
from dlcrunner.wind.box import box_grid
from dlcrunner.wind.generate import box_key, box_key_fields, generated_box


def case(**changes):
    values = {"wind_speed": 10.0, "ti": 0.1, "seed": 4, "duration": 20.0, **changes}
    return SimulationCase.from_dict(values)


@pytest.fixture(scope="module")
def turbine():
    return load_turbine("nrel_5mw", [("wind.turbulence", "mann")])


def key_of(turbine, c, model="mann"):
    grid = box_grid(turbine.rotor.tip_radius, c.duration, c.wind_speed)
    return box_key(box_key_fields(model, grid, c.wind_speed, c.ti * c.wind_speed, c.seed, turbine.rotor.hub_height))


def test_variants_of_a_case_share_its_box_and_other_seeds_do_not(turbine):
    base = key_of(turbine, case())
    assert key_of(turbine, case(controller="inertial", gearbox="4dof", event_size=0.08, event_time=10.0)) == base
    assert key_of(turbine, case(seed=5)) != base
    assert key_of(turbine, case(wind_speed=11.0)) != base
    assert key_of(turbine, case(ti=0.12)) != base
    assert key_of(turbine, case(), model="kaimal") != base


def test_second_use_reads_the_cache_and_equals_a_fresh_box(turbine, tmp_path, monkeypatch):
    first = generated_box("mann", turbine, case(), tmp_path)
    assert len(list((tmp_path / wind_cache.BOX_FOLDER).glob("*.npz"))) == 1

    def no_generation(*args, **kwargs):
        raise AssertionError("the cached box should have been read")

    with monkeypatch.context() as patch:
        patch.setattr(generate, "generate_box", no_generation)
        again = generated_box("mann", turbine, case(controller="droop"), tmp_path)
    fresh = generated_box("mann", turbine, case())  # no cache: regenerated from the key
    for name in ("u", "v", "w"):
        assert np.array_equal(getattr(again, name), getattr(first, name))
        assert np.array_equal(getattr(fresh, name), getattr(first, name))
    assert again.time_step == first.time_step and again.periodic


def test_a_cut_short_cache_file_is_a_miss_and_is_replaced(turbine, tmp_path):
    box = generated_box("mann", turbine, case(), tmp_path)
    (path,) = (tmp_path / wind_cache.BOX_FOLDER).glob("*.npz")
    path.write_bytes(path.read_bytes()[:1000])
    assert wind_cache.read_box_entry(tmp_path, path.stem) is None
    again = generated_box("mann", turbine, case(), tmp_path)
    assert np.array_equal(again.u, box.u)
    assert wind_cache.read_box_entry(tmp_path, path.stem) is not None


def test_a_failed_write_leaves_no_file(turbine, tmp_path, monkeypatch):
    box = generated_box("mann", turbine, case())

    def disk_full(handle, **arrays):
        handle.write(b"PK partial")
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(wind_cache.np, "savez", disk_full)
    assert wind_cache.write_box_entry(tmp_path, "k", box, {}) is False
    assert list(tmp_path.rglob("*")) == [tmp_path / wind_cache.BOX_FOLDER]


def test_an_unwritable_cache_still_gives_the_box(turbine, tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    box = generated_box("mann", turbine, case(), blocker)
    assert box.u.shape[1:] == (32, 32)


def _worker(folder):
    turbine = load_turbine("nrel_5mw", [("wind.turbulence", "mann")])
    return generated_box("mann", turbine, case(), folder).u


def test_concurrent_workers_get_the_same_whole_box(tmp_path):
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=2, mp_context=context) as pool:
        boxes = list(pool.map(_worker, [tmp_path] * 4))
    assert all(np.array_equal(box, boxes[0]) for box in boxes)
    entries = list((tmp_path / wind_cache.BOX_FOLDER).iterdir())
    assert len(entries) == 1 and entries[0].suffix == ".npz"  # no temporary file left behind
    assert np.array_equal(wind_cache.read_box_entry(tmp_path, entries[0].stem).u, boxes[0])


def test_workers_needing_the_same_missing_box_at_once_generate_it_once(turbine, tmp_path, monkeypatch):
    # the variants of a case start together on the workers: one generates, the others wait for its file
    import threading
    import time

    real, made = generate.generate_box, []

    def slow_generation(*args, **kwargs):
        made.append(threading.get_ident())
        time.sleep(0.3)  # long enough for the other thread to find the claim
        return real(*args, **kwargs)

    monkeypatch.setattr(generate, "generate_box", slow_generation)
    boxes = [None, None]

    def work(index):
        boxes[index] = generated_box("mann", turbine, case(controller=("baseline", "inertial")[index]), tmp_path)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert len(made) == 1
    assert np.array_equal(boxes[0].u, boxes[1].u)
    assert sorted(p.name for p in (tmp_path / wind_cache.BOX_FOLDER).iterdir())[0].endswith(".npz")
    assert not [p for p in tmp_path.rglob("*") if p.name.endswith(".tmp")]  # the claim is released


def _claim_file(tmp_path, text, age=0.0):
    import os
    import time

    folder = tmp_path / wind_cache.BOX_FOLDER
    folder.mkdir(exist_ok=True)
    claim = folder / ".k.npz.claim.tmp"
    claim.write_text(text)
    os.utime(claim, (time.time() - age, time.time() - age))
    return claim


def _dead_pid():
    import subprocess
    import sys

    command = [sys.executable, "-c", "import os; print(os.getpid())"]
    return subprocess.run(command, capture_output=True, text=True).stdout


@pytest.mark.parametrize(
    ("holder", "age"),
    [("this host, a pid no longer running", 0.0), ("another host, older than CLAIM_WAIT", 2 * wind_cache.CLAIM_WAIT)],
)
def test_a_claim_left_behind_is_not_waited_for_but_replaced(tmp_path, holder, age):
    import socket
    import time

    host = socket.gethostname() if holder.startswith("this host") else "elsewhere.example"
    claim = _claim_file(tmp_path, f"{host} {_dead_pid().strip()}", age)
    start = time.monotonic()
    with wind_cache.claim_entry(tmp_path, wind_cache.BOX_FOLDER, "k", wait=60.0) as mine:
        assert mine is True  # the left-behind claim removed, this process's own taken
        assert claim.read_text().split()[1] == str(__import__("os").getpid())
    assert time.monotonic() - start < 30.0  # not the 60 s of a live holder
    assert not list(claim.parent.iterdir())  # released, no temporary left


def test_a_live_holder_is_waited_for_at_most_the_wait(tmp_path):
    import os
    import socket

    claim = _claim_file(tmp_path, f"{socket.gethostname()} {os.getppid()}")  # alive: this test's parent
    with wind_cache.claim_entry(tmp_path, wind_cache.BOX_FOLDER, "k", wait=0.2) as mine:
        assert mine is False  # no claim: generate without one
    assert claim.exists()  # another's live claim is not removed


def test_a_claim_is_housekeeping_for_the_campaign(tmp_path):
    from dlcrunner.io.campaign import stale_temporaries

    claim = _claim_file(tmp_path, "host 1")
    assert stale_temporaries(claim.parent) == [claim]  # removed on the campaign's start, resume and stop


@pytest.mark.parametrize("failure", ["full disk", "a file where the folder should be"])
def test_a_cache_that_cannot_hold_a_claim_gives_none_and_leaves_nothing(tmp_path, monkeypatch, failure):
    import os

    folder = tmp_path / "cache"
    if failure == "full disk":
        folder.mkdir()

        def no_space(*args):
            raise OSError(28, "No space left on device")

        monkeypatch.setattr(os, "link", no_space)
    else:
        (folder / wind_cache.BOX_FOLDER).parent.mkdir()
        (folder / wind_cache.BOX_FOLDER).write_text("not a folder")
    with wind_cache.claim_entry(folder, wind_cache.BOX_FOLDER, "k", wait=60.0) as mine:
        assert mine is False
    if failure == "full disk":
        assert not list((folder / wind_cache.BOX_FOLDER).iterdir())  # no empty claim, no temporary


def test_a_left_behind_claim_that_cannot_be_removed_gives_no_claim_at_once(tmp_path, monkeypatch):
    # another user's stale claim in a shared cache: no endless retry, no wait
    import time

    claim = _claim_file(tmp_path, f"elsewhere.example {_dead_pid().strip()}", age=2 * wind_cache.CLAIM_WAIT)
    real_unlink = type(claim).unlink

    def refused(path, *args, **kwargs):
        if path == claim:
            raise PermissionError(13, "Permission denied", str(path))
        return real_unlink(path, *args, **kwargs)

    monkeypatch.setattr(type(claim), "unlink", refused)
    start = time.monotonic()
    with wind_cache.claim_entry(tmp_path, wind_cache.BOX_FOLDER, "k", wait=60.0) as mine:
        assert mine is False
    assert time.monotonic() - start < 30.0
