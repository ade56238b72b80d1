"""The IEA-3.4-130-RWT from its windIO 2.0 file against the bundled iea_3.4mw (imported from its OpenFAST deck).

The windIO file (tests/data/windio/, provenance in tests/data/PROVENANCE.md) gives the rotor, the
blade shape, the airfoil polars, the tower's diameter, wall and steel, the drivetrain ratio and the
control set points; the blade lay-up has no beam properties and no hub or nacelle masses, so those
come from --structure-from iea_3.4mw. Two routes to the same turbine: the windIO rotor's polars are
blended by thickness here, the deck's by WISDEM; the torque law is designed here from the BEM and the
file's TSR, the deck's by ROSCO from CCBlade; the tower's mass and stiffness are computed here from
the tube, the deck's by WISDEM.

Tolerances (the measured differences): steady rotor speed within 1.2 % (region 2 +0.40 %: k from
dlcrunner's coned C_P of the prebent blade at the file's tsr 8.02, 2.1683 against the bundled 2.2045 at
the table's 8.006; region 3 +1.16 %: maxTS / R = 11.77 rpm against PC_RefSpd 11.63 rpm; region 1.5 both
held at 6.9 rpm by the PI), electrical power within 0.75 % (-0.73 % at 3 m/s) and thrust within 0.5 %
outside the rated knee (9.8 to 10.4 m/s, where the two rated speeds put the knee at different wind
speeds), pitch above rated within 0.27 deg (-0.02 to -0.25 deg, both blades prebent: reference_axis.x
here, BlCrvAC there, within 0.07 m of each other);
parked modes within 1 % for the first tower and every blade and drivetrain mode, 2 % for the second
tower modes (the tube against WISDEM's tower beam above 80 % of the height).
"""

import math
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from dlcrunner.cli import main
from dlcrunner.control.operating_curve import steady_point
from dlcrunner.errors import InputError
from dlcrunner.io.templates import load_turbine
from dlcrunner.io.turbine_import import import_turbine
from dlcrunner.structure.system_modes import system_modes

WINDIO = Path(__file__).parents[2] / "data" / "windio" / "IEA-3p4-130-RWT.yaml"
WIND_SPEEDS = [3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 9.5, 11.0, 12.0, 14.0, 16.0, 18.0, 20.0]


@pytest.fixture(scope="module")
def pair():
    return load_turbine("iea_3.4mw"), import_turbine(WINDIO, structure_from="iea_3.4mw").turbine


def test_what_the_file_gives(pair):
    deck, windio = pair
    assert windio.rotor.tip_radius == pytest.approx(129.82183952 / 2)  # assembly.rotor_diameter
    assert windio.rotor.tip_radius == pytest.approx(deck.rotor.tip_radius, rel=1e-4)
    assert windio.rotor.precone == deck.rotor.precone == -3.0
    assert windio.rotor.shaft_tilt == pytest.approx(deck.rotor.shaft_tilt, abs=1e-9)
    assert windio.control.max_pitch_rate == pytest.approx(deck.control.max_pitch_rate, rel=1e-4)
    assert windio.control.max_torque_rate == pytest.approx(deck.control.max_torque_rate, rel=1e-9)
    assert windio.generator.rated_power == deck.generator.rated_power == 3.37e6
    assert len(windio.airfoils) == 30 and len(windio.blade.span) == 30
    # the prebend, components.blade.reference_axis.x, against the deck's BlCrvAC: 2.5 m upwind at the tip
    assert windio.blade.precurve[-1] == deck.blade.precurve[-1] == -2.5
    span = np.array(windio.blade.span) / windio.blade.span[-1]
    deck_curve = np.interp(span, np.array(deck.blade.span) / deck.blade.span[-1], deck.blade.precurve)
    np.testing.assert_allclose(windio.blade.precurve, deck_curve, atol=0.07)  # 0.06 m at 10 % span


def test_tower_mass_and_stiffness_from_the_tube(pair):
    deck, windio = pair
    assert windio.tower.height == deck.tower.height == 108.0
    assert windio.tower.mass == pytest.approx(deck.tower.mass, rel=0.005)  # 620 438 vs 617 783 kg
    # WISDEM's deck holds the wall piecewise constant over each section, the import interpolates it
    # linearly between the grid points: pointwise they differ up to 9 %, their integrals do not
    x = np.linspace(0.0, 1.0, 2001)
    for key in ("mass_density", "fore_aft_stiffness"):
        ours = np.trapezoid(np.interp(x, windio.tower.station_fraction, getattr(windio.tower, key)), x)
        theirs = np.trapezoid(np.interp(x, deck.tower.station_fraction, getattr(deck.tower, key)), x)
        assert ours == pytest.approx(theirs, rel=0.005)  # +0.42 % mass, +0.18 % stiffness
    # the base by hand: D = 5.99 m, t = 0.05697 m, steel rho 8500 kg/m^3 x 1.07, E = 210 GPa
    inner = 5.99 - 2 * 0.05697
    assert windio.tower.mass_density[0] == pytest.approx(1.07 * 8500 * math.pi / 4 * (5.99**2 - inner**2))
    assert windio.tower.fore_aft_stiffness[0] == pytest.approx(210e9 * math.pi / 64 * (5.99**4 - inner**4))


