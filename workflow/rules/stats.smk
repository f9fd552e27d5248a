rule stats:
    """Pooled peaks, mean ± sd per case and direction, and t-tests between cases (analysis.stats)."""
    input:
        peaks=peak_tables,
        code=ANALYSIS_CODE,
    output:
        peaks=R("tables/{setup}_peaks.csv"),
        summary=report(R("tables/{setup}_summary.csv"), caption="../report/summary.rst", category="Tables"),
        ttests=report(R("tables/{setup}_ttests.csv"), caption="../report/ttests.rst", category="Tables"),
        tracking=report(R("tables/{setup}_tracking.csv"), caption="../report/tracking.rst", category="Tables"),
    log:
        R("tables/{setup}_stats.log"),
    script:
        "../scripts/stats.py"


rule sec6_stats:
    """Sec. 6.2: pooled metrics, their summary per case, and t-tests of the peaks (analysis.sec6_tables)."""
    input:
        metrics=sec6_tables,
        code=ANALYSIS_CODE,
    output:
        metrics=R("tables/{setup}_sec6_metrics.csv"),
        summary=report(R("tables/{setup}_sec6_summary.csv"), caption="../report/sec6_summary.rst", category="Tables"),
        ttests=report(R("tables/{setup}_sec6_ttests.csv"), caption="../report/ttests.rst", category="Tables"),
    log:
        R("tables/{setup}_sec6_stats.log"),
    script:
        "../scripts/sec6_stats.py"


rule tables:
    """Every setup's tables."""
    input:
        tables("A"),
        tables("B"),
