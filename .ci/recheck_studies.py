"""CI's recheck of the studies (issue 26): regenerate a sample of the committed per-configuration
outcomes from scratch and compare them byte for byte, then the tables made from all outcomes.

Usage (from the repository root, after the paper-style run)::

    uv run python .ci/recheck_studies.py --budget-s 600

The sample is drawn afresh on every commit (the seed is the commit's hash, so a run can be
repeated) and sized to the budget by each study's measured cost (``COST_S``); at least one
configuration is always rechecked. A mismatch fails naming the configuration and the command that
regenerates it. Then the tables that read every outcome (the panel's, the claims table, the
realism table) are made again from the committed outcomes, the sampled ones now verified, and
compared too. Exit status 1 on any mismatch.
"""

from __future__ import annotations

import argparse
import filecmp
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from sims.config import load
from sims.studies import expected_runs_to_cover, outcome_path, sample, study_ids

#: Wall time of one configuration on 2 cores, seconds (measured: the default run's job times,
#: README "Fast feedback"), to size the sample.
COST_S = {"panel": 100.0, "realism": 100.0}
#: The tables made from every outcome: rechecked after the sample, on every run.
DERIVED = [
    "tables/panel_members.csv",
    "tables/panel_verdicts.csv",
    "tables/panel_claims.csv",
    "tables/panel_correlation.csv",
    "claims.csv",
    "claims.md",
    "tables/realism.csv",
]
DERIVED_RULES = ["panel_outcome", "panel_table", "claims", "realism_table"]
SNAKEMAKE = [sys.executable, "-m", "snakemake", "--cores", "all", "--quiet", "rules"]


def _commit_seed() -> int:
    head = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True, check=True)
    return int(head.stdout.strip()[:15], 16)


def _regenerate(paths: list[Path], extra: list[str]) -> list[str]:
    """Move the committed ``paths`` aside, make them again, and name those that differ."""
    aside = Path(tempfile.mkdtemp(prefix="committed-"))
    for k, p in enumerate(paths):
        shutil.copy2(p, aside / str(k))
        p.unlink()
    done = subprocess.run([*SNAKEMAKE, *extra, *map(str, paths)], check=False)
    if done.returncode != 0:
        print(f"FAILED: the workflow exited {done.returncode}", file=sys.stderr)
        sys.exit(1)
    return [str(p) for k, p in enumerate(paths) if not filecmp.cmp(aside / str(k), p, False)]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--budget-s", type=float, required=True, help="seconds for the sample")
    parser.add_argument("--results", default="results", help="the results root (default results)")
    args = parser.parse_args()
    config = load()
    root = Path(args.results)
    ids = [i for i in study_ids(config) if (root / outcome_path(i)).is_file()]
    chosen = sample(ids, _commit_seed(), args.budget_s, COST_S)
    runs = expected_runs_to_cover(len(ids), len(chosen))
    print(
        f"studies: rechecking {len(chosen)} of {len(ids)} committed configurations "
        f"({', '.join(chosen)}); every one is rechecked after {runs:.1f} runs on average"
    )
    start = time.perf_counter()
    differing = _regenerate([root / outcome_path(i) for i in chosen], [])
    print(f"studies: the sample took {time.perf_counter() - start:.0f} s")
    failed = False
    for i in chosen:
        if str(root / outcome_path(i)) in differing:
            failed = True
            print(
                f"FAILED: configuration {i}: {root / outcome_path(i)} differs from the committed "
                f"one; regenerate it with 'uv run snakemake --cores all "
                f"{root / outcome_path(i)}' and commit it (see results/README.md)"
            )
    derived = [root / p for p in DERIVED]
    for p in _regenerate(derived, ["--allowed-rules", *DERIVED_RULES]):
        failed = True
        print(
            f"FAILED: {p} differs from the committed one (made from the committed outcomes); "
            f"regenerate it with 'uv run snakemake --cores all {p}' and commit it"
        )
    if failed:
        sys.exit(1)
    print("studies: the sampled outcomes and the tables made from all outcomes are current")


if __name__ == "__main__":
    main()
