"""JUnit XML for CI systems: one test case per envelope figure."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pandas as pd

from dlcrunner.results import FAILING_STATUSES


def write_junit(comparison: pd.DataFrame, path: Path, rtol: float, suite_name: str = "dlc load envelope") -> Path:
    """Write the envelope comparison as a JUnit report (failures for ``fail`` and ``missing``)."""
    failures = int(comparison["status"].isin(FAILING_STATUSES).sum())
    suite = ET.Element("testsuite", name=suite_name, tests=str(len(comparison)), failures=str(failures), errors="0")
    for row in comparison.itertuples(index=False):
        case = ET.SubElement(suite, "testcase", classname=f"{row.kind}.{row.channel}", name=row.key or row.channel)
        if row.status in FAILING_STATUSES:
            text = (
                f"{row.kind} {row.channel} [{row.unit}] {row.key}: baseline {row.baseline:.6g}, now {row.value:.6g}, "
                f"change {row.relative_change:+.2%} (tolerance ±{row.tolerance:.6g} {row.unit}: rtol {rtol:.2%} "
                "or the absolute floor)"
                if row.status == "fail"
                else f"{row.kind} {row.channel} {row.key}: in the baseline envelope but not computed now"
            )
            ET.SubElement(case, "failure", message=text).text = text
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    ET.ElementTree(suite).write(path, encoding="unicode", xml_declaration=True)
    return path
