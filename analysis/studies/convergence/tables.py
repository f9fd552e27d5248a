"""The convergence study's tables: each step's session statistics against the finest step's.

Each session is reduced to its means (:func:`session_means`), and every statistic at every step
compared with the finest step's by a paired difference over the seeds (the same seed: the same
experimenter's noise), its confidence interval and a two-sample Kolmogorov–Smirnov test of the
session means (:func:`step_table`). The unit of replication is the session: a session's windows
are not independent samples. :func:`chosen_step` names the coarsest step at which every statistic
of a setup agrees with the finest.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np
import pandas as pd
from scipy import stats

from analysis.studies.convergence.batch import SESSION

__all__ = [
    "SEC6_METRICS",
    "chosen_step",
    "identified_table",
    "session_means",
    "step_table",
    "study_tolerances",
]

#: Sec. 6.2's per-movement metrics whose session means the study compares (analysis.hold), beside
#: the share of movements that came to rest on the encoder.
SEC6_METRICS = ("peak_force_n", "hold_travel_m", "hold_velocity_rms_m_per_s")


def session_means(rows: pd.DataFrame) -> pd.DataFrame:
    """Each session's statistics, one row per session and statistic (``statistic``, ``value``):
    ``stopped`` (1 where the lab's stop rule ended it, else 0); Sec. 5's mean peak force per
    direction over the windows it reached (``peak_force_n <direction>``); Sec. 6.2's mean of
    each of :data:`SEC6_METRICS` over its movements and ``share_at_rest`` (the movements whose
    encoder came to rest). A lost session gives none."""
    ok = rows[rows["status"] == "ok"]
    out = []
    for key, session in ok.groupby(SESSION, sort=False):
        head = dict(zip(SESSION, key, strict=True))
        stopped = float(session["stopped_s"].notna().any())
        out.append({**head, "statistic": "stopped", "value": stopped})
        if "peak_force_n" not in session.columns:
            continue
        session = session.dropna(subset=["peak_force_n"])
        if session.empty:
            continue
        if head["experiment"] == "sec5":
            for direction, group in session.groupby("direction"):
                value = group["peak_force_n"].mean()
                out.append({**head, "statistic": f"peak_force_n {direction}", "value": value})
        else:
            for metric in SEC6_METRICS:
                out.append({**head, "statistic": metric, "value": session[metric].mean()})
            rest = session["time_to_rest_s"].notna().mean()
            out.append({**head, "statistic": "share_at_rest", "value": rest})
    return pd.DataFrame(out, columns=[*SESSION, "statistic", "value"])


def _paired(x: np.ndarray, ref: np.ndarray, confidence: float) -> tuple[float, float, float, float]:
    """(mean difference, its interval's low and high ends, the paired t's p) of x − ref over
    seeds; NaN where fewer than two pairs, an interval of width 0 (p NaN) where they are equal."""
    d = x - ref
    n = len(d)
    if n < 2:
        return math.nan, math.nan, math.nan, math.nan
    mean, sem = float(d.mean()), float(d.std(ddof=1) / math.sqrt(n))
    if sem <= 1e-12 * max(1.0, abs(mean)):  # the same shift in every seed (to rounding)
        return mean, mean, mean, math.nan
    half = float(stats.t.ppf((1 + confidence) / 2, n - 1)) * sem
    return mean, mean - half, mean + half, float(stats.ttest_rel(x, ref).pvalue)


def _agrees(low: float, high: float, tolerance: float) -> bool:
    """An interval that holds 0, or lies within ± ``tolerance``; a missing one does not."""
    if math.isnan(low):
        return False
    return bool(low <= 0 <= high or max(abs(low), abs(high)) <= tolerance)


def step_table(
    sessions: pd.DataFrame,
    confidence: float,
    tolerances: Mapping[str, float] | None = None,
    confirm_from: int | None = None,
) -> pd.DataFrame:
    """Per setup, experiment, case, statistic and step: the sessions' mean and sd over seeds, the
    paired difference against the finest step with its ``confidence`` interval and p, the
    two-sample Kolmogorov–Smirnov p of the two steps' session means, and ``agrees``: the interval
    holds 0, or lies within ± the statistic's tolerance (``tolerances``: a statistic's name, its
    direction aside → a difference the rig does not resolve, in its unit; none: 0).

    Seeds from ``confirm_from`` on are the confirmation's, fresh: they are left out of the
    screen above and compared apart (``confirm_n``, ``confirm_difference``, ``confirm_low``,
    ``confirm_high``); a screen's disagreement stands only where their interval disagrees too,
    on the same side."""
    tolerances = tolerances or {}
    rows = []
    keys = ["setup", "experiment", "case", "statistic"]
    for key, group in sessions.groupby(keys, sort=False):
        by_step = group.pivot(index="seed", columns="substeps", values="value")
        fresh = (
            by_step.iloc[0:0] if confirm_from is None else by_step[by_step.index >= confirm_from]
        )
        by_step = by_step.drop(fresh.index)
        finest = max(by_step.columns)
        tolerance = tolerances.get(key[3].split(" ")[0], 0.0)
        for k in sorted(by_step.columns):
            row = dict(zip(keys, key, strict=True)) | _step_row(by_step, k, finest, confidence)
            row["agrees"] = bool(k == finest) or _agrees(row["low"], row["high"], tolerance)
            row |= _confirmation(fresh, k, finest, confidence)
            if not row["agrees"] and row["confirm_n"] >= 2:
                same_side = math.copysign(1, row["confirm_difference"]) == math.copysign(
                    1, row["difference"]
                )
                low, high = row["confirm_low"], row["confirm_high"]
                row["agrees"] = not same_side or _agrees(low, high, tolerance)
            rows.append(row)
    return pd.DataFrame(rows)


def _step_row(by_step: pd.DataFrame, k: int, finest: int, confidence: float) -> dict:
    """The screen's columns of one step: its sessions and their paired difference with the
    finest step's (NaN at the finest step itself)."""
    values = by_step[k].dropna().to_numpy()
    row = {
        "substeps": int(k),
        "finest": int(finest),
        "n_sessions": len(values),
        "mean": float(values.mean()) if len(values) else math.nan,
        "sd": float(values.std(ddof=1)) if len(values) > 1 else math.nan,
    }
    if k == finest:
        return row | dict.fromkeys(("difference", "low", "high", "p_paired", "p_ks"), math.nan)
    pair = by_step[[k, finest]].dropna()
    diff, low, high, p = _paired(pair[k].to_numpy(), pair[finest].to_numpy(), confidence)
    ks = stats.ks_2samp(values, by_step[finest].dropna().to_numpy()).pvalue
    return row | {"difference": diff, "low": low, "high": high, "p_paired": p, "p_ks": float(ks)}


