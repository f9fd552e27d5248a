# The physics step's convergence study (sims.studies.convergence, analysis.studies.convergence):
# `snakemake convergence`. A batch is one setup, experiment and case at one number of physics
# steps a tick: its seeds' sessions run in memory with the reference's identified friction and
# reduced to rows (committed: the batch's outcome); an identification batch identifies the
# setup's friction at one step. Then the table of every statistic against the finest step, the
# step each setup's statistics agree at, and the figure of the means against the step.

from sims.studies.convergence import batch_ids as convergence_batch_ids
from sims.studies.convergence import batch_seeds

CONVERGENCE_BATCHES = convergence_batch_ids(config)
CONVERGENCE_CASES = "|".join(config["convergence"]["cases"] + config["convergence"]["sec6_cases"])


def convergence_config():
    """What a batch reads: the sessions' sections and the identification's, the windows that
    reduce a session (experiment.window_s, Sec. 6.2's rest criteria), and of the study's own
    settings the seeds and the cycles (the cases and steps are the wildcards; the criterion is
    the table's)."""
    study = config["convergence"]
    return {
        **identify_config(),
        "experiment": config["experiment"],
        "sec6": config["sec6"],
        "convergence": {k: study[k] for k in ("seeds", "sec5_cycles")},
    }


rule convergence_batch:
    """One case's seeds at one step, reduced to rows (analysis.studies.convergence.batch)."""
    input:
        friction=reference("identified/{setup}.json"),
        code=code("convergence"),
    output:
        reference("convergence/{setup}/{experiment}/{case}/s{substeps}.csv"),
    log:
        reference("convergence/{setup}/{experiment}/{case}/s{substeps}.log"),
    params:
        config=convergence_config(),
        record=lambda w: RECORDS[f"convergence/{w.setup}/{w.experiment}/{w.case}/s{w.substeps}"],
    wildcard_constraints:
        setup=not_taken("[AB]", "convergence/", ".csv"),
        experiment="sec5|sec6",
        case=CONVERGENCE_CASES,
        substeps=r"\d+",
    script:
        "../scripts/convergence_batch.py"


rule convergence_follow_up:
    """The second stage: more seeds of one case at one step (sims.studies.convergence.follow_up_ids)."""
    input:
        friction=reference("identified/{setup}.json"),
        code=code("convergence"),
    output:
        reference("convergence/{setup}/{experiment}/{case}/s{substeps}-n{seeds}.csv"),
    log:
        reference("convergence/{setup}/{experiment}/{case}/s{substeps}-n{seeds}.log"),
    params:
        config=convergence_config(),
        seeds=lambda w: list(batch_seeds(config, f"convergence/{w.setup}/{w.experiment}/{w.case}/s{w.substeps}-n{w.seeds}")),
        record=lambda w: RECORDS[f"convergence/{w.setup}/{w.experiment}/{w.case}/s{w.substeps}-n{w.seeds}"],
    wildcard_constraints:
        setup=not_taken("[AB]", "convergence/", ".csv"),
        experiment="sec5|sec6",
        case=CONVERGENCE_CASES,
        substeps=r"\d+",
        seeds=r"\d+",
    script:
        "../scripts/convergence_batch.py"


rule convergence_confirmation:
    """The third stage: fresh seeds of one case at one step and at its reference
    (sims.studies.convergence.confirmation_ids)."""
    input:
        friction=reference("identified/{setup}.json"),
        code=code("convergence"),
    output:
        reference("convergence/{setup}/{experiment}/{case}/s{substeps}-c{seeds}.csv"),
    log:
        reference("convergence/{setup}/{experiment}/{case}/s{substeps}-c{seeds}.log"),
    params:
        config=convergence_config(),
        seeds=lambda w: list(batch_seeds(config, f"convergence/{w.setup}/{w.experiment}/{w.case}/s{w.substeps}-c{w.seeds}")),
        record=lambda w: RECORDS[f"convergence/{w.setup}/{w.experiment}/{w.case}/s{w.substeps}-c{w.seeds}"],
    wildcard_constraints:
        setup=not_taken("[AB]", "convergence/", ".csv"),
        experiment="sec5|sec6",
        case=CONVERGENCE_CASES,
        substeps=r"\d+",
        seeds=r"\d+",
    script:
        "../scripts/convergence_batch.py"


rule convergence_identify:
    """The setup's friction identified at one step (analysis.studies.convergence.batch)."""
    input:
        code=code("convergence"),
    output:
        reference("convergence/{setup}/identify/s{substeps}.csv"),
    log:
        reference("convergence/{setup}/identify/s{substeps}.log"),
    params:
        config=convergence_config(),
        record=lambda w: RECORDS[f"convergence/{w.setup}/identify/s{w.substeps}"],
    wildcard_constraints:
        setup=not_taken("[AB]", "convergence/", ".csv"),
        substeps=r"\d+",
    script:
        "../scripts/convergence_identify.py"


rule convergence_table:
    """Every session statistic at every step against the finest, and the step each setup's
    statistics agree at (analysis.studies.convergence.tables)."""
    input:
        batches=[reference(f"{i}.csv") for i in CONVERGENCE_BATCHES if "/identify/" not in i],
        identified=[reference(f"{i}.csv") for i in CONVERGENCE_BATCHES if "/identify/" in i],
        code=code("analysis"),
    output:
        table=reference("tables/convergence.csv"),
        steps=reference("tables/convergence_steps.csv"),
        identified=reference("tables/convergence_identified.csv"),
    log:
        reference("tables/convergence.log"),
    params:
        confidence=config["convergence"]["confidence"],
        tolerances={
            "peak_force_n": config["convergence"]["force_tolerance_n"],
            "hold_travel_m": config["convergence"]["travel_tolerance_m"],
            "hold_velocity_rms_m_per_s": config["convergence"]["velocity_tolerance_m_per_s"],
        },
        confirm_from=config["convergence"].get("follow_up_seeds", config["convergence"]["seeds"]),
    script:
        "../scripts/convergence_table.py"


rule convergence_figure:
    """Each Sec. 5 case's mean peak per direction against the physics step, with its interval
    (analysis.figures.convergence)."""
    input:
        table=reference("tables/convergence.csv"),
        code=code("analysis"),
    output:
        png=report(reference("figures/convergence.png"), caption="../report/convergence.rst", category="Convergence"),
        pdf=reference("figures/convergence.pdf"),
    log:
        reference("figures/convergence.log"),
    script:
        "../scripts/convergence_figure.py"
