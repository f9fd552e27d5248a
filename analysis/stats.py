"""Statistics of the peak tables (Sec. 5): per case and direction, and t-tests between cases.

- **summary**: mean, sample standard deviation (ddof = 1) and n of the peak force per setup, case
  and direction (all seeds pooled: a window is a sample).
- **t-tests**: between every pair of cases in each direction, Student's t-test with equal variances
  as the paper (``scipy.stats.ttest_ind``); beside it Welch's p (unequal variances) and Cohen's d
  with the pooled standard deviation, d = (mean_a − mean_b) / s_pooled.
- **stars**, as the paper's figures: ``***`` p < 0.001, ``**`` p < 0.01, ``*`` p < 0.05, ``ns``.
"""

from __future__ import annotations

from itertools import combinations

import numpy as np
import pandas as pd
from scipy import stats

__all__ = ["compare", "stars", "summarize"]


def stars(p: float) -> str:
    """The paper's significance mark of a p-value."""
    if p < 0.001:
        return "***"
    if p < 0.01:
        return "**"
    if p < 0.05:
        return "*"
    return "ns"


def summarize(peaks: pd.DataFrame, value: str = "peak_force_n") -> pd.DataFrame:
    """Mean, standard deviation and n of ``value`` per setup, case and direction."""
    g = peaks.groupby(["setup", "case", "direction"], sort=False)[value]
    out = g.agg(mean="mean", sd=lambda x: x.std(ddof=1), n="count").reset_index()
    return out


def compare(peaks: pd.DataFrame, value: str = "peak_force_n") -> pd.DataFrame:
    """Student's and Welch's t-tests and Cohen's d between every pair of cases, per direction."""
    rows = []
    cases = list(dict.fromkeys(peaks["case"]))
    for (setup, direction), group in peaks.groupby(["setup", "direction"], sort=False):
        for a, b in combinations(cases, 2):
            xa = group.loc[group["case"] == a, value].to_numpy()
            xb = group.loc[group["case"] == b, value].to_numpy()
            if len(xa) < 2 or len(xb) < 2:
                continue
            student = stats.ttest_ind(xa, xb, equal_var=True)
            welch = stats.ttest_ind(xa, xb, equal_var=False)
            na, nb = len(xa), len(xb)
            pooled = np.sqrt(
                ((na - 1) * xa.var(ddof=1) + (nb - 1) * xb.var(ddof=1)) / (na + nb - 2)
            )
            d = (xa.mean() - xb.mean()) / pooled if pooled > 0 else np.nan
            rows.append(
                {
                    "setup": setup,
                    "direction": direction,
                    "case_a": a,
                    "case_b": b,
                    "mean_a": xa.mean(),
                    "mean_b": xb.mean(),
                    "t": student.statistic,
                    "p_student": student.pvalue,
                    "p_welch": welch.pvalue,
                    "cohen_d": d,
                    "stars": stars(student.pvalue),
                }
            )
    return pd.DataFrame(rows)
