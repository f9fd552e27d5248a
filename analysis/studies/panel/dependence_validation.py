"""The dependence method (:mod:`analysis.studies.panel.dependence`) on synthetic members with known
answers: a monotone effect, a |x − x0| effect, an interaction of two unknowns, pure noise, on the
panel's own design; how often each is recovered and the false reports, beside Spearman's ρ and
Chatterjee's ξ (``results/tables/panel_dependence_validation.csv``)."""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd
from scipy import stats

from analysis.studies.panel.dependence import (
    FDR,
    P_SHAPE,
    bh_adjusted,
    can_act,
    screen,
)

__all__ = ["SCENARIOS", "positions", "validate", "validation_table"]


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
    can = np.array([[can_act(devices, p, i) for i in claim_ids] for p in names])  # k × c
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


def _reports(
    s: Mapping[str, np.ndarray], can: np.ndarray, pairs: np.ndarray, replicates: int
) -> tuple[np.ndarray, np.ndarray]:
    """The family's reports of :func:`screen`'s tests run on ``replicates`` stacked panels:
    (main: k × c × r, interaction: pairs × c × r), Benjamini–Hochberg per replicate."""
    k, c = can.shape
    main = s["main_p"].reshape(k * c, replicates)
    inter = s["interaction_p"].reshape(len(pairs) * c, replicates)
    adj = bh_adjusted(np.concatenate([main, inter]))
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
    xi_adj = bh_adjusted(xi_p.reshape(-1, replicates)).reshape(k, c, replicates)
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
