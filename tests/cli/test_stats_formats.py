"""`dlc sim -o` by extension and `dlc stats` of other simulators' files: the same statistics and DELs
as the Parquet route, and as computing them from the numbers read straight out of each file."""

import struct
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from click.testing import CliRunner

from dlcrunner.cli import main
from dlcrunner.post.fatigue import damage_equivalent_load
from dlcrunner.post.stats import channel_statistics

DATA = Path(__file__).resolve().parents[1] / "data"
CASE = ["--wind-speed", "12", "--duration", "40", "--event-time", "20", "--event-size", "0.05", "--gearbox", "2dof"]


def dlc(*args):
    result = CliRunner().invoke(main, [str(a) for a in args])
    return result.exit_code, result.output + (result.stderr if result.stderr_bytes is not None else "")


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    folder = tmp_path_factory.mktemp("formats")
    exact = {"outb": ["--outb-format", "float64", "--names", "dlcrunner"], "out": ["--names", "dlcrunner"]}
    for suffix in ("parquet", "outb", "out", "csv", "sel"):
        code, output = dlc("sim", *CASE, "-o", folder / f"x.{suffix}", *exact.get(suffix, []))
        assert code == 0, output
    code, output = dlc("sim", *CASE, "-o", folder / "of.csv", "--names", "openfast")
    assert code == 0, output
    return folder


def stats_tables(*args, outdir):
    code, output = dlc("stats", *args, "-o", outdir)
    assert code == 0, output
    return {kind: pd.read_parquet(outdir / f"{kind}.parquet") for kind in ("stats", "ldd", "del")}


@pytest.mark.parametrize("suffix", ["outb", "out", "csv"])
def test_round_trip_through_each_exact_format_equals_the_parquet_route(runs, tmp_path, suffix):
    reference = stats_tables(runs / "x.parquet", outdir=tmp_path / "p")
    other = stats_tables(runs / f"x.{suffix}", outdir=tmp_path / suffix)
    for kind in ("stats", "ldd", "del"):
        # bit-identical: every number and label but the file column
        pd.testing.assert_frame_equal(
            other[kind].drop(columns="file"), reference[kind].drop(columns="file"), check_exact=True
        )
    assert (other["stats"]["file"] == str(runs / f"x.{suffix}")).all()


def test_round_trip_through_hawc2_binary_is_within_its_int16_resolution(runs, tmp_path):
    reference = stats_tables(runs / "x.parquet", outdir=tmp_path / "p")["stats"].set_index("channel")
    hawc2 = stats_tables(runs / "x.sel", outdir=tmp_path / "h")["stats"].set_index("channel")
    peak = reference[["min", "max"]].abs().max(axis=1)
    for figure in ("min", "max", "mean"):
        assert ((hawc2[figure] - reference[figure]).abs() <= peak / 32000 * 0.5 + 1e-12).all(), figure
    assert (hawc2["unit"] == reference["unit"]).all()


def outb_numbers(path):
    """Decode a FileFmtID 3 file with struct, independently of dlcrunner's reader."""
    raw = Path(path).read_bytes()
    file_id, n, nt, start, step = struct.unpack_from("<hiidd", raw)
    assert file_id == 3
    at = 26
    (length,) = struct.unpack_from("<i", raw, at)
    at += 4 + length + 20 * (n + 1)
    return start + np.arange(nt) * step, np.frombuffer(raw, "<f8", nt * n, at).reshape(nt, n)


