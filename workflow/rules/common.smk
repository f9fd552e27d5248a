# Shared helpers: the results root, the configurations of the studies, the code each stage runs,
# target lists and input functions. No rule lives here.

import os
import re
import sys
import time
from pathlib import Path

from sims.studies import configurations, id_pattern, outcome_path, realism_ids, stale_configs, stale_outcomes
from sims.studies import study_ids
from sims.studies import provenance
from workflow.code_sets import (
    ANALYSIS_ROOT,
    BASELINES_CODE,
    BATCH_CODE,
    CLAIMS_CODE,
    CODE,
    CONVERGENCE_CODE,
    REPOSITORY,
    SIMS_CODE,
    SIMS_ROOT,
    commits_of,
    records,
)

#: Where every output goes (config key results_dir: results/ for the full run, results-smoke/ for
#: the smoke run, so that a smoke run never overwrites the committed results).
RESULTS = config.get("results_dir", "results")

#: Every configuration the rules run (sims.studies): id → complete config; "" is the reference.
CONFIGS = configurations(config)


def root_of(config_id):
    """The results root of a configuration: RESULTS for the reference, RESULTS/<id> otherwise."""
    return RESULTS if config_id == "" else f"{RESULTS}/{config_id}"


#: The wildcard {root} of the per-configuration rules: the reference's results root or one of
#: the studies' configurations below it.
ROOT_PATTERN = re.escape(RESULTS) + rf"(?:/(?:{id_pattern()}))?"
#: The roots of the studies' configurations alone (rules whose outputs differ there: temporary
#: logs, no report entries).
STUDY_ROOT = re.escape(RESULTS) + rf"/(?:{id_pattern()})"
ROOTS = {root_of(i): i for i in CONFIGS}


wildcard_constraints:
    root=ROOT_PATTERN,
    setup="[AB]",
    experiment="sec5|sec6",
    case=r"[A-Za-z0-9_]+",
    seed=r"\d+",


def cfg(wildcards):
    """The configuration of the {root} in ``wildcards``."""
    try:
        return CONFIGS[ROOTS[wildcards.root]]
    except KeyError:
        raise ValueError(f"{wildcards.root} is not a configuration of this config") from None


def is_study(wildcards):
    """True for a study's configuration (a panel member, a realism variant), False for the
    reference: a study's sessions are temporary and a session that leaves the physical regime
    is recorded as lost there (the reference run fails instead)."""
    return ROOTS.get(wildcards.root, "") != ""


def reference(path):
    """A path under the reference's results root."""
    return f"{RESULTS}/{path}"


def per_root(path):
    """A path under the results root of any configuration (the wildcard {root})."""
    return "{root}/" + path


def code(name):
    """The digest file of the code set ``name`` (CODE): a rule's input standing for its code."""
    return reference(f"code/{name}.sha256")


# --- The studies' committed outcomes: made again only when not current (sims.studies.provenance)

#: The provenance record each study outcome is made with, by id.
RECORDS = records(config, CONFIGS)
#: The ids listed stale (made under an earlier model, results/stale.txt), and those that the
#: config key regenerate asks to make again ('stale' asks for the listed ones).
STALE = set(stale_outcomes(config, RESULTS))
#: Of those, the configuration digest each line names (listed when a model change moved them).
STALE_CONFIGS = stale_configs(config, RESULTS)
REGENERATE = provenance.requested(config.get("regenerate", []), RECORDS, STALE)
#: The study outcomes taken as committed: current (their record is the one above) or listed
#: stale and of the configuration at hand or the one their line names, and not asked for. No rule makes them in this run:
#: Snakemake reads them as sources. A listed one is read as it is, so that a first run stays
#: minutes while a regeneration longer than a session is under way; the run says how many.
TAKEN = {
    i
    for i, expected in RECORDS.items()
    if i not in REGENERATE
    and (
        provenance.current(f"{RESULTS}/{outcome_path(i)}", expected)
        or (
            i in STALE
            and provenance.readable_as_listed(
                f"{RESULTS}/{outcome_path(i)}", expected, STALE_CONFIGS.get(i)
            )
        )
    )
}
#: The others a rule may make whose file is not of the record at hand, dated to the epoch so that
#: Snakemake makes them whatever its metadata says (provenance.outdate; an older commit's file
#: checked out after a run had made it anew: its metadata is today's, its date too).
OUTDATED = {
    i
    for i, expected in RECORDS.items()
    if i not in TAKEN and provenance.outdate(f"{RESULTS}/{outcome_path(i)}", expected)
}
if TAKEN & STALE:
    print(
        f"{len(TAKEN & STALE)} study outcomes are read as committed though made under an earlier "
        f"model (listed in {RESULTS}/stale.txt); --config 'regenerate=[stale]' makes them again",
        file=sys.stderr,
    )


