rule peaks:
    """The 1.5 s windowed force peaks of one run (analysis.peaks)."""
    input:
        "results/runs/{setup}/sec5/{case}/seed{seed}.mcap",
    output:
        "results/peaks/{setup}/{case}/seed{seed}.csv",
    log:
        "results/peaks/{setup}/{case}/seed{seed}.log",
    params:
        window_s=config["experiment"]["window_s"],
    script:
        "../scripts/peaks.py"


rule hold_metrics:
    """The Sec. 6.2 metrics of one run: peak per movement, and travel and rest in each hold (analysis.hold)."""
    input:
        "results/runs/{setup}/sec6/{case}/seed{seed}.mcap",
    output:
        "results/sec6/{setup}/{case}/seed{seed}.csv",
    log:
        "results/sec6/{setup}/{case}/seed{seed}.log",
    params:
        window_s=config["experiment"]["window_s"],
        rest_window_s=config["sec6"]["rest_window_s"],
        rest_band_m=config["sec6"]["rest_band_m"],
    script:
        "../scripts/hold_metrics.py"
