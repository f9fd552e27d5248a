# The paper's future work (sims.studies.guidelines, analysis.studies.guidelines.sweep, analysis.studies.guidelines.tables):
# `snakemake guidelines`. A batch is one sweep of the compensator's design parameters (or the
# saw-wave comparison) on one setup and one member of the panel, its sessions run in memory and
# reduced to rows (no logs); then the points' summary, the guidelines table, the saw comparison and
# their figures. Member 0 is the configuration itself; member k ≥ 1 runs on its panel config and
# the friction its own identification found (not the rest of its run).

from sims.studies.guidelines import batch_ids

GUIDELINE_BATCHES = batch_ids(config)


def batch_member_inputs(wildcards):
    """Member 0: the identified friction of this run; member k: its config and the friction its
    own identification found (the rule identify of its configuration, sims.studies): a batch
    waits for nothing else of the member's run."""
    if int(wildcards.member) == 0:
        return {"friction": reference(f"identified/{wildcards.setup}.json")}
    member = reference(f"panel/m{wildcards.member}")
    return {
        "friction": f"{member}/identified/{wildcards.setup}.json",
        "member_config": f"{member}/config.yaml",
    }


rule guidelines_batch:
    """One sweep on one setup and member: every point's session, reduced to rows (analysis.studies.guidelines.sweep)."""
    input:
        unpack(batch_member_inputs),
        code=code("batch"),
    output:
        reference("guidelines/m{member}/{setup}_{sweep}.csv"),
    log:
        reference("guidelines/m{member}/{setup}_{sweep}.log"),
    params:
        # member 0: this config's sections that a session and its reduction read; member k: none
        # (its panel config.yaml); the sweeps' own settings from this config either way
        config=lambda w: {k: config[k] for k in SIM_KEYS} if int(w.member) == 0 else None,
        guidelines=config["guidelines"],
        record=lambda w: RECORDS[f"guidelines/m{w.member}/{w.setup}_{w.sweep}"],
    wildcard_constraints:
        member=not_taken(r"\d+", "guidelines/m", ".csv"),
        setup="[AB]",
    script:
        "../scripts/guidelines_batch.py"


rule guidelines_table:
    """The points' summary, the paper's rules of thumb tested over the panel, and PD_saw against
    PD (analysis.studies.guidelines.tables)."""
    input:
        batches=[reference(f"guidelines/m{m}/{s}_{w}.csv") for m, s, w in GUIDELINE_BATCHES],
        code=code("analysis"),
    output:
        points=reference("tables/guidelines_points.csv"),
        guidelines=reference("tables/guidelines.csv"),
        saw=reference("tables/saw.csv"),
        saw_ttests=reference("tables/saw_ttests.csv"),
    log:
        reference("tables/guidelines.log"),
    params:
        config={k: config[k] for k in SIM_KEYS},
    script:
        "../scripts/guidelines_table.py"


rule guidelines_maps_figure:
    """Member 0's two-parameter maps: K/K_b × R_d and α × R_d (analysis.figures.guidelines)."""
    input:
        points=reference("tables/guidelines_points.csv"),
        code=code("analysis"),
    output:
        png=report(reference("figures/guidelines_maps.png"), caption="../report/guidelines.rst", category="Guidelines"),
        pdf=reference("figures/guidelines_maps.pdf"),
    log:
        reference("figures/guidelines_maps.log"),
    params:
        config={k: config[k] for k in SIM_KEYS},
    script:
        "../scripts/guidelines_figure.py"


use rule guidelines_maps_figure as guidelines_curves_figure with:
    output:
        png=report(reference("figures/guidelines_curves.png"), caption="../report/guidelines.rst", category="Guidelines"),
        pdf=reference("figures/guidelines_curves.pdf"),
    log:
        reference("figures/guidelines_curves.log"),


use rule guidelines_maps_figure as saw_figure with:
    input:
        points=reference("tables/guidelines_points.csv"),
        saw=reference("tables/saw.csv"),
        code=code("analysis"),
    output:
        png=report(reference("figures/saw.png"), caption="../report/guidelines.rst", category="Guidelines"),
        pdf=reference("figures/saw.pdf"),
    log:
        reference("figures/saw.log"),
