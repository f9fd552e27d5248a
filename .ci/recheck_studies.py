"""CI's recheck of the studies: regenerate a sample of the committed per-configuration
outcomes from scratch and compare them, then the tables made from all outcomes.

Usage (from the repository root, after the paper-style run)::

    uv run python .ci/recheck_studies.py --budget-s 600

The sample is drawn afresh on every commit (the seed is the commit's hash, so a run can be
repeated) and sized to the budget by each study's measured cost (:func:`cost_s`), in two rounds:
a first of ``FIRST_SHARE`` of the budget, then the time left filled at the pace the first round
took against its estimates (a slower machine or a dearer model recheck less, not past the
budget); at least one configuration is always rechecked. Then the tables that read every
outcome (the panel's, the claims table, the realism, engines and guidelines tables) are made
again from the committed outcomes (the sampled ones put back) and compared too. Exit status 1 on
any mismatch, naming the file and the command that regenerates it.

Compared how. A sampled outcome made on this numerical platform (its ``.platform`` record,
:mod:`sims.numerics`, equals this process's) must come back byte for byte. One made on another
platform, or before outcomes recorded theirs, is compared as CSV or JSON with every text equal and
every number within ``REL_TOL`` of the committed one (or ``ABS_TOL`` of it near zero: both in
.ci/compare_outcomes.py), and a difference beyond that is printed, not failed: the same code gives
other last bits on another processor (2026-12-17, the committed outcomes of earlier sessions'
machine against an AMD EPYC one: up to 3e-8 relative in a paired p-value, 1e-14 in a peak force),
and a chaotic session turns them into other peaks (the guidelines batch m04/B_alpha_H: a later peak
7 % apart), so only a regeneration on the platform at hand can be held to the code. The tables made
from the outcomes are analysis, not simulation, and are compared within the tolerances whatever the
platform.
"""

from __future__ import annotations

import argparse
import filecmp
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # the workflow's own modules

from compare_outcomes import difference  # .ci/, beside this script

from sims.config import load
from sims.numerics import SUFFIX, platform, recorded
from sims.studies import (
    coverage_by_sampling,
    outcome_path,
    sample,
    stale_outcomes,
    study_ids,
)
from sims.studies.guidelines import SWEEPS, batch_points
from workflow.code_sets import stale_records

#: Job-seconds of one panel member's, realism variant's or engines configuration on this kind of
#: machine (measured: panel member 3 regenerated alone, 189 s user + 9 s system, then × 1.15, the
#: paper-style run's cost at Setup A's 8 substeps against 4; an engines configuration is the
#: reference's sessions on one seed, on MuJoCo cheaper), to size the sample.
CONFIGURATION_S = 230.0
#: A session's cost per simulated second (s/s), Setup A and B (sims.bench: 3.25 s for A's
#: 91.5 s session at 4 substeps, × 1.80 at its configured 8, the paired ratio of
#: docs/performance.md; 16.65 s for B's 181.5 s), and a batch's fixed cost (its process, the
#: member's identification), for the guidelines' batches.
SESSION_S_PER_S = {"A": 0.065, "B": 0.092}
BATCH_FIXED_S = 15.0
#: The first round's share of the budget by these estimates; the second fills the time left at
#: the first's measured pace (chosen: CI's 2026-12-21 run took about twice the estimates on a
#: slower day, so a first round of a third could not pass the budget by itself).
FIRST_SHARE = 0.3
#: The tables made from every outcome: rechecked after the sample, on every run.
DERIVED = [
    "tables/panel_members.csv",
    "tables/panel_verdicts.csv",
    "tables/panel_claims.csv",
    "tables/panel_correlation.csv",
    "tables/panel_power.csv",
    "tables/panel_dependence.csv",
    "tables/panel_dependence_validation.csv",
    "claims.csv",
    "claims.md",
    "report/verdicts.rst",
    "tables/realism.csv",
    "tables/engines.csv",
    "tables/engines_peaks.csv",
    "tables/panel_baselines_members.csv",
    "tables/panel_baselines.csv",
    "tables/panel_baselines_claims.csv",
]
#: The same for the convergence study (where all of its batches are committed).
DERIVED_CONVERGENCE = [
    "tables/convergence.csv",
    "tables/convergence_steps.csv",
    "tables/convergence_identified.csv",
]
#: The same for the guidelines, made from every batch's rows (where all of them are committed).
DERIVED_GUIDELINES = [
    "tables/guidelines_points.csv",
    "tables/guidelines.csv",
    "tables/saw.csv",
    "tables/saw_ttests.csv",
]
DERIVED_RULES = [
    "code_digest",
    "panel_outcome",
    "panel_table",
    "panel_baselines_table",
    "panel_dependence_validation",
    "claims",
    "realism_table",
    "engines_outcome",
    "engines_table",
    "guidelines_table",
    "convergence_table",
]
SNAKEMAKE = [sys.executable, "-m", "snakemake"]  # then the targets, then OPTIONS
OPTIONS = ["--cores", "all", "--quiet", "rules"]  # (--quiet takes every word after it)


