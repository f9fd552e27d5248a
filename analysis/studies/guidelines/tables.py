"""The guidelines and the saw-wave comparison read from the sweeps' rows (the sweeps are
:mod:`sims.studies.guidelines`, their rows :mod:`analysis.studies.guidelines.sweep`).

- **point**: one session of a batch; its summary is the mean of its windows' (Sec. 5) or
  movements' (Sec. 6.2) values; **share at rest**: the share of its holds whose end-effector comes
  to rest (:func:`analysis.hold.time_to_rest`, the criterion of claims S6.2-b); beside it the share
  by the encoder's criterion.
- **guidelines**: each of the paper's rules of thumb as a comparison between two values of one
  parameter on the curves over the panel.

The unit of replication over the panel is the member: a panel statement is a paired test over
members' point summaries (:func:`analysis.studies.panel.verdicts.paired_p`), never over one
session's windows.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd

from analysis.stats import compare
from analysis.studies.guidelines.rules_of_thumb import RULES_OF_THUMB
from analysis.studies.panel.verdicts import paired_p, wilson_interval

__all__ = [
    "FEW_COUNTS",
    "P_PANEL",
    "SAW_CLAIMS",
    "guidelines_table",
    "point_summary",
    "saw_claims",
    "saw_ttests",
]

#: The significance level of the panel statements (two-sided paired t over members).
P_PANEL = 0.05


def point_summary(rows: pd.DataFrame) -> pd.DataFrame:
    """One row per point and case: the mean peak force, peak velocity and static switches, and
    for Sec. 6.2 the share of holds at rest, the mean hold travel and the dither oscillation."""
    axes = [c for c in _AXES if c in rows]
    keys = ["member", "setup", "sweep", "point", "case", *axes]
    rows = rows.copy()
    rows[axes] = rows[axes].fillna(-1.0)  # a sweep's other axes: absent (groupby drops NaN keys)
    out = []
    for key, g in rows.groupby(keys, sort=True):
        rec = dict(zip(keys, key, strict=True))
        ok = g[g["status"] == "ok"]
        rec["status"] = "ok" if len(ok) else str(g["status"].iloc[0])
        rec["n"] = len(ok)
        rec["mean_peak_force_n"] = ok["peak_force_n"].mean() if len(ok) else math.nan
        if "peak_velocity_m_per_s" in ok:
            rec["mean_peak_velocity"] = ok["peak_velocity_m_per_s"].mean()
        rec["static_switches_per_s"] = ok["static_switches_per_s"].mean() if len(ok) else math.nan
        if "hold_travel_m" in ok and ok["hold_travel_m"].notna().any():
            rec["share_at_rest"] = float(ok["time_to_rest_ee_s"].notna().mean())
            rec["share_at_rest_encoder"] = float(ok["time_to_rest_s"].notna().mean())
            rec["mean_hold_travel_m"] = ok["hold_travel_m"].mean()
            rec["dither_oscillation_counts"] = ok["dither_oscillation_counts"].median()
        out.append(rec)
    table = pd.DataFrame(out)
    table[axes] = table[axes].replace(-1.0, np.nan)
    return table


_AXES = (
    "stiffness_ratio",
    "alpha_per_s",
    "dither_ratio",
    "dither_frequency_hz",
    "velocity_threshold_factor",
    "alpha_high_per_s",
)


#: "A few encoder counts" (Sec. 4.2), read as 1 to 5 counts: chosen, the reading of "a few".
FEW_COUNTS = (1.0, 5.0)


def _curve(summary: pd.DataFrame, sweep: str, setup: str, metric: str) -> pd.DataFrame:
    """Members × values of one curve sweep's metric (NaN where a point was lost)."""
    from sims.studies.guidelines import SWEEPS

    axis = SWEEPS[sweep].axes[0]
    rows = summary[(summary["sweep"] == sweep) & (summary["setup"] == setup)]
    return rows.pivot_table(index="member", columns=axis, values=metric, dropna=False)


