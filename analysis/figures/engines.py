"""The engines figure, from ``results/tables/engines.csv`` and ``engines_peaks.csv``
(:mod:`analysis.studies.engines`): mean peaks on one engine against the other, and each claim's
verdict on each engine and seed."""

from __future__ import annotations

import pandas as pd

from analysis import style
from analysis.figures.realism import CELLS

#: Marker of each setup and experiment in the scatter.
MARKERS = {("A", "sec5"): "o", ("B", "sec5"): "s", ("A", "sec6"): "^", ("B", "sec6"): "D"}


def _scatter(ax, peaks: pd.DataFrame, first: str, second: str) -> None:
    for (setup, experiment), rows in peaks.groupby(["setup", "experiment"], sort=True):
        x, y = rows[f"{first}_mean_n"], rows[f"{second}_mean_n"]
        ax.errorbar(
            x,
            y,
            xerr=x * rows[f"{first}_seed_sd_pct"] / 100,
            yerr=y * rows[f"{second}_seed_sd_pct"] / 100,
            fmt=MARKERS.get((setup, experiment), "o"),
            markersize=4,
            linewidth=0.8,
            label=f"Setup {setup}, {'Sec. 5' if experiment == 'sec5' else 'Sec. 6.2'}",
        )
    # name the points the engines move beyond both seed spreads, significantly
    spread = peaks[[f"{first}_seed_sd_pct", f"{second}_seed_sd_pct"]].max(axis=1)
    moved = (peaks["p_paired"] < 0.05) & (peaks["change_pct"].abs() > spread)
    for _, row in peaks[moved].iterrows():
        ax.annotate(
            f"{row['setup']} {row['case']} {row['direction']} ({row['change_pct']:+.0f} %)",
            (row[f"{first}_mean_n"], row[f"{second}_mean_n"]),
            xytext=(6, -3),
            textcoords="offset points",
            fontsize=7,
        )
    low = min(peaks[f"{first}_mean_n"].min(), peaks[f"{second}_mean_n"].min()) * 0.8
    high = max(peaks[f"{first}_mean_n"].max(), peaks[f"{second}_mean_n"].max()) * 1.25
    ax.plot([low, high], [low, high], color="0.5", linewidth=0.8, zorder=0)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(low, high)
    ax.set_ylim(low, high)
    ax.set_xlabel(f"mean peak force on {first} (N)")
    ax.set_ylabel(f"mean peak force on {second} (N)")
    ax.set_title("Mean peak per case and direction (bars: seed sd; named: moved, p < 0.05)")
    ax.legend(fontsize=7, loc="upper left")


def _verdicts(ax, claims: pd.DataFrame, columns: list[str]) -> None:
    from matplotlib.patches import Rectangle

    ids = list(claims["id"])
    for y, (_, row) in enumerate(claims.iterrows()):
        for x, column in enumerate(columns):
            colour, mark = CELLS.get(row[column], ("#ffffff", "·"))
            ax.add_patch(Rectangle((x, y), 1, 1, facecolor=colour, edgecolor="white"))
            ax.text(x + 0.5, y + 0.5, mark, ha="center", va="center", fontsize=8, color="white")
    ax.set_xlim(0, len(columns))
    ax.set_ylim(len(ids), 0)
    ax.set_xticks([i + 0.5 for i in range(len(columns))], columns, rotation=60, ha="right")
    ax.set_yticks([i + 0.5 for i in range(len(ids))], ids, fontsize=7)
    ax.set_title("Verdicts on each engine and seed")
    ax.tick_params(length=0)
    for side in ax.spines.values():
        side.set_visible(False)


def draw(claims: pd.DataFrame, peaks: pd.DataFrame):
    """The two panels side by side."""
    import matplotlib.pyplot as plt

    style.use()
    engines = [c.removesuffix("_mean_n") for c in peaks.columns if c.endswith("_mean_n")]
    columns = [c for c in claims.columns if any(c.startswith(f"{e}_s") for e in engines)]
    columns = [c for c in columns if not c.endswith("_seeds")]
    fig, (left, right) = plt.subplots(
        1, 2, figsize=(11, 0.9 + 0.26 * len(claims)), gridspec_kw={"width_ratios": [1.3, 1]}
    )
    _scatter(left, peaks, engines[0], engines[-1])
    _verdicts(right, claims, columns)
    fig.tight_layout()
    return fig


def from_tables(claims_csv: str, peaks_csv: str, png: str, pdf: str | None = None) -> None:
    """Draw the figure from the engines tables."""
    claims = pd.read_csv(claims_csv, keep_default_na=False)
    peaks = pd.read_csv(peaks_csv)
    style.save(draw(claims, peaks), png, pdf)
