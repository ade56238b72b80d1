"""No percentage above 1 000 % in any table or in the report: near-zero baselines get absolute changes.

The campaign takes the demo's and the study's kinds of rows, short: the support controllers at 7.5 and
15 m/s on the rigid and the 4-DOF drivetrain (the rigid shaft at 15 m/s has a near-zero DEL, the 4-DOF
gearbox modes sit hundreds of times above 6P) and normal production for a lifetime.
"""

import math
import re

import numpy as np
import pandas as pd
import pytest
from report_test_helpers import TABLE_HEADER, dlc

TABLE = f"""{TABLE_HEADER}
1.2-FS,7.5;15,1,40,5,15,0.08,baseline;inertial;droop,rigid;4dof,ultimate,1/year
1.2,8;16,1,40,5,15,0,baseline;inertial,rigid;4dof,fatigue,1.0
"""
LIMIT = 1000.0  # [%]
PERCENT = re.compile(r"([+−-]?\d+(?:\.\d+)?)\s?%")


@pytest.fixture(scope="module")
def outputs(tmp_path_factory):
    folder = tmp_path_factory.mktemp("runaway")
    (folder / "table.csv").write_text(TABLE)
    code, output = dlc("run", folder / "table.csv", "-o", folder / "out", "-j", 2)
    assert code == 0, output
    html, markdown = folder / "report.html", folder / "summary.md"
    code, output = dlc("report", folder / "out", "-o", html, "--markdown", markdown)
    assert code == 0, output
    return folder / "out", html.read_text(encoding="utf-8"), markdown.read_text(encoding="utf-8")


def percentages(text: str) -> list[float]:
    values = []
    for match in PERCENT.finditer(re.sub(r"<[^>]+>", " ", text)):
        number = match.group(1).replace("−", "-")
        try:
            values.append(float(number))
        except ValueError:
            continue
    return values


def test_no_relative_column_of_the_tables_exceeds_ten(outputs):
    out, _, _ = outputs
    comparison = pd.read_parquet(out / "comparison.parquet")
    relative = ["relative_change", "paired_mean_change", "paired_ci_low", "paired_ci_high", "paired_p90_change"]
    values = comparison[relative].to_numpy(float)
    assert np.nanmax(np.abs(values)) <= LIMIT / 100.0
    # the near-zero figures are still there, as absolute changes in the channel's unit
    below = comparison[comparison["baseline"].abs() < comparison["near_zero_floor"]]
    assert len(below) and below["relative_change"].isna().all() and below["absolute_change"].notna().all()
    loads = pd.read_parquet(out / "paired_loads.parquet")
    assert np.nanmax(np.abs(loads["relative_peak_increment"].to_numpy(float))) <= LIMIT / 100.0


@pytest.mark.parametrize("which", ["html", "markdown"])
def test_no_percentage_in_the_report_exceeds_1000(outputs, which):
    _, html, markdown = outputs
    values = percentages(html if which == "html" else markdown)
    assert values, "the report quotes no percentage at all"
    assert max(abs(v) for v in values if math.isfinite(v)) <= LIMIT, sorted(values, key=abs)[-5:]


def test_with_normal_production_the_report_says_how_the_lifetime_is_composed(outputs):
    _, html, _ = outputs
    assert "Lifetime DELs over 20 years: the normal-production jobs weighted by the wind distribution" in html
    assert "plus N events a year of each event group" in html
    assert "Per-event DEL increments" not in html
