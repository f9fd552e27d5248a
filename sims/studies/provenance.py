"""Where a committed study outcome came from, and whether it is current.

A study configuration's outcome (a panel member's ``outcome.json``, a realism variant's claims
table, a batch's rows) takes an hour of sessions for a member and a few minutes for a batch, and
the repository holds all of them. Beside each one a **provenance record**
(``<outcome>.provenance``, :func:`record`) names what it was made from: the SHA-256 of its
study's code set (the package modules and workflow scripts its jobs ran, as
``sims.files.code_digest`` lists them) and the SHA-256 of the configuration values it read
(:func:`inputs`). An outcome is **current** when its record matches the code and config at hand
(:func:`current`); the workflow then reads it as a source instead of making it again, so that the
default target regenerates the paper-style run and every table made from the outcomes, and no
study session whose result is already committed. An outcome listed in ``stale.txt`` (made under
an earlier model while a regeneration longer than a session is under way) is read as committed
too while its configuration is the one at hand (:func:`same_config`), or the one its line names
(:func:`readable_as_listed`: a model change that moved every configuration), so that a first run
stays minutes, and is named as stale at the run's start. An outcome whose
record differs (the code or config changed) and is not listed, is missing, or is asked for with
the config key ``regenerate`` (:func:`requested`; ``stale`` asks for the listed ones) is made again
by its rules, which write its record anew; one a rule may make whose record is not the one at
hand is dated back first (:func:`outdate`), as Snakemake's metadata may say otherwise.

The digests are of inputs, as Snakemake's own rerun triggers are; what a study's code set holds
is the workflow's (``workflow/code_sets.py``, ``STUDY_CODE``).
"""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Iterable, Mapping
from pathlib import Path

from sims.config import ConfigError
from sims.files import write_text

__all__ = [
    "NOT_A_RUN",
    "RECORD_SUFFIX",
    "STALE_FILE",
    "STUDY_NAMES",
    "current",
    "inputs",
    "outdate",
    "read_record",
    "readable_as_listed",
    "record",
    "requested",
    "same_config",
    "sha256_of",
    "unlist_stale",
    "write_record",
]

#: The suffix of an outcome's provenance record, beside it.
RECORD_SUFFIX = ".provenance"
#: The studies whose outcomes are committed (the first part of their ids).
STUDY_NAMES = ("panel", "realism", "engines", "guidelines", "convergence")
#: The config's sections that no configuration's run reads: the studies' own settings (how many
#: members, which seeds the engines study runs, the figures' choices), where the results go, and
#: which outcomes to regenerate. A change of any other key changes every outcome's inputs.
NOT_A_RUN = (
    "convergence",
    "engines",
    "figures",
    "guidelines",
    "panel",
    "regenerate",
    "results_dir",
)
#: Of the guidelines' settings, those that say which batches exist rather than what one reads.
_GUIDELINES_COUNTS = ("members", "saw_members")


