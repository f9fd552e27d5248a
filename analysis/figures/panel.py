"""The panel's figures (:mod:`analysis.studies.panel.verdicts`): each claim's verdict per member,
the rank correlation of each claim's margin with each drawn parameter, and each claim's share of
members holding against the number of members (:mod:`analysis.studies.panel.power`)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from analysis import style
from analysis.figures.realism import CELLS
from analysis.studies.panel.verdicts import LOST, P_CORRELATION

#: A lost member's cell (the device lost: no verdict).
LOST_CELL = ("#555555", "L")


def draw_verdicts(verdicts: pd.DataFrame, claims: pd.DataFrame):
    """Claims (rows) × members (columns), coloured by the member's paper-style verdict; the
    panel verdict and share in a column at the right."""
    import matplotlib.pyplot as plt
    from matplotlib.patches import Rectangle

    style.use()
    ids = list(claims["id"])
    members = sorted(verdicts["member"].unique())
    # a cell 0.32 in wide up to 22 members, narrower above so that the figure stays ≤ 10.5 in
    width = min(0.32, 7.0 / max(len(members), 1))
    size = 8 if width >= 0.3 else 5
    fig, ax = plt.subplots(figsize=(3.4 + width * len(members), 0.8 + 0.28 * len(ids)))
    for row in verdicts.itertuples(index=False):
        x, y = members.index(row.member), ids.index(row.id)
        colour, mark = LOST_CELL if row.verdict == LOST else CELLS.get(row.verdict, ("#fff", "·"))
        ax.add_patch(Rectangle((x, y), 1, 1, facecolor=colour, edgecolor="white"))
        ax.text(x + 0.5, y + 0.5, mark, ha="center", va="center", fontsize=size, color="white")
    x = len(members) + 0.3
    for row in claims.itertuples(index=False):
        y = ids.index(row.id)
        colour, mark = CELLS.get(row.panel_verdict, ("#fff", "·"))
        ax.add_patch(Rectangle((x, y), 1, 1, facecolor=colour, edgecolor="white"))
        ax.text(x + 0.5, y + 0.5, mark, ha="center", va="center", fontsize=8, color="white")
        ax.text(x + 1.2, y + 0.5, f"{row.n_holds}/{row.n_members}", va="center", fontsize=7)
    ax.set_xlim(0, x + 2.4)
    ax.set_ylim(len(ids), 0)
    every = 1 if width >= 0.3 else 5  # label every 5th member where the cells are narrow
    shown = [i for i in range(len(members)) if i % every == 0]
    ticks = [i + 0.5 for i in shown] + [x + 0.5]
    ax.set_xticks(ticks, [str(members[i]) for i in shown] + ["panel"])
    ax.set_yticks([i + 0.5 for i in range(len(ids))], ids)
    ax.set_xlabel("member (0: the reference configuration)")
    ax.set_title(
        "Each member's verdict (✓ holds, ✗ does not, ? inconclusive, L lost) and the panel's"
    )
    ax.tick_params(length=0)
    for side in ax.spines.values():
        side.set_visible(False)
    fig.tight_layout()
    return fig


def draw_correlation(correlation: pd.DataFrame):
    """Claims × parameters: Spearman's ρ of the claim's margin with the parameter; a dot marks
    p < :data:`analysis.studies.panel.verdicts.P_CORRELATION` (uncorrected), a cross a pair that
    cannot act."""
    import matplotlib.pyplot as plt

    style.use()
    rho = correlation.pivot(index="id", columns="parameter", values="rho")
    p = correlation.pivot(index="id", columns="parameter", values="p")
    ids = list(correlation["id"].drop_duplicates())
    params = list(correlation["parameter"].drop_duplicates())
    rho, p = rho.loc[ids, params], p.loc[ids, params]
    fig, ax = plt.subplots(figsize=(2.0 + 0.36 * len(params), 1.8 + 0.28 * len(ids)))
    image = ax.imshow(rho.to_numpy(float), cmap="RdBu_r", vmin=-1, vmax=1, aspect="auto")
    ys, xs = np.nonzero(p.to_numpy(float) < P_CORRELATION)
    ax.plot(xs, ys, "o", color="black", markersize=3, linestyle="none")
    cannot = correlation.pivot(index="id", columns="parameter", values="can_act")
    ys, xs = np.nonzero(~cannot.loc[ids, params].to_numpy(bool))
    ax.plot(xs, ys, "x", color="#777777", markersize=3, linestyle="none", alpha=0.6)
    ax.set_xticks(range(len(params)), params, rotation=60, ha="right", fontsize=7)
    ax.set_yticks(range(len(ids)), ids, fontsize=7)
    ax.set_title(
        "Spearman's ρ of each claim's margin with each drawn parameter\n"
        f"(dot: uncorrected p < {P_CORRELATION}; ×: a parameter of the other setup, which cannot "
        "act: a negative control)"
    )
    fig.colorbar(image, ax=ax, label="ρ (grey: no spread)", shrink=0.7)
    ax.set_facecolor("#dddddd")
    fig.tight_layout()
    return fig


def draw_share_by_members(shares: pd.DataFrame, power: pd.DataFrame):
    """One small panel a claim: the share of members holding (line) and its 95 % Wilson
    interval (band) over the first k members, against k, with the pilot's size and the members
    the pilot's effect needs marked; the title gives the panel's verdict (``power``: the power
    table)."""
    import matplotlib.pyplot as plt

    style.use()
    ids = list(power["id"])
    cols = 5
    rows = -(-len(ids) // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(7.2, 1.35 * rows + 0.6), sharex=True, sharey=True)
    needed = dict(zip(power["id"], power["members_needed"], strict=True))
    decided = dict(zip(power["id"], power["decided"], strict=True))
    verdict = dict(zip(power["id"], power["panel_verdict"], strict=True))
    pilot = dict(zip(power["id"], power["pilot_members"], strict=True))
    for ax, claim_id in zip(axes.flat, ids, strict=False):
        s = shares[shares["id"] == claim_id]
        ax.fill_between(s["members"], s["ci_low"], s["ci_high"], color="#9ab8d8", linewidth=0)
        ax.plot(s["members"], s["share"], color="#1f4e79", linewidth=1.2)
        ax.axvline(pilot[claim_id], color="#888888", linewidth=0.6, linestyle=":")
        if str(needed[claim_id]).isdigit() and int(needed[claim_id]) <= s["members"].max():
            ax.axvline(int(needed[claim_id]), color="#b03a2e", linewidth=0.6, linestyle="--")
        note = verdict[claim_id] if decided[claim_id] else f"undecided, needs {needed[claim_id]}"
        ax.set_title(f"{claim_id}: {note}", fontsize=5.5)
        ax.set_ylim(-0.02, 1.02)
        ax.tick_params(labelsize=6)
    for ax in list(axes.flat)[len(ids) :]:
        ax.set_visible(False)
    fig.supxlabel("members in the panel (the first k: 0 … k − 1)", fontsize=7)
    fig.supylabel("share of members holding (95 % Wilson interval)", fontsize=7)
    fig.suptitle(
        "Each claim's share of members for which it holds, as the panel grows\n(dotted: the "
        "pilot's size; dashed: the members the pilot's effect needs for 80 % power);\nthe title: "
        "the whole panel's verdict, or the members the pilot's effect needs where it is undecided",
        fontsize=7,
    )
    fig.tight_layout()
    return fig


def share_from_tables(verdicts_csv: str, power_csv: str, png: str, pdf: str | None) -> None:
    """Draw the share-against-members figure from the panel's verdicts and power tables."""
    from analysis.studies.panel.power import share_by_members

    verdicts = pd.read_csv(verdicts_csv, keep_default_na=False)
    power = pd.read_csv(power_csv, keep_default_na=False, dtype={"members_needed": str})
    power["decided"] = power["decided"].astype(str) == "True"
    style.save(draw_share_by_members(share_by_members(verdicts), power), png, pdf)


def verdicts_from_tables(verdicts_csv: str, claims_csv: str, png: str, pdf: str | None) -> None:
    """Draw the verdict grid from the panel's tables."""
    verdicts = pd.read_csv(verdicts_csv, keep_default_na=False)
    claims = pd.read_csv(claims_csv, keep_default_na=False)
    style.save(draw_verdicts(verdicts, claims), png, pdf)


def correlation_from_table(csv: str, png: str, pdf: str | None) -> None:
    """Draw the correlation map from the panel's correlation table."""
    table = pd.read_csv(csv)
    table["can_act"] = table["can_act"].astype(str) == "True"
    style.save(draw_correlation(table), png, pdf)
