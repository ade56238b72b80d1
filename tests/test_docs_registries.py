"""The documentation lists exactly what the registries and the glossary hold (the pages list from them)."""

import re
from pathlib import Path

from dlcrunner.channels import CHANNELS
from dlcrunner.control.controllers import CONTROLLER_NAMES
from dlcrunner.drivetrain import MODELS

DOCS = Path(__file__).resolve().parents[1] / "docs"
COMMANDS = (DOCS / "user-guide.md").read_text(encoding="utf-8")
GLOSSARY = (DOCS / "channels.md").read_text(encoding="utf-8")
MODEL = (DOCS / "model.md").read_text(encoding="utf-8")


def backticked_after(text: str, label: str) -> list[str]:
    start = text.index(label) + len(label)
    sentence = text[start : text.index(".", start)]
    return re.findall(r"`([^`]+)`", sentence)


def test_the_commands_page_lists_every_controller_of_the_registry_in_order():
    assert backticked_after(COMMANDS, "Controllers (`--controller`):") == list(CONTROLLER_NAMES)


def test_the_commands_page_lists_every_drivetrain_model_of_the_registry_in_order():
    assert backticked_after(COMMANDS, "Drivetrain models (`--gearbox`):") == list(MODELS)


def test_the_glossary_page_is_the_channel_glossary_and_current():
    from dlcrunner.glossary_markdown import glossary_markdown

    assert GLOSSARY == glossary_markdown(), "run python tools/generated_docs.py"
    section = GLOSSARY
    rows = re.findall(r"^\| `([a-z0-9_]+)` \| ([^|]+) \|", section, flags=re.M)
    assert [(name, unit.strip()) for name, unit in rows] == [(c.name, c.unit) for c in CHANNELS]
    # the OpenFAST columns: name, unit and factor of each channel's counterpart, or its short name (†)
    row = r"^\| `[a-z0-9_]+` \|[^|]+\|[^|]+\| (`\w+`(?: †)?) \| ([^|]+) \| ([^|]+) \|"
    openfast = re.findall(row, section, flags=re.M)
    expected = [
        (f"`{c.openfast}`", c.openfast_unit, "1" if c.openfast_scale == 1 else f"× {c.openfast_scale:g}")
        if c.openfast
        else (f"`{c.short}` †", c.unit, "1")
        for c in CHANNELS
    ]
    assert [(name, unit.strip(), factor.strip()) for name, unit, factor in openfast] == expected


def test_the_model_page_lists_every_grid_preset_with_its_values():
    from dlcrunner.grid.presets import GRID_PRESETS

    rows = re.findall(r"^\| `([a-z_]+)`[^|]* \| ([^|]+) \| ([^|]+) \| ([^|]+) \| ([^|]+) \|", MODEL, flags=re.M)
    table = {name: [float(x) for x in values] for name, *values in rows if name in GRID_PRESETS}
    assert list(table) == list(GRID_PRESETS)
    for name, (m, d, kp, ki) in table.items():
        values = GRID_PRESETS[name].values
        assert (m, d, kp, ki) == (values["M"], values["D"], values["Kp"], values["Ki"]), name


def test_the_tower_mode_shapes_page_lists_every_choice_of_the_registry_in_order():
    from dlcrunner.structure.tower_shape_names import DEFAULT_TOWER_MODE_SHAPES, TOWER_MODE_SHAPES

    page = (DOCS / "tower-mode-shapes.md").read_text(encoding="utf-8")
    assert re.findall(r"^\| `([a-z_]+)`", page, flags=re.M) == list(TOWER_MODE_SHAPES)
    assert f"| `{DEFAULT_TOWER_MODE_SHAPES}` (default) |" in page
