"""Which drawn unknowns decide a claim: monotone, U-shaped and two-way dependence of the panel
members' margins, with the false discovery rate controlled over claims × parameters.

The method (chosen, and validated on synthetic members with known answers by
:func:`validate`, ``results/tables/panel_dependence_validation.csv``):

- **One parameter** (a *main* test per claim and parameter): the rank regression
  ``rank(margin) = b0 + b1 z + b2 (z² − mean z²)``, z the parameter's rank scaled to (−1, 1),
  tested against ``rank(margin) = b0`` by the F-test on (b1, b2). It finds a monotone effect
  (b1) and a U- or ∩-shaped one (b2) in one test; its shape is told from b2's own t-test
  (``p < 0.05``: curved, with the rank of its vertex mapped back to the parameter's value), else
  from b1's sign (rising, falling). A parameter with two values (a count of ticks) has b1 alone.
- **Two parameters** (an *interaction* test per claim and pair): ``rank(margin) = b0 + b1 z_i +
  b2 z_j + b3 z_i z_j`` against the model without b3, by the F-test on b3.
- **Multiplicity**: Benjamini–Hochberg at :data:`FDR` over the whole family: every claim × every
  parameter (main) and every claim × every pair (interaction), those that cannot act included — a
  parameter of the other setup cannot act on a setup's claim
  (:attr:`sims.panel.Parameter.device`), nor can a pair with such a parameter; they stay in the
  family as the **negative control** (a report among them is a false one) and are never named as
  deciding.

Why this and not the alternatives (the validation's figures are in docs/panel.md): Spearman's
ρ (the panel's earlier method) misses a |x − x₀| effect entirely; Chatterjee's ξ
(:func:`scipy.stats.chatterjeexi`, model-free) finds any functional dependence but, at a panel's
few dozen members, with far less power than a regression for the shapes a claim's margin takes;
a partial rank correlation over 26 parameters leaves too few degrees of freedom at 48 members
(and none at the pilot's 12). Ranks make the regression insensitive to the margin's scale and to
a monotone transformation of either variable; the F-tests' error rate on rank data is checked by
the validation's pure-noise panels.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd
from scipy import stats

from analysis.panel import claim_setup, margins

__all__ = [
    "FDR",
    "P_SHAPE",
    "deciding",
    "dependence",
    "negative_control",
    "positions",
    "screen",
    "validate",
    "validation_table",
    "written",
]

#: The false discovery rate controlled over the family (Benjamini–Hochberg).
FDR = 0.05
#: The level of b2's own t-test that calls a reported main effect curved.
P_SHAPE = 0.05


def _scaled_ranks(x: np.ndarray) -> np.ndarray:
    """Ranks (ties averaged) scaled to (−1, 1) along axis 0."""
    n = x.shape[0]
    return (stats.rankdata(x, axis=0) - (n + 1) / 2) / (n / 2)


def _fit(design: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray, int]:
    """Least squares of every column of ``y`` on ``design``: (coefficients, residual sums of
    squares, rank of the design)."""
    if design.shape[0] <= design.shape[1]:  # no residual: nothing to test (rank n)
        return np.zeros((design.shape[1], y.shape[1])), np.zeros(y.shape[1]), design.shape[0]
    q, r = np.linalg.qr(design)
    diag = np.abs(np.diag(r))
    if diag.min() <= 1e-10 * diag.max():  # a dependent column: least squares the slow way
        coef, _, rank, _ = np.linalg.lstsq(design, y, rcond=None)
        resid = y - design @ coef
        return coef, np.einsum("ij,ij->j", resid, resid), int(rank)
    qy = q.T @ y
    rss = np.maximum(np.einsum("ij,ij->j", y, y) - np.einsum("ij,ij->j", qy, qy), 0.0)
    return np.linalg.solve(r, qy), rss, design.shape[1]


def _f_p(rss_small: np.ndarray, rss_big: np.ndarray, df1: int, df2: int) -> np.ndarray:
    """p of the F-test of the bigger model's ``df1`` extra terms (``df2`` residual df)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        f = ((rss_small - rss_big) / df1) / (rss_big / df2)
        p = stats.f.sf(f, df1, df2)
    return np.where(rss_small > 0, p, np.nan)


