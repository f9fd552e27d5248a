"""Studies: named sets of configurations derived from the config, each run by the paper's own rules.

A **configuration** is a complete config that the workflow's rules (identify, ramp, simulate,
peaks, hold metrics, stats, claims) run as they run the reference one. Its **id** is a path
below the results root: ``""`` for the reference configuration (the paper-style run, today's
paths), ``panel/m07`` for panel member 7 (:mod:`sims.studies.panel`), ``realism/stiction`` for a
realism variant (:mod:`sims.studies.realism`). The workflow's wildcard ``root`` is ``<results_dir>``
or ``<results_dir>/<id>``, and a rule's parameters are read from :func:`configurations`' entry for
it: so a member's sessions are jobs of the one DAG, not a nested workflow.

Which configurations alias the reference: panel member 0 and the realism variant ``all`` are
the reference configuration itself (sims.studies.panel, sims.studies.realism), so their outcomes are
read from the reference run instead of being simulated twice.

The **engines** study (:mod:`sims.studies.engines`) runs the reference configuration on each physics
engine with several seeds, ids ``engines/<engine>/s<seed>``; the one with the reference's engine
and seed is the reference itself (:func:`sims.studies.engines.alias`).

The guidelines' **batches** (:mod:`sims.studies.guidelines`: one sweep on one setup and member, its
points' sessions run in memory in one job and reduced to rows) are the third study: their ids
``guidelines/m<k>/<setup>_<sweep>`` (:func:`guideline_ids`) name committed outcomes that CI
samples like the others, but a batch is not a configuration of the paper's rules (its hundreds
of short sessions would each pay a job's start and write a log that nothing keeps).

The physics step's **convergence** study (:mod:`sims.studies.convergence`) is the fourth: its
batches ``convergence/<setup>/<experiment>/<case>/s<k>`` (a case's seed ensemble at k physics
steps a tick) and ``convergence/<setup>/identify/s<k>`` run in memory like the guidelines' and
commit their rows.

Every configuration's outcome is small and committed (:func:`outcome_path`), so that CI can
regenerate a reproducible sample of them (:func:`sample`, :func:`expected_runs_to_cover`).

This module only derives configs; it runs nothing (the workflow orchestrates).
"""

from __future__ import annotations

import functools
import json
import re
from collections.abc import Mapping

from sims.errors import UserError
from sims.studies.engines import alias, engine_config, engine_ids
from sims.studies.engines import id_pattern as engine_id_pattern
from sims.studies.panel import draw_members, member_config
from sims.studies.provenance import STALE_FILE, requested, unlist_stale
from sims.studies.realism import VARIANTS, variant_config
from sims.studies.stale import read_stale

__all__ = [
    "ALIASES",
    "OUTCOME_KEYS",
    "STALE_FILE",
    "STUDIES",
    "OutcomeError",
    "check_csv",
    "check_outcomes",
    "check_workflow_config",
    "configuration",
    "configurations",
    "coverage_by_sampling",
    "expected_runs_to_cover",
    "guideline_ids",
    "id_pattern",
    "outcome_path",
    "panel_ids",
    "read_outcome",
    "realism_ids",
    "sample",
    "stale_configs",
    "stale_outcomes",
    "study_ids",
    "unlist_stale",
]

#: The studies whose configurations run through the paper's rules.
STUDIES = ("panel", "realism", "engines")
#: Configurations equal to the reference one: their outcome is the reference's (and the engines
#: study's :func:`sims.studies.engines.alias`, which depends on the config).
ALIASES = ("panel/m00", "realism/all")


def check_workflow_config(config: dict) -> None:
    """Every check the workflow makes of its config before any job, in the Snakefile's order:
    the schema and the keys' relations (:func:`sims.config.validate`, after reading the numbers
    Snakemake's ``--config`` passes as strings, and integral floats where integers are asked
    for as those integers), the panel's ranges and members
    (:func:`sims.studies.panel.check_panel`), the realism variants
    (:func:`sims.studies.realism.check_realism`), the guidelines
    (:func:`sims.studies.guidelines.check_guidelines`), the convergence study and the outcomes
    asked to be made again (:func:`sims.studies.provenance.requested`).

    Raises
    ------
    sims.config.ConfigError
        Naming the key, the value and what is allowed.
    """
    from sims.config import coerce_cli_values, coerce_integers, validate
    from sims.studies.convergence import check_convergence
    from sims.studies.guidelines import check_guidelines
    from sims.studies.panel import check_panel
    from sims.studies.realism import check_realism

    validate(coerce_integers(coerce_cli_values(config)), workflow=True)
    check_panel(config)
    check_realism(config)
    check_guidelines(config)
    check_convergence(config)
    requested(config.get("regenerate", []), study_ids(config))


def panel_ids(config: Mapping) -> list[str]:
    """The panel's configuration ids, member 0 (the reference) first: ``panel/m00`` …"""
    return [f"panel/m{m:02d}" for m in range(config["panel"]["members"])]


def realism_ids() -> list[str]:
    """The realism variants' configuration ids, in the order of their table."""
    return [f"realism/{v}" for v in VARIANTS]


