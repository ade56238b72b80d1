"""The compiled kernel's cache is keyed by the kernel's source: an edited room is never run from a stale cache."""

import shutil
from pathlib import Path

import numba

import dlcrunner
from dlcrunner._kernel_cache import cache_folder, kernel_source_digest

PACKAGE = Path(dlcrunner.__file__).resolve().parent


def copy_package(tmp_path):
    copy = tmp_path / "dlcrunner"
    shutil.copytree(PACKAGE, copy, ignore=shutil.ignore_patterns("__pycache__"))
    return copy


def test_editing_a_room_changes_the_digest(tmp_path):
    copy = copy_package(tmp_path)
    before = kernel_source_digest(copy)
    assert before == kernel_source_digest(PACKAGE)
    room = copy / "grid" / "power_system.py"
    room.write_text(room.read_text() + "\n# an edit\n")
    assert kernel_source_digest(copy) != before


def test_editing_a_wing_keeps_the_digest(tmp_path):
    copy = copy_package(tmp_path)
    before = kernel_source_digest(copy)
    wing = copy / "report" / "build.py"
    wing.write_text(wing.read_text() + "\n# an edit\n")
    assert kernel_source_digest(copy) == before


def test_numba_caches_into_the_digest_folder():
    assert numba.config.CACHE_DIR == str(cache_folder())
    assert cache_folder().name == f"numba-{kernel_source_digest()}"


def test_cached_arrays_are_stored_whole_and_read_back_without_computing(tmp_path, monkeypatch):
    import numpy as np

    from dlcrunner import _kernel_cache

    monkeypatch.setattr(_kernel_cache, "table_cache_folder", lambda: tmp_path / "tables")
    calls = []

    def compute():
        calls.append(1)
        return {"a": np.arange(5.0)}

    first = _kernel_cache.cached_arrays("k", compute)
    again = _kernel_cache.cached_arrays("k", compute)
    assert calls == [1] and np.array_equal(first["a"], again["a"])
    assert [path.name for path in (tmp_path / "tables").iterdir()] == ["k.npz"]  # no temporary file left


def test_a_cache_that_cannot_be_written_leaves_no_temporary_and_still_gives_the_arrays(tmp_path, monkeypatch):
    import numpy as np

    from dlcrunner import _kernel_cache

    monkeypatch.setattr(_kernel_cache, "table_cache_folder", lambda: tmp_path / "tables")
    monkeypatch.setattr(np, "savez", lambda *args, **kwargs: (_ for _ in ()).throw(OSError(28, "No space left")))
    arrays = _kernel_cache.cached_arrays("k", lambda: {"a": np.arange(3.0)})
    assert np.array_equal(arrays["a"], np.arange(3.0))
    assert list((tmp_path / "tables").iterdir()) == []  # the temporary file removed (mkstemp's stayed)
