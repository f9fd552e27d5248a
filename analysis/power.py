"""How many panel members each claim needs: the power of the panel's paired test, from a pilot.

The panel tests each of a claim's inequalities ``low < high`` by a two-sided paired t-test over
the members' values (:mod:`analysis.panel`). From a pilot panel (the committed members), the
standardised effect of an inequality is d_z = mean(high − low) / sd(high − low) over the members;
the members a paired test needs to detect d_z at the claim's own p threshold with a given power
follow from the noncentral t distribution (:func:`members_needed`). A claim *holds* only if every
inequality passes, so the claim needs the largest of its inequalities' numbers when the pilot
points the claimed way; it *does not hold* once one inequality goes significantly the other way,
so it needs the smallest of those when the pilot points against it (:func:`power_table`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np
import pandas as pd
from scipy import stats

from analysis.claims import CLAIMS, LOST
from analysis.panel import wilson_interval

__all__ = [
    "POWER",
    "detectable_effect",
    "effect_size",
    "members_needed",
    "paired_power",
    "pilot_power",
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
        t = thresholds[claim_id]
        alpha = {"hold": t.get("p_hold", 0.05), "against": t.get("p_against", 0.05)}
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


def robustness(row: Mapping, n_holds: int, deciding: str, cap: int) -> str:
    """How firm a claim's panel verdict is: ``decided`` (the panel verdict holds or does not
    hold), ``split`` (members' own verdicts differ) with the drawn unknown that decides it named
    (or none found), or ``undecided``, with the members that would decide it or, above the cap,
    the smallest effect the cap would detect (``row``: a :func:`power_table` row)."""
    verdict, n = row["pilot_verdict"], int(row["pilot_members"])
    if row["decided"]:
        return f"decided: {verdict}"
    over = row["members_needed"].startswith(">")
    more = (
        f"more than {cap} members would be needed: {cap} would show at most that there is no "
        f"effect of d_z ≥ {row['d_z_detectable_at_cap']:.2f}"
        if over
        else f"about {row['members_needed']} members would decide it"
    )
    if 0 < n_holds < n:
        who = deciding if deciding not in ("", "none") else "no deciding unknown found"
        return f"split ({n_holds}/{n} hold; {who}); {more}"
    return f"{'undecided at the cap' if over else 'undecided'} ({n_holds}/{n} hold); {more}"


def pilot_power(
    verdicts: pd.DataFrame,
    quantities: pd.DataFrame,
    claims: pd.DataFrame,
    cap: int,
    deciding: Mapping[str, str] | None = None,
) -> pd.DataFrame:
    """:func:`power_table` of a pilot panel, with each claim's :func:`robustness`: ``verdicts``
    and ``quantities`` of its members (:func:`analysis.panel.read_outcomes`; a member that lost a
    claim's device is left out of that claim, as the panel's test leaves it out), ``claims``
    (:func:`analysis.panel.panel_claims`) and ``deciding``, the unknowns that decide each claim
    (:func:`analysis.panel.decided_by`), in the claims' order."""
    counted = []
    for claim_id, v in verdicts.groupby("id", sort=False):
        complete = set(v.loc[v["verdict"] != LOST, "member"])
        q = quantities[(quantities["id"] == claim_id) & quantities["member"].isin(complete)]
        counted.append(q)
    thresholds = {s.id: s.thresholds for s in CLAIMS}
    table = power_table(
        pd.concat(counted, ignore_index=True),
        thresholds,
        dict(zip(claims["id"], claims["panel_verdict"], strict=True)),
        dict(zip(claims["id"], claims["n_members"], strict=True)),
        cap,
    )
    order = {i: k for k, i in enumerate(claims["id"])}
    table = table.sort_values("id", key=lambda c: c.map(order)).reset_index(drop=True)
    holds = dict(zip(claims["id"], claims["n_holds"], strict=True))
    deciding = deciding or {}
    table["robustness"] = [
        robustness(r, int(holds[r["id"]]), deciding.get(r["id"], "none"), cap)
        for _, r in table.iterrows()
    ]
    return table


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
