"""PD against the field's compensators over the panel (:mod:`analysis.studies.baselines` per
configuration; docs/baselines.md).

The unit of replication is the **member** (one experimenter on one device of each kind, one
session a case): each member's mean peak per case and direction (its outcome's ``baselines``),
paired over the members by Wilcoxon's signed-rank test with a stopped session ranked as the
claims read it (Student's paired t beside it), Holm-corrected over the setup's family (every
baseline × direction). The claims "PD's force peaks are smaller than
<baseline>'s" get a row in the panel's claims table's form: the share of members whose own
verdict holds, and the panel verdict by the claims' rule on the paired, corrected p-values.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd
from scipy import stats

from analysis.studies.baselines import ALPHA, holm
from analysis.verdict_rules import Comparison, lower

__all__ = [
    "make_panel_tables",
    "panel_claims",
    "panel_claims_markdown",
    "panel_comparisons",
    "panel_markdown",
]


def _panel_rows(outcomes: Sequence[Mapping]) -> pd.DataFrame:
    """Every member's comparisons (its outcome's ``baselines``), one row a member, setup,
    direction and baseline."""
    rows = [{"member": o["member"], **r} for o in outcomes for r in o.get("baselines", ())]
    columns = ["member", "setup", "direction", "baseline", "mean_pd", "mean_baseline"]
    frame = pd.DataFrame(rows, columns=[*columns, "stopped", "lost", "outcome"])
    for column in ("stopped", "lost"):
        frame[column] = frame[column].fillna("").astype(str)
    for column in ("mean_pd", "mean_baseline"):  # null: no window of a stopped case
        frame[column] = frame[column].astype(float)
    return frame


def stop_ranked_differences(g: pd.DataFrame) -> np.ndarray:
    """PD − baseline (N) of each member of ``g`` (rows of :func:`_panel_rows`, none lost), a stop
    read as docs/claims.md reads it: the baseline's session alone stopped ranks below every
    finite difference, PD's alone above, both stopped is 0 (not told apart). Only the ranks
    matter: the stopped ones get ±(2 max|d| + 1)."""
    d = (g["mean_pd"] - g["mean_baseline"]).to_numpy(float, copy=True)
    stops = [set(str(s).split()) for s in g["stopped"]]
    plain = np.array([not s for s in stops]) & np.isfinite(d)
    big = 2 * (np.abs(d[plain]).max() if plain.any() else 1.0) + 1
    for k, s in enumerate(stops):
        if s:
            pd_stopped, other = "PD" in s, bool(s - {"PD"})
            d[k] = 0.0 if pd_stopped and other else (big if pd_stopped else -big)
    return d[np.isfinite(d)]


def signed_rank(d: np.ndarray) -> tuple[float, float]:
    """The signed-rank sum of ``d``'s non-zero values and the two-sided p of Wilcoxon's test
    (:func:`scipy.stats.wilcoxon`; 1 with nothing to test)."""
    nonzero = d[d != 0]
    if not len(nonzero):
        return 0.0, 1.0
    ranks = stats.rankdata(np.abs(nonzero))
    return float(np.sum(np.sign(nonzero) * ranks)), float(stats.wilcoxon(nonzero).pvalue)


def panel_comparisons(outcomes: Sequence[Mapping]) -> pd.DataFrame:
    """PD against each baseline over the panel's members (the outcomes' ``baselines``), per
    setup, direction and baseline.

    A member is compared where neither session was lost. The deciding test is Wilcoxon's
    signed-rank test of PD − baseline over the compared members with a stop ranked as the claims
    read it (:func:`stop_ranked_differences`): a paired t cannot take a session stopped before its
    first window, and leaving those members out would drop the baselines' worst sessions. Its p
    is Holm-corrected over the setup's comparisons. Beside it, as the panel's claims report it,
    Student's paired t over the members with a window of both cases. Columns: setup, direction,
    baseline, n_members, n_lost, n_stopped (members one of whose two sessions the stop rule
    ended), n_paired, mean_pd, mean_baseline, difference_n (PD − baseline; over the n_paired
    members, N), p_paired_t, rank_sum (negative: PD's the smaller), p_signed_rank, p_holm,
    n_pd_smaller, n_baseline_smaller (the members' own outcomes) and outcome (of p_holm and the
    rank sum's sign).
    """
    from analysis.studies.panel.verdicts import paired_p

    frame = _panel_rows(outcomes)
    rows = []
    for (setup, direction, baseline), g in frame.groupby(
        ["setup", "direction", "baseline"], sort=False
    ):
        kept = g[g["lost"] == ""]
        both = kept[np.isfinite(kept["mean_pd"]) & np.isfinite(kept["mean_baseline"])]
        lo, hi = both["mean_pd"].to_numpy(float), both["mean_baseline"].to_numpy(float)
        rank_sum, p_rank = signed_rank(stop_ranked_differences(kept))
        rows.append(
            {
                "setup": setup,
                "direction": direction,
                "baseline": baseline,
                "n_members": len(kept),
                "n_lost": len(g) - len(kept),
                "n_stopped": int((kept["stopped"] != "").sum()),
                "n_paired": len(both),
                "mean_pd": lo.mean() if len(lo) else math.nan,
                "mean_baseline": hi.mean() if len(hi) else math.nan,
                "difference_n": (lo - hi).mean() if len(lo) else math.nan,
                "p_paired_t": paired_p(lo, hi)["paired_t"],
                "rank_sum": rank_sum,
                "p_signed_rank": p_rank,
                "n_pd_smaller": int((kept["outcome"] == "PD smaller").sum()),
                "n_baseline_smaller": int((kept["outcome"] == "baseline smaller").sum()),
            }
        )
    out = pd.DataFrame(rows)
    if out.empty:
        return out
    out.insert(out.columns.get_loc("p_signed_rank") + 1, "p_holm", math.nan)
    for _, g in out.groupby("setup", sort=False):
        out.loc[g.index, "p_holm"] = holm(g["p_signed_rank"].to_numpy())
    out["outcome"] = [
        "no difference"
        if not r["p_holm"] < ALPHA
        else ("PD smaller" if r["rank_sum"] < 0 else "baseline smaller")
        for r in out.to_dict("records")
    ]
    return out


def panel_claims(outcomes: Sequence[Mapping], comparisons: pd.DataFrame) -> pd.DataFrame:
    """One row a claim "PD's force peaks are smaller than <baseline>'s" over the panel, in the
    panel's claims table's form (:func:`analysis.studies.panel.verdicts.panel_claims`): the share
    of members whose own verdict holds (lost ones left out) with its Wilson interval, and the
    panel verdict by the claims' rule (:func:`analysis.verdict_rules.lower`) on each direction's
    signed-rank sum (below 0: PD's the smaller) and Holm's p (:func:`panel_comparisons`);
    ``deciding``: the direction whose p decides (one significantly against, else the weakest)."""
    from analysis.studies.panel.verdicts import wilson_interval

    verdicts = pd.DataFrame(
        [{"member": o["member"], **v} for o in outcomes for v in o.get("baseline_verdicts", ())],
        columns=["member", "id", "verdict"],
    )
    rows = []
    for (setup, baseline), g in comparisons.groupby(["setup", "baseline"], sort=False):
        claim_id = f"B-{setup}-{baseline}"
        v = verdicts[verdicts["id"] == claim_id]
        kept = v[v["verdict"] != "lost"]
        n, k = len(kept), int((kept["verdict"] == "holds").sum())
        low, high = wilson_interval(k, n)
        records = {r["direction"]: r for r in g.to_dict("records") if r["n_members"]}
        comps = [
            Comparison(d, "PD − baseline", "0", r["rank_sum"], 0.0, {"holm": r["p_holm"]})
            for d, r in records.items()
        ]
        deciding = _deciding(comps)
        rows.append(
            {
                "id": claim_id,
                "claim": f"Setup {setup}: PD's force peaks are smaller than {baseline}'s",
                "n_members": n,
                "n_lost": len(v) - n,
                "n_stopped": int(g["n_stopped"].max()),
                "n_holds": k,
                "share": k / n if n else math.nan,
                "ci_low": low,
                "ci_high": high,
                "panel_verdict": lower(comps, ALPHA, ALPHA, "holm"),
                "deciding": _describe(records[deciding.where], baseline) if deciding else "",
                "p_holm": deciding.p["holm"] if deciding else math.nan,
            }
        )
    return pd.DataFrame(rows)


def _describe(r: Mapping, baseline: str) -> str:
    """A direction's comparison in words: the paired means and the rank sum."""
    means = (
        f"PD {r['mean_pd']:.3g} vs {baseline} {r['mean_baseline']:.3g} N over {r['n_paired']}"
        if r["n_paired"]
        else "no member with a window of both"
    )
    return f"{r['direction']}: {means}; signed-rank sum {r['rank_sum']:+.0f} of {r['n_members']}"


def _deciding(comps: Sequence[Comparison]) -> Comparison | None:
    """The direction that decides: one significantly against PD (the most significant), else the
    weakest (PD above, or the largest p)."""
    against = [c for c in comps if c.mean_low > c.mean_high and c.p["holm"] < ALPHA]
    if against:
        return min(against, key=lambda c: c.p["holm"])
    return max(comps, key=lambda c: (c.mean_low >= c.mean_high, c.p["holm"]), default=None)


def make_panel_tables(
    outcome_paths: Sequence[str], members_out: str, comparisons_out: str, claims_out: str
) -> None:
    """The members' comparisons, the panel's comparisons and its claims, of the members'
    committed outcomes; each table written whole."""
    import json
    from pathlib import Path

    from sims.files import write_csv

    outcomes = [json.loads(Path(p).read_text()) for p in outcome_paths]
    write_csv(_panel_rows(outcomes), members_out, index=False, float_format="%.6g")
    comparisons = panel_comparisons(outcomes)
    write_csv(comparisons, comparisons_out, index=False, float_format="%.6g")
    write_csv(panel_claims(outcomes, comparisons), claims_out, index=False, float_format="%.6g")


def _p(p: float | str) -> str:
    try:
        p = float(p)
    except ValueError:  # an empty cell of a CSV read as text
        return "–"
    if p != p:
        return "–"
    return f"{p:.0e}" if p < 1e-3 else f"{p:.3f}"


def panel_markdown(comparisons: pd.DataFrame) -> str:
    """docs/baselines.md's panel table: per setup, direction and baseline, the members compared
    (with windows of both; stopped), their mean peaks and paired difference, the signed-rank
    sum, Holm's p, the members' own outcomes and the panel's."""
    head = (
        "| setup | dir. | baseline | members (paired; stopped) | PD (N) | baseline (N) | "
        "PD − baseline (N) | paired t p | signed-rank sum | p (Holm) | "
        "members: PD smaller / baseline smaller | outcome |"
    )
    lines = [head, "|---" * 12 + "|"]

    def n(x: float, fmt: str) -> str:
        return "–" if x != x else format(x, fmt)

    for r in comparisons.to_dict("records"):
        lines.append(
            f"| {r['setup']} | {r['direction']} | {r['baseline']} | {r['n_members']} "
            f"({r['n_paired']}; {r['n_stopped']}) | {n(r['mean_pd'], '.3g')} | "
            f"{n(r['mean_baseline'], '.3g')} | {n(r['difference_n'], '+.3g')} | "
            f"{_p(r['p_paired_t'])} | {r['rank_sum']:+.0f} | {_p(r['p_holm'])} | "
            f"{r['n_pd_smaller']} / {r['n_baseline_smaller']} | {r['outcome']} |"
        )
    return "\n".join(lines) + "\n"


def panel_claims_markdown(table: pd.DataFrame) -> str:
    """docs/baselines.md's panel claims: members holding, the panel verdict and what decides it."""
    lines = [
        "| id | claim | members holding | panel verdict | deciding | p (Holm) |",
        "|---|---|---|---|---|---|",
    ]
    for r in table.to_dict("records"):
        lines.append(
            f"| {r['id']} | {r['claim']} | {r['n_holds']}/{r['n_members']} | "
            f"**{r['panel_verdict']}** | {r['deciding']} | {_p(r['p_holm'])} |"
        )
    return "\n".join(lines) + "\n"
