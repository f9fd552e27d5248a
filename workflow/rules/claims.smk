rule paper_claims:
    """The paper's claims checked against one configuration's run, paper-style (analysis.claims):
    the verdicts and the inequalities each claim measured (what the panel tests across members).
    For a study's configuration it reads every session's /config too: the claims that read a
    setup's experiment in which a session left the physical regime are recorded as lost, the
    others count."""
    input:
        A_peaks=per_root("tables/A_peaks.csv"),
        B_peaks=per_root("tables/B_peaks.csv"),
        A_sec6_metrics=per_root("tables/A_sec6_metrics.csv"),
        B_sec6_metrics=per_root("tables/B_sec6_metrics.csv"),
        identified=per_root("tables/identified_vs_true.csv"),
        A_ramp=per_root("identified/A_ramp.csv"),
        B_ramp=per_root("identified/B_ramp.csv"),
        A_pairs=per_root("identified/A_pairs.csv"),
        B_pairs=per_root("identified/B_pairs.csv"),
        log_A=c_session_log("A"),
        log_B=c_session_log("B"),
        sessions=all_logs,
        code=code("claims"),
    output:
        csv=per_root("tables/claims_paper.csv"),
        md=per_root("tables/claims_paper.md"),
        quantities=per_root("tables/claims_quantities.csv"),
    log:
        per_root("tables/claims_paper.log"),
    wildcard_constraints:
        # a realism variant's claims table is its committed outcome: not made while current
        root=not_taken(ROOT_PATTERN, "realism/", "/tables/claims_paper.csv", f"{RESULTS}/realism/"),
    params:
        config=lambda w: sim_config(cfg(w)),
        window_s=lambda w: cfg(w)["experiment"]["window_s"],
        record=lambda w: RECORDS.get(ROOTS[w.root]) if ROOTS[w.root].startswith("realism/") else None,
    script:
        "../scripts/claims.py"


rule claims:
    """The claims table: the paper-style verdicts with the panel's beside them (analysis.studies.panel.verdicts):
    results/claims.{csv,md}, and the verdict table the HTML report opens on
    (report/verdicts.rst, included by workflow/report/workflow.rst)."""
    input:
        paper=reference("tables/claims_paper.csv"),
        panel=reference("tables/panel_claims.csv"),
        dependence=reference("tables/panel_dependence.csv"),
        code=code("analysis"),
    output:
        csv=report(reference("claims.csv"), caption="../report/claims.rst", category="Claims"),
        md=reference("claims.md"),
        rst=report(reference("report/verdicts.rst"), caption="../report/verdicts.rst", category="Claims"),
    log:
        reference("claims.log"),
    script:
        "../scripts/claims_table.py"
