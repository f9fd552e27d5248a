"""The Sec. 6.2 tables: per-movement metrics pooled, their summary, and t-tests of the peaks."""

from __future__ import annotations

from collections.abc import Sequence

import pandas as pd

from analysis.stats import compare
from sims.files import write_csv

__all__ = ["make_sec6_tables", "summarize_sec6"]


def summarize_sec6(metrics: pd.DataFrame) -> pd.DataFrame:
    """Per setup and case, both directions pooled: mean and sd of the peak force, hold travel and
    hold velocity RMS; how many holds came to rest (encoder and end-effector definitions) and the
    median time to rest among those that did."""
    rows = []
    for (setup, case), g in metrics.groupby(["setup", "case"], sort=False):
        row = {"setup": setup, "case": case, "n": len(g)}
        for col in ("peak_force_n", "hold_travel_m", "hold_velocity_rms_m_per_s"):
            row[f"{col}_mean"] = g[col].mean()
            row[f"{col}_sd"] = g[col].std(ddof=1)
        for col, name in (("time_to_rest_s", "encoder"), ("time_to_rest_ee_s", "end_effector")):
            rested = g[col].dropna()
            row[f"at_rest_{name}"] = len(rested)
            row[f"time_to_rest_{name}_median_s"] = rested.median() if len(rested) else float("nan")
        rows.append(row)
    return pd.DataFrame(rows)


def make_sec6_tables(
    metric_csvs: Sequence[str], metrics_out: str, summary_out: str, ttests_out: str
) -> None:
    """Pool per-run metric tables; write them, their summary and the peak t-tests (both
    directions pooled, as the movements alternate)."""
    metrics = pd.concat([pd.read_csv(p) for p in metric_csvs], ignore_index=True)
    write_csv(metrics, metrics_out, index=False)
    write_csv(summarize_sec6(metrics), summary_out, index=False, float_format="%.6g")
    ttests = compare(metrics.assign(direction="both"))
    write_csv(ttests, ttests_out, index=False, float_format="%.6g")