def test_outb_and_out_pair_give_the_statistics_and_dels_of_their_numbers(runs, tmp_path):
    tables = stats_tables(runs / "x.outb", runs / "x.out", "--m", "4", outdir=tmp_path / "pair")
    names = list(pd.read_parquet(runs / "x.parquet").columns)
    time, values = outb_numbers(runs / "x.outb")
    text = np.loadtxt(runs / "x.out", skiprows=8)
    # .outb stores time as start + increment, .out as a column: the same up to rounding
    assert np.allclose(text[:, 0], time, rtol=0, atol=1e-12)
    direct = {"x.outb": (time, values), "x.out": (text[:, 0], text[:, 1:])}
    for file, (file_time, numbers) in direct.items():
        stats = tables["stats"][tables["stats"]["file"].str.endswith(file)].set_index("channel")
        dels = tables["del"][tables["del"]["file"].str.endswith(file)].set_index("channel")
        for column, name in enumerate(names[1:]):
            expected = channel_statistics(numbers[:, column])
            assert stats.loc[name, ["min", "max", "mean", "std"]].tolist() == list(expected.values()), (file, name)
            n_eq = file_time[-1] - file_time[0]
            assert dels.loc[name, "del"] == damage_equivalent_load(numbers[:, column], 4.0, n_eq), (file, name)


def test_real_openfast_and_hawc2_files_give_the_statistics_of_their_numbers(tmp_path):
    files = [DATA / "openfast" / "FASTOut.out", DATA / "hawc2" / "HAWC2_out_ascii.sel"]
    tables = stats_tables(*files, "--m", "3", outdir=tmp_path / "real")
    assert list(dict.fromkeys(tables["stats"]["file"])) == [str(f) for f in files]  # one row group per file
    out = np.loadtxt(files[0], skiprows=8)
    genspeed = tables["stats"].set_index(["file", "channel"]).loc[(str(files[0]), "GenSpeed")]
    assert genspeed["unit"] == "rpm" and genspeed["max"] == out[:, 1].max() and genspeed["mean"] == np.mean(out[:, 1])
    hawc = np.loadtxt(DATA / "hawc2" / "HAWC2_out_ascii.dat")
    rows = tables["del"][tables["del"]["file"] == str(files[1])].set_index("channel")
    n_eq = hawc[-1, 0] - hawc[0, 0]
    assert rows.loc["WSP gl. coo.,Vy#28", "del"] == damage_equivalent_load(hawc[:, 27], 3.0, n_eq)
    assert rows.loc["WSP gl. coo.,Vy#28", "n_eq"] == n_eq


def test_glob_transient_and_n_eq(runs, tmp_path):
    tables = stats_tables(runs / "x.out*", "--transient", "10", "--n-eq", "1e7", "--m", "4", outdir=tmp_path / "g")
    assert sorted(set(tables["stats"]["file"])) == [str(runs / "x.out"), str(runs / "x.outb")]
    assert (tables["del"]["n_eq"] == 1e7).all()
    # DEL at n_eq cycles scales as n_eq^(-1/m): compare with the default n_eq = record length after the transient
    default = stats_tables(runs / "x.outb", "--transient", "10", "--m", "4", outdir=tmp_path / "d")["del"]
    one = tables["del"][tables["del"]["file"] == str(runs / "x.outb")].set_index("channel")["del"]
    ratio = (one / default.set_index("channel")["del"]).dropna()
    assert np.allclose(ratio[one > 0], (30.0 / 1e7) ** 0.25, rtol=1e-12)


def test_openfast_names_in_sim_and_stats(runs, tmp_path):
    header = (runs / "of.csv").read_text().splitlines()[0].split(",")
    assert header[:3] == ["Time [s]", "RtVAvgxh [m/s]", "RotSpeed [rpm]"]
    assert "RtAeroMxh [N-m]" in header and "RtAeroFxh [N]" in header and "GridFreq [Hz]" in header
    glossary = pd.read_parquet(runs / "x.parquet")
    openfast = pd.read_csv(runs / "of.csv")
    assert np.allclose(openfast["RtAeroMxh [N-m]"], glossary["aero_torque"] * 1e3, rtol=1e-15)
    assert np.allclose(openfast["RtAeroPwr [W]"], glossary["aero_power"] * 1e3, rtol=1e-15)
    assert np.array_equal(openfast["GenTq [kN-m]"], glossary["gen_torque"])
    stats = stats_tables(runs / "x.parquet", "--names", "openfast", outdir=tmp_path / "o")["stats"].set_index("channel")
    assert stats.loc["RtAeroFxh", "unit"] == "N" and stats.loc["RtAeroFxh", "max"] == pytest.approx(
        glossary["thrust"].max() * 1e3
    )
    back = stats_tables(runs / "of.csv", "--names", "dlcrunner", outdir=tmp_path / "b")["stats"].set_index("channel")
    assert back.loc["thrust", "unit"] == "kN" and back.loc["thrust", "max"] == pytest.approx(
        glossary["thrust"].max(), rel=1e-14
    )