def id_pattern() -> str:
    """A regular expression that every configuration id below the results root matches."""
    variants = "|".join(re.escape(v) for v in VARIANTS if f"realism/{v}" not in ALIASES)
    return rf"panel/m\d\d+|realism/(?:{variants})|{engine_id_pattern()}"


def _derive(config: Mapping, config_id: str) -> dict:
    if config_id == "":
        return dict(config)
    study, _, name = config_id.partition("/")
    if study == "panel":
        member = int(name.removeprefix("m"))
        return member_config(config, member, draw_members(config)[member])
    if study == "realism":
        out = variant_config(config, name)
        out["results_dir"] = f"{config.get('results_dir', 'results')}/{config_id}"
        return out
    if study == "engines":
        return engine_config(config, config_id)
    raise KeyError(config_id)


@functools.lru_cache(maxsize=4)
def _cached(frozen: str) -> dict[str, dict]:
    config = json.loads(frozen)
    aliases = (*ALIASES, alias(config))
    ids = ["", *panel_ids(config), *realism_ids(), *engine_ids(config)]
    ids = [i for i in ids if i not in aliases]
    return {i: _derive(config, i) for i in ids}


def configurations(config: Mapping) -> dict[str, dict]:
    """Every configuration of every study by id, the reference (``""``) first, the aliases of
    the reference (:data:`ALIASES`) left out. Pure and cached: the same config gives the same
    configurations (do not modify them)."""
    return _cached(json.dumps(config, sort_keys=True, default=str))


def configuration(config: Mapping, config_id: str) -> dict:
    """One configuration by id (:func:`configurations`).

    Raises
    ------
    KeyError
        For an id that is not one of this config's configurations.
    """
    return configurations(config)[config_id]


def outcome_path(config_id: str) -> str:
    """The committed outcome of a study's configuration, relative to the results root: what CI's
    sample of the studies regenerates and compares byte for byte (a member's verdicts and
    inequalities; a realism variant's claims table)."""
    study, _, _ = config_id.partition("/")
    if study in ("panel", "engines"):
        return f"{config_id}/outcome.json"
    if study == "realism":
        return f"{config_id}/tables/claims_paper.csv"
    if study in ("guidelines", "convergence"):
        return f"{config_id}.csv"
    raise KeyError(config_id)


def guideline_ids(config: Mapping) -> list[str]:
    """The guidelines' batches as ids ``guidelines/m<k>/<setup>_<sweep>``: a batch (one sweep on
    one setup and member, :func:`sims.studies.guidelines.batch_ids`) runs its points' sessions in
    memory in one job, and its rows are its committed outcome."""
    from sims.studies.guidelines import batch_ids

    return [f"guidelines/m{m}/{setup}_{sweep}" for m, setup, sweep in batch_ids(config)]


#: The keys a committed JSON outcome has, by study (sims.studies.panel.outcome_from_tables,
#: analysis.studies.engines.outcome); a member's ``baselines`` and ``baseline_verdicts`` are
#: optional (outcomes made before the baselines joined the panel: the panel's baselines tables
#: count the members that have them).
OUTCOME_KEYS = {
    "panel": ("member", "status", "lost", "verdicts", "quantities"),
    "engines": ("engine", "seed", "verdicts", "sessions"),
}


class OutcomeError(UserError):
    """A committed outcome that cannot be read; the message names the file and the way out."""

    def __init__(self, path: str, reason: str) -> None:
        super().__init__(
            f"committed outcome {path}: {reason}; restore it (git checkout -- {path}) or delete "
            "it, and the workflow makes it anew"
        )


def read_outcome(path: str) -> dict:
    """A committed JSON outcome (a panel member's, an engines configuration's), its keys
    checked; :class:`OutcomeError` naming the file if it is damaged."""
    from pathlib import PurePath

    parts = PurePath(path).parts  # <panel>/m05/outcome.json, <engines>/mujoco/s1/outcome.json
    study = next((s for s, up in (("panel", 3), ("engines", 4)) if parts[-up:][0] == s), None)
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise OutcomeError(path, f"is not readable JSON ({e})") from None
    if not isinstance(data, dict):
        raise OutcomeError(path, "does not hold a JSON object")
    missing = [k for k in OUTCOME_KEYS.get(study, ()) if k not in data]
    if missing:
        raise OutcomeError(path, f"lacks the key(s) {', '.join(missing)}")
    return data


def check_csv(path: str) -> None:
    """:class:`OutcomeError` naming a committed CSV outcome that is damaged: not UTF-8 text, no
    header, or a row whose number of fields is not the header's (a file cut mid-row)."""
    import csv

    try:
        with open(path, encoding="utf-8", newline="") as f:
            rows = csv.reader(f)
            header = next(rows, None)
            if not header:
                raise OutcomeError(path, "is empty or has no header")
            for number, row in enumerate(rows, start=2):
                if len(row) != len(header):
                    raise OutcomeError(
                        path, f"line {number} has {len(row)} fields, the header {len(header)}"
                    )
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise OutcomeError(path, f"is not readable CSV ({e})") from None