def screen(x: np.ndarray, y: np.ndarray) -> dict[str, np.ndarray]:
    """The raw tests of every column of ``y`` (n members × c margins) on the parameters ``x``
    (n × k), all members complete.

    Returns arrays: ``main_p`` (k × c), ``curved_p`` (k × c, b2's t-test; NaN with two values),
    ``b1``, ``b2`` (k × c), ``vertex_rank`` (k × c, the fitted parabola's vertex as a rank
    1 … n), ``r2`` (k × c, the share of the rank variance the parameter's terms explain),
    ``pairs`` (p × 2 indices), ``interaction_p`` (p × c), ``interaction_b`` (p × c).
    """
    x, y = np.asarray(x, float), np.asarray(y, float)
    n, k = x.shape
    ry = stats.rankdata(y, axis=0)
    ry = ry - ry.mean(axis=0)
    rss0 = np.einsum("ij,ij->j", ry, ry)
    z = _scaled_ranks(x)
    ones = np.ones((n, 1))
    c = y.shape[1]
    out = {name: np.full((k, c), np.nan) for name in ("main_p", "curved_p", "b1", "b2", "r2")}
    out["vertex_rank"] = np.full((k, c), np.nan)
    for j in range(k):
        zj = z[:, j]
        two_valued = len(np.unique(zj)) < 3
        cols = [ones, zj[:, None]] + ([] if two_valued else [(zj**2 - (zj**2).mean())[:, None]])
        design = np.hstack(cols)
        coef, rss, rank = _fit(design, ry)
        df1, df2 = rank - 1, n - rank
        if df1 < 1 or df2 < 1:
            continue
        out["main_p"][j] = _f_p(rss0, rss, df1, df2)
        with np.errstate(divide="ignore", invalid="ignore"):
            out["r2"][j] = np.where(rss0 > 0, 1 - rss / rss0, np.nan)
        out["b1"][j] = coef[1]
        if not two_valued:
            out["b2"][j] = coef[2]
            sigma2 = rss / df2
            cov = np.linalg.pinv(design.T @ design)
            with np.errstate(divide="ignore", invalid="ignore"):
                t = coef[2] / np.sqrt(sigma2 * cov[2, 2])
                out["curved_p"][j] = np.where(rss0 > 0, 2 * stats.t.sf(np.abs(t), df2), np.nan)
                vertex = -coef[1] / (2 * coef[2])  # in z; z = (rank − (n + 1)/2) / (n/2)
            out["vertex_rank"][j] = vertex * n / 2 + (n + 1) / 2
    pairs = np.array(list(itertools.combinations(range(k), 2)), dtype=int).reshape(-1, 2)
    inter_p = np.full((len(pairs), c), np.nan)
    inter_b = np.full((len(pairs), c), np.nan)
    for m, (i, j) in enumerate(pairs):
        small = np.hstack([ones, z[:, [i, j]]])
        big = np.hstack([small, (z[:, i] * z[:, j])[:, None]])
        _, rss_s, rank_s = _fit(small, ry)
        coef, rss_b, rank_b = _fit(big, ry)
        if rank_b <= rank_s or n - rank_b < 1:
            continue
        inter_p[m] = _f_p(rss_s, rss_b, rank_b - rank_s, n - rank_b)
        inter_b[m] = coef[3]
    out["pairs"], out["interaction_p"], out["interaction_b"] = pairs, inter_p, inter_b
    return out


def _bh(p: np.ndarray) -> np.ndarray:
    """Benjamini–Hochberg adjusted p of the finite entries along axis 0 (NaN stays NaN)."""
    p = np.asarray(p, float)
    if p.size == 0:
        return p.copy()
    if np.isfinite(p).all():
        return stats.false_discovery_control(p, axis=0, method="bh")
    out = np.full(p.shape, np.nan)
    for col in range(p.shape[1]) if p.ndim == 2 else [None]:
        v = p[:, col] if col is not None else p
        ok = np.isfinite(v)
        adj = np.full(v.shape, np.nan)
        if ok.any():
            adj[ok] = stats.false_discovery_control(v[ok], method="bh")
        if col is None:
            out = adj
        else:
            out[:, col] = adj
    return out


def _shape(b1: float, b2: float, curved_p: float, vertex_rank: float, xs: np.ndarray) -> str:
    """``rising``/``falling``, or ``U-shaped``/``∩-shaped`` with the parameter's value at the
    vertex where b2's own test passes and the vertex lies inside the members' range."""
    n = len(xs)
    if curved_p < P_SHAPE and 1 <= vertex_rank <= n:
        value = float(np.interp(vertex_rank, np.arange(1, n + 1), np.sort(xs)))
        return f"{'U-shaped, lowest' if b2 > 0 else '∩-shaped, highest'} near {value:.3g}"
    return "rising" if b1 > 0 else "falling"