def _lost(summary: pd.DataFrame, sweep: str, setup: str) -> str:
    """Which values of a curve left which members out, and why: their session lost the device
    (``lost``) or the lab's rule stopped it (``stopped``)."""
    from sims.studies.guidelines import SWEEPS

    axis = SWEEPS[sweep].axes[0]
    rows = summary[(summary["sweep"] == sweep) & (summary["setup"] == setup)]
    out = rows[rows["status"] != "ok"].copy()
    if out.empty:
        return "none"
    out["why"] = ["stopped" if str(s).startswith("stopped") else "lost" for s in out["status"]]
    parts = out.groupby([axis, "why"])["member"].apply(lambda m: " ".join(map(str, sorted(m))))
    return "; ".join(f"at {v:g}: member(s) {m} {why}" for (v, why), m in parts.items())


def _nearest(values: Sequence[float], target: float) -> float:
    return min(values, key=lambda v: abs(v - target))


def _verdict(p: float, lower: bool, claimed_lower: bool | None) -> str:
    if not math.isfinite(p) or p >= P_PANEL:
        return "inconclusive" if claimed_lower is not None else "no difference"
    if claimed_lower is None:
        return "differs"
    return "supported" if lower == claimed_lower else "contradicted"


_AXIS_OF = {
    "K": "stiffness_ratio",
    "R_d": "dither_ratio",
    "hold_R_d": "dither_ratio",
    "alpha": "alpha_per_s",
    "Omega_d": "dither_frequency_hz",
    "V_W": "velocity_threshold_factor",
    "alpha_H": "alpha_high_per_s",
}


def _pick(which, grid: Sequence[float], paper: float) -> float | None:
    if isinstance(which, int | float):
        return float(which) if which in grid else None
    below = [v for v in grid if v < 1]
    above = [v for v in grid if v > 1]
    choice = {
        "min": min(grid),
        "max": max(grid),
        "paper": _nearest(grid, paper),
        "below": max(below) if below else None,
        "above": max(above) if above else None,
    }
    return choice[which]


def _level_row(v: pd.Series, at: float) -> dict:
    """Members' values ``v`` at the paper's value ``at`` against :data:`FEW_COUNTS`."""
    lo, hi = FEW_COUNTS
    within = int(((v >= lo) & (v <= hi)).sum())
    share = within / len(v) if len(v) else math.nan
    verdict = "supported" if share == 1 else "contradicted" if share == 0 else "inconclusive"
    return {
        "from": math.nan,
        "to": at,
        "mean_from": math.nan,
        "mean_to": v.mean(),
        "paired_p": math.nan,
        "members": len(v),
        "verdict": f"{verdict} ({within}/{len(v)} within {lo:g}–{hi:g} counts; "
        f"range {v.min():g}–{v.max():g})",
    }


def _compare_row(curve: pd.DataFrame, a: float, b: float, claimed: bool | None) -> dict:
    """Members' values at ``a`` against ``b``: a two-sided paired t-test over members."""
    both = curve[[a, b]].dropna()
    p = paired_p(both[a].to_numpy(), both[b].to_numpy())["paired_t"]
    ma, mb = float(both[a].mean()), float(both[b].mean())
    return {
        "from": a,
        "to": b,
        "mean_from": ma,
        "mean_to": mb,
        "paired_p": p,
        "members": len(both),
        "verdict": _verdict(p, mb < ma, claimed),
    }


