"""Fig. 9: mean ± standard deviation of the peak external force in each of the four directions per
case, Setup B, with Student's t-test marks (see :mod:`analysis.figures.peakbars`)."""

from __future__ import annotations

from collections.abc import Mapping

from analysis.figures import peakbars

TITLE = "Setup B: peak external force (reproduces Fig. 9)"


def from_tables(
    summary_csv: str,
    ttests_csv: str,
    png: str,
    pdf: str | None = None,
    stopped: Mapping[str, float] | None = None,
) -> None:
    """Draw the figure from the workflow's summary and t-test tables; ``stopped``: case → when
    the lab's rule stopped its session (s)."""
    peakbars.from_tables("B", TITLE, summary_csv, ttests_csv, png, pdf, stopped)
