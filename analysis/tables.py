"""The workflow's tables: pooled peaks, their summary, the t-tests and the tracking, as CSV."""

from __future__ import annotations

from collections.abc import Sequence

import pandas as pd

from analysis.stats import compare, summarize
from sims.files import write_csv

__all__ = ["TRACKING", "make_tables"]

#: The tracking metrics of analysis.peaks, summarised in the tracking table.
TRACKING = ["peak_velocity_m_per_s", "end_error_m", "overshoot_m"]


def make_tables(
    peak_csvs: Sequence[str], peaks_out: str, summary_out: str, ttests_out: str, tracking_out: str
) -> None:
    """Pool per-run peak tables; write the pooled table, the force summary, the t-tests and the
    tracking summary (mean and sd of each tracking metric per case and direction)."""
    peaks = pd.concat([pd.read_csv(p) for p in peak_csvs], ignore_index=True)
    write_csv(peaks, peaks_out, index=False)
    write_csv(summarize(peaks), summary_out, index=False, float_format="%.6g")
    write_csv(compare(peaks), ttests_out, index=False, float_format="%.6g")
    keys = ["setup", "case", "direction"]
    tracking = summarize(peaks, TRACKING[0])[[*keys, "n"]]
    for metric in TRACKING:
        s = summarize(peaks, metric).rename(
            columns={"mean": f"{metric}_mean", "sd": f"{metric}_sd"}
        )
        tracking = tracking.merge(s.drop(columns="n"), on=keys)
    write_csv(tracking, tracking_out, index=False, float_format="%.6g")
