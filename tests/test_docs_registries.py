"""The README lists exactly what the registries and the glossary hold (docs list from them)."""

import re
from pathlib import Path

from dlcrunner.channels import CHANNELS
from dlcrunner.control.controllers import CONTROLLER_NAMES
from dlcrunner.drivetrain import MODELS

README = (Path(__file__).resolve().parents[1] / "README.md").read_text(encoding="utf-8")


def backticked_after(label: str) -> list[str]:
    start = README.index(label) + len(label)
    sentence = README[start : README.index(".", start)]
    return re.findall(r"`([^`]+)`", sentence)


def test_readme_lists_every_controller_of_the_registry_in_order():
    assert backticked_after("Controllers (`--controller`):") == list(CONTROLLER_NAMES)


def test_readme_lists_every_drivetrain_model_of_the_registry_in_order():
    assert backticked_after("Drivetrain models (`--gearbox`):") == list(MODELS)


def test_readme_glossary_is_the_channel_glossary():
    section = README[README.index("## Channel glossary") :]
    section = section[: section.index("\n## ")]
    rows = re.findall(r"^\| `([a-z0-9_]+)` \| ([^|]+) \|", section, flags=re.M)
    assert [(name, unit.strip()) for name, unit in rows] == [(c.name, c.unit) for c in CHANNELS]
    # the OpenFAST columns: name, unit and factor of each channel's counterpart, "–" where it has none
    openfast = re.findall(r"^\| `[a-z0-9_]+` \|[^|]+\|[^|]+\| (`\w+`|–) \| ([^|]+) \| ([^|]+) \|", section, flags=re.M)
    expected = [
        (f"`{c.openfast}`", c.openfast_unit, "1" if c.openfast_scale == 1 else f"× {c.openfast_scale:g}")
        if c.openfast
        else ("–", "–", "–")
        for c in CHANNELS
    ]
    assert [(name, unit.strip(), factor.strip()) for name, unit, factor in openfast] == expected


def test_readme_lists_every_grid_preset_with_its_values():
    from dlcrunner.grid.presets import GRID_PRESETS

    rows = re.findall(r"^\| `([a-z_]+)`[^|]* \| ([^|]+) \| ([^|]+) \| ([^|]+) \| ([^|]+) \|", README, flags=re.M)
    table = {name: [float(x) for x in values] for name, *values in rows if name in GRID_PRESETS}
    assert list(table) == list(GRID_PRESETS)
    for name, (m, d, kp, ki) in table.items():
        values = GRID_PRESETS[name].values
        assert (m, d, kp, ki) == (values["M"], values["D"], values["Kp"], values["Ki"]), name
