"""PD against the field's compensators over the panel: each member's difference of mean peak
force, PD − baseline, per setup, baseline and direction, with the mean over the members with
windows of both and the Holm-corrected p of the signed-rank test that decides
(:func:`analysis.studies.panel.baselines.panel_comparisons`). Below zero: PD's peaks are the
smaller. A member one of whose two sessions the lab's stop rule ended is drawn as a cross; one
with no window of a case is not drawn (counted in the title; the test ranks it)."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from analysis import style
from analysis.figures.baselines import BASELINE_COLORS

#: The symmetric-log axis's linear range (N): differences of a few newtons stay readable beside
#: the baselines' stopped sessions of hundreds (chosen, because the paper's peaks are 5–30 N).
LINEAR_N = 10.0


def draw(members: pd.DataFrame, comparisons: pd.DataFrame, png: str, pdf: str | None) -> None:
    """One row of panels per setup, one panel per baseline, the directions along x."""
    style.use()
    setups = list(dict.fromkeys(comparisons["setup"]))
    baselines = list(dict.fromkeys(comparisons["baseline"]))
    fig, axes = plt.subplots(
        len(setups),
        len(baselines),
        figsize=(2.9 * len(baselines), 3.4 * len(setups)),
        squeeze=False,
        sharey=True,
        layout="constrained",
    )
    for row, setup in zip(axes, setups, strict=True):
        for ax, baseline in zip(row, baselines, strict=True):
            c = comparisons[(comparisons["setup"] == setup) & (comparisons["baseline"] == baseline)]
            m = members[(members["setup"] == setup) & (members["baseline"] == baseline)]
            m = m[m["lost"].fillna("") == ""]
            directions = list(c["direction"])
            for x, r in enumerate(c.to_dict("records")):
                d = m[m["direction"] == r["direction"]]
                diff = (d["mean_pd"] - d["mean_baseline"]).to_numpy(float)
                stopped = d["stopped"].fillna("").to_numpy(str) != ""
                ok = np.isfinite(diff)
                # a fixed spread along x, by member order: the same picture every run
                spread = x + np.linspace(-0.25, 0.25, len(diff)) if len(diff) > 1 else np.full(1, x)
                color = BASELINE_COLORS.get(baseline, "k")
                ax.scatter(spread[ok & ~stopped], diff[ok & ~stopped], s=7, color=color, alpha=0.7)
                ax.scatter(
                    spread[ok & stopped], diff[ok & stopped], s=14, color="k", marker="x", lw=0.7
                )
                ax.plot([x - 0.3, x + 0.3], [r["difference_n"]] * 2, color="k", lw=1.5)
                p = r["p_holm"]
                label = "–" if p != p else (f"p={p:.0e}" if p < 1e-3 else f"p={p:.2f}")
                ax.text(x, 1.02, label, transform=ax.get_xaxis_transform(), ha="center", fontsize=6)
            ax.axhline(0, color="0.5", lw=0.6)
            ax.set_yscale("symlog", linthresh=LINEAR_N)
            ax.set_xticks(range(len(directions)), directions, fontsize=7)
            missing = int((c["n_members"] - c["n_paired"]).max()) if len(c) else 0
            note = f"; {missing} without a window" if missing else ""
            ax.set_title(f"Setup {setup}: PD − {baseline}{note}", fontsize=8, pad=12)
        row[0].set_ylabel("PD − baseline, mean peak (N)")
    fig.suptitle(
        "PD against the field's compensators over the panel (signed-rank, stops ranked; Holm)"
    )
    style.save(fig, png, pdf)


def from_tables(members_csv: str, comparisons_csv: str, png: str, pdf: str | None = None) -> None:
    """Draw the figure from the panel's baselines tables."""
    members = pd.read_csv(members_csv, keep_default_na=False, na_values=[""])
    comparisons = pd.read_csv(comparisons_csv)
    draw(members, comparisons, png, pdf)