def sha256_of(value: object) -> str:
    """The SHA-256 of ``value`` as canonical JSON (sorted keys, no spaces; a non-JSON value as
    its ``str``): equal values, equal digests, whatever their key order."""
    text = json.dumps(value, sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def _run(configuration: Mapping) -> dict:
    return {k: v for k, v in configuration.items() if k not in NOT_A_RUN}


def inputs(config: Mapping, config_id: str, configurations: Mapping[str, Mapping]) -> dict:
    """The configuration values the outcome of ``config_id`` is made from.

    A panel member's, realism variant's or engines configuration's: its run's sections
    (``configurations[config_id]`` without :data:`NOT_A_RUN`). A guidelines batch
    ``guidelines/m<k>/<setup>_<sweep>``: its member's run (the reference's for member 0) and the
    guidelines' settings. A convergence batch: the reference's run and the study's seeds and
    cycles (its steps and cases are in its id). The id itself is part of each.
    """
    study, _, rest = config_id.partition("/")
    if study in ("panel", "realism", "engines"):
        return {"id": config_id, "run": _run(configurations[config_id])}
    if study == "guidelines":
        member = f"panel/{rest.split('/')[0]}"
        run = _run(configurations.get(member, configurations[""]))
        settings = {k: v for k, v in config["guidelines"].items() if k not in _GUIDELINES_COUNTS}
        return {"id": config_id, "run": run, "guidelines": settings}
    if study == "convergence":
        study_settings = {k: config["convergence"][k] for k in ("seeds", "sec5_cycles")}
        return {"id": config_id, "run": _run(configurations[""]), "convergence": study_settings}
    raise KeyError(config_id)


def record(code_sha256: str, inputs_: Mapping) -> str:
    """The text of a provenance record: the code set's and the configuration's digests, as JSON
    (one key a line, so that a diff of two records reads)."""
    out = {"code_sha256": code_sha256, "config_sha256": sha256_of(inputs_)}
    return json.dumps(out, indent=1, sort_keys=True) + "\n"


def read_record(path: str | Path) -> str | None:
    """The record beside the outcome ``path``, or None without one (or an unreadable one: an
    outcome whose record cannot be read is not current)."""
    try:
        return Path(str(path) + RECORD_SUFFIX).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError):
        return None


def write_record(path: str | Path, text: str | None) -> None:
    """Write the record ``text`` beside the outcome ``path`` just made (nothing for None: an
    output that is no study's outcome, as the reference's claims table)."""
    if text is not None:
        write_text(str(path) + RECORD_SUFFIX, text)


def current(path: str | Path, expected: str) -> bool:
    """True when the outcome ``path`` exists and its record is ``expected`` (:func:`record` of
    the code and config at hand)."""
    return Path(path).is_file() and read_record(path) == expected


def outdate(path: str | Path, expected: str) -> bool:
    """Date the outcome ``path`` to the epoch when it exists and its record is not ``expected``,
    so that Snakemake makes it again whatever its metadata says: a file checked out from an
    older commit after a run had made it anew is dated now, and by the metadata made with the
    parameters at hand. The content is untouched. True when it dated it."""
    p = Path(path)
    if not p.is_file() or read_record(p) == expected:
        return False
    os.utime(p, (0, 0))
    return True


def same_config(path: str | Path, expected: str) -> bool:
    """True when the outcome ``path`` exists and its record's configuration digest is
    ``expected``'s: made from the configuration at hand, whatever the code (an outcome listed in
    ``stale.txt`` is read only so; another configuration's is made again)."""
    try:
        made = json.loads(read_record(path) or "")["config_sha256"]
        return Path(path).is_file() and made == json.loads(expected)["config_sha256"]
    except (ValueError, KeyError, TypeError):
        return False


def readable_as_listed(path: str | Path, expected: str, listed: str | None = None) -> bool:
    """True when a listed outcome (``stale.txt``) is read as it is: made from the configuration
    at hand (:func:`same_config`), or its line names the configuration digest at hand
    (``listed``: the project's configuration when a model change moved every one)."""
    if same_config(path, expected):
        return True
    try:
        at_hand = json.loads(expected)["config_sha256"]
    except (ValueError, KeyError, TypeError):
        return False
    return listed is not None and listed == at_hand and Path(path).is_file()


