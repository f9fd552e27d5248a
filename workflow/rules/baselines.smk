# The field's compensators beside the paper's (config baseline_cases; docs/baselines.md): the Sec. 5
# sessions of each baseline on both setups, their peaks, and PD against them, for the reference
# and every study configuration (a panel member's enter its outcome); the reference's figure.


def baseline_logs(wildcards):
    """The Sec. 5 logs of the baselines of the {root}, {setup} and {seed} in ``wildcards``."""
    pattern = f"{wildcards.root}/runs/{wildcards.setup}/sec5/{{case}}/seed{wildcards.seed}.mcap"
    return expand(pattern, case=cfg(wildcards)["baseline_cases"])


def baselines_inputs(kind):
    """An input function: PD's and the baselines' per-session peak tables (``peaks``) or logs
    (``logs``) of the {root} in its wildcards, both setups and every seed."""

    def inputs(wildcards):
        c = cfg(wildcards)
        cases = ["PD", *c["baseline_cases"]]
        if kind == "peaks":
            pattern = f"{wildcards.root}/peaks/{{setup}}/{{case}}/seed{{seed}}.csv"
        else:
            pattern = f"{wildcards.root}/runs/{{setup}}/sec5/{{case}}/seed{{seed}}.mcap"
        return expand(pattern, setup=["A", "B"], case=cases, seed=c["seeds"])

    return inputs


rule baseline_peaks:
    """The 1.5 s windowed force peaks of the baselines' sessions of a configuration, setup and
    seed, one table a session (analysis.peaks; the paper's cases have theirs from rule peaks).
    Every configuration has the reference's baseline_cases (the studies change none)."""
    input:
        logs=baseline_logs,
        code=code("claims"),
    output:
        expand(per_root("peaks/{setup}/{case}/seed{seed}.csv"), case=config["baseline_cases"], allow_missing=True),
    log:
        per_root("peaks/{setup}_seed{seed}_baselines.log"),
    params:
        window_s=lambda w: cfg(w)["experiment"]["window_s"],
    script:
        "../scripts/peaks.py"


rule baselines_table:
    """PD against each baseline per setup and direction: the summary with the stops, the
    Holm-corrected t-tests with their outcomes, and the claims "PD's force peaks are smaller than
    <baseline>'s" (analysis.studies.baselines)."""
    input:
        peaks=baselines_inputs("peaks"),
        logs=baselines_inputs("logs"),
        code=code("baselines"),
    output:
        summary=report(per_root("tables/baselines_summary.csv"), caption="../report/baselines.rst", category="Baselines"),
        comparisons=report(per_root("tables/baselines_ttests.csv"), caption="../report/baselines.rst", category="Baselines"),
        claims=report(per_root("tables/baselines_claims.csv"), caption="../report/baselines.rst", category="Baselines"),
    log:
        per_root("tables/baselines.log"),
    params:
        baselines=lambda w: cfg(w)["baseline_cases"],
    wildcard_constraints:
        root=re.escape(RESULTS),
    script:
        "../scripts/baselines_table.py"


use rule baselines_table as baselines_table_study with:
    output:
        summary=per_root("tables/baselines_summary.csv"),
        comparisons=per_root("tables/baselines_ttests.csv"),
        claims=per_root("tables/baselines_claims.csv"),
    wildcard_constraints:
        root=STUDY_ROOT,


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