def _confirmation(fresh: pd.DataFrame, k: int, finest: int, confidence: float) -> dict:
    """The confirmation's columns of one step: its fresh seeds' paired difference with the
    finest step's (``confirm_n`` 0 and NaN where it has none)."""
    names = ("confirm_difference", "confirm_low", "confirm_high")
    if k == finest or k not in fresh.columns or finest not in fresh.columns:
        return {"confirm_n": 0} | dict.fromkeys(names, math.nan)
    pair = fresh[[k, finest]].dropna()
    diff, low, high, _ = _paired(pair[k].to_numpy(), pair[finest].to_numpy(), confidence)
    return {"confirm_n": len(pair)} | dict(zip(names, (diff, low, high), strict=True))


def study_tolerances(study: Mapping) -> dict[str, float]:
    """The tolerances of the ``convergence`` section by statistic (:func:`step_table`'s)."""
    return {
        "peak_force_n": study["force_tolerance_n"],
        "hold_travel_m": study["travel_tolerance_m"],
        "hold_velocity_rms_m_per_s": study["velocity_tolerance_m_per_s"],
    }


def chosen_step(table: pd.DataFrame) -> pd.DataFrame:
    """Per setup and step: how many statistics disagree with the finest step's (``disagree``),
    and ``chosen``: the coarsest step at which they all agree, and at every finer step too (a
    coarse step that agrees by chance while a finer one does not is not taken)."""
    out = []
    for setup, group in table.groupby("setup", sort=True):
        counts = (~group["agrees"]).groupby(group["substeps"]).sum()
        steps = sorted(counts.index)
        converged = [k for i, k in enumerate(steps) if all(counts[j] == 0 for j in steps[i:])]
        coarsest = converged[0] if converged else math.nan
        for k in sorted(counts.index):
            out.append(
                {
                    "setup": setup,
                    "substeps": int(k),
                    "statistics": int((group["substeps"] == k).sum()),
                    "disagree": int(counts[k]),
                    "chosen": bool(k == coarsest),
                }
            )
    return pd.DataFrame(out)


def identified_table(identified: pd.DataFrame) -> pd.DataFrame:
    """The identification's own convergence: per setup, joint and identified level (F_p, F_n,
    Φ's slope), its value at each step and its change against the finest step (%). One
    identification a step: a deterministic run, so no interval."""
    rows = []
    for (setup, joint), group in identified.groupby(["setup", "joint"], sort=True):
        finest = group.loc[group["substeps"].idxmax()]
        for _, row in group.sort_values("substeps").iterrows():
            for name in ("F_p", "F_n", "phi_slope"):
                ref = finest[name]
                change = 100 * (row[name] - ref) / abs(ref) if ref else math.nan
                rows.append(
                    {
                        "setup": setup,
                        "joint": int(joint),
                        "level": name,
                        "substeps": int(row["substeps"]),
                        "value": float(row[name]),
                        "change_pct": float(change),
                    }
                )
    return pd.DataFrame(rows)
