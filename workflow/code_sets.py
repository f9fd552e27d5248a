"""The code each stage of the workflow runs, and each study's outcomes are made from.

The stages' code sets are inputs of their rules (one digest file a set,
``workflow/rules/code.smk``): editing a set reruns what depends on it. The studies' code sets
are recorded in each committed outcome's provenance record (:mod:`sims.studies.provenance`):
an outcome whose study's code changed is made again. Imported by the workflow
(``workflow/rules/common.smk``) and by CI's recheck of the studies (``.ci/recheck_studies.py``),
so that both compute the same records.

Made from folders, never from lists of files: a new module joins the set of the folder it is
put in. The scripts are named, a rule each (a new rule of a configuration's run joins
:data:`RUN_SCRIPTS`).
"""

from __future__ import annotations

import hashlib
from collections.abc import Iterable, Mapping
from pathlib import Path

import analysis
import sims
from sims.files import code_digest, write_text
from sims.studies import provenance, study_ids

SIMS_ROOT = Path(sims.__file__).resolve().parent
ANALYSIS_ROOT = Path(analysis.__file__).resolve().parent
#: The repository's root: the digests name the files relative to it.
REPOSITORY = SIMS_ROOT.parent
SCRIPTS = REPOSITORY / "workflow" / "scripts"


def _code(package) -> list[str]:
    root = Path(package.__file__).resolve().parent
    return sorted(
        str(p) for p in [*root.rglob("*.py"), *root.rglob("*.urdf"), *root.rglob("*.mplstyle")]
    )


def _outside(paths: list[str], root: Path, *folders: str) -> list[str]:
    """``paths`` but those in the given folders of ``root``."""
    return [p for p in paths if Path(p).relative_to(root).parts[0] not in folders]


def _scripts(*names: str) -> list[str]:
    return [str(SCRIPTS / f"{name}.py") for name in names]


#: The package code a stage runs (the analysis stages are downstream of the simulations, so a
#: sims edit reruns them too):
#: - the sessions: sims/ but its studies/ and pictures/ folders (sims/foxglove_layout.py, the
#:   Foxglove layout, counts: it follows the log's channels; the studies derive configurations,
#:   whose values reach the jobs through their parameters, so editing a study reruns only what it
#:   changes; the plants' pictures are drawn by no session);
#: - a configuration's claims: analysis/ but its studies/ (the studies' own tables), figures/
#:   (drawing only) and docs/ (the docs' tables: no rule runs them);
#: - a guidelines batch: both, with the sweeps' definitions and their reduction to rows (the
#:   guidelines study's sims/studies/guidelines.py and analysis/studies/guidelines/sweep.py).
SIMS_CODE = _outside(_code(sims), SIMS_ROOT, "studies", "pictures")
ANALYSIS_CODE = _code(analysis)
CLAIMS_CODE = _outside(ANALYSIS_CODE, ANALYSIS_ROOT, "studies", "figures", "docs")
BATCH_CODE = [
    *SIMS_CODE,
    *CLAIMS_CODE,
    str(SIMS_ROOT / "studies" / "guidelines.py"),
    str(ANALYSIS_ROOT / "studies" / "guidelines" / "sweep.py"),
]
#: - a convergence batch: the sessions' and the claims' code, with the study's configurations and
#:   its batches' reduction (not its tables: editing those reruns no session).
CONVERGENCE_CODE = [
    *SIMS_CODE,
    *CLAIMS_CODE,
    str(SIMS_ROOT / "studies" / "convergence.py"),
    str(ANALYSIS_ROOT / "studies" / "convergence" / "batch.py"),
]
#: - the baselines' tables: the claims' code and the baselines' comparisons (not their figure).
BASELINES_CODE = [*CLAIMS_CODE, str(ANALYSIS_ROOT / "studies" / "baselines.py")]
#: The stages' code sets by name: each is one digest file (workflow/rules/code.smk), the one code
#: input of the rules that run it.
CODE = {
    "sims": SIMS_CODE,
    "claims": CLAIMS_CODE,
    "analysis": ANALYSIS_CODE,
    "batch": BATCH_CODE,
    "convergence": CONVERGENCE_CODE,
    "baselines": BASELINES_CODE,
}

#: The scripts of a configuration's run: its identification, sessions, per-session and pooled
#: tables and claims (the rules on {root}); a study's outcome adds its own.
RUN_SCRIPTS = _scripts(
    "identify",
    "ramp",
    "identified_vs_true",
    "simulate",
    "peaks",
    "hold_metrics",
    "stats",
    "sec6_stats",
    "claims",
)
#: Each study's code set: the package code and the scripts its outcomes are made from. What a
#: study derives from the config (sims/studies/) reaches its outcomes through their
#: configuration, which the record digests apart, so editing a study's derivation remakes only
#: the outcomes whose configuration it changes.
STUDY_CODE = {
    "panel": [
        *SIMS_CODE,
        *BASELINES_CODE,
        str(SIMS_ROOT / "studies" / "outcomes.py"),
        *RUN_SCRIPTS,
        *_scripts("baselines_table", "panel_outcome"),
    ],
    "realism": [*SIMS_CODE, *CLAIMS_CODE, *RUN_SCRIPTS],
    "engines": [
        *SIMS_CODE,
        *CLAIMS_CODE,
        str(ANALYSIS_ROOT / "studies" / "engines.py"),
        *RUN_SCRIPTS,
        *_scripts("engines_outcome"),
    ],
    "guidelines": [*BATCH_CODE, *_scripts("identify", "guidelines_batch")],
    "convergence": [
        *CONVERGENCE_CODE,
        *_scripts("identify", "convergence_batch", "convergence_identify"),
    ],
}


