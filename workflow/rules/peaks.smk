rule peaks:
    """The 1.5 s windowed force peaks of one run (analysis.peaks)."""
    input:
        "results/runs/{setup}/{case}/seed{seed}.mcap",
    output:
        "results/peaks/{setup}/{case}/seed{seed}.csv",
    log:
        "results/peaks/{setup}/{case}/seed{seed}.log",
    params:
        window_s=config["experiment"]["window_s"],
    script:
        "../scripts/peaks.py"
