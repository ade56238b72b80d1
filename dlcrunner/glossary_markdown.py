"""The channel glossary as Markdown, generated from :data:`dlcrunner.channels.CHANNELS`.

``python tools/generated_docs.py`` writes it to ``docs/channels.md``; a test checks that the committed
page is what the glossary gives, so the documentation cannot drift from the channels the kernel writes.
"""

from __future__ import annotations

from dlcrunner.channels import CHANNELS, SHORT_NAME_LENGTH

HEADER = f"""# Channel glossary (generated)

Generated from `dlcrunner/channels.py` by `python tools/generated_docs.py`; do not edit. Every written
time series (`dlc sim -o`, `dlc run --timeseries`, the report's representative series) has these channels
in this order, in these units; the kernel addresses them by name (`channels.CHANNEL_LAYOUT`), never by
column number.

**OpenFAST names.** The OpenFAST name is the ElastoDyn, ServoDyn or AeroDyn OutList channel that
`--names openfast` writes and `--names dlcrunner` reads back, in OpenFAST's unit (values × the factor).
The sign conventions agree (torques and power positive when the rotor drives the generator, thrust and
fore-aft displacement positive downwind, pitch positive towards feather, tower moments right-handed
about ElastoDyn's x downwind, z up) except the tower-top side-to-side displacement and acceleration,
positive with the roll moment, i.e. towards −y_t, and the blade tip's in-plane deflection, positive in
the direction of rotation (ElastoDyn's `IPDefl1` is along y_c, against it): factor −1. Blade root
moments are in the coned, unpitched blade frame (`RootMxc`/`RootMyc`); with `rotor.model = table` the
blade channels stay 0. A channel without an OpenFAST counterpart has a short name of at most
{SHORT_NAME_LENGTH} characters in OpenFAST's style instead (marked †, in the glossary's unit), so that
under `--names openfast` (the default for `.outb` and `.out`) every name is unique within the ten
characters of an `.outb` name ([File formats](file-formats.md)). (The issue's longer names such as
`tower_top_fore_aft_acceleration` exceed HAWC2's 30-character channel names; the `fa`/`ss` forms are
kept.)
"""

NOTES = """
Notes:

- `gen_torque`: with `generator.model = dfig` it is the machine's `1.5 p (L_m/L_s) Im(λ_s* i_r)`.
- `tower_top_side_moment`, `tower_top_fa_moment`, `tower_top_*_force`: the rotor-nacelle assembly's
  loads on the tower top from its equilibrium (rotor loads, the rotor's yaw moment turned into roll by
  the shaft tilt, drivetrain roll reaction, weight with its offsets and the bent blades', inertia under
  the top's translation and rotation; [Tower-top loads](tower-top-loads.md)), as ElastoDyn's `YawBrMxp`, `YawBrMyp`,
  `YawBrFxp`, `YawBrFyp`, `YawBrFzp` (in the frame that turns with the top).
- `tower_base_fa_moment`, `tower_base_ss_moment`: as ElastoDyn's `TwrBsMyt`, `TwrBsMxt`.
"""


def _factor(scale: float) -> str:
    return "1" if scale == 1 else f"× {scale:g}"


def glossary_markdown() -> str:
    """The glossary page: a row per channel with its unit, meaning and OpenFAST (or short) name, unit, factor."""
    lines = [HEADER, "| channel | unit | meaning | OpenFAST name | OpenFAST unit | factor |", "|---" * 6 + "|"]
    for c in CHANNELS:
        if c.openfast:
            name, unit, factor = f"`{c.openfast}`", c.openfast_unit, _factor(c.openfast_scale)
        else:
            name, unit, factor = f"`{c.short}` †", c.unit, "1"
        cells = (f"`{c.name}`", c.unit, c.description, name, unit, factor)
        lines.append("| " + " | ".join(str(cell).replace("|", "\\|") for cell in cells) + " |")
    return "\n".join(lines) + "\n" + NOTES