COLUMNS = [
    "id",
    "kind",
    "parameter",
    "partner",
    "members",
    "r2",
    "shape",
    "p",
    "p_adjusted",
    "can_act",
    "reported",
]


def _rows(
    claim_ids: Sequence[str],
    names: Sequence[str],
    x: np.ndarray,
    s: Mapping[str, np.ndarray],
    devices: Mapping[str, str],
) -> list[dict]:
    n = x.shape[0]
    rows = []
    for c, claim_id in enumerate(claim_ids):
        for j, name in enumerate(names):
            rows.append(
                {
                    "id": claim_id,
                    "kind": "main",
                    "parameter": name,
                    "partner": "",
                    "members": n,
                    "r2": s["r2"][j, c],
                    "shape": _shape(
                        s["b1"][j, c],
                        s["b2"][j, c],
                        s["curved_p"][j, c],
                        s["vertex_rank"][j, c],
                        x[:, j],
                    ),
                    "p": s["main_p"][j, c],
                    "can_act": _acts(devices, name, claim_id),
                }
            )
        for m, (i, j) in enumerate(s["pairs"]):
            b = s["interaction_b"][m, c]
            rows.append(
                {
                    "id": claim_id,
                    "kind": "interaction",
                    "parameter": names[i],
                    "partner": names[j],
                    "members": n,
                    "r2": math.nan,
                    "shape": "reinforcing" if b > 0 else "opposing",
                    "p": s["interaction_p"][m, c],
                    "can_act": _acts(devices, names[i], claim_id)
                    and _acts(devices, names[j], claim_id),
                }
            )
    return rows


def dependence(
    quantities: pd.DataFrame,
    members: pd.DataFrame,
    parameters: Sequence[str],
    devices: Mapping[str, str] | None = None,
) -> pd.DataFrame:
    """Every test of the family (module's method) on the panel: one row per claim and parameter
    (``kind`` main) and per claim and pair (``kind`` interaction), with its members, r2 (main:
    the share of the margin's rank variance the parameter explains), shape, p, p_adjusted
    (Benjamini–Hochberg over the whole family), can_act and reported (p_adjusted < :data:`FDR`
    and can_act).

    ``quantities``: member plus :func:`analysis.claims.quantities_frame`'s columns (a member that
    lost a claim's device has none for it: the claim's tests use the members it has);
    ``members``: member and the ``parameters``' columns; ``devices``: parameter → setup.
    """
    devices = devices or {}
    m = margins(quantities).pivot(index="member", columns="id", values="margin")
    m = m[list(dict.fromkeys(margins(quantities)["id"]))]
    params = members.set_index("member")[list(parameters)]
    rows = []
    # claims measured on the same members share one screen
    for _, claim_ids in m.notna().T.groupby(list(m.index), sort=False).groups.items():
        claim_ids = list(claim_ids)
        have = m[claim_ids].dropna().index
        if len(have) < 4:
            continue
        x = params.loc[have].to_numpy(float)
        s = screen(x, m.loc[have, claim_ids].to_numpy(float))
        rows += _rows(claim_ids, list(parameters), x, s, devices)
    table = pd.DataFrame(rows, columns=[c for c in COLUMNS if c not in ("p_adjusted", "reported")])
    order = {i: k for k, i in enumerate(m.columns)}
    table = table.sort_values("id", key=lambda c: c.map(order), kind="stable").reset_index(
        drop=True
    )
    table["p_adjusted"] = _bh(table["p"].to_numpy())
    table["reported"] = (table["p_adjusted"] < FDR) & table["can_act"]
    return table[COLUMNS]


def written(table: pd.DataFrame) -> pd.DataFrame:
    """The part of :func:`dependence`'s family that ``tables/panel_dependence.csv`` keeps: every
    main test, and the interaction tests with p < 0.05 before the correction (every report and
    every negative-control pass is among them), with ``family``, the number of tests the
    correction ran over, and ``family_cannot_act``, how many of them could not act."""
    keep = (table["kind"] == "main") | (table["p"] < FDR)
    out = table[keep].copy()
    out["family"] = int(table["p"].notna().sum())
    out["family_cannot_act"] = int((~table["can_act"].astype(bool) & table["p"].notna()).sum())
    return out.reset_index(drop=True)


