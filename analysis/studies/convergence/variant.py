"""One convergence batch under a changed setting, compared with the committed batches: how a
suspect of the step dependence is measured, one at a time (docs/model.md, "The physics step").

The batch runs as the study's do (:func:`analysis.studies.convergence.batch.batch_table`: the
committed identification, the same seeds, in memory), with ``--set`` overrides of the
configuration. Its session means are compared, paired by seed, with the committed batch at the
same step (does the setting move the statistic?) and with the committed finest step (does it close
the gap?), or with the steps ``--against`` names (a step finer than the study's: is its finest
converged?). With no override it remakes the committed rows. Usage::

    uv run python -m analysis.studies.convergence.variant --setup B --case CD --substeps 4 \\
        --seeds 32 --set setup_b.plant.solver_inner_iterations=100 --out /tmp/B-CD-s4-it100.csv

``--shift F_n=-1e-4`` runs it with an identified level moved (by 0.1 mN here).

Not part of the workflow: a variant is a measurement for the docs, not a result.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
from collections.abc import Mapping
from pathlib import Path

import pandas as pd

from analysis.studies.convergence.tables import session_means, step_table, study_tolerances
from sims.files import write_text

__all__ = ["committed_rows", "compare", "main", "shifted_friction"]


def committed_rows(
    root: Path, setup: str, experiment: str, case: str, substeps: int
) -> pd.DataFrame:
    """The committed rows of one case at one step: its first-stage batch and every follow-up
    (``s<k>.csv``, ``s<k>-n<N>.csv``), or an empty frame."""
    folder = root / "convergence" / setup / experiment / case
    paths = sorted(folder.glob(f"s{substeps}.csv")) + sorted(folder.glob(f"s{substeps}-n*.csv"))
    frames = [pd.read_csv(p) for p in paths]
    return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()


def compare(
    variant: pd.DataFrame,
    references: Mapping[str, pd.DataFrame],
    confidence: float,
    tolerances: Mapping[str, float] | None = None,
) -> pd.DataFrame:
    """Per statistic, the variant's session means against each reference's (``references``:
    label → batch rows), paired over the seeds both have: one row a statistic and reference, with
    ``reference``, the paired seeds' count ``n_sessions``, the variant's ``mean`` over them, the
    reference's ``reference_mean``, the ``difference`` (variant − reference) with its interval
    (``low``, ``high``), ``p_paired`` and ``agrees`` as
    :func:`~analysis.studies.convergence.tables.step_table` gives them."""
    mine = session_means(variant)
    out = []
    for label, rows in references.items():
        theirs = session_means(rows)
        theirs = theirs[theirs.seed.isin(mine.seed)]
        paired = mine[mine.seed.isin(theirs.seed)]  # so that n_sessions and mean are the pair's
        both = pd.concat([paired.assign(substeps=0), theirs.assign(substeps=1)], ignore_index=True)
        table = step_table(both, confidence, tolerances)
        ref = table[table.substeps == 1].set_index("statistic")["mean"]
        mine_row = table[table.substeps == 0]
        out.append(mine_row.assign(reference=label, reference_mean=mine_row.statistic.map(ref)))
    columns = ["statistic", "reference", "n_sessions", "mean", "reference_mean"]
    columns += ["difference", "low", "high", "p_paired", "agrees"]
    return pd.concat(out, ignore_index=True)[columns]


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m analysis.studies.convergence.variant")
    parser.add_argument("--setup", choices=("A", "B"), required=True)
    parser.add_argument("--experiment", choices=("sec5", "sec6"), default="sec5")
    parser.add_argument("--case", required=True)
    parser.add_argument("--substeps", type=int, required=True)
    parser.add_argument("--seeds", type=int, default=8, help="seeds 0 … N − 1 (default 8)")
    parser.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE")
    parser.add_argument(
        "--against",
        type=int,
        nargs="+",
        metavar="K",
        help="the committed steps to compare with (default: the variant's, and the finest)",
    )
    parser.add_argument(
        "--shift",
        action="append",
        default=[],
        metavar="LEVEL[J]=DELTA",
        help="add DELTA to joint J's identified F_p or F_n (N or N m; J 0 if omitted), e.g. "
        'F_n=-1e-4: how much the identified levels select (docs/model.md, "Setup A\'s case CD")',
    )
    parser.add_argument("--results", default="results", help="the committed results root")
    parser.add_argument("--out", required=True, help="the CSV file of the variant's rows")
    return parser


_SHIFT = re.compile(r"(F_p|F_n)(?:\[(\d+)\])?=(.+)")


def shifted_friction(path: Path, shifts: list[str], out: Path) -> Path:
    """The identification ``path`` with each shift (``LEVEL[J]=DELTA``) added, written to
    ``out``; ``path`` itself without shifts.

    Raises
    ------
    ValueError
        Naming the shift and what is allowed.
    """
    if not shifts:
        return path
    identified = json.loads(path.read_text(encoding="utf-8"))
    joints = identified["joints"]
    for shift in shifts:
        match = _SHIFT.fullmatch(shift)
        try:
            delta = float(match.group(3)) if match else math.nan
        except ValueError:
            delta = math.nan
        joint = int(match.group(2) or 0) if match else 0
        if not match or not math.isfinite(delta) or joint >= len(joints):
            raise ValueError(
                f"--shift {shift!r}: allowed is F_p or F_n, an optional joint [0 … "
                f"{len(joints) - 1}] and a finite number of N (or N m), e.g. F_n=-1e-4"
            )
        joints[joint][match.group(1)] += delta
    write_text(out, json.dumps(identified, indent=2) + "\n")
    return out


def main(argv: list[str] | None = None) -> int:
    """Run the variant batch, write its rows (``--out``) and print its comparison."""
    from analysis.studies.convergence.batch import batch_table
    from sims.config import load
    from sims.files import write_csv

    parser = _parser()
    args = parser.parse_args(argv)
    if args.seeds < 2:
        parser.error(f"--seeds {args.seeds}: a paired comparison needs 2 or more seeds")
    root = Path(args.results)
    friction = root / "identified" / f"{args.setup}.json"
    if not friction.exists():
        parser.error(f"{friction} is missing: make it with `uv run snakemake --cores all paper`")
    try:
        friction = shifted_friction(friction, args.shift, Path(f"{args.out}.friction.json"))
    except ValueError as error:
        parser.error(str(error))
    try:
        config = load(overrides=args.overrides)
    except ValueError as error:  # sims.config.ConfigError: the message names the key
        parser.error(str(error))
    study = config["convergence"]
    cases = study["cases"] if args.experiment == "sec5" else study["sec6_cases"]
    if args.case not in cases:
        allowed = ", ".join(cases)
        parser.error(f"--case {args.case!r}: choose one of {allowed} for {args.experiment}")
    finest = max(study["substeps"])
    against = args.against or [k for k in (args.substeps, finest) if k in study["substeps"]]
    references = {
        f"committed, {k} substeps": committed_rows(root, args.setup, args.experiment, args.case, k)
        for k in dict.fromkeys(against)
    }
    empty = [label for label, rows in references.items() if rows.empty]
    if empty:
        parser.error(f"no committed batch to compare with under {root}: {', '.join(empty)}")
    rows = batch_table(
        config,
        args.setup,
        args.experiment,
        args.case,
        args.substeps,
        str(friction),
        lambda line: print(line, file=sys.stderr, flush=True),
        range(args.seeds),
    )
    write_csv(rows, args.out, index=False)
    tolerances = study_tolerances(study)
    table = compare(rows, references, study["confidence"], tolerances)
    table = table[table.statistic != "stopped"] if "stopped" in set(table.statistic) else table
    with pd.option_context("display.width", 200, "display.max_rows", 500):
        print(table.to_string(index=False, float_format="%.4g"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
