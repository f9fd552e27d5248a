"""Which drawn unknowns decide a claim: monotone, U-shaped and two-way dependence of the panel
members' margins, with the false discovery rate controlled over claims × parameters.

The method (chosen, and validated on synthetic members with known answers by
:mod:`analysis.studies.panel.dependence_validation`,
``results/tables/panel_dependence_validation.csv``):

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
  (:attr:`sims.studies.panel.Parameter.device`), nor can a pair with such a parameter; they stay in
  the family as the **negative control** (a report among them is a false one) and are never named as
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

from analysis.studies.panel.verdicts import claim_setup, margins

__all__ = [
    "FDR",
    "P_SHAPE",
    "bh_adjusted",
    "can_act",
    "deciding",
    "dependence",
    "negative_control",
    "screen",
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


def can_act(devices: Mapping[str, str], name: str, claim_id: str) -> bool:
    """False where parameter ``name`` belongs to the other setup than claim ``claim_id``'s
    (``devices``: parameter → its setup, or ``""`` for one of the experimenter's)."""
    device, setup = devices.get(name, ""), claim_setup(claim_id)
    return not (device and setup and device != setup)


def bh_adjusted(p: np.ndarray) -> np.ndarray:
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
                    "can_act": can_act(devices, name, claim_id),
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
                    "can_act": can_act(devices, names[i], claim_id)
                    and can_act(devices, names[j], claim_id),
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
    table["p_adjusted"] = bh_adjusted(table["p"].to_numpy())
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