def _batch_cost_s(config: dict, config_id: str) -> float:
    """A guidelines batch's job-seconds: its sessions' simulated time × the setup's cost."""
    _, member, name = config_id.split("/")
    setup, sweep = name.split("_", 1)
    spec = SWEEPS[sweep]
    points = batch_points(config["guidelines"], sweep, int(member.removeprefix("m")))
    if spec.experiment == "sec5":
        cycles = (
            config["guidelines"]["sec5_cycles"] if spec.short else config["experiment"]["n_cycles"]
        )
        beats = {"A": 2, "B": 4}[setup] * cycles  # a cycle: there and back (A), a square (B)
        simulated = config["hand"]["lead_in_s"] + beats / config["hand"]["metronome_hz"]
    else:
        sec6 = config["sec6"]
        simulated = config["hand"]["lead_in_s"] + sec6["n_movements"] * sec6["movement_period_s"]
    sessions = len(points) * len(spec.cases)
    return BATCH_FIXED_S + sessions * simulated * SESSION_S_PER_S[setup]


def _convergence_cost_s(config: dict, config_id: str) -> float:
    """A convergence batch's job-seconds: a job's fixed cost, then its seeds' simulated time ×
    the setup's cost at the configured step, scaled by its number of substeps (the physics steps
    dominate: measured, Setup B's short sessions at 4, 8, 16 and 32 substeps cost 1.1 × this
    estimate in all)."""
    from sims.studies.convergence import IDENTIFY, batch_seeds, parse_id

    setup, experiment, _, substeps = parse_id(config_id)
    if experiment == IDENTIFY:
        return BATCH_FIXED_S * substeps / 4
    if experiment == "sec5":
        beats = {"A": 2, "B": 4}[setup] * config["convergence"]["sec5_cycles"]
        simulated = config["hand"]["lead_in_s"] + beats / config["hand"]["metronome_hz"]
    else:
        sec6 = config["sec6"]
        simulated = config["hand"]["lead_in_s"] + sec6["n_movements"] * sec6["movement_period_s"]
    scale = substeps / config[f"setup_{setup.lower()}"]["plant"]["physics_substeps"]
    seeds = len(batch_seeds(config, config_id))  # a follow-up's seeds past the first stage's
    # its own job too (measured 2026-12-21: A/sec5/CD/s2, estimated 3 s, took 23 s)
    return BATCH_FIXED_S + seeds * simulated * SESSION_S_PER_S[setup] * scale


def _baselines_cost_s(config: dict) -> float:
    """A panel member's Sec. 5 sessions of the baselines (config baseline_cases), both setups:
    their simulated time × the setup's cost (not in CONFIGURATION_S, measured before them)."""
    total = 0.0
    for setup in ("A", "B"):
        beats = {"A": 2, "B": 4}[setup] * config["experiment"]["n_cycles"]
        simulated = config["hand"]["lead_in_s"] + beats / config["hand"]["metronome_hz"]
        total += simulated * SESSION_S_PER_S[setup]
    return len(config["baseline_cases"]) * total


def cost_s(config: dict, config_id: str) -> float:
    """The estimated job-seconds of regenerating one configuration's outcome."""
    if config_id.startswith("guidelines/"):
        return _batch_cost_s(config, config_id)
    if config_id.startswith("convergence/"):
        return _convergence_cost_s(config, config_id)
    if config_id.startswith("panel/"):
        return CONFIGURATION_S + _baselines_cost_s(config)
    return CONFIGURATION_S


