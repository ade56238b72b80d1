"""Load envelopes: frozen from a campaign's extremes and lifetime DELs, compared figure by figure."""

import math

import numpy as np
import pandas as pd
import pytest

from dlcrunner.post.envelope import ENVELOPE_COLUMNS, campaign_envelope, check_failed, compare_envelopes


def envelope(*rows):
    return pd.DataFrame([dict(zip(ENVELOPE_COLUMNS, row, strict=True)) for row in rows], columns=ENVELOPE_COLUMNS)


def test_the_group_key_is_every_column_that_is_not_a_figure():
    extremes = pd.DataFrame(
        {
            "channel": ["lss_torque"],
            "unit": ["kNm"],
            "dlc": ["1.2"],
            "wind_speed": [7.5],
            "controller": ["inertial"],
            "psf": [1.35],
            "n_seeds": [2],
            "design_max": [1200.0],
            "design_min": [-10.0],
        }
    )
    lifetime = pd.DataFrame(
        {"channel": ["lss_torque", "thrust"], "unit": ["kNm", "kN"], "m": [4.0, 3.0], "lifetime_del": [300.0, np.nan]}
    )
    table = campaign_envelope(extremes, lifetime)
    assert list(table.columns) == ENVELOPE_COLUMNS
    assert table["kind"].tolist() == ["extreme_max", "extreme_min", "lifetime_del"]  # the NaN lifetime is left out
    assert table["key"].tolist() == ["dlc=1.2|wind_speed=7.5|controller=inertial"] * 2 + ["m=4"]
    assert table["value"].tolist() == [1200.0, -10.0, 300.0]


def test_each_figure_passes_fails_or_is_missing_or_new():
    baseline = envelope(
        ("extreme_max", "lss_torque", "a", "kNm", 100.0),
        ("extreme_max", "lss_torque", "b", "kNm", 100.0),
        ("extreme_min", "lss_torque", "a", "kNm", -50.0),
        ("lifetime_del", "lss_torque", "m=4", "kNm", 0.0),
    )
    current = envelope(
        ("extreme_max", "lss_torque", "a", "kNm", 101.0),  # +1 %: within 2 %
        ("extreme_min", "lss_torque", "a", "kNm", -53.0),  # −6 % of |−50|: outside
        ("lifetime_del", "lss_torque", "m=4", "kNm", 0.0),  # zero and unchanged: passes
        ("extreme_max", "thrust", "a", "kN", 400.0),  # not in the baseline
    )
    comparison = compare_envelopes(current, baseline, rtol=0.02)
    status = {(row.kind, row.channel, row.key): row.status for row in comparison.itertuples()}
    assert status == {
        ("extreme_max", "lss_torque", "a"): "pass",
        ("extreme_max", "lss_torque", "b"): "missing",
        ("extreme_min", "lss_torque", "a"): "fail",
        ("lifetime_del", "lss_torque", "m=4"): "pass",
        ("extreme_max", "thrust", "a"): "new",
    }
    change = {(row.kind, row.key): row.relative_change for row in comparison.itertuples() if row.channel != "thrust"}
    assert change[("extreme_max", "a")] == pytest.approx(0.01) and change[("extreme_min", "a")] == pytest.approx(-0.06)
    assert change[("lifetime_del", "m=4")] == 0.0
    # worst first: the figures without a change (missing, new) before the largest change
    assert set(comparison["status"].iloc[:2]) == {"missing", "new"} and comparison["status"].iloc[2] == "fail"
    assert check_failed(comparison)


def test_a_zero_baseline_that_moves_fails_and_only_pass_and_new_do_not_fail_the_check():
    baseline = envelope(("lifetime_del", "gen_torque", "m=4", "kNm", 0.0))
    moved = compare_envelopes(envelope(("lifetime_del", "gen_torque", "m=4", "kNm", 1e-3)), baseline, rtol=0.02)
    assert moved["status"].tolist() == ["fail"] and math.isinf(moved["relative_change"].iloc[0])
    passing = envelope(("lifetime_del", "gen_torque", "m=4", "kNm", 0.0), ("extreme_max", "thrust", "a", "kN", 1.0))
    assert not check_failed(compare_envelopes(passing, baseline, rtol=0.02))


def test_a_figure_near_zero_is_held_to_an_absolute_floor():
    baseline = envelope(
        ("extreme_max", "support_torque", "a", "kNm", 30.0),
        ("extreme_min", "support_torque", "a", "kNm", -0.069),
        ("extreme_max", "lss_torque", "a", "kNm", 1000.0),
    )
    current = envelope(
        ("extreme_max", "support_torque", "a", "kNm", 30.0),
        ("extreme_min", "support_torque", "a", "kNm", -0.048),  # −31 % of a figure near zero
        ("extreme_max", "lss_torque", "a", "kNm", 1030.0),  # +3 %
    )

    def status(**tolerances):
        comparison = compare_envelopes(current, baseline, rtol=0.02, **tolerances)
        return {(row.kind, row.channel): (row.status, row.tolerance) for row in comparison.itertuples()}

    assert status()[("extreme_min", "support_torque")] == ("fail", pytest.approx(0.02 * 0.069))
    # 1 % of the channel's largest |extreme| (30 kNm, its maximum): 0.3 kNm > |−0.048 + 0.069| = 0.021 kNm
    floored = status(floor=0.01)
    assert floored[("extreme_min", "support_torque")] == ("pass", pytest.approx(0.3))
    # the floor of the large figure (10 kNm) stays below its relative tolerance (20 kNm): +30 kNm still fails
    assert floored[("extreme_max", "lss_torque")] == ("fail", pytest.approx(20.0))
    # a channel's own absolute floor replaces the share
    strict = status(floor=0.01, atol={"support_torque": 0.01})
    assert strict[("extreme_min", "support_torque")] == ("fail", pytest.approx(0.01))


def test_an_empty_baseline_fails_even_when_the_campaign_has_figures():
    current = envelope(("extreme_max", "lss_torque", "a", "kNm", 100.0))
    comparison = compare_envelopes(current, envelope(), rtol=0.02)
    assert set(comparison["status"]) == {"new"}
    assert check_failed(comparison)
    assert check_failed(compare_envelopes(envelope(), envelope(), rtol=0.02))
