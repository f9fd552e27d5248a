"""The convergence study's batches reduced to rows (:mod:`sims.studies.convergence`).

A batch's sessions run in memory (no logs) and become Sec. 5's windowed peaks or Sec. 6.2's
per-movement metrics (:func:`batch_table`); an identification batch becomes the identified levels
(:func:`identify_table`). The tables over the batches are in
:mod:`analysis.studies.convergence.tables`, apart, so that editing them reruns no session.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping

import pandas as pd

from analysis import hold, peaks

__all__ = ["SESSION", "batch_table", "identify_table"]

#: The columns that key a session.
SESSION = ["setup", "experiment", "case", "substeps", "seed"]


def batch_table(
    config: Mapping,
    setup: str,
    experiment: str,
    case: str,
    substeps: int,
    friction_file: str | None,
    progress: Callable[[str], None] = lambda _: None,
    seeds: Iterable[int] | None = None,
) -> pd.DataFrame:
    """Run one batch's sessions (``seeds``; default 0 … ``convergence.seeds`` − 1, a follow-up's
    those of :func:`sims.studies.convergence.batch_seeds`) in memory and return their rows:
    Sec. 5's windowed peaks (analysis.peaks) or Sec. 6.2's per-movement metrics (analysis.hold),
    each with ``status`` (``ok``, or why the session left the physical regime) and ``stopped_s``
    (when the lab's stop rule ended it; NaN for a whole session)."""
    from sims.experiment import run
    from sims.log import to_frame
    from sims.regime import RegimeError
    from sims.studies.convergence import batch_config

    cfg = batch_config(config, setup, experiment, substeps)
    head = {"setup": setup, "experiment": experiment, "case": case, "substeps": substeps}
    frames = []
    for seed in range(config["convergence"]["seeds"]) if seeds is None else seeds:
        progress(f"{setup} {experiment} {case} at {substeps} substeps: seed {seed}")
        try:
            log = run(setup, case, seed, cfg, None, experiment, friction_file)
        except RegimeError as error:
            frames.append(pd.DataFrame([{**head, "seed": seed, "status": str(error)}]))
            continue
        topics = {topic: to_frame(log.time_s, cols) for topic, cols in log.topics.items()}
        window_s = cfg["experiment"]["window_s"]
        if experiment == "sec5":
            table = peaks.extract(log.config, topics, window_s)
        else:
            s6 = cfg["sec6"]
            table = hold.extract(
                log.config, topics, window_s, s6["rest_window_s"], s6["rest_band_m"]
            )
        stopped = (log.config.get("stopped") or {}).get("time_s", math.nan)
        table = table.drop(columns=["setup", "case", "seed"])
        if table.empty:  # stopped before its first window: the session is still an outcome
            table = pd.DataFrame([{}])
        frames.append(table.assign(**head, seed=seed, status="ok", stopped_s=stopped))
    out = pd.concat(frames, ignore_index=True)
    first = [*SESSION, "status", "stopped_s"]
    return out[[*first, *(c for c in out.columns if c not in first)]]


def identify_table(config: Mapping, setup: str, substeps: int) -> pd.DataFrame:
    """The setup's friction identified (Sec. 2.3, sims.identify) at ``substeps`` physics steps a
    tick: one row per joint with F_p, F_n and Φ's slope between its outermost points."""
    from sims.identify import identify_setup
    from sims.studies.convergence import batch_config

    laws, _ = identify_setup(setup, batch_config(config, setup, "identify", substeps))
    rows = []
    for joint, law in enumerate(laws):
        v, f = law.phi.velocity, law.phi.force
        rows.append(
            {
                "setup": setup,
                "substeps": substeps,
                "joint": joint,
                "F_p": law.positive,
                "F_n": law.negative,
                "phi_slope": (f[-1] - f[0]) / (v[-1] - v[0]),
            }
        )
    return pd.DataFrame(rows)