def _commit_seed() -> int:
    head = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True, check=True)
    return int(head.stdout.strip()[:15], 16)


def _regenerate(paths: list[Path], extra: list[str]) -> dict[Path, tuple[bool, float, bool]]:
    """Move the committed ``paths`` aside, make them again, compare (``difference``; ``exact``:
    the same bytes), then put the committed files back whatever the workflow met, so that the
    tables made next read the committed outcomes: {path: (same, largest difference, exact)}."""
    compared = {}
    with tempfile.TemporaryDirectory(prefix="committed-") as tmp:
        aside = Path(tmp)
        for k, p in enumerate(paths):
            shutil.copy2(p, aside / str(k))
        try:
            for p in paths:
                p.unlink()
            done = subprocess.run([*SNAKEMAKE, *map(str, paths), *extra, *OPTIONS], check=False)
            if done.returncode != 0:
                print(f"FAILED: the workflow exited {done.returncode}", file=sys.stderr)
                sys.exit(1)
            for k, p in enumerate(paths):
                same, worst = difference(aside / str(k), p)
                compared[p] = (same, worst, filecmp.cmp(aside / str(k), p, False))
        finally:
            for k, p in enumerate(paths):
                shutil.copy2(aside / str(k), p)
                # dated now, not as committed: older than the inputs just regenerated, the
                # committed file would be made again by the next step's rules (a member's
                # outcome from its new tables)
                os.utime(p)
    return compared


