"""``--wind-cache DIR`` shared by campaigns, ``--wind-cache-size`` (0: keep no boxes): the same results every way."""

from pathlib import Path

import pytest
from click.testing import CliRunner

from dlcrunner.cli import main
from dlcrunner.wind import generate

TABLE = """dlc,wind_speed,seeds,duration,transient,event_time,event_size,controller,gearbox,analysis,probability
1.2-FS,8;12,1,20,5,10,0.08,baseline;inertial,2dof,ultimate,1/year
"""
KINDS = ("stats", "extremes", "event_stats", "del", "kpi")


def run(tmp_path: Path, name: str, *options) -> Path:
    (tmp_path / "t.csv").write_text(TABLE)  # one table path: it is part of the results' metadata
    out = tmp_path / name
    command = ["run", str(tmp_path / "t.csv"), "-o", str(out), "-j", "1", "--turbine", "nrel_5mw"]
    result = CliRunner().invoke(main, [*command, "--set", "wind.turbulence=mann", *map(str, options)])
    assert result.exit_code == 0, result.output
    return out


def results(out: Path) -> dict[str, bytes]:
    return {kind: (out / f"{kind}.parquet").read_bytes() for kind in KINDS}


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    folder = tmp_path_factory.mktemp("wind")
    return folder, run(folder, "reference")


def boxes(folder: Path) -> list[Path]:
    return sorted((folder / "boxes").glob("*.npz"))


def test_a_size_of_zero_keeps_no_box_and_gives_the_same_results(reference):
    folder, out = reference
    none = run(folder, "none", "--wind-cache-size", "0")
    assert not (none / "wind_cache").exists()
    assert results(none) == results(out)


def test_a_shared_folder_serves_a_second_campaign_without_making_its_boxes_again(reference, monkeypatch):
    folder, out = reference
    shared = folder / "shared"
    first = run(folder, "first", "--wind-cache", shared)
    assert len(boxes(shared)) == 2 and not (first / "wind_cache").exists()
    made = []
    original = generate.generate_box
    monkeypatch.setattr(generate, "generate_box", lambda *a, **k: made.append(a) or original(*a, **k))
    second = run(folder, "second", "--wind-cache", shared)
    assert made == []  # every box read from the shared folder
    assert results(first) == results(second) == results(out)


def test_a_cap_of_one_box_keeps_one_and_gives_the_same_results(reference):
    folder, out = reference
    size = max(path.stat().st_size for path in boxes(out / "wind_cache"))
    capped = run(folder, "capped", "--wind-cache-size", int(size * 1.5))
    assert len(boxes(capped / "wind_cache")) == 1
    assert results(capped) == results(out)


@pytest.mark.parametrize("size", ["lots", "-1GB", "2 GBs", "1e9"])
def test_a_bad_size_is_one_line_naming_the_option(tmp_path, size):
    (tmp_path / "t.csv").write_text(TABLE)
    result = CliRunner().invoke(
        main, ["run", str(tmp_path / "t.csv"), "-o", str(tmp_path / "out")] + ["--wind-cache-size", size]
    )
    assert result.exit_code == 2
    assert result.output.strip().splitlines() == [
        f"error: command line: --wind-cache-size: {size!r}: use a size such as 2GB, 500MB, 1.5GiB, or 0 (keep no boxes)"
    ]
    assert not (tmp_path / "out").exists()


def test_sizes_are_si_or_binary():
    from dlcrunner.cli.campaign import parse_size

    assert [parse_size(text, "-") for text in ("0", "1000", "2GB", "500 MB", "1.5GiB", "3kb")] == [
        0, 1000, 2 * 10**9, 5 * 10**8, 3 * 2**29, 3000
    ]  # fmt: skip


@pytest.mark.parametrize(
    ("size", "message"),
    [
        ("1.5", "'1.5': a size without a unit is a whole number of bytes; give the unit (1.5GB, 1.5GiB)"),
        ("5", "'5' is 5 B, smaller than any box: give 0 (keep no boxes) or at least 1000 B, e.g. 500MB"),
        ("0.5kB", "'0.5kB' is 500 B, smaller than any box: give 0 (keep no boxes) or at least 1000 B, e.g. 500MB"),
    ],
)
def test_a_size_without_a_unit_is_whole_bytes_and_a_size_is_0_or_at_least_1000_bytes(size, message):
    """On main ``--wind-cache-size 1.5`` (meant as GB) was 2 B: every box evicted as soon as written."""
    from dlcrunner.cli.campaign import parse_size
    from dlcrunner.errors import InputError

    with pytest.raises(InputError) as caught:
        parse_size(size, "--wind-cache-size")
    assert caught.value.key == "--wind-cache-size" and caught.value.message == message
    assert parse_size("1000", "-") == 1000 and parse_size("1kB", "-") == 1000 and parse_size("0", "-") == 0