def _describe(r) -> str:
    if r.kind == "interaction":
        return f"{r.parameter} × {r.partner} ({r.shape}, q {r.p_adjusted:.1g})"
    return f"{r.parameter} ({r.shape}, R² {r.r2:.2f}, q {r.p_adjusted:.1g})"


#: The most unknowns :func:`deciding` names for a claim (the rest counted): a table cell's worth.
MAX_NAMED = 3


def deciding(table: pd.DataFrame) -> dict[str, str]:
    """Per claim: its reported unknowns, strongest first (``name (shape, R², q)``; a pair as
    ``a × b``), at most :data:`MAX_NAMED` of them and how many more, or "none"."""
    out = {}
    for claim_id, rows in table.groupby("id", sort=False):
        rep = rows[rows["reported"].astype(bool)].sort_values(["p_adjusted", "kind"], kind="stable")
        named = [_describe(r) for r in rep.head(MAX_NAMED).itertuples()]
        if len(rep) > MAX_NAMED:
            named.append(f"{len(rep) - MAX_NAMED} more (tables/panel_dependence.csv)")
        out[claim_id] = "; ".join(named) or "none"
    return out


def negative_control(table: pd.DataFrame) -> tuple[int, int]:
    """(tests that cannot act, how many of them pass the family's adjusted threshold): every such
    pass is a false report the method would have made."""
    cannot = table[~table["can_act"].astype(bool) & table["p"].notna()]
    return len(cannot), int((cannot["p_adjusted"] < FDR).sum())


#: The synthetic members' scenarios (:func:`validate`): the margin of one claim is a known
#: function of the parameters' positions u ∈ [0, 1] in their ranges; every other claim's is noise.
SCENARIOS = ("monotone", "|x − x0|", "interaction", "noise")


def _truth(scenario: str, u: np.ndarray, which: Sequence[int]) -> np.ndarray:
    if scenario == "monotone":
        return u[:, which[0]]
    if scenario == "|x − x0|":
        return np.abs(u[:, which[0]] - 0.5)
    if scenario == "interaction":
        return (u[:, which[0]] - 0.5) * (u[:, which[1]] - 0.5)
    return np.zeros(len(u))


def validate(
    u: np.ndarray,
    names: Sequence[str],
    claim_ids: Sequence[str],
    devices: Mapping[str, str],
    which: Mapping[str, Sequence[str]],
    r2_levels: Sequence[float],
    replicates: int,
    seed: int,
) -> pd.DataFrame:
    """The method (:func:`screen`, Benjamini–Hochberg over the whole family) on synthetic
    panels with known answers, beside Spearman's ρ (Bonferroni over a claim's parameters, the
    panel's earlier method) and Chatterjee's ξ (Benjamini–Hochberg) for the one-parameter
    scenarios.

    ``u``: the members' parameter positions in their ranges (n × k, the panel's own design);
    ``claim_ids``: the synthetic claims (the first carries the effect, the others are noise);
    ``which``: per scenario the parameter names of its effect; ``r2_levels``: the share of the
    effect claim's variance the effect explains; ``replicates`` noise draws each (seeded).

    Returns one row per scenario, R² and method: replicates, recovered (the share of replicates
    in which the effect is reported, with the right shape: rising, U-shaped, the pair), false
    reports per replicate, any_false (the share of replicates with one or more false report) and
    fdp (the mean false discovery proportion, the rate Benjamini–Hochberg bounds by :data:`FDR`).
    """
    rng = np.random.default_rng(seed)
    n, k = u.shape
    c = len(claim_ids)
    idx = {name: j for j, name in enumerate(names)}
    can = np.array([[_acts(devices, p, i) for i in claim_ids] for p in names])  # k × c
    pairs = np.array(list(itertools.combinations(range(k), 2)), dtype=int)
    rows = []
    for scenario in SCENARIOS:
        cols = [idx[p] for p in which.get(scenario, [])]
        g = _truth(scenario, u, cols)
        for r2 in r2_levels if scenario != "noise" else [0.0]:
            y = rng.standard_normal((n, c, replicates))
            if scenario != "noise":
                g_std = (g - g.mean()) / g.std()
                y[:, 0, :] = math.sqrt(r2) * g_std[:, None] + math.sqrt(1 - r2) * y[:, 0, :]
            flat = y.reshape(n, c * replicates)
            s = screen(u, flat)
            truth_main, truth_inter = _planted(scenario, cols, pairs, (k, c))
            rep_main, rep_inter = _reports(s, can, pairs, replicates)
            false = (rep_main & ~truth_main[:, :, None]).sum((0, 1)) + (
                rep_inter & ~truth_inter[:, :, None]
            ).sum((0, 1))
            hit = _recovered(scenario, s, cols, rep_main, rep_inter[truth_inter], (k, c, n))
            reports = rep_main.sum((0, 1)) + rep_inter.sum((0, 1))
            method = "rank regression, BH over the family (this)"
            rows.append(_row(scenario, r2, method, n, hit, false, reports))
            if scenario != "interaction":  # the alternatives: one-parameter tests only
                for method, rep in _alternatives(u, flat.reshape(n, c, replicates), can):
                    false_m = (rep & ~truth_main[:, :, None]).sum((0, 1))
                    hit_m = rep[cols[0], 0] if cols else np.zeros(replicates, bool)
                    rows.append(_row(scenario, r2, method, n, hit_m, false_m, rep.sum((0, 1))))
    return pd.DataFrame(rows)