def test_steady_curve_against_the_deck_import(pair):
    deck, windio = pair
    for wind_speed in WIND_SPEEDS:
        p, q = steady_point(deck, wind_speed), steady_point(windio, wind_speed)
        assert q.region == p.region
        assert q.rotor_speed == pytest.approx(p.rotor_speed, rel=0.012)
        power = q.aero_power * windio.generator.efficiency, p.aero_power * deck.generator.efficiency
        assert power[0] == pytest.approx(power[1], rel=0.0075)
        assert q.thrust == pytest.approx(p.thrust, rel=0.005)
        if p.region == "3":
            assert math.degrees(q.pitch) == pytest.approx(math.degrees(p.pitch), abs=0.27)


def test_parked_modes_against_the_deck_import(pair):
    deck, windio = pair
    ours, theirs = system_modes(windio, 0.0), system_modes(deck, 0.0)
    assert [m.name for m in ours] == [m.name for m in theirs]
    for a, b in zip(ours, theirs, strict=True):
        tolerance = 0.02 if "tower 2nd" in a.name else 0.01
        assert a.frequency == pytest.approx(b.frequency, rel=tolerance), a.name


def test_without_structure_the_import_names_the_missing_key():
    with pytest.raises(InputError) as error:
        import_turbine(WINDIO)
    assert "components.blade.structure.elastic_properties" in str(error.value)
    assert "--structure-from" in str(error.value)


def bad_copy(tmp_path, old, new):
    text = WINDIO.read_text(encoding="utf-8")
    assert old in text
    path = tmp_path / "bad.yaml"
    path.write_text(text.replace(old, new, 1), encoding="utf-8")
    return path


@pytest.mark.parametrize(
    ("old", "new", "key", "text"),
    [
        ("windIO_version: '2.0'", "windIO_version: '1.0'", "windIO_version", "'1.0'"),
        ("    hub_height: 110.0", "    hub_height: -110.0", "assembly.hub_height", "-110.0"),
        ("    number_of_blades: 3", "    number_of_blades: three", "assembly.number_of_blades", "three"),
        ("        maxTS: 80.0", "        maxTS_: 80.0", "control.supervisory.maxTS", "missing"),
        ("        maxTS: 80.0", "        maxTS: -80.0", "control.supervisory.maxTS", "-80.0: must be within [1, 200]"),
        ("                  material: steel", "                  material: unobtainium", "materials.unobtainium.rho",
         "missing"),
    ],
)  # fmt: skip
def test_bad_file_is_one_line_naming_the_key(tmp_path, old, new, key, text):
    path = bad_copy(tmp_path, old, new)
    result = CliRunner().invoke(main, ["turbine", "import", str(path), "-o", str(tmp_path / "t.toml"),
                                       "--structure-from", "iea_3.4mw"])  # fmt: skip
    assert result.exit_code == 2
    message = result.output.strip().splitlines()
    assert len(message) == 1 and key in message[0] and text in message[0], result.output
    assert "Traceback" not in result.output and not (tmp_path / "t.toml").exists()


def test_cli_writes_a_template_that_loads(tmp_path):
    output = tmp_path / "iea_windio.toml"
    result = CliRunner().invoke(main, ["turbine", "import", str(WINDIO), "-o", str(output),
                                       "--structure-from", "iea_3.4mw"])  # fmt: skip
    assert result.exit_code == 0, result.output
    assert "not in the windIO file, from iea_3.4mw.toml" in result.output
    turbine = load_turbine(str(output))
    assert "windIO file IEA-3p4-130-RWT.yaml" in turbine.meta.provenance


def test_another_gear_ratio_rescales_the_stages_and_the_pole_pairs(tmp_path):
    """A windIO gear ratio unlike the structure template's: its stages are re-split, the pole pairs follow the rule."""
    path = bad_copy(tmp_path, "gear_ratio: 97", "gear_ratio: 50")
    turbine = import_turbine(path, structure_from="iea_3.4mw").turbine
    assert math.prod(turbine.drivetrain.stage_ratios) == pytest.approx(50.0, rel=1e-12)
    rated_rpm = turbine.control.rated_generator_speed
    assert rated_rpm == pytest.approx(80.0 / turbine.rotor.tip_radius * 50.0 * 30.0 / math.pi)
    assert turbine.generator.pole_pairs == round(60.0 * turbine.grid.f0 * 1.2 / rated_rpm)  # 5 at 589 rpm
