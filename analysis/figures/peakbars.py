"""Bar charts of the peak external force per case and direction (Figs. 7 and 9).

Bars: mean ± standard deviation over the windows of every seed. Significance marks (Student's
t-test, as the paper) are drawn for the comparisons the paper discusses: C vs CD and P vs PD (does
dither lower the force?), and PD against each other case.
"""

from __future__ import annotations

from collections.abc import Mapping

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from analysis import style

#: The comparisons marked on the figure, in drawing order.
COMPARISONS = [("C", "CD"), ("P", "PD"), ("NC", "PD"), ("C", "PD"), ("CD", "PD")]


def _pair(ttests: pd.DataFrame, direction: str, a: str, b: str) -> pd.Series | None:
    sel = ttests[(ttests["direction"] == direction)]
    row = sel[
        ((sel["case_a"] == a) & (sel["case_b"] == b))
        | ((sel["case_a"] == b) & (sel["case_b"] == a))
    ]
    return None if row.empty else row.iloc[0]


def draw(
    summary: pd.DataFrame,
    ttests: pd.DataFrame,
    png: str,
    pdf: str | None,
    title: str,
    stopped: Mapping[str, float] | None = None,
) -> None:
    """Bars from :func:`analysis.stats.summarize`, marks from :func:`analysis.stats.compare`; a
    case in ``stopped`` (case → when the lab's rule stopped its session, s) is hatched and says
    so: its bar is the windows recorded before the stop (docs/claims.md)."""
    stopped = stopped or {}
    style.use()
    directions = list(dict.fromkeys(summary["direction"]))
    cases = list(dict.fromkeys(summary["case"]))
    fig, axes = plt.subplots(
        1, len(directions), figsize=(3.4 * len(directions), 3.2), sharey=True, squeeze=False
    )
    top = float((summary["mean"] + summary["sd"]).max())
    for ax, direction in zip(axes[0], directions, strict=True):
        s = summary[summary["direction"] == direction].set_index("case").reindex(cases)
        x = np.arange(len(cases))
        bars = ax.bar(
            x,
            s["mean"],
            yerr=s["sd"],
            capsize=3,
            color=[style.CASE_COLORS.get(c, "k") for c in cases],
        )
        for xi, case in zip(x, cases, strict=True):
            if case in stopped:
                bars[xi].set_hatch("//")
                ax.text(
                    xi,
                    top * 0.02,
                    f"stopped {stopped[case]:.1f} s",
                    rotation=90,
                    ha="center",
                    va="bottom",
                    fontsize=6,
                )
        ax.set_xticks(x, cases)
        ax.set_title(f"direction {direction}")
        level = top * 1.05
        for a, b in COMPARISONS:
            if a not in cases or b not in cases:
                continue
            row = _pair(ttests, direction, a, b)
            if row is None:
                continue
            xa, xb = cases.index(a), cases.index(b)
            ax.plot([xa, xa, xb, xb], [level, level * 1.02, level * 1.02, level], "k", lw=0.6)
            ax.text(
                (xa + xb) / 2, level * 1.025, row["stars"], ha="center", va="bottom", fontsize=7
            )
            level *= 1.09
    axes[0, 0].set_ylabel("peak external force (N)")
    fig.suptitle(title)
    style.save(fig, png, pdf)


def from_tables(
    setup: str,
    title: str,
    summary_csv: str,
    ttests_csv: str,
    png: str,
    pdf: str | None = None,
    stopped: Mapping[str, float] | None = None,
) -> None:
    """Draw one setup's chart from the workflow's summary and t-test tables."""
    summary = pd.read_csv(summary_csv)
    ttests = pd.read_csv(ttests_csv)
    s, t = summary[summary["setup"] == setup], ttests[ttests["setup"] == setup]
    draw(s, t, png, pdf, title, stopped)
