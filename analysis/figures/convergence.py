"""The convergence figure, from ``results/tables/convergence.csv``
(:mod:`analysis.studies.convergence.tables`): each Sec. 5 case's mean peak force per direction
against the physics step, with the seed-to-seed spread, one panel per setup and case."""

from __future__ import annotations

import pandas as pd

from analysis import style


def _panel(ax, rows: pd.DataFrame) -> None:
    """One setup's and case's lines: a direction's mean against the substeps a tick (the step
    h = 1 ms over them), ± one seed sd, a cross where the step disagrees with the finest; the
    stopped sessions named in a corner."""
    stopped = rows[rows["statistic"] == "stopped"]
    rows = rows[rows["statistic"].str.startswith("peak_force_n")]
    for statistic, line in rows.groupby("statistic", sort=True):
        line = line.sort_values("substeps")
        steps_k = line["substeps"]
        disagree = ~line["agrees"].astype(bool)
        bars = ax.errorbar(
            steps_k,
            line["mean"],
            yerr=line["sd"],
            marker="o",
            markersize=3,
            linewidth=0.9,
            capsize=2,
            label=statistic.removeprefix("peak_force_n "),
        )
        colour = bars[0].get_color()
        ax.plot(steps_k[disagree], line["mean"][disagree], "x", color=colour, markersize=8)
    steps = sorted(rows["substeps"].unique())
    ax.set_xscale("log", base=2)
    ax.set_xticks(steps, [str(k) for k in steps], fontsize=7)
    ax.minorticks_off()
    rows_k = list(stopped.sort_values("substeps").itertuples())
    shares = [
        f"{r.mean * r.n_sessions:.0f}/{r.n_sessions} at {r.substeps}" for r in rows_k if r.mean > 0
    ]
    if shares and all(r.mean == 1 for r in rows_k):  # the short form: it fits the panel
        text = "stopped: every session at every step"
    elif shares:
        text = "stopped: " + ", ".join(shares)
    if shares:
        ax.text(0.02, 0.98, text, transform=ax.transAxes, fontsize=6, va="top")
    ax.legend(fontsize=6, loc="best")


def draw(table: pd.DataFrame):
    """One row of panels per setup, one panel per Sec. 5 case (:func:`_panel`): the session
    means' mean over seeds against the number of physics steps a 1 ms tick (log scale)."""
    import matplotlib.pyplot as plt

    style.use()
    sec5 = table[table["experiment"] == "sec5"]
    setups = sorted(sec5["setup"].unique())
    cases = list(dict.fromkeys(sec5["case"]))
    fig, axes = plt.subplots(
        len(setups),
        len(cases),
        figsize=(2.3 * len(cases), 2.3 * len(setups) + 0.6),
        squeeze=False,
        sharex=True,
    )
    for i, setup in enumerate(setups):
        for j, case in enumerate(cases):
            ax = axes[i][j]
            _panel(ax, sec5[(sec5["setup"] == setup) & (sec5["case"] == case)])
            ax.set_title(f"Setup {setup}, {case}", fontsize=9)
            if j == 0:
                ax.set_ylabel("mean peak force (N)")
            if i == len(setups) - 1:
                ax.set_xlabel("physics steps a 1 ms tick")
    fig.suptitle(
        "Session mean peaks against the physics step (bars: seed sd; ×: differs from the finest)",
        fontsize=10,
    )
    fig.tight_layout()
    return fig


def from_table(table: pd.DataFrame, png: str, pdf: str | None = None) -> None:
    """Draw the figure from the convergence table."""
    style.save(draw(table), png, pdf)
