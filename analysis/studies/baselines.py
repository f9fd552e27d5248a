"""The proposed method against the field's compensators (cases CV, LuGre, DOB; docs/baselines.md).

One configuration's Sec. 5 peaks, PD beside each baseline, per setup and direction:

- **summary**: mean, sd and n of the peak force per setup, case and direction, with the time the
  lab's stop rule ended the case's session (blank where it ran to its end);
- **comparisons**: PD against each baseline in each direction, Student's t-test over the windows
  (as the paper's), its p-values Holm-corrected over the setup's family (every baseline ×
  direction), and the outcome by the claims' rules (docs/claims.md): a stopped case counts as the
  larger against one that completed; two stopped cases are not told apart; a case whose session
  left the physical regime (a study's, :mod:`sims.regime`) makes the comparison ``lost``.

The unit of replication is the window of one session per case, as in the paper's own tests: the
p-values say how far one experimenter's sessions on one device differ, not how any experimenter's
would. Over the panel (:mod:`analysis.studies.panel.baselines`) the unit is the member.
"""

from __future__ import annotations

from collections.abc import Collection, Mapping, Sequence

import numpy as np
import pandas as pd
from scipy import stats

from analysis.stats import stars, summarize
from analysis.verdict_rules import Comparison, lower

__all__ = [
    "ALPHA",
    "OUTCOMES",
    "claims",
    "claims_markdown",
    "compare_with",
    "holm",
    "lost_cases",
    "make_tables",
    "markdown",
    "summary_with_stops",
]

#: The family-wise level of the comparisons (chosen: the paper's 0.05).
ALPHA = 0.05
#: The outcomes of one comparison, as its table writes them.
OUTCOMES = ("PD smaller", "baseline smaller", "no difference", "both stopped", "lost")


def holm(p: Sequence[float]) -> np.ndarray:
    """Holm's step-down adjusted p-values (Holm 1979), in the order given.

    The k-th smallest of m p-values is multiplied by m − k + 1, made non-decreasing along the
    sorted order and capped at 1 (scipy has no Holm; ``scipy.stats.false_discovery_control``
    controls the false discovery rate, not the family-wise error).

    Examples
    --------
    >>> holm([0.01, 0.04, 0.03, 0.005]).round(3).tolist()
    [0.03, 0.06, 0.06, 0.02]
    """
    p = np.asarray(p, dtype=float)
    m = len(p)
    if m == 0:
        return p
    order = np.argsort(p, kind="stable")
    scaled = p[order] * (m - np.arange(m))
    adjusted = np.minimum(np.maximum.accumulate(scaled), 1.0)
    out = np.empty(m)
    out[order] = adjusted
    return out


def summary_with_stops(
    peaks: pd.DataFrame, stopped: pd.DataFrame, cases: Sequence[str] | None = None
) -> pd.DataFrame:
    """:func:`analysis.stats.summarize` with ``stopped_s``: when the lab's stop rule ended the
    case's session (the earliest over seeds; NaN where none was stopped). Every case (of
    ``cases``, default: those with a window) has a row in every direction of its setup: n = 0
    where its session was stopped before a window there."""
    out = summarize(peaks)
    full = [
        (setup, case, direction)
        for setup, group in peaks.groupby("setup", sort=False)
        for case in (cases or dict.fromkeys(group["case"]))
        for direction in dict.fromkeys(group["direction"])
    ]
    out = out.set_index(["setup", "case", "direction"]).reindex(full).reset_index()
    out["n"] = out["n"].fillna(0).astype(int)
    stops = _stops(stopped)
    out["stopped_s"] = [
        stops.get((s, c), np.nan) for s, c in zip(out["setup"], out["case"], strict=True)
    ]
    return out


def _stops(stopped: pd.DataFrame) -> dict[tuple[str, str], float]:
    sec5 = stopped[stopped["experiment"] == "sec5"]
    return sec5.groupby(["setup", "case"])["time_s"].min().to_dict()


