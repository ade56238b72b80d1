"""``dlc report``: a self-contained HTML report of a campaign and a Markdown summary for CI.

:func:`build_report` computes the sections from the campaign tables (:mod:`.build`, from a
:mod:`.context` shared by the section modules of :mod:`.sections`), :func:`render_html` and
:func:`render_markdown` turn them into text; reading OUTDIR and writing the files is
:mod:`dlcrunner.io.report`'s job.
"""

from dlcrunner.report.build import build_report
from dlcrunner.report.html import render_html
from dlcrunner.report.markdown import CHARACTER_LIMIT, render_markdown

__all__ = ["CHARACTER_LIMIT", "build_report", "render_html", "render_markdown"]
