"""Cost versus benefit per wind speed, end to end from job records to the report and the Markdown summary.

The runs are synthetic (no simulation): at both wind speeds inertial response lifts the nadir, but it raises
the event-window LSS-torque maximum at 7.5 m/s and lowers it at 15 m/s, so a figure pooled over the wind
speeds would hide one of the two.
"""

from types import SimpleNamespace

import numpy as np
import pandas as pd
import pytest
from report_test_helpers import sections_by_title

from dlcrunner.campaign.aggregate import campaign_frames
from dlcrunner.campaign.reduce import reduce_simulation
from dlcrunner.campaign.tables import read_table
from dlcrunner.campaign.worker import representative_window
from dlcrunner.channels import CHANNEL_NAMES, CHANNEL_UNITS
from dlcrunner.io.templates import load_turbine
from dlcrunner.report import build_report, render_markdown
from dlcrunner.report.context import ReportContext
from dlcrunner.report.data import CampaignResults, RepresentativeSeries
from dlcrunner.report.document import Figure
from dlcrunner.report.formatting import CHANNEL_LABELS, channel_label
from dlcrunner.report.representative import series_panel
from dlcrunner.report.sections.trade_off import trade_offs

TABLE = """dlc,wind_speed,seeds,duration,transient,event_time,event_size,controller,gearbox,analysis,probability
1.2-FS,7.5;15,1,100,5,60,0.08,baseline;inertial,2dof,ultimate,1/year
"""
PULSE = {("baseline", 7.5): 200.0, ("inertial", 7.5): 300.0, ("baseline", 15.0): 200.0, ("inertial", 15.0): 100.0}
"""Height of the LSS-torque pulse 1 s after the event [kNm] on 1000 kNm: +8.3 % at 7.5 m/s, −8.3 % at 15 m/s."""
DIP = {"baseline": 0.30, "inertial": 0.25}
"""Depth of the frequency dip [Hz]: inertial lifts the nadir by 50 mHz."""


def synthetic_run(controller, wind_speed, step=0.05):
    time = np.arange(0.0, 100.0 + step / 2, step)
    after = np.clip(time - 60.0, 0.0, None)
    ripple = np.sin(0.7 * time + wind_speed)  # the same turbulence for both controllers of a wind speed
    support = 1.0 if controller == "inertial" else 0.0
    channels = {name: np.zeros(time.size) for name in CHANNEL_NAMES}
    channels.update(
        time=time,
        lss_torque=1000.0 + np.clip(PULSE[controller, wind_speed] * (1 - np.abs(time - 61.0)), 0, None),
        grid_frequency=50.0 - DIP[controller] * after * np.exp(1.0 - after),  # nadir 1 s after the event
        plant_power=250.0 + 10.0 * ripple + support * np.interp(time, [60, 61, 62], [0.0, 8.0, 0.0]),
        power_electric=1000.0 + 40.0 * ripple + support * np.interp(time, [60, 61, 62, 70, 80], [0, 50, 0, -20, 0]),
        rotor_speed=15.0 + 0.1 * ripple - support * np.interp(time, [60, 65, 80], [0.0, 0.3, 0.0]),
    )
    return SimpleNamespace(channels=channels, units=CHANNEL_UNITS)


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    table = tmp_path_factory.mktemp("table") / "table.csv"
    table.write_text(TABLE)
    jobs = read_table(table)
    turbine = load_turbine("windpact_1.5mw")
    records = []
    for job in jobs:
        run = synthetic_run(job.case["controller"], job.case["wind_speed"])
        reduced = reduce_simulation(run, 5.0, 60.0, 0.08, dict(turbine.fatigue.wohler_exponents), 50.0)
        records.append({"job_id": job.job_id, "status": "done", "wall_time": 0.1, **reduced})
    frames = campaign_frames(jobs, records, turbine)
    kept = {}
    for job in jobs:
        channels = synthetic_run(job.case["controller"], job.case["wind_speed"]).channels
        window = representative_window(channels, 60.0, (-10.0, 40.0))
        kept[job.job_id] = RepresentativeSeries(job.job_id, pd.DataFrame(window), CHANNEL_UNITS)
    return CampaignResults("synthetic", frames, {"turbine": "windpact_1.5mw", "tables": [str(table)]}, kept)


def test_the_comparison_keeps_the_opposite_signs_of_the_two_wind_speeds(results):
    comparison = results.frames["comparison"]
    rows = comparison[(comparison["channel"] == "lss_torque") & (comparison["metric"] == "largest_max")]
    event = rows[rows["window"] == "event"].set_index("wind_speed")["relative_change"]
    assert event.loc[7.5] == pytest.approx(100.0 / 1200.0, rel=1e-3)
    assert event.loc[15.0] == pytest.approx(-100.0 / 1200.0, rel=1e-3)


