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
