"""dlc keys lists every template key from the field definitions; dlc templates lists what is bundled."""

import io

import pandas as pd
from click.testing import CliRunner

from dlcrunner.cli import main
from dlcrunner.config import Turbine
from dlcrunner.config.fields import describe
from dlcrunner.grid.presets import GRID_PRESETS
from dlcrunner.io.templates import available_templates


def csv_frame(*args):
    result = CliRunner().invoke(main, [*args, "--format", "csv"])
    assert result.exit_code == 0, result.output
    return result.output


def keys_frame(*args):
    frame = pd.read_csv(io.StringIO(csv_frame("keys", *args)), keep_default_na=False)
    return frame.rename(columns=lambda c: c.split(" [")[0])  # headers are "name [unit]"


def test_keys_lists_every_schema_key_with_its_unit():
    frame = keys_frame()
    assert list(frame["key"]) == [key for key, *_ in describe(Turbine)]
    units = dict(zip(frame["key"], frame["unit"], strict=True))
    assert units["grid.M"] == "s" and units["rotor.tip_radius"] == "m"


def test_keys_shows_the_turbine_value_default_and_range_after_overrides():
    frame = keys_frame("--set", "grid.preset=island")
    row = frame.set_index("key").loc["grid.M"]
    assert float(row["value"]) == 5.0 and row["default"] == "required" and row["allowed"] == "> 0"
    choices = frame.set_index("key").loc["grid.prime_mover", "allowed"]
    assert choices == "first_order | reheat"


def test_templates_lists_the_bundled_turbines_and_grid_presets_in_one_csv_table():
    """One table pandas reads (issue 23: two tables in one stream), the rows told apart by ``table``."""
    frame = pd.read_csv(io.StringIO(csv_frame("templates"))).rename(columns=lambda c: c.split(" [")[0])
    assert list(frame.loc[frame["table"] == "turbines", "template"]) == available_templates()
    assert list(frame.loc[frame["table"] == "grids", "grid_preset"]) == list(GRID_PRESETS)
    assert "rating [MVA]" in csv_frame("templates").splitlines()[0]


def test_templates_json_is_one_document():
    """On main ``--format json`` printed two JSON documents one after the other (json.loads failed)."""
    import json

    result = CliRunner().invoke(main, ["templates", "--format", "json"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert [row["template"] for row in data["turbines"]["rows"]] == available_templates()
    assert [row["grid_preset"] for row in data["grids"]["rows"]] == list(GRID_PRESETS)
    assert data["turbines"]["units"]["rating"] == "MVA" and data["grids"]["units"]["M"] == "s"
    assert [row["source"] for row in data["grids"]["rows"]] == [p.source for p in GRID_PRESETS.values()]  # whole


def test_keys_text_fits_100_columns_and_lists_every_key():
    from click.testing import CliRunner

    from dlcrunner.cli import main
    from dlcrunner.config.fields import field_rows
    from dlcrunner.config.turbine import Turbine

    result = CliRunner().invoke(main, ["keys"])
    assert result.exit_code == 0, result.output
    lines = result.output.splitlines()
    assert max(map(len, lines)) <= 100
    starts = {line.split()[0] for line in lines if not line.startswith(" ")}
    assert starts == {row["key"] for row in field_rows(Turbine)}


def test_keys_json_and_csv_carry_every_value_whole():
    # issue 23: values were cut for reading ("…3-blad...", "[17 values]") in the machine formats too
    import json

    from dlcrunner.config.fields import to_dict
    from dlcrunner.io.templates import load_turbine

    turbine = load_turbine("windpact_1.5mw")
    span = to_dict(turbine)["blade"]["span"]
    assert len(span) > 4 and len(turbine.meta.description) > 40  # both were cut
    result = CliRunner().invoke(main, ["keys", "--format", "json"])
    assert result.exit_code == 0, result.output
    values = {row["key"]: row["value"] for row in json.loads(result.output)["rows"]}
    assert values["meta.description"] == turbine.meta.description and values["blade.span"] == span
    frame = keys_frame().set_index("key")
    assert frame.loc["meta.description", "value"] == turbine.meta.description
    assert json.loads(frame.loc["blade.span", "value"]) == span
