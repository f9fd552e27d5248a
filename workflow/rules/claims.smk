rule claims:
    """The paper's claims checked against the simulation (analysis.claims): results/claims.{csv,md}."""
    input:
        A_peaks="results/tables/A_peaks.csv",
        B_peaks="results/tables/B_peaks.csv",
        A_sec6_metrics="results/tables/A_sec6_metrics.csv",
        B_sec6_metrics="results/tables/B_sec6_metrics.csv",
        identified="results/tables/identified_vs_true.csv",
        A_ramp="results/identified/A_ramp.csv",
        B_ramp="results/identified/B_ramp.csv",
        A_pairs="results/identified/A_pairs.csv",
        B_pairs="results/identified/B_pairs.csv",
        log_A=f"results/runs/A/sec5/C/seed{config['seeds'][0]}.mcap",
        log_B=f"results/runs/B/sec5/C/seed{config['seeds'][0]}.mcap",
    output:
        csv=report("results/claims.csv", caption="../report/claims.rst", category="Claims"),
        md="results/claims.md",
    log:
        "results/claims.log",
    params:
        config=sim_config(),
        window_s=config["experiment"]["window_s"],
    script:
        "../scripts/claims.py"