def _planted(scenario, cols, pairs, shape) -> tuple[np.ndarray, np.ndarray]:
    """Where the effect is planted: (main: k × c, interaction: pairs × c) masks."""
    truth_main = np.zeros(shape, bool)
    truth_inter = np.zeros((len(pairs), shape[1]), bool)
    if scenario in ("monotone", "|x − x0|"):
        truth_main[cols[0], 0] = True
    elif scenario == "interaction":
        truth_inter[(pairs[:, 0] == min(cols)) & (pairs[:, 1] == max(cols)), 0] = True
    return truth_main, truth_inter


def _acts(devices: Mapping[str, str], name: str, claim_id: str) -> bool:
    device, setup = devices.get(name, ""), claim_setup(claim_id)
    return not (device and setup and device != setup)


def _reports(
    s: Mapping[str, np.ndarray], can: np.ndarray, pairs: np.ndarray, replicates: int
) -> tuple[np.ndarray, np.ndarray]:
    """The family's reports of :func:`screen`'s tests run on ``replicates`` stacked panels:
    (main: k × c × r, interaction: pairs × c × r), Benjamini–Hochberg per replicate."""
    k, c = can.shape
    main = s["main_p"].reshape(k * c, replicates)
    inter = s["interaction_p"].reshape(len(pairs) * c, replicates)
    adj = _bh(np.concatenate([main, inter]))
    can_pair = can[pairs[:, 0]] & can[pairs[:, 1]]
    rep_main = (adj[: k * c].reshape(k, c, replicates) < FDR) & can[:, :, None]
    rep_inter = (adj[k * c :].reshape(len(pairs), c, replicates) < FDR) & can_pair[:, :, None]
    return rep_main, rep_inter


def _recovered(scenario, s, cols, rep_main, rep_pair, shape) -> np.ndarray:
    """Per replicate: the planted effect reported with the right shape (rising; U-shaped with its
    vertex inside the members' range; the pair)."""
    k, c, n = shape
    replicates = rep_main.shape[2]
    if scenario == "interaction":
        return rep_pair[0]
    if scenario not in ("monotone", "|x − x0|"):
        return np.zeros(replicates, bool)
    j = cols[0]

    def at(key: str) -> np.ndarray:
        return s[key].reshape(k, c, replicates)[j, 0]

    curved = (at("curved_p") < P_SHAPE) & (at("vertex_rank") >= 1) & (at("vertex_rank") <= n)
    right = ~curved & (at("b1") > 0) if scenario == "monotone" else curved & (at("b2") > 0)
    return rep_main[j, 0] & right