def not_taken(pattern, prefix, after, lead=""):
    """A wildcard's ``pattern`` that no taken outcome matches, so that no rule makes one: the
    wildcard starts at the text ``lead`` + the id past ``prefix`` (``panel/m`` for rule
    panel_outcome's {member}) and ``after`` follows the id in the outcome's path; a negative
    lookahead of the taken ones' texts leaves the others to the rule."""
    texts = sorted(re.escape(lead + i.removeprefix(prefix)) for i in TAKEN if i.startswith(prefix))
    if not texts:
        return pattern
    return rf"(?!(?:{'|'.join(texts)}){re.escape(after)})(?:{pattern})"


#: The keys a simulation reads; the analysis-only keys (windows, rest criteria) are left out, so
#: that changing them does not rerun the sessions.
ANALYSIS_ONLY = {"experiment": ("window_s",), "sec6": ("rest_window_s", "rest_band_m")}
SIM_KEYS = (
    "engine",
    "control_period_s",
    "experiment",
    "sec6",
    "setup_a",
    "setup_b",
    "hand",
    "force_sensor",
    "baselines",
)


def sim_config(c=None):
    """The part of a configuration (default: the reference) that a simulation reads (figure and
    analysis settings do not rerun it)."""
    c = config if c is None else c
    out = {}
    for key in SIM_KEYS:
        value = c[key]
        if key in ANALYSIS_ONLY:
            value = {k: v for k, v in value.items() if k not in ANALYSIS_ONLY[key]}
        out[key] = value
    return out


def identify_config(c=None):
    """What identification reads: the plants and the identification's own settings."""
    c = config if c is None else c
    return {**sim_config(c), "identification": c["identification"]}


def runs(setup, seeds=None, experiment="sec5", root=None, c=None):
    """Every run log of a setup and experiment of a configuration (default: the reference): one
    per configured case and seed."""
    c = config if c is None else c
    seeds = c["seeds"] if seeds is None else seeds
    cases = c["cases"] if experiment == "sec5" else c["sec6_cases"]
    pattern = f"{root or RESULTS}/runs/{{setup}}/{{experiment}}/{{case}}/seed{{seed}}.mcap"
    return expand(pattern, setup=setup, experiment=experiment, case=cases, seed=seeds)


def session_logs(experiment):
    """An input function: every log of the {setup} and {seed} in its wildcards, of
    ``experiment``, in the order of the per-session tables."""

    def logs(wildcards):
        c = cfg(wildcards)
        return runs(wildcards.setup, [int(wildcards.seed)], experiment, wildcards.root, c)

    return logs


def _per_run(wildcards, folder, experiment):
    c = cfg(wildcards)
    cases = c["cases"] if experiment == "sec5" else c["sec6_cases"]
    pattern = f"{wildcards.root}/{folder}/{wildcards.setup}/{{case}}/seed{{seed}}.csv"
    return expand(pattern, case=cases, seed=c["seeds"])


def peak_tables(wildcards):
    """Every per-session peak table (Sec. 5) of the {root} and {setup} in ``wildcards``."""
    return _per_run(wildcards, "peaks", "sec5")


def sec6_tables(wildcards):
    """Every per-session Sec. 6 metric table of the {root} and {setup} in ``wildcards``."""
    return _per_run(wildcards, "sec6", "sec6")


