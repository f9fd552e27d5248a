"""The guidelines' figures (:mod:`analysis.studies.guidelines.tables`): member 0's two-parameter
maps, the one-parameter curves over the panel's members, and PD_saw against PD per member. The
paper's value of each parameter is marked."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pandas as pd

from analysis import style

__all__ = ["curves", "draw_curves", "draw_maps", "draw_saw", "maps", "saw"]

_LABEL = {
    "stiffness_ratio": "K/K_b",
    "alpha_per_s": "α (1/s)",
    "dither_ratio": "R_d",
    "dither_frequency_hz": "Ω_d/2π (Hz)",
    "velocity_threshold_factor": "V_W / V_W,paper",
    "alpha_high_per_s": "α_H (1/s)",
}
_METRIC = {
    "mean_peak_force_n": "mean peak force",
    "static_switches_per_s": "static switches (1/s)",
    "dither_oscillation_counts": "oscillation (counts)",
    "share_at_rest": "share of holds at rest",
    "mean_hold_travel_m": "hold travel (mm)",
}
#: (sweep, axis, metric) of each curve panel, in columns.
CURVES = (
    ("K", "stiffness_ratio", "mean_peak_force_n"),
    ("K", "stiffness_ratio", "static_switches_per_s"),
    ("R_d", "dither_ratio", "mean_peak_force_n"),
    ("alpha", "alpha_per_s", "mean_peak_force_n"),
    ("Omega_d", "dither_frequency_hz", "mean_peak_force_n"),
    ("hold_R_d", "dither_ratio", "dither_oscillation_counts"),
    ("V_W", "velocity_threshold_factor", "share_at_rest"),
    ("alpha_H", "alpha_high_per_s", "mean_hold_travel_m"),
)


def _rows(points: pd.DataFrame, sweep: str, setup: str) -> pd.DataFrame:
    return points[(points["sweep"] == sweep) & (points["setup"] == setup)]


def draw_maps(points: pd.DataFrame, reference: Mapping[tuple[str, str], float]):
    """Setups (rows) × maps (columns): member 0's mean peak force (Sec. 5, PD, N) over K/K_b × R_d
    and α × R_d; a lost point is a grey cell marked L, the paper's values a white star."""
    import matplotlib.pyplot as plt

    style.use()
    maps = (("map_K_Rd", "stiffness_ratio"), ("map_alpha_Rd", "alpha_per_s"))
    fig, axes = plt.subplots(2, 2, figsize=(8.0, 6.4), squeeze=False)
    for i, setup in enumerate(("A", "B")):
        for j, (sweep, x_axis) in enumerate(maps):
            ax = axes[i][j]
            rows = _rows(points, sweep, setup)
            if rows.empty:
                ax.set_axis_off()
                continue
            grid = rows.pivot_table(
                index="dither_ratio", columns=x_axis, values="mean_peak_force_n", dropna=False
            )
            xs, ys = list(grid.columns), list(grid.index)
            image = ax.imshow(grid.to_numpy(), origin="lower", aspect="auto", cmap="viridis")
            for r in rows[rows["status"] != "ok"].itertuples(index=False):
                x, y = xs.index(getattr(r, x_axis)), ys.index(r.dither_ratio)
                ax.text(x, y, "L", ha="center", va="center", color="white", fontsize=9)
            for (y, x), v in np.ndenumerate(grid.to_numpy()):
                if np.isfinite(v):
                    ax.text(x, y, f"{v:.0f}", ha="center", va="center", color="white", fontsize=6)
            ax.set_xticks(range(len(xs)), [f"{v:g}" for v in xs])
            ax.set_yticks(range(len(ys)), [f"{v:g}" for v in ys])
            rx = np.interp(reference[(setup, x_axis)], xs, range(len(xs)))
            ry = np.interp(reference[(setup, "dither_ratio")], ys, range(len(ys)))
            ax.plot(rx, ry, marker="*", color="white", markersize=12, markeredgecolor="black")
            ax.set_xlabel(_LABEL[x_axis])
            ax.set_ylabel("R_d")
            ax.set_title(f"Setup {setup}: mean peak force (N), PD")
            fig.colorbar(image, ax=ax, shrink=0.85)
    fig.suptitle("Member 0 (the reference): ★ the paper's values; L a lost session", fontsize=9)
    fig.tight_layout()
    return fig