def _alternatives(u: np.ndarray, y: np.ndarray, can: np.ndarray):
    """The earlier and the model-free methods' reports on the same panels (``y``: n × c × r):
    Spearman's ρ with Bonferroni over a claim's parameters that can act, and Chatterjee's ξ with
    Benjamini–Hochberg over claims × parameters."""
    n, c, replicates = y.shape
    k = u.shape[1]
    ranks = stats.rankdata(y, axis=0)
    ry = (ranks - ranks.mean(0)) / ranks.std(0)
    rho_p = np.empty((k, c, replicates))
    xi_p = np.empty((k, c, replicates))
    for j in range(k):
        rx = stats.rankdata(u[:, j])
        rx = (rx - rx.mean()) / rx.std()
        rho = np.einsum("i,icr->cr", rx, ry) / n
        t = rho * np.sqrt((n - 2) / np.clip(1 - rho**2, 1e-300, None))
        rho_p[j] = 2 * stats.t.sf(np.abs(t), n - 2)
        x = np.broadcast_to(u[:, j][:, None, None], y.shape)
        xi_p[j] = stats.chatterjeexi(x, y, axis=0, y_continuous=True).pvalue
    limit = FDR / can.sum(0)
    rep_rho = (rho_p < limit[None, :, None]) & can[:, :, None]
    xi_adj = _bh(xi_p.reshape(-1, replicates)).reshape(k, c, replicates)
    return [
        ("Spearman's ρ, Bonferroni per claim (before)", rep_rho),
        ("Chatterjee's ξ, BH over claims × parameters", (xi_adj < FDR) & can[:, :, None]),
    ]


VALIDATION_COLUMNS = [
    "scenario",
    "r2",
    "method",
    "members",
    "replicates",
    "recovered",
    "false_per_replicate",
    "any_false",
    "fdp",
]


def _row(scenario, r2, method, n, hit, false, reports) -> dict:
    fdp = np.where(reports > 0, false / np.maximum(reports, 1), 0.0)
    return {
        "scenario": scenario,
        "r2": r2,
        "method": method,
        "members": n,
        "replicates": len(hit),
        "recovered": float(np.mean(hit)),
        "false_per_replicate": float(np.mean(false)),
        "any_false": float(np.mean(false > 0)),
        "fdp": float(np.mean(fdp)),
    }


#: The validation's settings (chosen): the effect rides on a Setup B claim (so the other setup's
#: parameters are its negative control), on unknowns of the kinds the panel meets — the hand's
#: stiffness (monotone), the gravity model's mass error about zero (the |x − x0| of S2.3-b,
#: x0 the middle of its range), B's stiction ratio × Stribeck velocity (an interaction); the
#: shares of variance 0.3, 0.5 and 0.7 span a weak to a dominant unknown; 200 noise draws put a
#: rate's standard error at about 3 points or less (1.5 at 5 %).
VALIDATION = {
    "claim": "S2.3-b",
    "which": {
        "monotone": ["hand_stiffness_n_per_m"],
        "|x − x0|": ["gravity_model_mass_error"],
        "interaction": ["b_stiction_ratio", "b_stribeck_velocity_rad_per_s"],
    },
    "r2_levels": (0.3, 0.5, 0.7),
    "replicates": 200,
    "seed": 0,
}


def positions(members: Sequence[Mapping[str, float]], ranges: Mapping[str, Mapping]) -> np.ndarray:
    """The members' parameter values as positions in their ranges, u ∈ [0, 1] (in the logarithm
    for a log-scaled range): members × parameters in ``ranges``' order."""
    u = np.empty((len(members), len(ranges)))
    for j, (name, r) in enumerate(ranges.items()):
        low, high = float(r["low"]), float(r["high"])
        x = np.array([m[name] for m in members], float)
        if r.get("scale", "linear") == "log":
            x, low, high = np.log(x), math.log(low), math.log(high)
        u[:, j] = (x - low) / (high - low)
    return u


def validation_table(
    members: Sequence[Mapping[str, float]],
    ranges: Mapping[str, Mapping],
    pilot_members: int,
    devices: Mapping[str, str],
) -> pd.DataFrame:
    """:func:`validate` with :data:`VALIDATION` on the panel's own design: all its members, then
    the pilot's alone (``members``: every member's drawn values, member 0 first)."""
    from analysis.claims import CLAIMS

    names = [n for n in ranges if n in members[0]]
    ranges = {n: ranges[n] for n in names}
    claim = VALIDATION["claim"]
    claim_ids = [claim] + [s.id for s in CLAIMS if s.id != claim]
    u = positions(members, ranges)
    # the smallest panel tested: 8 members leave the interaction test 4 residual degrees of freedom
    sizes = [n for n in dict.fromkeys([len(members), pilot_members]) if 8 <= n <= len(members)]
    if not sizes:
        return pd.DataFrame(columns=VALIDATION_COLUMNS)
    parts = [
        validate(
            u[:size],
            names,
            claim_ids,
            devices,
            VALIDATION["which"],
            VALIDATION["r2_levels"],
            VALIDATION["replicates"],
            VALIDATION["seed"],
        )
        for size in sizes
    ]
    return pd.concat(parts, ignore_index=True)
