rule claims:
    """The paper's claims checked against the simulation (analysis.claims): claims.{csv,md}."""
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
        csv=report(R("claims.csv"), caption="../report/claims.rst", category="Claims"),
        md=R("claims.md"),
    log:
        R("claims.log"),
    params:
        config=sim_config(),
        window_s=config["experiment"]["window_s"],
    script:
        "../scripts/claims.py"
