"""A panel member's committed outcome (:mod:`sims.studies.panel`): read from its tables, written
as JSON."""

from __future__ import annotations

import json
import math
from collections.abc import Mapping

__all__ = ["BASELINE_COLUMNS", "outcome_from_tables", "write_outcome"]

#: The columns of a baselines comparison a member's outcome keeps
#: (:func:`analysis.studies.baselines.compare_with`).
BASELINE_COLUMNS = (
    "setup",
    "direction",
    "baseline",
    "mean_pd",
    "mean_baseline",
    "stopped",
    "lost",
    "outcome",
)


def outcome_from_tables(
    member: int,
    claims_csv: str,
    quantities_csv: str,
    baselines_csv: str | None = None,
    baseline_claims_csv: str | None = None,
) -> dict:
    """A member's outcome: its verdicts (id, verdict) and measured inequalities, read from its
    paper-style claims tables. ``status``: ``complete``, or ``lost`` and which sessions
    (``lost B sec6``, ``lost A sec5, B sec6``) where the claims reading them were lost (a session
    of that setup and experiment left the physical regime: those claims' verdict ``lost``);
    ``lost`` lists what was lost, one entry per setup and experiment (those claims' ``why``);
    ``stopped`` the sessions the lab's stop rule ended that a claim compared (``B sec5 PD``):
    outcomes, read by the claims as docs/claims.md says. ``baselines``: PD against each baseline
    per setup and direction (:data:`BASELINE_COLUMNS` of ``baselines_csv``), and
    ``baseline_verdicts`` the claims of ``baseline_claims_csv`` (both empty without them: a
    configuration with no ``baseline_cases``)."""
    import pandas as pd

    claims = pd.read_csv(claims_csv, keep_default_na=False, dtype={"section": str})
    quantities = pd.read_csv(quantities_csv, keep_default_na=False)
    lost_rows = claims[claims["verdict"] == "lost"]
    sessions = sorted(
        {f"{c} sec{s[0]}" for c, s in zip(lost_rows["setup"], lost_rows["section"], strict=True)}
    )
    reasons = list(dict.fromkeys(w.removeprefix("lost the device: ") for w in lost_rows["why"]))
    where = claims.set_index("id")[["setup", "section"]]
    stopped = sorted(
        {
            f"{where.at[i, 'setup']} sec{where.at[i, 'section'][0]} {case}"
            for i, cases in zip(quantities["id"], quantities["stopped"], strict=True)
            for case in filter(None, str(cases).split(", "))
        }
    )
    return {
        "member": member,
        "status": "lost " + ", ".join(sessions) if sessions else "complete",
        "lost": reasons,
        "stopped": stopped,
        "verdicts": claims[["id", "verdict"]].to_dict("records"),
        "quantities": quantities.to_dict("records"),
        "baselines": _baselines(baselines_csv),
        "baseline_verdicts": (
            pd.read_csv(baseline_claims_csv, keep_default_na=False)[["id", "verdict"]].to_dict(
                "records"
            )
            if baseline_claims_csv
            else []
        ),
    }


def _baselines(path: str | None) -> list[dict]:
    """The comparisons of a baselines table, NaN (no window of a stopped case) as null."""
    import pandas as pd

    if not path:
        return []
    table = pd.read_csv(path, dtype={"stopped": str, "lost": str})
    table[["stopped", "lost"]] = table[["stopped", "lost"]].fillna("")
    records = table[list(BASELINE_COLUMNS)].to_dict("records")
    return [
        {k: (None if isinstance(v, float) and math.isnan(v) else v) for k, v in r.items()}
        for r in records
    ]


def write_outcome(outcome: Mapping, path: str) -> None:
    """Write a member's outcome as JSON (whole or not at all)."""
    from sims.files import write_text

    write_text(path, json.dumps(outcome, indent=1, sort_keys=True) + "\n")