def reference_sessions():
    """The reference's session logs and per-session tables (peaks, Sec. 6 metrics): part of its
    targets, so that one removed since (a log found damaged, and the failed job's tables) is made
    again by the next run. (Snakemake remakes a missing file only for a job that must run; a
    table made from the log before it was damaged would otherwise stand, its inputs gone.)"""
    out = []
    for setup in ("A", "B"):
        for experiment, folder, cases in (
            ("sec5", "peaks", config["cases"]),
            ("sec6", "sec6", config["sec6_cases"]),
        ):
            out += runs(setup, None, experiment)
            out += expand(reference(f"{folder}/{setup}/{{case}}/seed{{seed}}.csv"), case=cases,
                          seed=config["seeds"])
    return out


def all_logs(wildcards):
    """Every session log of a configuration: its claims read which were lost (a study's only:
    the reference's sessions cannot be lost) and which the lab's stop rule ended."""
    c = cfg(wildcards)
    return [
        log
        for setup in ("A", "B")
        for experiment in ("sec5", "sec6")
        for log in runs(setup, None, experiment, wildcards.root, c)
    ]


def tables(setup):
    """The reference's pooled tables of a setup: Sec. 5 and Sec. 6."""
    kinds = ["peaks", "summary", "ttests", "tracking", "sec6_metrics", "sec6_summary", "sec6_ttests"]
    return expand(reference("tables/{setup}_{kind}.csv"), setup=setup, kind=kinds)


def figure(name):
    """A figure's PNG and PDF."""
    return [reference(f"figures/{name}.png"), reference(f"figures/{name}.pdf")]


def first_seed_runs(setup, experiment="sec5"):
    """One log per configured case, of the first seed: what a 'typical cycle' figure shows."""
    return runs(setup, seeds=config["seeds"][:1], experiment=experiment)


def identified_friction(wildcards):
    """The identified friction a run's compensator needs: none for NC or with friction_source truth."""
    c = cfg(wildcards)
    source = c[f"setup_{wildcards.setup.lower()}"]["compensator"]["friction_source"]
    if wildcards.case == "NC" or source == "truth":
        return []
    return [f"{wildcards.root}/identified/{wildcards.setup}.json"]


def c_session_log(setup):
    """An input function: the first seed's case-C log of a setup (the reversal claims), or none
    if C is not configured."""

    def log(wildcards):
        c = cfg(wildcards)
        if "C" not in c["cases"]:
            return []
        return f"{wildcards.root}/runs/{setup}/sec5/C/seed{c['seeds'][0]}.mcap"

    return log


#: When this run read its Snakefile: what is newer under the results root it made.
RUN_STARTED_S = time.time()


def report_provenance():
    """The run's last lines (and RESULTS/last_run.txt): what it made, and which study outcomes
    it read as committed, with the commit that last changed each (sims.studies.provenance)."""
    study_roots = [f"{RESULTS}/{s}" for s in provenance.STUDY_NAMES]
    outcome_of = {i: f"{RESULTS}/{outcome_path(i)}" for i in RECORDS}
    commits = commits_of([outcome_of[i] for i in TAKEN], study_roots)
    taken = {i: commits.get(outcome_of[i], "") for i in TAKEN}
    made = [
        i for i, p in outcome_of.items()
        if i not in TAKEN and os.path.isfile(p) and os.path.getmtime(p) >= RUN_STARTED_S
    ]
    skip = {p for p in outcome_of.values()}
    files = {}
    for folder, _, names in os.walk(RESULTS):
        for name in names:
            path = os.path.join(folder, name)
            if name.endswith((".log", ".platform", ".provenance")) or path in skip:
                continue
            if os.path.getmtime(path) >= RUN_STARTED_S:
                top = os.path.relpath(path, RESULTS).split(os.sep)[0]
                top = top if os.path.isdir(os.path.join(RESULTS, top)) else "top level"
                files[top] = files.get(top, 0) + 1
    lines = provenance.summary(taken, made, files, RESULTS, STALE)
    with open(f"{RESULTS}/last_run.txt", "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines), file=sys.stderr)
