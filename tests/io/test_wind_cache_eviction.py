"""The wind cache's size cap removes the least recently used entries, a read counting as a use."""

import os

import numpy as np
import pytest

from dlcrunner.config import SimulationCase
from dlcrunner.io import wind_cache
from dlcrunner.io.templates import load_turbine
from dlcrunner.wind import generate


def entry(folder, kind, name, size, age):
    """A fake entry of ``size`` bytes last used ``age`` seconds ago."""
    path = folder / kind / f"{name}.npz"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(b"x" * size)
    used = 1_700_000_000 - age
    os.utime(path, (used, used))
    return path


def test_the_least_recently_used_go_first_until_the_entries_fit(tmp_path):
    oldest = entry(tmp_path, wind_cache.BOX_FOLDER, "a", 400, age=300)
    stencil = entry(tmp_path, wind_cache.STENCIL_FOLDER, "s", 300, age=200)
    middle = entry(tmp_path, wind_cache.BOX_FOLDER, "b", 400, age=100)
    newest = entry(tmp_path, wind_cache.BOX_FOLDER, "c", 400, age=0)
    assert wind_cache.evict_entries(tmp_path, 900) == [oldest, stencil]  # 1500 B -> 800 B
    assert middle.exists() and newest.exists()
    assert wind_cache.evict_entries(tmp_path, 800) == []


def test_the_entry_in_use_is_kept_even_alone_above_the_limit(tmp_path):
    big = entry(tmp_path, wind_cache.BOX_FOLDER, "big", 1000, age=500)
    other = entry(tmp_path, wind_cache.BOX_FOLDER, "other", 10, age=0)
    assert wind_cache.evict_entries(tmp_path, 100, keep=big) == [other]
    assert big.exists()


@pytest.fixture(scope="module")
def turbine():
    return load_turbine("nrel_5mw", [("wind.turbulence", "mann")])


def case(seed):
    return SimulationCase.from_dict({"wind_speed": 10.0, "ti": 0.1, "seed": seed, "duration": 20.0})


def test_a_box_read_again_outlives_an_older_unread_one(turbine, tmp_path):
    generate._STENCILS.clear()
    first = generate.generated_box("mann", turbine, case(1), tmp_path)
    (first_path,) = (tmp_path / wind_cache.BOX_FOLDER).glob("*.npz")
    generate.generated_box("mann", turbine, case(2), tmp_path)
    (second_path,) = set((tmp_path / wind_cache.BOX_FOLDER).glob("*.npz")) - {first_path}
    for age, path in ((200, first_path), (100, second_path)):  # the first made first
        os.utime(path, (1_700_000_000 - age,) * 2)
    again = generate.generated_box("mann", turbine, case(1), tmp_path)  # read: the first is used last now
    assert np.array_equal(again.u, first.u)
    size = first_path.stat().st_size
    stencils = sum(p.stat().st_size for p in (tmp_path / wind_cache.STENCIL_FOLDER).glob("*.npz"))
    with generate.box_cache(tmp_path, size_limit=2 * size + stencils):  # room for two boxes and the stencil
        generate.generated_box("mann", turbine, case(3), tmp_path)
    assert first_path.exists() and not second_path.exists()
    assert len(list((tmp_path / wind_cache.BOX_FOLDER).glob("*.npz"))) == 2
