"""The Campbell section: harmonic margins (closed form), the figure per gearbox, and the smoke campaign's table."""

import numpy as np
import pandas as pd
import pytest

from dlcrunner.io.report import read_campaign_results
from dlcrunner.report.context import ReportContext
from dlcrunner.report.document import Figure, Table
from dlcrunner.report.sections.modes import campbell_section, closest_harmonic


def test_a_mode_crossing_3p_has_zero_margin_at_the_crossing():
    rpm = np.array([6.0, 8.0, 10.0, 12.0])  # 3P = 0.3, 0.4, 0.5, 0.6 Hz
    label, margin, wind, speed = closest_harmonic(np.full(4, 0.45), rpm, np.array([4.0, 6.0, 8.0, 10.0]))
    assert (label, margin, wind, speed) == ("3P", 0.0, 6.0, 8.0)


def test_the_margin_is_relative_to_the_harmonic():
    rpm = np.array([10.0, 12.0])  # 1P = 0.1667, 0.2 Hz; 3P = 0.5, 0.6 Hz; 6P = 1.0, 1.2 Hz
    label, margin, _, speed = closest_harmonic(np.array([0.8, 0.8]), rpm, np.array([8.0, 11.0]))
    assert label == "6P" and speed == 10.0
    assert margin == pytest.approx(0.2)


def test_one_figure_and_table_per_gearbox_and_the_reading_names_the_modes_near_a_harmonic(smoke_campaign):
    rows = []
    for gearbox in ("2dof", "4dof"):
        for v, rpm in ((6.0, 8.0), (8.0, 10.0), (10.0, 12.0)):
            rows.append((gearbox, v, rpm, "tower 1st fore-aft", 0.31))  # 3P = 0.4–0.6: 1P 0.133–0.2: far
            rows.append((gearbox, v, rpm, "blade 1st flap (collective)", 0.52))  # crosses 3P at 10 rpm
    frame = pd.DataFrame(rows, columns=["gearbox", "wind_speed", "rotor_speed", "mode", "frequency"])
    results = read_campaign_results(smoke_campaign)
    results.frames["campbell"] = frame
    section = campbell_section(ReportContext(results, 0.05))
    assert [type(b) for b in section.blocks] == [Figure, Table, Figure, Table]
    # near 3P on both drivetrains: named once
    assert section.reading.count("blade 1st flap (collective) near 3P") == 1
    assert "blade 1st flap (collective) near 3P (every drivetrain)" in section.reading
    assert "tower 1st fore-aft" not in section.reading
    tower = next(row for row in section.blocks[1].rows if row[0].text == "tower 1st fore-aft")
    assert tower[3].text == "3P" and "exceeds" not in tower[4].css_class  # 0.31 vs 0.4 Hz: 22.5 %
    assert tower[4].text == "22.5"


def test_the_smoke_campaign_carries_the_campbell_diagram_of_its_turbine(smoke_campaign):
    from dlcrunner.io.templates import load_turbine
    from dlcrunner.structure.system_modes import system_modes

    frame = read_campaign_results(smoke_campaign).frames["campbell"]
    assert set(frame["gearbox"]) == {"2dof"}
    rated = frame[frame["wind_speed"] == frame["wind_speed"].max()]
    omega = float(rated["rotor_speed"].iloc[0]) * np.pi / 30.0
    direct = {m.name: m.frequency for m in system_modes(load_turbine("windpact_1.5mw"), omega)}
    for row in rated.itertuples():
        assert row.frequency == pytest.approx(direct[row.mode], rel=1e-9)
    assert frame["wind_speed"].min() == load_turbine("windpact_1.5mw").control.cut_in_wind_speed


def test_a_turbine_without_a_campbell_diagram_gets_a_note(smoke_campaign):
    results = read_campaign_results(smoke_campaign)
    results.frames["campbell"] = results.frames["campbell"].iloc[0:0]
    section = campbell_section(ReportContext(results, 0.05))
    assert section.reading == "No Campbell diagram for this turbine."
