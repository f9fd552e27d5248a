"""The proposed method against the field's compensators: mean ± sd of the peak force per case and
direction on both setups, PD first, each baseline marked with its Holm-corrected comparison with
PD (:mod:`analysis.studies.baselines`); a case whose session the lab's stop rule ended is hatched
and says when."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from analysis import style

#: A colour per baseline (the paper's cases keep theirs: analysis.style.CASE_COLORS).
BASELINE_COLORS = {"CV": "#bcbd22", "LuGre": "#e377c2", "DOB": "#393b79"}


def draw(summary: pd.DataFrame, comparisons: pd.DataFrame, png: str, pdf: str | None) -> None:
    """One row of panels per setup, one panel per direction."""
    style.use()
    setups = list(dict.fromkeys(summary["setup"]))
    width = max(summary.groupby("setup")["direction"].nunique())
    fig, axes = plt.subplots(
        len(setups), width, figsize=(2.6 * width, 2.9 * len(setups)), squeeze=False
    )
    for row, setup in zip(axes, setups, strict=True):
        s_setup = summary[summary["setup"] == setup]
        cases = list(dict.fromkeys(s_setup["case"]))
        directions = list(dict.fromkeys(s_setup["direction"]))
        top = float((s_setup["mean"] + s_setup["sd"].fillna(0)).max())
        for ax in row[len(directions) :]:
            ax.set_axis_off()  # a setup with fewer directions (A: ±x)
        for ax, direction in zip(row, directions, strict=False):
            s = s_setup[s_setup["direction"] == direction].set_index("case").reindex(cases)
            x = np.arange(len(cases))
            colors = [style.CASE_COLORS.get(c, BASELINE_COLORS.get(c, "k")) for c in cases]
            bars = ax.bar(x, s["mean"], yerr=s["sd"], capsize=3, color=colors)
            for bar, stop, n in zip(bars, s["stopped_s"], s["n"], strict=True):
                if stop == stop:
                    bar.set_hatch("//")
                    ax.text(
                        bar.get_x() + bar.get_width() / 2,
                        top * 0.02,
                        f"stopped {stop:.1f} s" + ("" if n else ", no window"),
                        ha="center",
                        va="bottom",
                        fontsize=6,
                        rotation=90,
                    )
            ax.set_xticks(x, cases, fontsize=7)
            ax.set_title(f"Setup {setup}, {direction}", fontsize=8)
            c = comparisons[
                (comparisons["setup"] == setup) & (comparisons["direction"] == direction)
            ]
            level = top * 1.05
            for r in c.to_dict("records"):
                if r["baseline"] not in cases or "PD" not in cases:
                    continue
                xa, xb = cases.index("PD"), cases.index(r["baseline"])
                mark = r["stars"] or r["outcome"]
                ax.plot([xa, xa, xb, xb], [level, level * 1.02, level * 1.02, level], "k", lw=0.6)
                ax.text((xa + xb) / 2, level * 1.025, mark, ha="center", va="bottom", fontsize=6)
                level *= 1.1
            ax.set_ylim(0, top * 1.45)
        row[0].set_ylabel("peak external force (N)")
    fig.suptitle("PD against the field's compensators (Student's t, Holm-corrected per setup)")
    style.save(fig, png, pdf)


def from_tables(summary_csv: str, comparisons_csv: str, png: str, pdf: str | None = None) -> None:
    """Draw the figure from the workflow's baselines tables."""
    summary = pd.read_csv(summary_csv)
    comparisons = pd.read_csv(comparisons_csv, keep_default_na=False, na_values=[""])
    comparisons["stars"] = comparisons["stars"].fillna("")
    draw(summary, comparisons, png, pdf)