def _restore_records(records: dict[Path, str | None]) -> None:
    """The committed platform records back (a regenerated outcome wrote this platform's)."""
    for outcome, committed in records.items():
        path = Path(str(outcome) + SUFFIX)
        if committed is None:
            path.unlink(missing_ok=True)
        else:
            path.write_text(committed + "\n", encoding="utf-8")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--budget-s", type=float, required=True, help="wall seconds for the sample, on all cores"
    )
    parser.add_argument("--results", default="results", help="the results root (default results)")
    parser.add_argument(
        "--include",
        nargs="*",
        default=[],
        metavar="ID",
        help="configurations to recheck besides the sample (e.g. panel/m07 guidelines/m01/B_K)",
    )
    args = parser.parse_args()
    config = load()
    root = Path(args.results)
    stale = stale_outcomes(config, str(root))
    if stale:
        print(
            f"studies: {len(stale)} committed configurations are listed stale in "
            f"{root / 'stale.txt'} (made under an earlier model, regenerated next): not rechecked"
        )
    ids = [i for i in study_ids(config) if (root / outcome_path(i)).is_file() and i not in stale]
    # every committed outcome not listed stale must say it is current (its provenance record the
    # code and config at hand): else the default target would make it again, and the committed
    # tables would not be what the code makes
    not_current = stale_records(config, ids, root)
    if not_current:
        studies = sorted({i.split("/")[0] for i in not_current})
        print(
            f"FAILED: {len(not_current)} committed outcomes are not current (their provenance "
            f"records are not the code and config at hand; studies: {', '.join(studies)}; e.g. "
            f"{not_current[0]}): regenerate them ('uv run snakemake --cores all <target>'), list "
            f"them in {root / 'stale.txt'} while a regeneration is under way, or, for a change "
            "shown not to move them, record them current ('uv run python -m workflow.code_sets "
            "record', results/README.md)"
        )
    costs = {i: cost_s(config, i) for i in ids}
    cores = os.cpu_count() or 1
    unknown = sorted(set(args.include) - set(ids))
    if unknown:
        parser.error(f"--include {unknown[0]}: not a committed configuration (e.g. {ids[0]})")
    first = sample(ids, _commit_seed(), args.budget_s * cores * FIRST_SHARE, costs)
    first += [i for i in args.include if i not in first]
    runs, share = coverage_by_sampling(ids, args.budget_s * cores, costs)
    by_study = {}
    for i, p in share.items():
        by_study.setdefault(i.split("/")[0], []).append(p)
    shares = ", ".join(
        f"a {study} configuration in 1 of {1 / (sum(ps) / len(ps)):.1f} runs"
        for study, ps in by_study.items()
    )
    print(
        f"studies: {len(ids)} committed configurations; at this budget every one is rechecked "
        f"after about {runs:.1f} runs ({shares}; sims.studies.coverage_by_sampling, at the "
        "estimated costs)"
    )
    here = platform()
    start = time.perf_counter()
    chosen, compared, records = [], {}, {}
    for round_ids in (first, None):
        if round_ids is None:  # the rest of the budget, at the first round's measured pace
            estimated = sum(costs[i] for i in chosen) / cores
            pace = max(time.perf_counter() - start, 1.0) / max(estimated, 1.0)
            left_s = args.budget_s - (time.perf_counter() - start)
            fit = left_s * cores / pace  # job-seconds at the estimates' scale
            rest = [i for i in ids if i not in chosen and costs[i] <= fit]
            round_ids = sample(rest, _commit_seed(), fit, costs) if rest else []
            print(f"studies: the first round took {pace:.2f}x its estimate; {len(round_ids)} more")
        if not round_ids:
            continue
        print(f"studies: rechecking {', '.join(round_ids)}")
        outcomes = [root / outcome_path(i) for i in round_ids]
        made = {p: recorded(str(p)) for p in outcomes}
        try:
            compared |= _regenerate(outcomes, [])
        finally:
            _restore_records(made)
        chosen += round_ids
        records |= made
    print(
        f"studies: the sample, {len(chosen)} of {len(ids)} configurations, took "
        f"{time.perf_counter() - start:.0f} s"
    )
    outcomes = [root / outcome_path(i) for i in chosen]
    failed = False
    for i, p in zip(chosen, outcomes, strict=True):
        same, worst, exact = compared[p]
        made = records[p]
        if made == here:  # the platform it was made on: the same bytes, or it is stale
            if not exact:
                failed = True
                print(
                    f"FAILED: configuration {i}: {p} differs from the committed one, made on "
                    f"this platform ({here}); regenerate it with 'uv run snakemake --cores all "
                    f"{p}' and commit it with its {SUFFIX} record (see results/README.md)"
                )
        elif not same:  # another or an unrecorded platform: chaotic sessions part ways there
            print(
                f"studies: NOT FAILED: configuration {i}: {p} differs beyond the tolerances "
                f"(relative difference {worst:.1e} where it first does) from the committed one, "
                f"made on {made or 'an unrecorded platform'}, here {here}: a chaotic session turns "
                f"another processor's last bits into other peaks (sims.numerics), so only its "
                f"regeneration on this platform, recorded, can be rechecked here"
            )
        elif worst:
            print(
                f"studies: {p} equal within the tolerances (largest relative difference "
                f"{worst:.1e}; made on {made or 'an unrecorded platform'}, here {here})"
            )
    derived = [root / p for p in DERIVED]
    batches = [i for i in study_ids(config) if i.startswith("guidelines/")]
    if all((root / outcome_path(i)).is_file() for i in batches):
        derived += [root / p for p in DERIVED_GUIDELINES]
    else:
        print("studies: the guidelines' batches are not all committed: their tables not rechecked")
    batches = [i for i in study_ids(config) if i.startswith("convergence/")]
    remade = [i for i in batches if i not in stale]  # the tables compare them: of one model
    whole = all((root / outcome_path(i)).is_file() for i in batches)
    if whole and len(remade) in (0, len(batches)):
        derived += [root / p for p in DERIVED_CONVERGENCE]
    else:
        print("studies: the convergence batches not all committed or of one model: no tables")
    for p, (same, worst, _) in _regenerate(derived, ["--allowed-rules", *DERIVED_RULES]).items():
        if not same:
            failed = True
            print(
                f"FAILED: {p} differs from the committed one (made from the committed outcomes); "
                f"regenerate it with 'uv run snakemake --cores all {p}' and commit it"
            )
        elif worst:
            print(
                f"studies: {p} equal within the tolerances (largest relative difference "
                f"{worst:.1e})"
            )
    if failed or not_current:
        sys.exit(1)
    print(
        "studies: every committed outcome's record is current; the sampled outcomes and the "
        "tables made from all outcomes are what the code makes"
    )


if __name__ == "__main__":
    main()
