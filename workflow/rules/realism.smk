# The claims under each realism knob of the plants (issue 15, sims.realism): `snakemake realism`.
# Each variant is a whole run of the claims in its own results folder, by a nested Snakemake on a
# config written for it; its session logs are removed once its claims are written.

from sims.realism import VARIANTS


rule realism_config:
    """The complete config of one realism variant (sims.realism.variant_config)."""
    output:
        R("realism/{variant}/config.yaml"),
    log:
        R("realism/{variant}/config.log"),
    params:
        config=lambda w: {**config, "results_dir": R(f"realism/{w.variant}")},
    wildcard_constraints:
        variant="|".join(VARIANTS),
    script:
        "../scripts/realism_config.py"


rule realism_claims:
    """The claims of one variant: a nested `snakemake paper_claims` on its config (its logs
    removed)."""
    input:
        config=R("realism/{variant}/config.yaml"),
        code=NESTED_CODE,
    output:
        R("realism/{variant}/tables/claims_paper.csv"),
    log:
        R("realism/{variant}/claims.log"),
    params:
        runs=lambda w: R(f"realism/{w.variant}/runs"),
    threads: 2  # chosen: a nested run takes its sessions two at a time; on more cores several run side by side
    wildcard_constraints:
        variant="|".join(VARIANTS),
    shell:
        "python -m snakemake paper_claims --cores {threads} --nolock --quiet rules"
        " --configfile {input.config} > {log} 2>&1 && rm -rf {params.runs}"


rule realism_table:
    """Claims × variants: results/tables/realism.csv (analysis.realism)."""
    input:
        claims=expand(R("realism/{variant}/tables/claims_paper.csv"), variant=VARIANTS),
        code=ANALYSIS_CODE,
    output:
        R("tables/realism.csv"),
    log:
        R("tables/realism.log"),
    params:
        variants=list(VARIANTS),
    script:
        "../scripts/realism_table.py"


rule realism_figure:
    """Each claim's verdict under each variant (analysis.figures.realism)."""
    input:
        table=R("tables/realism.csv"),
        code=ANALYSIS_CODE,
    output:
        png=report(R("figures/realism.png"), caption="../report/realism.rst", category="Realism"),
        pdf=R("figures/realism.pdf"),
    log:
        R("figures/realism.log"),
    script:
        "../scripts/realism_figure.py"