def study_code_sha256() -> dict[str, str]:
    """{study: the SHA-256 of its code set's digest text (``sims.files.code_digest``)}, read now."""
    return {
        study: hashlib.sha256(code_digest(paths, REPOSITORY).encode("utf-8")).hexdigest()
        for study, paths in STUDY_CODE.items()
    }


def records(config: Mapping, configurations: Mapping[str, Mapping]) -> dict[str, str]:
    """{id: the provenance record its outcome gets if made now} of every study outcome of
    ``config`` (:func:`sims.studies.study_ids`)."""
    code = study_code_sha256()
    out = {}
    for i in study_ids(config):
        inputs = provenance.inputs(config, i, configurations)
        out[i] = provenance.record(code[i.partition("/")[0]], inputs)
    return out


def stale_records(config: Mapping, ids: list[str], root: str | Path) -> list[str]:
    """The ids of ``ids`` whose committed outcome under ``root`` is not current (its record is
    not the one the code and config at hand give, :func:`records`)."""
    from sims.studies import configurations, outcome_path

    expected = records(config, configurations(config))
    return [i for i in ids if not provenance.current(Path(root) / outcome_path(i), expected[i])]


def commits_of(paths: Iterable[str], folders: Iterable[str]) -> dict[str, str]:
    """{path: the short hash of the last commit that changed it} for the ``paths`` that git
    knows, read from one ``git log`` of ``folders``; empty outside a git checkout."""
    import subprocess

    wanted = set(paths)
    try:
        log = subprocess.run(
            ["git", "log", "--format=@%h", "--name-only", "--", *folders],
            capture_output=True,
            text=True,
            check=True,
        ).stdout
    except (OSError, subprocess.CalledProcessError):
        return {}
    out: dict[str, str] = {}
    commit = ""
    for line in log.splitlines():
        if line.startswith("@"):
            commit = line[1:]
        elif line in wanted and line not in out:
            out[line] = commit
    return out


def list_stale(
    expected: Mapping[str, str], ids: Iterable[str], root: str | Path, reason: str
) -> list[str]:
    """List in ``stale.txt`` under ``root`` each of ``ids`` whose committed outcome is not
    current, with ``config=`` the configuration digest at hand (``expected``: id → record) and
    ``reason``, so that it is read as it is until made again (a model change that moves every
    configuration: the outcomes stay a first run's while a regeneration longer than a session
    is under way); a line already there for one of them is replaced. Returns the ids listed."""
    import json

    from sims.studies import STALE_FILE, outcome_path

    path = Path(root) / STALE_FILE
    ids = [
        i
        for i in ids
        if (Path(root) / outcome_path(i)).is_file()
        and not provenance.current(Path(root) / outcome_path(i), expected[i])
    ]
    lines = path.read_text(encoding="utf-8").splitlines() if path.is_file() else []
    listed = set(ids)
    kept = [line for line in lines if (line.partition("#")[0].split() or [""])[0] not in listed]
    for i in ids:
        digest = json.loads(expected[i])["config_sha256"]
        kept.append(f"{i}  config={digest}  # {reason}")
    write_text(path, "".join(f"{line}\n" for line in kept))
    return ids


def main(argv: list[str] | None = None) -> None:
    """``python -m workflow.code_sets record [ID ...]``: write the records at hand beside the
    committed outcomes named (default: every one), marking them current. Only for outcomes known
    to be what the code at hand makes: after a change shown not to move them (regenerated and
    compared byte for byte, .ci/recheck_studies.py), or when the records are first written.
    ``python -m workflow.code_sets list --reason TEXT [ID ...]``: list those of them that are not
    current in stale.txt with the configuration at hand (:func:`list_stale`)."""
    import argparse

    from sims.config import load
    from sims.studies import configurations, outcome_path

    parser = argparse.ArgumentParser(prog="python -m workflow.code_sets", description=main.__doc__)
    parser.add_argument("command", choices=["record", "list"])
    parser.add_argument("--reason", help="list: why they are listed (e.g. the model change)")
    parser.add_argument("ids", nargs="*", metavar="ID", help="e.g. panel/m07 (default: all)")
    parser.add_argument("--results", default="results", help="the results root (default results)")
    args = parser.parse_intermixed_args(argv)  # ids after --reason too
    config = load()
    expected = records(config, configurations(config))
    unknown = sorted(set(args.ids) - set(expected))
    if unknown:
        parser.error(f"{unknown[0]} is not a study configuration of this config (e.g. panel/m07)")
    if args.command == "list":
        if not args.reason:
            parser.error("list: give --reason, the model change the listed outcomes predate")
        listed = list_stale(expected, args.ids or expected, args.results, args.reason)
        print(f"stale: {len(listed)} outcomes listed in {args.results}/stale.txt")
        return
    written = 0
    for i in args.ids or expected:
        path = Path(args.results) / outcome_path(i)
        if path.is_file():
            provenance.write_record(path, expected[i])
            written += 1
    print(f"provenance: {written} records written under {args.results}/")


if __name__ == "__main__":
    main()
