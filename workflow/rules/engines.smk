# The engines study (sims.studies.engines, analysis.studies.engines): `snakemake engines`. Each
# configuration engines/<engine>/s<seed> is the paper-style run on one physics engine with one
# session seed; its sessions, identification, tables and claims are jobs of this workflow's own
# rules under results/engines/<engine>/s<seed>/, its session logs temporary. The configuration
# with the reference's engine and seed is the reference itself: its outcome is read from the
# reference run. Each outcome (verdicts and session mean peaks, small) is committed (CI's sample
# of the studies regenerates and compares it); then the cross-engine tables and their figure.

from pathlib import Path

from sims.studies.engines import alias, engine_ids

ENGINE_IDS = engine_ids(config)
ENGINE_ALIAS = alias(config)


def engine_tables(wildcards):
    """A configuration's claims and peak tables: the reference's own for the alias."""
    config_id = f"engines/{wildcards.engine}/s{wildcards.seed}"
    root = RESULTS if config_id == ENGINE_ALIAS else reference(config_id)
    return {
        "claims": f"{root}/tables/claims_paper.csv",
        **{f"{s}_{kind}": f"{root}/tables/{s}_{kind}.csv" for s in "AB" for kind in ("peaks", "sec6_metrics")},
    }


rule engines_outcome:
    """One configuration's outcome: its claims' verdicts and its sessions' mean peak forces
    (analysis.studies.engines.outcome). Committed."""
    input:
        unpack(engine_tables),
        code=str(ANALYSIS_ROOT / "studies" / "engines.py"),
    output:
        reference("engines/{engine}/s{seed}/outcome.json"),
    log:
        reference("engines/{engine}/s{seed}/outcome.log"),
    params:
        record=lambda w: RECORDS.get(f"engines/{w.engine}/s{w.seed}"),  # none for the alias
    wildcard_constraints:
        engine=not_taken("pybullet|mujoco", "engines/", "/outcome.json"),
    script:
        "../scripts/engines_outcome.py"


rule engines_table:
    """Per claim the verdict on each engine and seed; per setup, experiment, case and direction
    the mean peak on each engine, their difference and a paired test over the seeds
    (analysis.studies.engines)."""
    input:
        outcomes=[reference(f"{i}/outcome.json") for i in ENGINE_IDS],
        reference=reference("tables/claims_paper.csv"),
        code=code("analysis"),
    output:
        claims=reference("tables/engines.csv"),
        peaks=reference("tables/engines_peaks.csv"),
    log:
        reference("tables/engines.log"),
    script:
        "../scripts/engines_table.py"


rule engines_figure:
    """The engines at a glance: mean peaks on one engine against the other, and the verdicts
    (analysis.figures.engines)."""
    input:
        claims=reference("tables/engines.csv"),
        peaks=reference("tables/engines_peaks.csv"),
        code=code("analysis"),
    output:
        png=report(reference("figures/engines.png"), caption="../report/engines.rst", category="Engines"),
        pdf=reference("figures/engines.pdf"),
    log:
        reference("figures/engines.log"),
    script:
        "../scripts/engines_figure.py"
