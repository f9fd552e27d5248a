# The panel of simulated experimenters and devices (issue 16, sims.panel, analysis.panel).
# Member 0 is the paper-style run itself (results/); member k ≥ 1 is a whole paper-style run on its
# own config, by a nested Snakemake, in results/panel/m<k>/, whose session logs are removed once
# its claims are written (panel.keep_logs keeps them). Then the members' table, the panel's claims,
# the correlations and their figures.

from sims.panel import draw_members, member_config

#: Every member's drawn parameter values, member 0 (the reference) first: fixed by the config.
PANEL_MEMBERS = draw_members(config)
PANEL_IDS = [f"{m:02d}" for m in range(len(PANEL_MEMBERS))]


rule panel_config:
    """The complete config of one drawn member (sims.panel.member_config)."""
    output:
        R("panel/m{member}/config.yaml"),
    log:
        R("panel/m{member}/config.log"),
    params:
        config=lambda w: member_config(config, int(w.member), PANEL_MEMBERS[int(w.member)]),
    wildcard_constraints:
        member=r"0[1-9]|[1-9]\d+",
    script:
        "../scripts/panel_config.py"


rule panel_member:
    """One drawn member's paper-style run (a nested `snakemake paper_claims`, every job tried):
    its verdicts and inequalities, or the sessions in which its experimenter lost the device."""
    input:
        config=R("panel/m{member}/config.yaml"),
        code=NESTED_CODE,
    output:
        R("panel/m{member}/outcome.json"),
    log:
        R("panel/m{member}/run.log"),
    params:
        keep_logs=config["panel"]["keep_logs"],
    threads: 2  # chosen: a nested run takes its sessions two at a time; on more cores several run side by side
    wildcard_constraints:
        member=r"0[1-9]|[1-9]\d+",
    script:
        "../scripts/panel_member.py"


rule panel_reference:
    """Member 0's outcome: the paper-style run's own claims."""
    input:
        claims=R("tables/claims_paper.csv"),
        quantities=R("tables/claims_quantities.csv"),
    output:
        R("panel/m00/outcome.json"),
    log:
        R("panel/m00/outcome.log"),
    script:
        "../scripts/panel_reference.py"


rule panel_table:
    """The members' parameters and outcomes, their verdicts, the panel's claims and the rank
    correlations of each claim's margin with each parameter (analysis.panel)."""
    input:
        outcomes=expand(R("panel/m{member}/outcome.json"), member=PANEL_IDS),
        code=ANALYSIS_CODE,
    output:
        members=R("tables/panel_members.csv"),
        verdicts=R("tables/panel_verdicts.csv"),
        claims=R("tables/panel_claims.csv"),
        correlation=R("tables/panel_correlation.csv"),
    log:
        R("tables/panel_table.log"),
    params:
        members=PANEL_MEMBERS,
    script:
        "../scripts/panel_table.py"


rule panel_verdicts_figure:
    """Each claim's verdict per member (analysis.figures.panel)."""
    input:
        verdicts=R("tables/panel_verdicts.csv"),
        claims=R("tables/panel_claims.csv"),
        code=ANALYSIS_CODE,
    output:
        png=report(R("figures/panel_verdicts.png"), caption="../report/panel.rst", category="Panel"),
        pdf=R("figures/panel_verdicts.pdf"),
    log:
        R("figures/panel_verdicts.log"),
    script:
        "../scripts/panel_verdicts_figure.py"


rule panel_correlation_figure:
    """Claims × drawn parameters: Spearman's ρ of each claim's margin (analysis.figures.panel)."""
    input:
        correlation=R("tables/panel_correlation.csv"),
        code=ANALYSIS_CODE,
    output:
        png=report(R("figures/panel_correlation.png"), caption="../report/panel.rst", category="Panel"),
        pdf=R("figures/panel_correlation.pdf"),
    log:
        R("figures/panel_correlation.log"),
    script:
        "../scripts/panel_correlation_figure.py"
