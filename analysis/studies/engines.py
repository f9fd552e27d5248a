"""What changes with the physics engine (:mod:`sims.studies.engines`): verdicts and peak forces.

Each configuration ``engines/<engine>/s<seed>`` is the paper-style run on one engine with one
session seed; its **outcome** (:func:`outcome`) is its claims' verdicts and, per setup,
experiment, case and direction, its session's mean peak force. The tables join the outcomes:

- :func:`claims_table`: per claim, its verdict on each engine and seed, how many seeds give each
  engine's most frequent verdict, and whether the two engines' verdicts differ on any seed;
- :func:`peaks_table`: per setup, experiment, case and direction, each engine's mean over seeds
  of the session means, the difference (MuJoCo against PyBullet, %), the seed-to-seed spread on
  each engine, and a paired t-test over the seeds (``scipy.stats.ttest_rel``): the session is the
  unit, and a seed's two sessions share the experimenter's plan and the sensor's noise.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import pandas as pd
from scipy import stats

__all__ = [
    "claims_markdown",
    "claims_table",
    "engine_dependent",
    "outcome",
    "peaks_markdown",
    "peaks_table",
    "read_outcomes",
    "session_means",
]

#: The columns of a session's mean peaks (:func:`session_means`).
KEYS = ["setup", "experiment", "case", "direction"]


def session_means(peaks: pd.DataFrame, experiment: str) -> pd.DataFrame:
    """Per setup, case and direction of one session's peak table (Sec. 5's windows or Sec.
    6.2's movements): the mean peak force (N) and the number of windows."""
    grouped = peaks.groupby(["setup", "case", "direction"], sort=True)["peak_force_n"]
    out = grouped.agg(mean_peak_n="mean", n_windows="size").reset_index()
    out.insert(1, "experiment", experiment)
    return out


def outcome(engine: str, seed: int, claims: pd.DataFrame, sessions: pd.DataFrame) -> dict:
    """One configuration's outcome: its engine and seed, its claims' verdicts (id, verdict) and
    its sessions' mean peaks (:func:`session_means`, both setups and experiments)."""
    return {
        "engine": engine,
        "seed": seed,
        "verdicts": claims[["id", "verdict"]].to_dict("records"),
        "sessions": sessions[[*KEYS, "mean_peak_n", "n_windows"]].to_dict("records"),
    }


def read_outcomes(paths: Sequence[str]) -> list[dict]:
    """The outcomes in these JSON files; a damaged one named (sims.studies.read_outcome)."""
    from sims.studies import read_outcome

    return [read_outcome(path) for path in paths]


def _engines(outcomes: Sequence[Mapping]) -> list[str]:
    return list(dict.fromkeys(o["engine"] for o in outcomes))


def _majority(verdicts: pd.Series) -> str:
    """The verdict of more than half the seeds, or ``split``."""
    counts = verdicts.value_counts()
    return counts.index[0] if counts.iloc[0] > len(verdicts) / 2 else "split"


def _counts(verdicts: pd.Series) -> str:
    """Each verdict and on how many seeds, the most frequent first: "holds 3, inconclusive 1"."""
    counts = sorted(verdicts.value_counts().items(), key=lambda kv: (-kv[1], kv[0]))
    return ", ".join(f"{verdict} {n}" for verdict, n in counts)


def claims_table(outcomes: Sequence[Mapping], claim_texts: Mapping[str, str]) -> pd.DataFrame:
    """Per claim: its verdict on each engine and seed (``<engine>_s<seed>`` columns), each
    engine's majority verdict (``<engine>``: the verdict of more than half its seeds, or
    ``split``) and its verdicts counted (``<engine>_seeds``: "holds 3, inconclusive 1"), the
    seeds on which the engines' verdicts differ (``differs_on``) and ``engine_dependent`` (the
    engines' majority verdicts differ)."""
    engines = _engines(outcomes)
    rows = [
        {"id": v["id"], "engine": o["engine"], "seed": o["seed"], "verdict": v["verdict"]}
        for o in outcomes
        for v in o["verdicts"]
    ]
    long = pd.DataFrame(rows)
    ids = list(dict.fromkeys(long["id"]))
    wide = long.pivot_table(
        index="id", columns=["engine", "seed"], values="verdict", aggfunc="first"
    ).reindex(ids)
    table = pd.DataFrame({"id": ids, "claim": [claim_texts.get(i, "") for i in ids]})
    for engine in engines:
        per_seed = wide[engine]
        for seed in per_seed.columns:
            table[f"{engine}_s{seed}"] = per_seed[seed].to_numpy()
        table[engine] = per_seed.apply(_majority, axis=1).to_numpy()
        table[f"{engine}_seeds"] = per_seed.apply(_counts, axis=1).to_numpy()
    first, *others = engines
    seeds = sorted(set(wide[first].columns).intersection(*(wide[e].columns for e in others)))
    table["differs_on"] = [
        " ".join(f"s{s}" for s in seeds if len({wide[e][s].loc[i] for e in engines}) > 1) or "none"
        for i in ids
    ]
    table["engine_dependent"] = table[engines].nunique(axis=1).to_numpy() > 1
    return table


