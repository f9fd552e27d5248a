# The field's compensators beside the paper's (config baseline_cases; docs/baselines.md): the
# reference's Sec. 5 sessions of each baseline on both setups, their peaks, and PD against them.


def baseline_logs(wildcards):
    """The reference's Sec. 5 logs of the baselines, of the {setup} and {seed} in ``wildcards``."""
    pattern = reference("runs/{setup}/sec5/{case}/seed{seed}.mcap")
    return expand(pattern, case=config["baseline_cases"], allow_missing=True)


def baselines_inputs(kind):
    """PD's and the baselines' per-session peak tables (``peaks``) or logs (``logs``), both
    setups and every seed."""
    cases = ["PD", *config["baseline_cases"]]
    if kind == "peaks":
        pattern = reference("peaks/{setup}/{case}/seed{seed}.csv")
    else:
        pattern = reference("runs/{setup}/sec5/{case}/seed{seed}.mcap")
    return expand(pattern, setup=["A", "B"], case=cases, seed=config["seeds"])


rule baseline_peaks:
    """The 1.5 s windowed force peaks of the baselines' sessions of a setup and seed, one table a
    session (analysis.peaks; the paper's cases have theirs from rule peaks)."""
    input:
        logs=baseline_logs,
        code=code("claims"),
    output:
        expand(reference("peaks/{setup}/{case}/seed{seed}.csv"), case=config["baseline_cases"], allow_missing=True),
    log:
        reference("peaks/{setup}_seed{seed}_baselines.log"),
    params:
        window_s=config["experiment"]["window_s"],
    script:
        "../scripts/peaks.py"


rule baselines_table:
    """PD against each baseline per setup and direction: the summary with the stops, the
    Holm-corrected t-tests with their outcomes, and the claims "PD's force peaks are smaller than
    <baseline>'s" (analysis.studies.baselines)."""
    input:
        peaks=baselines_inputs("peaks"),
        logs=baselines_inputs("logs"),
        code=code("analysis"),
    output:
        summary=report(reference("tables/baselines_summary.csv"), caption="../report/baselines.rst", category="Baselines"),
        comparisons=report(reference("tables/baselines_ttests.csv"), caption="../report/baselines.rst", category="Baselines"),
        claims=report(reference("tables/baselines_claims.csv"), caption="../report/baselines.rst", category="Baselines"),
    log:
        reference("tables/baselines.log"),
    params:
        baselines=config["baseline_cases"],
    script:
        "../scripts/baselines_table.py"


rule baselines_figure:
    """The peaks of PD and the baselines per direction on both setups, with the comparisons."""
    input:
        summary=reference("tables/baselines_summary.csv"),
        comparisons=reference("tables/baselines_ttests.csv"),
        code=code("analysis"),
    output:
        png=report(reference("figures/baselines.png"), caption="../report/baselines.rst", category="Baselines"),
        pdf=reference("figures/baselines.pdf"),
    log:
        reference("figures/baselines.log"),
    script:
        "../scripts/baselines_figure.py"


#: The baselines' outputs, part of the paper-style run (none where baseline_cases is empty).
BASELINES = (
    [
        reference("tables/baselines_summary.csv"),
        reference("tables/baselines_ttests.csv"),
        reference("tables/baselines_claims.csv"),
        *figure("baselines"),
    ]
    if config["baseline_cases"]
    else []
)
