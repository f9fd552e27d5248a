"""How many panel members each claim needs: the power of the panel's paired test, from a pilot.

The panel tests each of a claim's inequalities ``low < high`` by a two-sided paired t-test over
the members' values (:mod:`analysis.studies.panel.verdicts`). From a pilot panel (the committed
members), the standardised effect of an inequality is d_z = mean(high − low) / sd(high − low) over
the members; the members a paired test needs to detect d_z at the claim's own p threshold with a
given power follow from the noncentral t distribution (:func:`members_needed`). A claim *holds* only
if every inequality passes, so the claim needs the largest of its inequalities' numbers when the
pilot points the claimed way; it *does not hold* once one inequality goes significantly the other
way, so it needs the smallest of those when the pilot points against it (:func:`power_table`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np
import pandas as pd
from scipy import stats

from analysis.claims import CLAIMS, LOST
from analysis.studies.panel.verdicts import wilson_interval

__all__ = [
    "POWER",
    "detectable_effect",
    "effect_size",
    "members_needed",
    "paired_power",
    "panel_power",
    "power_table",
    "robustness",
    "share_by_members",
]

#: The power a panel should have to detect the pilot's effect (the usual 80 %).
POWER = 0.8


def paired_power(d_z: float, n: int, alpha: float) -> float:
    """Power of the two-sided paired t-test at level ``alpha`` with ``n`` pairs against a true
    standardised mean difference ``d_z``: P(|T| > t_crit) for T noncentral t, n − 1 degrees of
    freedom, noncentrality d_z √n."""
    if n < 2:
        return 0.0
    df = n - 1
    crit = stats.t.ppf(1 - alpha / 2, df)
    nc = abs(d_z) * math.sqrt(n)
    # the tail against the effect is negligible where scipy's series fails (NaN) far out in it
    against = float(stats.nct.cdf(-crit, df, nc))
    return float(stats.nct.sf(crit, df, nc)) + (against if math.isfinite(against) else 0.0)


def members_needed(d_z: float, alpha: float, power: float = POWER, cap: int = 10_000) -> int | None:
    """The fewest pairs (members) with which the two-sided paired t-test at level ``alpha``
    detects ``d_z`` with at least ``power``; ``None`` if more than ``cap`` are needed (or
    d_z = 0). An infinite d_z (every member the same non-zero difference) needs 2."""
    if d_z == 0 or d_z != d_z:
        return None
    if math.isinf(d_z):
        return 2
    d_z = abs(d_z)
    lo, hi = 2, 2
    while paired_power(d_z, hi, alpha) < power:  # bracket, then bisect (power rises with n)
        if hi >= cap:
            return None
        lo, hi = hi, min(2 * hi, cap)
    while lo < hi:
        mid = (lo + hi) // 2
        if paired_power(d_z, mid, alpha) >= power:
            hi = mid
        else:
            lo = mid + 1
    return lo


def detectable_effect(n: int, alpha: float, power: float = POWER) -> float:
    """The smallest d_z that ``n`` pairs detect with ``power`` at level ``alpha`` (two-sided):
    below it, "no effect" at the cap means no effect of this size or larger."""
    lo, hi = 0.0, 1.0
    while paired_power(hi, n, alpha) < power:
        lo, hi = hi, 2 * hi
    for _ in range(60):
        mid = (lo + hi) / 2
        lo, hi = (lo, mid) if paired_power(mid, n, alpha) >= power else (mid, hi)
    return hi


def effect_size(low: np.ndarray, high: np.ndarray) -> tuple[float, float]:
    """(mean difference, d_z) of ``high − low`` over paired members; d_z is ±inf where every
    difference is the same non-zero value and 0 where they are all zero."""
    diff = np.asarray(high, dtype=float) - np.asarray(low, dtype=float)
    mean = float(diff.mean())
    sd = float(diff.std(ddof=1)) if len(diff) > 1 else math.nan
    if sd == 0:
        return mean, 0.0 if mean == 0 else math.copysign(math.inf, mean)
    return mean, mean / sd


def _inequalities(q: pd.DataFrame, alpha: Mapping[str, float], cap: int) -> list[dict]:
    out = []
    for (where, low, high), rows in q.groupby(["where", "low", "high"], sort=False):
        mean, d_z = effect_size(rows["low_value"], rows["high_value"])
        level = alpha["hold"] if d_z > 0 else alpha["against"]
        out.append(
            {
                "inequality": f"{'' if where in ('', 'both') else where + ': '}{low} < {high}",
                "mean_difference": mean,
                "d_z": d_z,
                "needed": members_needed(d_z, level, cap=cap),
            }
        )
    return out


def power_table(
    quantities: pd.DataFrame,
    thresholds: Mapping[str, Mapping[str, float]],
    verdicts: Mapping[str, str],
    n_members: Mapping[str, int],
    cap: int,
) -> pd.DataFrame:
    """Per claim: the inequality that decides how many members it needs, the pilot's effect
    (mean difference and d_z), the members needed (``> cap`` where more than ``cap``), and
    whether the pilot panel of ``n_members`` already decided it (its ``verdicts``).

    ``quantities``: member plus :func:`analysis.claims.quantities_frame`'s columns, of the
    members that count for each claim; ``thresholds``: per claim ``p_hold`` and ``p_against``.
    """
    rows = []
    for claim_id, q in quantities.groupby("id", sort=False):
        alpha = _alpha(thresholds[claim_id])
        ineq = _inequalities(q, alpha, cap)
        against = [i for i in ineq if i["d_z"] < 0]
        if against:  # one significantly against suffices: the easiest of them
            pick = min(against, key=lambda i: (i["needed"] or cap + 1, -abs(i["d_z"])))
            direction = "does not hold"
        else:  # every one must pass: the hardest
            pick = max(ineq, key=lambda i: (i["needed"] or cap + 1, -abs(i["d_z"])))
            direction = "holds"
        needed = pick["needed"]
        verdict = verdicts[claim_id]
        level = alpha["hold"] if direction == "holds" else alpha["against"]
        rows.append(
            {
                "id": claim_id,
                "inequality": pick["inequality"],
                "pilot_direction": direction,
                "pilot_members": n_members[claim_id],
                "mean_difference": pick["mean_difference"],
                "d_z": pick["d_z"],
                "members_needed": str(needed) if needed is not None else f"> {cap}",
                "d_z_detectable_at_cap": detectable_effect(cap, level),
                "pilot_verdict": verdict,
                "decided": verdict in ("holds", "does not hold"),
            }
        )
    return pd.DataFrame(rows)


def robustness(row: Mapping, deciding: str) -> str:
    """How firm a claim's panel verdict is at the panel's final size: ``decided`` (the panel
    verdict holds or does not hold), ``split`` (members' own verdicts differ) with the drawn
    unknowns that decide it named (or none found), or ``undecided``; for the last two, the
    members the pilot's effect needs and what the panel's members rule out (``row``: a
    :func:`panel_power` row; ``deciding``: :func:`analysis.studies.panel.dependence.deciding`'s
    text)."""
    verdict, n, k = row["panel_verdict"], int(row["members"]), int(row["holds"])
    if row["decided"]:
        return f"decided: {verdict}"
    needed = str(row["members_needed"])
    found = f"{n} members would find any |d_z| ≥ {row['d_z_detectable']:.2f} (80 % power)"
    if needed.startswith(">"):
        more = f"the pilot's effect needs more than {needed.lstrip('> ')} members; {found}"
    elif int(needed) <= n:
        more = f"the pilot's effect needs {needed} members; {found}, and found none"
    else:
        more = f"about {needed} members would decide it"
    if 0 < k < n:
        who = deciding if deciding not in ("", "none") else "no deciding unknown found"
        return f"split ({k}/{n} hold; {who}); {more}"
    return f"undecided ({k}/{n} hold); {more}"


def _counted(verdicts: pd.DataFrame, quantities: pd.DataFrame) -> pd.DataFrame:
    """The quantities of the members that count for each claim (not lost)."""
    counted = []
    for claim_id, v in verdicts.groupby("id", sort=False):
        complete = set(v.loc[v["verdict"] != LOST, "member"])
        counted.append(
            quantities[(quantities["id"] == claim_id) & quantities["member"].isin(complete)]
        )
    return pd.concat(counted, ignore_index=True)


def panel_power(
    verdicts: pd.DataFrame,
    quantities: pd.DataFrame,
    claims: pd.DataFrame,
    cap: int,
    pilot_members: int,
    deciding: Mapping[str, str] | None = None,
) -> pd.DataFrame:
    """The power table: :func:`power_table` of the pilot (members 0 … ``pilot_members`` − 1),
    then, for the same inequality, the whole panel's effect and each claim's verdict and
    :func:`robustness` at its final size.

    ``verdicts`` and ``quantities`` of every member (:func:`.verdicts.read_outcomes`; a member that
    lost a claim's device is left out of that claim, as the panel's test leaves it out), ``claims``
    (:func:`.verdicts.panel_claims` of every member), ``deciding`` (per claim the unknowns that
    decide it). Columns: id, inequality, pilot_direction, pilot_members, pilot_mean_difference,
    pilot_d_z, members_needed, pilot_verdict, members, holds, mean_difference, d_z, panel_verdict,
    p_paired_t, decided, d_z_detectable (the smallest d_z the final members detect with 80 % power),
    robustness; in the claims' order.
    """
    from analysis.studies.panel.verdicts import panel_claims

    pv = verdicts[verdicts["member"] < pilot_members]
    pq = quantities[quantities["member"] < pilot_members]
    pilot = panel_claims(pv, pq, None)
    thresholds = {s.id: s.thresholds for s in CLAIMS}
    table = power_table(
        _counted(pv, pq),
        thresholds,
        dict(zip(pilot["id"], pilot["panel_verdict"], strict=True)),
        dict(zip(pilot["id"], pilot["n_members"], strict=True)),
        cap,
    ).rename(columns={"mean_difference": "pilot_mean_difference", "d_z": "pilot_d_z"})
    table = table.drop(columns=["d_z_detectable_at_cap", "decided"])
    final = _counted(verdicts, quantities)
    by_claim = {i: c for i, c in claims.set_index("id").iterrows()}
    rows = []
    for r in table.to_dict("records"):
        c = by_claim[r["id"]]
        t = thresholds[r["id"]]
        ineq = {
            i["inequality"]: i for i in _inequalities(final[final["id"] == r["id"]], _alpha(t), cap)
        }
        level = _alpha(t)["hold" if r["pilot_direction"] == "holds" else "against"]
        n = int(c["n_members"])
        r |= {
            "members": n,
            "holds": int(c["n_holds"]),
            "mean_difference": ineq[r["inequality"]]["mean_difference"],
            "d_z": ineq[r["inequality"]]["d_z"],
            "panel_verdict": c["panel_verdict"],
            "p_paired_t": c["p_paired_t"],
            "decided": c["panel_verdict"] in ("holds", "does not hold"),
            "d_z_detectable": detectable_effect(n, level) if n >= 2 else math.nan,
        }
        r["robustness"] = robustness(r, (deciding or {}).get(r["id"], "none"))
        rows.append(r)
    out = pd.DataFrame(rows)
    order = {i: k for k, i in enumerate(claims["id"])}
    return out.sort_values("id", key=lambda col: col.map(order)).reset_index(drop=True)


def _alpha(t: Mapping[str, float]) -> dict[str, float]:
    return {"hold": t.get("p_hold", 0.05), "against": t.get("p_against", 0.05)}


def share_by_members(verdicts: pd.DataFrame) -> pd.DataFrame:
    """Each claim's share of members whose own verdict holds, with its 95 % Wilson interval,
    over the first k members (0 … k − 1) for k = 1 … M: how the share settles as the panel grows
    (``verdicts``: member, id, verdict; a lost member is left out of its claims). Columns: id,
    members (k), n (counted), holds, share, ci_low, ci_high."""
    rows = []
    for claim_id, v in verdicts.groupby("id", sort=False):
        v = v.sort_values("member")
        counted = (v["verdict"] != LOST).to_numpy()
        holds = (v["verdict"] == "holds").to_numpy()
        for k in range(1, len(v) + 1):
            n, h = int(counted[:k].sum()), int(holds[:k].sum())
            low, high = wilson_interval(h, n)
            share = h / n if n else math.nan
            rows.append(
                {"id": claim_id, "members": k, "n": n, "holds": h, "share": share}
                | {"ci_low": low, "ci_high": high}
            )
    return pd.DataFrame(rows)