def peaks_table(outcomes: Sequence[Mapping]) -> pd.DataFrame:
    """Per setup, experiment, case and direction: each engine's mean (over seeds) of the session
    mean peaks (``<engine>_mean_n``) and its seed spread (sd over seeds, % of the mean), the
    change of the second engine against the first (%), and the paired t-test's p over the seeds
    both engines ran (``p_paired``; ``n_seeds``)."""
    engines = _engines(outcomes)
    rows = [
        {**s, "engine": o["engine"], "seed": o["seed"]} for o in outcomes for s in o["sessions"]
    ]
    long = pd.DataFrame(rows)
    first, second = engines[0], engines[-1]
    out = []
    for key, group in long.groupby(KEYS, sort=False):
        by_seed = group.pivot_table(index="seed", columns="engine", values="mean_peak_n")
        row = dict(zip(KEYS, key, strict=True))
        for engine in engines:
            x = by_seed[engine].dropna()
            row[f"{engine}_mean_n"] = x.mean()
            row[f"{engine}_seed_sd_pct"] = 100 * x.std(ddof=1) / x.mean()
        paired = by_seed[[first, second]].dropna()
        row["change_pct"] = (
            100 * (paired[second].mean() - paired[first].mean()) / paired[first].mean()
        )
        row["p_paired"] = (
            stats.ttest_rel(paired[second], paired[first]).pvalue
            if len(paired) >= 2
            else float("nan")
        )
        row["n_seeds"] = len(paired)
        out.append(row)
    return pd.DataFrame(out)


def engine_dependent(claims: pd.DataFrame) -> list[str]:
    """The ids of the claims whose most frequent verdict differs between the engines."""
    flags = claims["engine_dependent"].astype(str) == "True"
    return list(claims.loc[flags, "id"])


def claims_markdown(table: pd.DataFrame) -> str:
    """docs/engines.md's verdict table: per claim, each engine's verdicts counted over the seeds
    (its majority first, "split:" where there is none), and the seeds on which the engines
    differ (in bold where the majorities differ)."""
    engines = [c.removesuffix("_seeds") for c in table.columns if c.endswith("_seeds")]
    lines = ["| id | " + " | ".join(engines) + " | differs on |", "|" + "---|" * (len(engines) + 2)]
    for _, row in table.iterrows():
        bold = str(row["engine_dependent"]) == "True"
        cells = [
            f"split: {row[f'{e}_seeds']}" if row[e] == "split" else row[f"{e}_seeds"]
            for e in engines
        ]
        cells = [f"**{c}**" for c in cells] if bold else cells
        lines.append(f"| {row['id']} | " + " | ".join(cells) + f" | {row['differs_on']} |")
    return "\n".join(lines) + "\n"


def _percent(x: float) -> str:
    return f"{x:+.0f} %" if abs(x) >= 10 else f"{x:+.2g} %"


def peaks_markdown(table: pd.DataFrame) -> str:
    """docs/engines.md's peak table: per setup, experiment, case and direction, each engine's
    mean peak (N, mean over seeds) with its seed spread, the change (%) and the paired p."""
    engines = [c.removesuffix("_mean_n") for c in table.columns if c.endswith("_mean_n")]
    head = " | ".join(f"{e} (N, seed sd)" for e in engines)
    lines = [f"| setup | exp. | case | dir. | {head} | change | p (paired) |"]
    lines.append("|" + "---|" * (len(engines) + 6))
    for _, row in table.iterrows():
        cells = [f"{row[f'{e}_mean_n']:.3g} ({row[f'{e}_seed_sd_pct']:.2g} %)" for e in engines]
        p = row["p_paired"]
        lines.append(
            f"| {row['setup']} | {row['experiment']} | {row['case']} | {row['direction']} | "
            + " | ".join(cells)
            + f" | {_percent(row['change_pct'])} | {'–' if pd.isna(p) else f'{p:.2g}'} |"
        )
    return "\n".join(lines) + "\n"