def guidelines_table(
    summary: pd.DataFrame, reference: Mapping[tuple[str, str], float]
) -> pd.DataFrame:
    """The paper's rules of thumb (:mod:`analysis.studies.guidelines.rules_of_thumb`) tested on
    the curves over the panel, per setup.

    ``reference`` maps (setup, axis) to the paper's value. Each row: the parameter, the paper's
    rule, the quantity, the two values compared and the members' means there, the two-sided
    paired t-test over members (the member is the unit), the number of members, the verdict
    (``supported`` / ``contradicted`` / ``inconclusive`` at :data:`P_PANEL`; ``differs`` / ``no
    difference`` where the paper gives no direction; for a "level" row the share of members within
    :data:`FEW_COUNTS`) and the lost points of the curve.
    """
    out = []
    for setup in ("A", "B"):
        for r in RULES_OF_THUMB:
            axis = _AXIS_OF[r.sweep]
            if axis not in summary or r.metric not in summary:
                continue
            curve = _curve(summary, r.sweep, setup, r.metric)
            if curve.empty:
                continue
            counts = curve.notna().sum()  # the values every member ran (member 0 runs more)
            grid = sorted(counts[counts == counts.max()].index)
            paper = reference[(setup, axis)]
            row = {"setup": setup, "parameter": r.parameter, "paper_rule": r.paper_rule}
            row["quantity"] = r.quantity
            if r.compared == "level":
                row.update(_level_row(curve[_nearest(grid, paper)].dropna(), _nearest(grid, paper)))
            else:
                a, b = (_pick(w, grid, paper) for w in r.compared)
                if a is None or b is None or a == b:
                    continue
                row.update(_compare_row(curve, a, b, r.claimed_lower))
            row["lost"] = _lost(summary, r.sweep, setup)
            out.append(row)
    return pd.DataFrame(out)


#: The saw comparison's claims: (sweep, per-window value, per-point metric, claim).
SAW_CLAIMS = (
    ("saw_sec5", "peak_force_n", "mean_peak_force_n", "smaller force peaks than PD (Sec. 5)"),
    ("saw_sec6", "peak_force_n", "mean_peak_force_n", "smaller force peaks than PD (Sec. 6.2)"),
    ("saw_sec6", "hold_travel_m", "mean_hold_travel_m", "less fluctuation in the hold than PD"),
)


def saw_ttests(rows: pd.DataFrame) -> pd.DataFrame:
    """Member 0's paper-style t-tests of PD against PD_saw per setup and direction
    (:func:`analysis.stats.compare`: the windows or movements of one session are the samples)."""
    out = []
    for sweep, value, _, claim in SAW_CLAIMS:
        r0 = rows[(rows["sweep"] == sweep) & (rows["member"] == 0) & (rows["status"] == "ok")]
        tests = compare(r0[["setup", "case", "direction", value]], value)
        if len(tests):
            tests = tests[(tests["case_a"] == "PD") & (tests["case_b"] == "PD_saw")]
            out.append(tests.assign(claim=f"PD_saw: {claim}", value=value))
    table = pd.concat(out, ignore_index=True)
    return table[["claim", "value", *(c for c in table.columns if c not in ("claim", "value"))]]