def lost_cases(logs: Sequence[str]) -> set[tuple[str, str]]:
    """The (setup, case) of the Sec. 5 sessions among ``logs`` that left the physical regime
    (the ``lost`` entry of their ``/config``: a study's sessions only)."""
    from sims.log import read_log

    out = set()
    for path in logs:
        config, _ = read_log(path, [])
        if config.get("lost") and config["experiment"] == "sec5":
            out.add((config["setup"], config["case"]))
    return out


def compare_with(
    peaks: pd.DataFrame,
    baselines: Sequence[str],
    stopped: pd.DataFrame,
    reference: str = "PD",
    lost: Collection[tuple[str, str]] = (),
) -> pd.DataFrame:
    """``reference`` against each of ``baselines`` per setup and direction (module docstring).

    Columns: setup, direction, baseline, mean_pd, mean_baseline, difference (PD − baseline, N),
    t, p_student, p_holm (over the setup's comparisons that have a t-test and no stopped or lost
    case), stars (of p_holm), stopped (the cases whose session was stopped), lost (the cases
    whose session left the physical regime, of ``lost``: (setup, case) pairs) and outcome
    (:data:`OUTCOMES`).
    """
    stops = _stops(stopped)
    rows = []
    for setup, by_setup in peaks.groupby("setup", sort=False):
        first = len(rows)
        for baseline in baselines:
            halted = [c for c in (reference, baseline) if (setup, c) in stops]
            gone = [c for c in (reference, baseline) if (setup, c) in lost]
            for direction, group in by_setup.groupby("direction", sort=False):
                a = group.loc[group["case"] == reference, "peak_force_n"].to_numpy()
                b = group.loc[group["case"] == baseline, "peak_force_n"].to_numpy()
                test = stats.ttest_ind(a, b) if len(a) > 1 and len(b) > 1 else None
                rows.append(
                    {
                        "setup": setup,
                        "direction": direction,
                        "baseline": baseline,
                        "mean_pd": a.mean() if len(a) else np.nan,
                        "mean_baseline": b.mean() if len(b) else np.nan,
                        "difference_n": a.mean() - b.mean() if len(a) and len(b) else np.nan,
                        "t": test.statistic if test else np.nan,
                        "p_student": test.pvalue if test else np.nan,
                        "stopped": " ".join(halted),
                        "lost": " ".join(gone),
                    }
                )
        family = [i for i in range(first, len(rows)) if not rows[i]["stopped"] + rows[i]["lost"]]
        family = [i for i in family if rows[i]["p_student"] == rows[i]["p_student"]]
        adjusted = holm([rows[i]["p_student"] for i in family])
        for i, p in zip(family, adjusted, strict=True):
            rows[i]["p_holm"] = p
    out = pd.DataFrame(rows)
    if out.empty:
        return out
    out["p_holm"] = out.get("p_holm", np.nan)
    out["stars"] = [stars(p) if p == p else "" for p in out["p_holm"]]
    out["outcome"] = [_outcome(r, reference) for r in out.to_dict("records")]
    return out


def _outcome(row: Mapping, reference: str) -> str:
    if row["lost"]:
        return "lost"
    halted = row["stopped"].split()
    if len(halted) == 2:
        return "both stopped"
    if halted:
        return "baseline smaller" if halted == [reference] else "PD smaller"
    if row["p_holm"] == row["p_holm"] and row["p_holm"] < ALPHA:
        return "PD smaller" if row["difference_n"] < 0 else "baseline smaller"
    return "no difference"


