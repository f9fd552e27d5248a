rule paper_claims:
    """The paper's claims checked against this run, paper-style (analysis.claims): the verdicts
    and the inequalities each claim measured (what the panel tests across members)."""
    input:
        A_peaks=R("tables/A_peaks.csv"),
        B_peaks=R("tables/B_peaks.csv"),
        A_sec6_metrics=R("tables/A_sec6_metrics.csv"),
        B_sec6_metrics=R("tables/B_sec6_metrics.csv"),
        identified=R("tables/identified_vs_true.csv"),
        A_ramp=R("identified/A_ramp.csv"),
        B_ramp=R("identified/B_ramp.csv"),
        A_pairs=R("identified/A_pairs.csv"),
        B_pairs=R("identified/B_pairs.csv"),
        log_A=c_session_log("A"),
        log_B=c_session_log("B"),
        code=ANALYSIS_CODE,
    output:
        csv=R("tables/claims_paper.csv"),
        md=R("tables/claims_paper.md"),
        quantities=R("tables/claims_quantities.csv"),
    log:
        R("tables/claims_paper.log"),
    params:
        config=sim_config(),
        window_s=config["experiment"]["window_s"],
    script:
        "../scripts/claims.py"


rule claims:
    """The claims table: the paper-style verdicts with the panel's beside them (analysis.panel):
    results/claims.{csv,md}."""
    input:
        paper=R("tables/claims_paper.csv"),
        panel=R("tables/panel_claims.csv"),
        correlation=R("tables/panel_correlation.csv"),
        code=ANALYSIS_CODE,
    output:
        csv=report(R("claims.csv"), caption="../report/claims.rst", category="Claims"),
        md=R("claims.md"),
    log:
        R("claims.log"),
    script:
        "../scripts/claims_table.py"
