"""A cached wind box or stencil whose values changed on disk is detected by its checksum and made again."""

import json
import warnings

import numpy as np
import pytest
from click.testing import CliRunner

from dlcrunner.cli import main
from dlcrunner.config import SimulationCase
from dlcrunner.io import wind_cache
from dlcrunner.io.templates import load_turbine
from dlcrunner.wind import generate
from dlcrunner.wind.generate import generated_box

CASE = SimulationCase.from_dict({"wind_speed": 10.0, "ti": 0.1, "seed": 4, "duration": 20.0})


@pytest.fixture(scope="module")
def turbine():
    return load_turbine("nrel_5mw", [("wind.turbulence", "mann")])


def scale_entry(path, name, factor=1.5):
    """Rewrite a cache file with one array scaled and everything else, its header included, as it was."""
    with np.load(path) as data:
        arrays = {key: data[key] for key in data.files}
    arrays[name] = (arrays[name] * factor).astype(arrays[name].dtype)
    np.savez(path, **arrays)


@pytest.mark.parametrize(("folder", "array"), [(wind_cache.BOX_FOLDER, "u"), (wind_cache.STENCIL_FOLDER, "matrix")])
def test_an_entry_scaled_by_one_and_a_half_is_a_miss_with_a_warning_naming_it(turbine, tmp_path, folder, array):
    generate._STENCILS.clear()  # stencils are kept in memory too: make this process write and read them
    box = generated_box("mann", turbine, CASE, tmp_path)
    (path,) = (tmp_path / folder).glob("*.npz")
    scale_entry(path, array)
    read = wind_cache.read_box_entry if folder == wind_cache.BOX_FOLDER else wind_cache.read_stencil
    with pytest.warns(wind_cache.CacheEntryWarning) as caught:
        assert read(tmp_path, path.stem) is None
    assert [str(w.message) for w in caught] == [
        f"{path}: the cached wind does not match its checksum; it is made again"
    ]
    if folder == wind_cache.STENCIL_FOLDER:
        for entry in (tmp_path / wind_cache.BOX_FOLDER).glob("*.npz"):
            entry.unlink()  # so that the box is made again, from the stencil on disk
    generate._STENCILS.clear()
    with pytest.warns(wind_cache.CacheEntryWarning):
        again = generated_box("mann", turbine, CASE, tmp_path)
    assert np.array_equal(again.u, box.u) and np.array_equal(again.w, box.w)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # rewritten whole: read without a warning
        assert read(tmp_path, path.stem) is not None


def test_an_entry_without_a_checksum_is_made_again(turbine, tmp_path):
    generated_box("mann", turbine, CASE, tmp_path)
    (path,) = (tmp_path / wind_cache.BOX_FOLDER).glob("*.npz")
    with np.load(path) as data:
        arrays = {key: data[key] for key in data.files}
    header = json.loads(str(arrays["header"]))
    del header["checksum"]
    arrays["header"] = json.dumps(header)
    np.savez(path, **arrays)
    with pytest.warns(wind_cache.CacheEntryWarning, match="has no checksum"):
        assert wind_cache.read_box_entry(tmp_path, path.stem) is None


TABLE = """dlc,wind_speed,seeds,duration,transient,event_time,event_size,controller,gearbox,analysis,probability
1.2-FS,8,1,20,5,10,0.08,baseline;inertial,2dof,ultimate,1/year
"""


def test_a_campaign_rerun_on_a_scaled_box_warns_once_and_gives_the_first_results(tmp_path):
    (tmp_path / "t.csv").write_text(TABLE)
    out = tmp_path / "out"
    command = ["run", str(tmp_path / "t.csv"), "-o", str(out), "-j", "1", "--turbine", "nrel_5mw"]
    command += ["--set", "wind.turbulence=mann"]
    first = CliRunner().invoke(main, command)
    assert first.exit_code == 0, first.output
    before = {kind: (out / f"{kind}.parquet").read_bytes() for kind in ("stats", "extremes", "event_stats", "del")}
    (box,) = (out / "wind_cache" / wind_cache.BOX_FOLDER).glob("*.npz")
    scale_entry(box, "u")
    again = CliRunner().invoke(main, [*command, "--no-resume"])
    assert again.exit_code == 0, again.output
    warned = [line for line in again.output.splitlines() if "checksum" in line]
    assert len(warned) == 1 and warned[0].startswith("warning: job ") and str(box) in warned[0], again.output
    for kind, content in before.items():
        assert (out / f"{kind}.parquet").read_bytes() == content, kind
