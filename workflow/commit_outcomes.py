"""Commit the studies' outcomes as they become current, while a long run makes them.

``python -m workflow.commit_outcomes --every-s 600 --while-pid PID`` stages, every 10 minutes
while process PID lives (and once more after), each study outcome under the results root
whose provenance record is the one the code and config at hand give
(:func:`workflow.code_sets.stale_records`), with its record and platform files, and commits
them, and removes their lines from ``stale.txt`` (:func:`sims.studies.unlist_stale`). A record
is written after its outcome (:func:`sims.studies.provenance.write_record`), so a current one
marks a complete outcome; nothing else under ``results/`` is staged (the tables
and figures come from all outcomes once the run ends). So a regeneration longer than a session
keeps what it finished: Snakemake, run again, makes only what is still stale.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import time
from collections import Counter
from pathlib import Path

from sims.config import load
from sims.studies import STALE_FILE, outcome_path, study_ids, unlist_stale
from workflow.code_sets import stale_records


def current_files(root: Path) -> dict[str, list[Path]]:
    """{id: its outcome, record and platform files} of every current study outcome under
    ``root``."""
    config = load()
    ids = study_ids(config)
    stale = set(stale_records(config, ids, root))
    out = {}
    for i in ids:
        if i in stale:
            continue
        outcome = root / outcome_path(i)
        siblings = [Path(f"{outcome}{suffix}") for suffix in ("", ".provenance", ".platform")]
        out[i] = [p for p in siblings if p.exists()]
    return out


def _git(*args: str) -> str:
    return subprocess.run(["git", *args], capture_output=True, text=True, check=True).stdout


def commit_round(root: Path) -> list[str]:
    """Stage the current outcomes' files and commit those that changed; return their ids."""
    files = current_files(root)
    paths = [str(p) for ps in files.values() for p in ps]
    unlisted = unlist_stale(root, files)  # made again: no longer made under an earlier model
    if unlisted:
        paths.append(str(root / STALE_FILE))
    for start in range(0, len(paths), 200):
        _git("add", "--", *paths[start : start + 200])
    staged = set(_git("diff", "--cached", "--name-only").split())
    changed = [i for i, ps in files.items() if any(str(p) in staged for p in ps) or i in unlisted]
    if changed:
        by_study = Counter(i.partition("/")[0] for i in changed)
        summary = ", ".join(f"{study} {n}" for study, n in sorted(by_study.items()))
        body = "\n".join(sorted(changed))
        _git(
            "commit",
            "--quiet",
            "-m",
            f"results: {len(changed)} study outcomes made again",
            "-m",
            f"Current under the code and config at hand: {summary}.",
            "-m",
            body,
        )
    return changed


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    return True


def main(argv: list[str] | None = None) -> None:
    """Entry point: one round, or rounds every ``--every-s`` while ``--while-pid`` lives."""
    parser = argparse.ArgumentParser(prog="python -m workflow.commit_outcomes", description=__doc__)
    parser.add_argument("--results", default="results", help="the results root (default results)")
    parser.add_argument("--every-s", type=float, default=600.0, help="seconds between rounds")
    parser.add_argument("--while-pid", type=int, help="keep going while this process lives")
    args = parser.parse_args(argv)
    root = Path(args.results)
    while True:
        alive = args.while_pid is not None and _alive(args.while_pid)
        changed = commit_round(root)
        print(time.strftime("%H:%M:%S"), f"committed {len(changed)} outcomes", flush=True)
        if not alive:
            return
        time.sleep(args.every_s)


if __name__ == "__main__":
    main()