def claims(comparisons: pd.DataFrame) -> pd.DataFrame:
    """One claim a setup and baseline, "PD's force peaks are smaller than <baseline>'s", checked
    by the paper's comparison rule (:func:`analysis.verdict_rules.lower`) on Holm's p: it holds
    where PD is below in every direction (significantly, or the baseline alone was stopped), does
    not hold where PD is above in one (significantly, or PD alone was stopped), else is
    inconclusive (two stopped cases are not told apart); ``lost`` where a compared session left
    the physical regime."""
    rows = []
    for (setup, baseline), group in comparisons.groupby(["setup", "baseline"], sort=False):
        records = group.to_dict("records")
        lost = any(isinstance(r.get("lost"), str) and r["lost"] for r in records)
        found = [
            Comparison(
                r["direction"],
                "PD",
                baseline,
                r["mean_pd"],
                r["mean_baseline"],
                {"holm": r["p_holm"]},
                tuple(str(r["stopped"]).split()) if r["stopped"] == r["stopped"] else (),
            )
            for r in records
        ]
        rows.append(
            {
                "id": f"B-{setup}-{baseline}",
                "setup": setup,
                "baseline": baseline,
                "claim": f"Setup {setup}: PD's force peaks are smaller than {baseline}'s",
                "rule": f"PD below {baseline} in every direction, Holm p < {ALPHA}",
                "verdict": "lost" if lost else lower(found, ALPHA, ALPHA, test="holm"),
                "measured": "; ".join(f"{r['direction']}: {r['outcome']}" for r in records),
            }
        )
    return pd.DataFrame(rows)


def make_tables(
    peak_csvs: Sequence[str],
    logs: Sequence[str],
    baselines: Sequence[str],
    summary_out: str,
    comparisons_out: str,
    claims_out: str,
) -> None:
    """The summary, the comparisons and the claims of the per-session peak tables ``peak_csvs``
    (PD's and the baselines'), the stops read from the sessions' ``logs``; each table written
    whole."""
    from analysis.claims import stopped_sessions
    from sims.files import write_csv

    # a session stopped before its first window has a table of no rows: left out of the concat,
    # whose columns it would make of objects
    tables = [t for t in (pd.read_csv(p) for p in peak_csvs) if len(t)]
    peaks = pd.concat(tables, ignore_index=True)
    stopped = stopped_sessions(logs)
    summary = summary_with_stops(peaks, stopped, ["PD", *baselines])
    write_csv(summary, summary_out, index=False, float_format="%.6g")
    comparisons = compare_with(peaks, baselines, stopped, lost=lost_cases(logs))
    write_csv(comparisons, comparisons_out, index=False, float_format="%.6g")
    write_csv(claims(comparisons), claims_out, index=False)


def markdown(summary: pd.DataFrame, comparisons: pd.DataFrame) -> str:
    """docs/baselines.md's table: per setup, direction and baseline, PD's and the baseline's mean
    peak (N, ± sd, windows), the difference, Holm's p and the outcome."""
    s = summary.set_index(["setup", "case", "direction"])

    def cell(setup: str, case: str, direction: str) -> str:
        r = s.loc[(setup, case, direction)]
        stop = "" if pd.isna(r["stopped_s"]) else f"; stopped {r['stopped_s']:.1f} s"
        if r["n"] == 0:
            return f"no window{stop}"
        sd = "" if pd.isna(r["sd"]) else f" ± {r['sd']:.3g}"
        return f"{r['mean']:.3g}{sd} ({int(r['n'])}{stop})"

    head = "| setup | dir. | baseline | PD (N) | baseline (N) | PD − baseline (N) | p (Holm) |"
    lines = [head + " outcome |"]
    lines.append("|---|---|---|---|---|---|---|---|")
    for r in comparisons.to_dict("records"):
        diff = "–" if pd.isna(r["difference_n"]) else f"{r['difference_n']:+.3g}"
        p = "–" if pd.isna(r["p_holm"]) else f"{r['p_holm']:.2g}"
        lines.append(
            f"| {r['setup']} | {r['direction']} | {r['baseline']} | "
            f"{cell(r['setup'], 'PD', r['direction'])} | "
            f"{cell(r['setup'], r['baseline'], r['direction'])} | {diff} | {p} | {r['outcome']} |"
        )
    return "\n".join(lines) + "\n"


def claims_markdown(table: pd.DataFrame) -> str:
    """docs/baselines.md's claims: one row a setup and baseline, its verdict and per direction."""
    lines = ["| id | claim | verdict | per direction |", "|---|---|---|---|"]
    for r in table.to_dict("records"):
        lines.append(f"| {r['id']} | {r['claim']} | **{r['verdict']}** | {r['measured']} |")
    return "\n".join(lines) + "\n"