def test_each_wind_speed_has_its_own_benefit_and_cost(results):
    trades = {trade.wind_speed: trade for trade in trade_offs(ReportContext(results, 0.05))}
    assert sorted(trades) == [7.5, 15.0]
    kpi = results.frames["kpi"].set_index("job_id")
    for trade in trades.values():
        (job,) = [job for job in results.jobs.to_dict("records") if job["controller"] == "inertial"
                  and job["wind_speed"] == trade.wind_speed]  # fmt: skip
        nadir_time = kpi.loc[job["job_id"], "nadir_time"]  # 1 s, refined by a parabola to within a few ms
        assert nadir_time == pytest.approx(1.0, abs=5e-3)
        assert trade.n_pairs == 1 and trade.variant.controller == "inertial"
        assert trade.benefit["delta_nadir"] == pytest.approx(0.05, rel=1e-6)
        # 500 ms RoCoF of the dip d τ e^{1−τ}: (d · 0.5 e^{0.5}) / 0.5 = d e^{0.5}; lifted by 0.05 e^{0.5} Hz/s
        assert trade.benefit["delta_rocof_500ms"] == pytest.approx(0.05 * np.exp(0.5), rel=1e-6)
        # the plant's extra power is a triangle of 8 MW over 2 s: until the nadir, 8 − 4 (2 − t_n)² MW s past its top
        expected = 4.0 * nadir_time**2 if nadir_time <= 1.0 else 8.0 - 4.0 * (2.0 - nadir_time) ** 2
        assert trade.benefit["extra_energy"] == pytest.approx(expected / 3.6, rel=1e-4)
        assert trade.benefit["net_extra_energy"] == pytest.approx(8.0 / 3.6, rel=1e-3)
        assert trade.benefit["rotor_speed_dip"] == pytest.approx(-0.3, rel=1e-5)
    assert trades[7.5].cost["event_max"] == pytest.approx(1.0 / 12.0, rel=1e-3)
    assert trades[15.0].cost["event_max"] == pytest.approx(-1.0 / 12.0, rel=1e-3)


def test_the_report_and_the_summary_show_both_wind_speeds(results):
    report = build_report(results)
    section = sections_by_title(report)["Cost versus benefit"]
    assert sum(isinstance(block, Figure) for block in section.blocks) == 2  # nadir and energy, panels per speed
    assert "at 7.5 m/s" in section.reading and "at 15 m/s" in section.reading
    markdown = render_markdown(report.summary)
    assert "### Cost versus benefit per wind speed" in markdown
    table = markdown.split("### Cost versus benefit per wind speed")[1].split("###")[0]
    lines = [line for line in table.splitlines() if line.startswith("| 7.5 ") or line.startswith("| 15 ")]
    assert len(lines) == 2
    assert "**+8.3 %**" in lines[0] and "-8.3 %" in lines[1] and "+50" in lines[0] and "+50" in lines[1]
    headline = markdown.split("### Frequency support per controller")[1].split("###")[0]
    assert len([line for line in headline.splitlines() if line.startswith("| inertial |")]) == 2  # per speed


def test_the_zoomed_nadir_panel_shows_only_its_window(results):
    context = ReportContext(results, 0.05)
    panel = series_panel(context, context.event_jobs, "grid_frequency", "zoom", (-1.0, 10.0))
    assert len(panel.lines) == 4 and not panel.missing
    for line in panel.lines:
        assert (line.x[0], line.x[-1]) == (pytest.approx(-1.0), pytest.approx(10.0))
        assert line.y.min() == pytest.approx(50.0 - DIP[line.controller], abs=1e-12)  # the nadir is in the zoom
    captions = [block.caption for block in sections_by_title(build_report(results))["Frequency support"].blocks
                if isinstance(block, Figure)]  # fmt: skip
    assert len(captions) == 2 and "nadir zoomed, -1…10 s after the event" in captions[1]


def test_the_event_figure_has_speeds_and_powers_beside_the_torques(results):
    section = sections_by_title(build_report(results))["Time series around the event"]
    (caption,) = [block.caption for block in section.blocks if isinstance(block, Figure)][:1]
    for name in ("generator torque (HSS)", "LSS torque", "rotor speed", "electrical power", "plant power", "pitch"):
        assert name in caption
    assert "every gearbox model on the same axes" in caption


def test_axis_labels_come_from_the_glossary():
    assert channel_label("lss_torque", "kNm") == "LSS torque [kNm]"
    assert channel_label("grid_frequency") == "grid frequency [Hz]"
    assert set(CHANNEL_NAMES) <= set(CHANNEL_LABELS)
