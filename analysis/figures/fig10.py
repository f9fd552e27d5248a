"""Fig. 10: one movement and its hold on Setup A for α_N, α_H and algFC2 (Sec. 6.2), with the
metrics over all movements (see :mod:`analysis.figures.sec6`)."""

from __future__ import annotations

from collections.abc import Sequence

from analysis.figures import sec6

TITLE = "Setup A: variable α, one movement and its hold (reproduces Fig. 10)"


def from_runs(
    logs: Sequence[str],
    summary_csv: str,
    movement: int,
    period_s: float,
    window_s: float,
    png: str,
    pdf: str,
) -> None:
    """Draw the figure from the Sec. 6 logs (one per case) and the Sec. 6 summary table."""
    sec6.from_runs("A", TITLE, logs, summary_csv, movement, period_s, window_s, png, pdf)