def check_outcomes(config: Mapping) -> None:
    """Check every committed study outcome under the config's results_dir before any job, so
    that a damaged one is named in one line (:class:`OutcomeError`) instead of failing a table
    job, whose outputs (committed tables) Snakemake would delete. Missing ones are fine: the
    workflow makes them."""
    from pathlib import Path

    root = config.get("results_dir", "results")
    stale_outcomes(config, root)  # a bad line of the stale list is named here too
    for config_id in study_ids(config):
        path = f"{root}/{outcome_path(config_id)}"
        if not Path(path).is_file():
            continue
        if path.endswith(".json"):
            read_outcome(path)
        else:
            check_csv(path)


def stale_outcomes(config: Mapping, root: str | None = None) -> dict[str, str]:
    """{id: reason} of :data:`STALE_FILE` under the results root (empty without one); an id
    whose committed outcome is not there (neither it nor its record, which stays while it is
    made again) is an error naming the line (the ids are the outcomes' paths, not the current
    config's: ``--config seeds=[1]`` changes the engines study's ids)."""
    return {
        i: reason
        for i, (_, reason) in read_stale(
            root or config.get("results_dir", "results"), outcome_path
        ).items()
    }


def stale_configs(config: Mapping, root: str | None = None) -> dict[str, str]:
    """{id: the configuration digest its line names} of the :data:`STALE_FILE` lines that carry
    ``config=<sha256>``: listed when the project's configuration moved (a model change that
    changes every configuration, such as the physics step), such an outcome is read as it is
    while its configuration's digest is the listed one, not its record's."""
    return {
        i: digest
        for i, (digest, _) in read_stale(
            root or config.get("results_dir", "results"), outcome_path
        ).items()
        if digest
    }


def study_ids(config: Mapping) -> list[str]:
    """Every study configuration whose outcome is committed (the reference and its aliases
    aside), in a fixed order: the panel's members, the realism variants, the engines study's
    configurations, the guidelines' batches, the convergence study's batches."""
    from sims.studies.convergence import batch_ids

    return [*(i for i in configurations(config) if i), *guideline_ids(config), *batch_ids(config)]


def sample(ids: list[str], seed: int, budget_s: float, cost_s: Mapping[str, float]) -> list[str]:
    """A reproducible random sample of ``ids`` whose estimated cost fits ``budget_s``: the ids in
    the order of a permutation drawn from ``seed``, each taken if the summed cost (``cost_s``:
    id → seconds) stays within the budget; at least one id whatever the budget (a run that
    rechecks nothing proves nothing)."""
    import random

    order = list(ids)
    random.Random(seed).shuffle(order)
    out: list[str] = []
    spent = 0.0
    for i in order:
        cost = cost_s[i]
        if out and spent + cost > budget_s:
            continue
        out.append(i)
        spent += cost
    return out


def expected_runs_to_cover(n: int, k: int) -> float:
    """The expected number of runs, each rechecking ``k`` of ``n`` configurations drawn afresh
    (uniformly, without replacement within a run), until every one has been rechecked at least
    once.

    A Markov chain on the number m already rechecked: a run adds i new ones with the
    hypergeometric probability C(n−m, i) C(m, k−i) / C(n, k), so E[m] = (1 + Σ_{i≥1} P(i | m)
    E[m+i]) / (1 − P(0 | m)) with E[n] = 0 (exact integer binomials, one division each: stable
    for any n, where inclusion–exclusion over the unseen ones cancels catastrophically).
    """
    from math import comb

    if not 0 < k <= n:
        raise ValueError(f"k = {k} must be in 1 … n = {n}")
    draws = comb(n, k)
    expected = [0.0] * (n + 1)
    for m in range(n - 1, -1, -1):
        stay = comb(m, k) / draws
        moves = sum(
            comb(n - m, i) * comb(m, k - i) / draws * expected[m + i]
            for i in range(1, min(k, n - m) + 1)
        )
        expected[m] = (1.0 + moves) / (1.0 - stay)
    return expected[0]


def coverage_by_sampling(
    ids: list[str],
    budget_s: float,
    cost_s: Mapping[str, float],
    n_sequences: int = 200,
    seed: int = 0,
) -> tuple[float, dict[str, float]]:
    """How :func:`sample` covers ``ids`` over many CI runs at one budget, by Monte Carlo (its
    greedy fill takes the cheap configurations more often than the dear ones, so
    :func:`expected_runs_to_cover`'s uniform draw would flatter the dear ones).

    Returns the mean number of runs, each drawn from a fresh seed, until every id has been
    rechecked at least once (over ``n_sequences`` sequences of runs), and each id's share of
    runs that recheck it.
    """
    import random

    rng = random.Random(seed)
    counts = dict.fromkeys(ids, 0)
    total_runs, lengths = 0, []
    for _ in range(n_sequences):
        unseen, runs = set(ids), 0
        while unseen:
            chosen = sample(ids, rng.getrandbits(60), budget_s, cost_s)
            unseen.difference_update(chosen)
            for i in chosen:
                counts[i] += 1
            runs += 1
        lengths.append(runs)
        total_runs += runs
    return sum(lengths) / n_sequences, {i: counts[i] / total_runs for i in ids}