def test_printed_stats_of_several_files_carry_the_file(runs):
    code, output = dlc("stats", runs / "x.outb", runs / "x.csv", "--channels", "lss_torque", "--m", "4")
    assert code == 0, output
    assert output.count("lss_torque") == 4 and "x.outb" in output and "x.csv" in output


@pytest.mark.parametrize(
    "args, fragments",
    [
        (("sim", *CASE, "-o", "ts.xyz"), ("ts.xyz", "'.xyz'", ".parquet, .csv, .out, .outb, .sel")),
        (("stats", "nowhere/*.outb"), ("nowhere/*.outb", "no file matches")),
        (("stats", "missing.outb"), ("missing.outb", "no such file")),
    ],
)
def test_bad_files_and_extensions_are_one_line_and_exit_2(args, fragments, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code, output = dlc(*args)
    assert code == 2 and "Traceback" not in output, output
    for fragment in fragments:
        assert fragment in output, output
    assert not (tmp_path / "ts.xyz").exists()


def test_stats_of_an_unknown_extension_names_the_extra(tmp_path, monkeypatch):
    monkeypatch.setitem(__import__("sys").modules, "weio", None)  # as on CI, without the extra
    (tmp_path / "r.$41").write_text("1 2\n")
    code, output = dlc("stats", tmp_path / "r.$41")
    assert code == 2 and "pip install 'dlcrunner[io]'" in output and "r.$41" in output


def test_channels_may_be_named_as_the_output_names(runs):
    # an OpenFAST-named file read with --names dlcrunner: --channels takes the glossary's name or the file's
    by_glossary = dlc("stats", runs / "of.csv", "--names", "dlcrunner", "--channels", "gen_torque", "--m", "4")
    by_file = dlc("stats", runs / "of.csv", "--names", "dlcrunner", "--channels", "GenTq", "--m", "4")
    assert by_glossary[0] == by_file[0] == 0, by_glossary[1]
    assert by_glossary[1] == by_file[1] and "gen_torque" in by_glossary[1]


def test_stats_csv_is_one_table_at_full_precision_that_pandas_reads_back(tmp_path):
    # issue 23: two tables in one stream with 6 significant digits, misread by pandas
    import io

    time = np.arange(200) * 0.05
    path = tmp_path / "x.parquet"
    pd.DataFrame({"time": time, "a": np.pi * np.sin(time) + 1 / 3, "b": np.cos(3 * time) * 1e-7}).to_parquet(path)
    code, output = dlc("stats", path, "--channels", "a", "--channels", "b", "--format", "csv")
    assert code == 0, output
    table = pd.read_csv(io.StringIO(output))
    exact = stats_tables(path, outdir=tmp_path / "out")
    stats = table[table["table [-]"] == "stats"]
    dels = table[table["table [-]"] == "del"]
    assert stats["channel [-]"].tolist() == ["a", "b"]  # both --channels, not the last one only
    assert stats["std [channel unit]"].tolist() == exact["stats"]["std"].tolist()  # bit for bit
    assert dels["del [channel unit]"].tolist() == exact["del"]["del"].tolist()
    assert len(dels) == len(exact["del"]) == 6
