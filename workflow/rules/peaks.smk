rule peaks:
    """The 1.5 s windowed force peaks of one run (analysis.peaks)."""
    input:
        log=R("runs/{setup}/sec5/{case}/seed{seed}.mcap"),
        code=ANALYSIS_CODE,
    output:
        R("peaks/{setup}/{case}/seed{seed}.csv"),
    log:
        R("peaks/{setup}/{case}/seed{seed}.log"),
    params:
        window_s=config["experiment"]["window_s"],
    script:
        "../scripts/peaks.py"


rule hold_metrics:
    """The Sec. 6.2 metrics of one run: peak per movement, and travel and rest in each hold (analysis.hold)."""
    input:
        log=R("runs/{setup}/sec6/{case}/seed{seed}.mcap"),
        code=ANALYSIS_CODE,
    output:
        R("sec6/{setup}/{case}/seed{seed}.csv"),
    log:
        R("sec6/{setup}/{case}/seed{seed}.log"),
    params:
        window_s=config["experiment"]["window_s"],
        rest_window_s=config["sec6"]["rest_window_s"],
        rest_band_m=config["sec6"]["rest_band_m"],
    script:
        "../scripts/hold_metrics.py"