def requested(value: object, ids: Iterable[str], stale: Iterable[str] = ()) -> set[str]:
    """The ids of ``ids`` that the config key ``regenerate`` asks to make again: a list whose
    items are ``all``, a study's name (:data:`STUDY_NAMES`), ``stale`` (the ids of ``stale``, the
    results root's ``stale.txt``) or one of the ids.

    Raises
    ------
    sims.config.ConfigError
        Naming the key, the item and what is allowed, for anything else.
    """
    ids = list(ids)
    if value is None:
        return set()
    items = [value] if isinstance(value, str) else value
    if not isinstance(items, list):
        raise ConfigError(
            f"regenerate: {value!r} is not a list; allowed: a list of 'all', 'stale', a study's "
            f"name ({', '.join(STUDY_NAMES)}) or a configuration's id (e.g. panel/m07)"
        )
    out: set[str] = set()
    for item in items:
        if item == "all":
            out.update(ids)
        elif item == "stale":
            out.update(i for i in stale if i in ids)
        elif item in STUDY_NAMES:
            out.update(i for i in ids if i.partition("/")[0] == item)
        elif item in ids:
            out.add(item)
        else:
            example = ids[0] if ids else "panel/m07"
            raise ConfigError(
                f"regenerate: {item!r} is neither 'all', 'stale', a study "
                f"({', '.join(STUDY_NAMES)}) nor a configuration of this config (e.g. {example})"
            )
    return out


#: The committed outcomes known to be made under an earlier model than the committed code's, one
#: id a line with the reason after ``#`` (beside the results root): listed while a regeneration
#: that outlasts a session is under way, so that CI does not hold them to today's code and the
#: tables made from them say which they are.
STALE_FILE = "stale.txt"


def unlist_stale(root: str | os.PathLike, ids: Iterable[str]) -> list[str]:
    """Remove the lines of ``ids`` from :data:`STALE_FILE` under ``root`` (an outcome made again,
    its record current) and return the ids removed; the other lines, comments included, stay."""
    path = Path(root) / STALE_FILE
    if not path.is_file():
        return []
    ids = set(ids)
    kept, removed = [], []
    for line in path.read_text(encoding="utf-8").splitlines():
        config_id = (line.partition("#")[0].split() or [""])[0]  # a config= digest may follow
        if config_id in ids:
            removed.append(config_id)
        else:
            kept.append(line)
    if removed:
        write_text(path, "".join(f"{line}\n" for line in kept))
    return removed


def summary(
    taken: Mapping[str, str],
    made: Iterable[str],
    files: Mapping[str, int],
    root: str,
    stale: Iterable[str] = (),
) -> list[str]:
    """The lines a run ends with: which study outcomes it read as committed (``taken``: id → the
    commit that last changed it, "" if unknown; those of ``stale`` named apart, as made under an
    earlier model), which it made (``made``), and how many other files it wrote, by folder below
    ``root`` (``files``)."""

    def by_study(ids: Iterable[str]) -> str:
        counts: dict[str, int] = {}
        for i in ids:
            counts[i.partition("/")[0]] = counts.get(i.partition("/")[0], 0) + 1
        return ", ".join(f"{s} {counts[s]}" for s in STUDY_NAMES if s in counts) or "none"

    commits: dict[str, int] = {}
    for c in taken.values():
        commits[c or "unknown"] = commits.get(c or "unknown", 0) + 1
    made = sorted(made)
    listed = sorted(set(stale) & set(taken))
    current = [i for i in taken if i not in set(listed)]
    lines = [
        f"made by this run: {sum(files.values())} files under {root}/ ("
        + (", ".join(f"{k} {v}" for k, v in sorted(files.items())) or "none")
        + f"); study outcomes: {len(made)} ({by_study(made)})",
        f"current, so not made again (read as committed where a target needs them; their "
        f"provenance records are the code and config at hand): {len(current)} study outcomes "
        f"({by_study(current)})",
    ]
    if listed:
        lines.append(
            f"made under an earlier model and read as they are (listed in {root}/stale.txt; "
            f"--config 'regenerate=[stale]' makes them again): {len(listed)} study outcomes "
            f"({by_study(listed)})"
        )
    if commits:
        ranked = sorted(commits.items(), key=lambda kv: (-kv[1], kv[0]))
        lines.append("  last changed in commits: " + ", ".join(f"{c} ({n})" for c, n in ranked))
    lines.append(
        f"what each file is: {root}/README.md; the HTML report: uv run snakemake --report "
        f"{root}/report.html; to make study outcomes again: --config 'regenerate=[all]' "
        "(or a study's name, or an id)"
    )
    return lines
