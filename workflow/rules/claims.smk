rule paper_claims:
    """The paper's claims checked against one configuration's run, paper-style (analysis.claims):
    the verdicts and the inequalities each claim measured (what the panel tests across members).
    For a study's configuration it reads every session's /config too: the claims that read a
    setup's experiment in which a session left the physical regime are recorded as lost, the
    others count."""
    input:
        A_peaks=P("tables/A_peaks.csv"),
        B_peaks=P("tables/B_peaks.csv"),
        A_sec6_metrics=P("tables/A_sec6_metrics.csv"),
        B_sec6_metrics=P("tables/B_sec6_metrics.csv"),
        identified=P("tables/identified_vs_true.csv"),
        A_ramp=P("identified/A_ramp.csv"),
        B_ramp=P("identified/B_ramp.csv"),
        A_pairs=P("identified/A_pairs.csv"),
        B_pairs=P("identified/B_pairs.csv"),
        log_A=c_session_log("A"),
        log_B=c_session_log("B"),
        sessions=all_logs,
        code=code("claims"),
    output:
        csv=P("tables/claims_paper.csv"),
        md=P("tables/claims_paper.md"),
        quantities=P("tables/claims_quantities.csv"),
    log:
        P("tables/claims_paper.log"),
    params:
        config=lambda w: sim_config(cfg(w)),
        window_s=lambda w: cfg(w)["experiment"]["window_s"],
    script:
        "../scripts/claims.py"


rule claims:
    """The claims table: the paper-style verdicts with the panel's beside them (analysis.studies.panel.verdicts):
    results/claims.{csv,md}, and the verdict table the HTML report opens on
    (report/verdicts.rst, included by workflow/report/workflow.rst)."""
    input:
        paper=R("tables/claims_paper.csv"),
        panel=R("tables/panel_claims.csv"),
        dependence=R("tables/panel_dependence.csv"),
        code=code("analysis"),
    output:
        csv=report(R("claims.csv"), caption="../report/claims.rst", category="Claims"),
        md=R("claims.md"),
        rst=report(R("report/verdicts.rst"), caption="../report/verdicts.rst", category="Claims"),
    log:
        R("claims.log"),
    script:
        "../scripts/claims_table.py"
