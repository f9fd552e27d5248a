rule peaks:
    """The 1.5 s windowed force peaks of every Sec. 5 session of a setup, one table per session
    (analysis.peaks): one job per setup, so that one interpreter reads all its logs."""
    input:
        logs=sec5_logs,
        code=ANALYSIS_CODE,
    output:
        expand(R("peaks/{{setup}}/{case}/seed{seed}.csv"), case=config["cases"], seed=config["seeds"]),
    log:
        R("peaks/{setup}.log"),
    params:
        window_s=config["experiment"]["window_s"],
    wildcard_constraints:
        setup="[AB]",
    script:
        "../scripts/peaks.py"


rule hold_metrics:
    """The Sec. 6.2 metrics of every session of a setup, one table per session: peak per movement,
    and travel and rest in each hold (analysis.hold); one job per setup."""
    input:
        logs=sec6_logs,
        code=ANALYSIS_CODE,
    output:
        expand(R("sec6/{{setup}}/{case}/seed{seed}.csv"), case=config["sec6_cases"], seed=config["seeds"]),
    log:
        R("sec6/{setup}.log"),
    params:
        window_s=config["experiment"]["window_s"],
        rest_window_s=config["sec6"]["rest_window_s"],
        rest_band_m=config["sec6"]["rest_band_m"],
    wildcard_constraints:
        setup="[AB]",
    script:
        "../scripts/hold_metrics.py"