def draw_curves(points: pd.DataFrame, reference: Mapping[tuple[str, str], float]):
    """Setups (rows) × :data:`CURVES` (columns): each member's curve (thin; member 0 thick), the
    paper's value a dashed line; a lost point is a cross at the axis' bottom."""
    import matplotlib.pyplot as plt

    style.use()
    fig, axes = plt.subplots(2, len(CURVES), figsize=(2.3 * len(CURVES), 4.8), squeeze=False)
    for i, setup in enumerate(("A", "B")):
        for j, (sweep, axis, metric) in enumerate(CURVES):
            ax = axes[i][j]
            rows = _rows(points, sweep, setup)
            if rows.empty or axis not in rows:
                ax.set_axis_off()
                continue
            rows = rows.sort_values(axis)
            scale = 1e3 if metric == "mean_hold_travel_m" else 1.0
            for member, g in rows.groupby("member"):
                ok = g[g["status"] == "ok"]
                width, colour = (2.0, "black") if member == 0 else (0.8, "tab:blue")
                ax.plot(ok[axis], ok[metric] * scale, color=colour, lw=width, alpha=0.8, marker=".")
                lost = g[g["status"] != "ok"]
                if len(lost):
                    ax.plot(lost[axis], [0] * len(lost), "x", color="tab:red")
            if axis in ("alpha_per_s", "alpha_high_per_s", "dither_frequency_hz"):
                ax.set_xscale("symlog", linthresh=1.0)
            ax.axvline(reference[(setup, axis)], ls="--", color="grey", lw=0.8)
            ax.set_xlabel(_LABEL[axis])
            ax.set_ylabel(_METRIC[metric], fontsize=7)
            ax.set_title(f"{setup}: {sweep}", fontsize=8)
    fig.suptitle(
        "Curves over the panel (member 0 black, others blue; dashed: the paper's value; × lost)",
        fontsize=9,
    )
    fig.tight_layout()
    return fig


def draw_saw(points: pd.DataFrame):
    """Per setup and quantity: each member's PD value against its PD_saw value (below the
    diagonal: the saw lowers it); member 0 black."""
    import matplotlib.pyplot as plt

    style.use()
    panels = (
        ("saw_sec5", "mean_peak_force_n", "Sec. 5: mean peak force (N)"),
        ("saw_sec6", "mean_peak_force_n", "Sec. 6.2: mean peak force (N)"),
        ("saw_sec6", "mean_hold_travel_m", "Sec. 6.2: hold travel (mm)"),
    )
    fig, axes = plt.subplots(2, 3, figsize=(8.4, 5.4), squeeze=False)
    for i, setup in enumerate(("A", "B")):
        for j, (sweep, metric, title) in enumerate(panels):
            ax = axes[i][j]
            rows = _rows(points, sweep, setup)
            rows = rows[rows["status"] == "ok"]
            wide = rows.pivot_table(index="member", columns="case", values=metric).dropna()
            if not {"PD", "PD_saw"} <= set(wide.columns):
                ax.set_axis_off()
                continue
            scale = 1e3 if metric == "mean_hold_travel_m" else 1.0
            x, y = wide["PD"] * scale, wide["PD_saw"] * scale
            colours = ["black" if m == 0 else "tab:blue" for m in wide.index]
            ax.scatter(x, y, c=colours, s=16)
            lim = [0, 1.05 * max(x.max(), y.max())] if len(wide) else [0, 1]
            ax.plot(lim, lim, color="grey", lw=0.8)
            ax.set_xlim(lim)
            ax.set_ylim(lim)
            ax.set_xlabel("PD")
            ax.set_ylabel("PD_saw")
            ax.set_title(f"Setup {setup}, {title}", fontsize=8)
    fig.suptitle("PD_saw against PD per member (member 0 black; below the line: lower)", fontsize=9)
    fig.tight_layout()
    return fig


def maps(points: str, reference, png: str, pdf: str) -> None:
    """Draw :func:`draw_maps` from the points' table and save it."""
    style.save(draw_maps(pd.read_csv(points), reference), png, pdf)


def curves(points: str, reference, png: str, pdf: str) -> None:
    """Draw :func:`draw_curves` from the points' table and save it."""
    style.save(draw_curves(pd.read_csv(points), reference), png, pdf)


def saw(points: str, reference, png: str, pdf: str) -> None:
    """Draw :func:`draw_saw` from the points' table and save it (``reference`` unused)."""
    style.save(draw_saw(pd.read_csv(points)), png, pdf)
