"""The design levers of a campaign: template keys the support settings vary alone."""

from dlcrunner.report.context import TradeOff, Variant
from dlcrunner.report.sections.levers import lever_keys

FILTER, INERTIA = "control.inertial.T_filter", "control.inertial.H_wt"


def trade(*settings):
    variant = Variant("inertial", "2dof", tuple(sorted(settings)))
    return TradeOff(("1.2-FS", 0.08), 7.5, variant, 6, {"delta_nadir": 0.02}, {"pulse": 30.0}, {})


def test_a_key_set_alone_to_two_values_is_a_lever():
    trades = [trade(), trade((FILTER, 0.1)), trade((FILTER, 0.5)), trade((INERTIA, 5.4), (FILTER, 0.1))]
    # H_wt is set only together with T_filter: a combination, not a lever
    assert lever_keys(trades) == [FILTER]


def test_one_value_is_no_lever():
    assert lever_keys([trade(), trade((INERTIA, 7.2))]) == []


def test_the_report_draws_a_lever_the_table_varies(tmp_path):
    from report_test_helpers import TABLE_HEADER, dlc

    table = tmp_path / "lever.csv"
    table.write_text(
        f"{TABLE_HEADER},{FILTER}\n"
        "1.2-FS,7.5,1,40,5,15,0.08,baseline,2dof,ultimate,1/year,\n"
        "1.2-FS,7.5,1,40,5,15,0.08,inertial,2dof,ultimate,1/year,0.1;0.5\n"
    )
    code, output = dlc("run", table, "-o", tmp_path / "out", "-j", 2)
    assert code == 0, output
    code, output = dlc("report", tmp_path / "out", "-o", tmp_path / "r.html")
    assert code == 0, output
    html = (tmp_path / "r.html").read_text(encoding="utf-8")
    assert f"The lever T_filter ({FILTER})" in html