def saw_claims(summary: pd.DataFrame, rows: pd.DataFrame) -> pd.DataFrame:
    """PD_saw against PD, per setup and claim of :data:`SAW_CLAIMS`.

    Paper-style (member 0): ``holds`` where PD_saw's mean is lower in every direction at Student's
    p < 0.05 in each, ``does not hold`` where it is higher in every direction at p < 0.05, else
    ``inconclusive``. Over the panel (the member is the unit): the share of members whose mean is
    lower with its Wilson interval, and the two-sided paired t-test of the members' means
    (Wilcoxon beside it): ``holds`` / ``does not hold`` at p < :data:`P_PANEL` by the sign of the
    mean difference, else ``inconclusive``. A member with a lost session is left out and named.
    """
    tests = saw_ttests(rows)
    out = []
    for setup in ("A", "B"):
        for sweep, _, metric, claim in SAW_CLAIMS:
            name = f"PD_saw: {claim}"
            t = tests[(tests["setup"] == setup) & (tests["claim"] == name)]
            significant = bool(len(t)) and bool((t["p_student"] < 0.05).all())
            if significant and (t["mean_b"] < t["mean_a"]).all():
                paper = "holds"
            elif significant and (t["mean_b"] > t["mean_a"]).all():
                paper = "does not hold"
            else:
                paper = "inconclusive"
            s = summary[(summary["sweep"] == sweep) & (summary["setup"] == setup)]
            lost = sorted(set(s.loc[s["status"] != "ok", "member"]))
            wide = s[~s["member"].isin(lost)].pivot_table(
                index="member", columns="case", values=metric
            )
            pd_m, saw_m = wide["PD"].to_numpy(), wide["PD_saw"].to_numpy()
            p = paired_p(pd_m, saw_m)
            n_hold = int((saw_m < pd_m).sum())
            lo, hi = wilson_interval(n_hold, len(wide))
            if not math.isfinite(p["paired_t"]) or p["paired_t"] >= P_PANEL:
                verdict = "inconclusive"
            else:
                verdict = "holds" if saw_m.mean() < pd_m.mean() else "does not hold"
            out.append(
                {
                    "setup": setup,
                    "claim": name,
                    "member0_pd": float(t["mean_a"].mean()) if len(t) else math.nan,
                    "member0_pd_saw": float(t["mean_b"].mean()) if len(t) else math.nan,
                    "member0_max_p_student": float(t["p_student"].max()) if len(t) else math.nan,
                    "paper_style": paper,
                    "panel_pd": float(pd_m.mean()),
                    "panel_pd_saw": float(saw_m.mean()),
                    "members_holding": f"{n_hold}/{len(wide)}",
                    "ci95_low": lo,
                    "ci95_high": hi,
                    "paired_t_p": p["paired_t"],
                    "wilcoxon_p": p["wilcoxon"],
                    "panel_verdict": verdict,
                    "lost_members": " ".join(str(m) for m in lost) or "none",
                }
            )
    return pd.DataFrame(out)


def _g(x: float, digits: int = 3) -> str:
    return "" if x is None or (isinstance(x, float) and not math.isfinite(x)) else f"{x:.{digits}g}"


def guidelines_markdown(table: pd.DataFrame) -> str:
    """The guidelines table (:func:`guidelines_table`, read back from its CSV) in Markdown."""
    lines = [
        "| setup | parameter | the paper's rule | quantity | from → to | members' mean | paired p "
        "| verdict | left out |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in table.to_dict("records"):
        if math.isfinite(r["from"]):
            span = f"{_g(r['from'])} → {_g(r['to'])}"
            means = f"{_g(r['mean_from'])} → {_g(r['mean_to'])}"
        else:
            span, means = _g(r["to"]), _g(r["mean_to"])
        lines.append(
            f"| {r['setup']} | {r['parameter']} | {r['paper_rule']} | {r['quantity']} | {span} "
            f"| {means} | {_g(r['paired_p'], 2)} | {r['verdict']} ({r['members']} members) "
            f"| {r['lost']} |"
        )
    return "\n".join(lines) + "\n"


def saw_markdown(table: pd.DataFrame) -> str:
    """The saw comparison (:func:`saw_claims`, read back from its CSV) in Markdown."""
    lines = [
        "| setup | claim | member 0: PD → PD_saw | member 0 (paper-style) | panel: PD → PD_saw "
        "| members holding | 95 % CI | paired t p | panel verdict | lost members |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in table.itertuples(index=False):
        lines.append(
            f"| {r.setup} | {r.claim.removeprefix('PD_saw: ')} | {_g(r.member0_pd)} → "
            f"{_g(r.member0_pd_saw)} | {r.paper_style} (max p {_g(r.member0_max_p_student, 2)}) "
            f"| {_g(r.panel_pd)} → {_g(r.panel_pd_saw)} | {r.members_holding} "
            f"| {r.ci95_low:.0%}–{r.ci95_high:.0%} | {_g(r.paired_t_p, 2)} | **{r.panel_verdict}** "
            f"| {r.lost_members} |"
        )
    return "\n".join(lines) + "\n"
