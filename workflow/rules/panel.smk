# The panel of simulated experimenters and devices (sims.studies.panel, analysis.studies.panel.verdicts).
# Member 0 is the paper-style run itself (results/); member k ≥ 1 is a configuration of the
# studies (sims.studies): its sessions, identification, tables and claims are jobs of this
# workflow's own rules under results/panel/m<k>/, its session logs temporary (panel.keep_logs
# keeps them). Its outcome (verdicts and measured inequalities, small) is committed. Then the
# members' table, the panel's claims, the correlations and their figures.

from sims.studies.panel import draw_members
from sims.studies import panel_ids

#: Every member's drawn parameter values, member 0 (the reference) first: fixed by the config.
PANEL_MEMBERS = draw_members(config)
PANEL_IDS = [i.removeprefix("panel/m") for i in panel_ids(config)]
MEMBER = r"0[1-9]|[1-9]\d+"


rule panel_config:
    """The complete config of one drawn member (sims.studies.panel.member_config), as a record and for
    the guidelines' batches on it."""
    output:
        reference("panel/m{member}/config.yaml"),
    log:
        reference("panel/m{member}/config.log"),
    params:
        config=lambda w: CONFIGS[f"panel/m{w.member}"],
    wildcard_constraints:
        member=MEMBER,
    script:
        "../scripts/panel_config.py"


def member_claims(wildcards):
    """A member's claims tables, and PD against the baselines where the config has any (rule
    baselines_table): member 0's are the paper-style run's own."""
    root = RESULTS if int(wildcards.member) == 0 else reference(f"panel/m{wildcards.member}")
    out = {
        "claims": f"{root}/tables/claims_paper.csv",
        "quantities": f"{root}/tables/claims_quantities.csv",
    }
    if config["baseline_cases"]:
        out["baselines"] = f"{root}/tables/baselines_ttests.csv"
        out["baseline_claims"] = f"{root}/tables/baselines_claims.csv"
    return out


rule panel_outcome:
    """One member's outcome: its claims' verdicts and inequalities (the claims of a setup whose
    experimenter lost the device recorded as lost), and PD against the baselines. Committed: the
    unit that CI's sample of the studies regenerates and compares."""
    input:
        unpack(member_claims),
        code=str(SIMS_ROOT / "studies" / "outcomes.py"),  # sims.studies.outcomes.outcome_from_tables
    output:
        reference("panel/m{member}/outcome.json"),
    log:
        reference("panel/m{member}/outcome.log"),
    params:
        record=lambda w: RECORDS.get(f"panel/m{w.member}"),  # none for member 0, the reference
    wildcard_constraints:
        member=not_taken(r"\d\d+", "panel/m", "/outcome.json"),
    script:
        "../scripts/panel_outcome.py"


rule panel_table:
    """The members' parameters and outcomes, their verdicts, the panel's claims, the rank
    correlations of each claim's margin with each parameter (analysis.studies.panel.verdicts), the unknowns each
    claim depends on (analysis.studies.panel.dependence), and the members each claim needs for 80 % power with
    the pilot's effects, beside what the whole panel decided (analysis.studies.panel.power)."""
    input:
        outcomes=expand(reference("panel/m{member}/outcome.json"), member=PANEL_IDS),
        code=code("analysis"),
    output:
        members=reference("tables/panel_members.csv"),
        verdicts=reference("tables/panel_verdicts.csv"),
        claims=reference("tables/panel_claims.csv"),
        correlation=reference("tables/panel_correlation.csv"),
        dependence=reference("tables/panel_dependence.csv"),
        power=reference("tables/panel_power.csv"),
    log:
        reference("tables/panel_table.log"),
    params:
        members=PANEL_MEMBERS,
        max_members=config["panel"]["max_members"],
        pilot_members=config["panel"]["pilot_members"],
    script:
        "../scripts/panel_table.py"


rule panel_verdicts_figure:
    """Each claim's verdict per member (analysis.figures.panel)."""
    input:
        verdicts=reference("tables/panel_verdicts.csv"),
        claims=reference("tables/panel_claims.csv"),
        code=code("analysis"),
    output:
        png=report(reference("figures/panel_verdicts.png"), caption="../report/panel.rst", category="Panel"),
        pdf=reference("figures/panel_verdicts.pdf"),
    log:
        reference("figures/panel_verdicts.log"),
    script:
        "../scripts/panel_verdicts_figure.py"


rule panel_correlation_figure:
    """Claims × drawn parameters: Spearman's ρ of each claim's margin (analysis.figures.panel)."""
    input:
        correlation=reference("tables/panel_correlation.csv"),
        code=code("analysis"),
    output:
        png=report(reference("figures/panel_correlation.png"), caption="../report/panel.rst", category="Panel"),
        pdf=reference("figures/panel_correlation.pdf"),
    log:
        reference("figures/panel_correlation.log"),
    script:
        "../scripts/panel_correlation_figure.py"


rule panel_share_figure:
    """Each claim's share of members holding against the number of members, and the members it
    needs (analysis.studies.panel.power, analysis.figures.panel)."""
    input:
        verdicts=reference("tables/panel_verdicts.csv"),
        power=reference("tables/panel_power.csv"),
        code=code("analysis"),
    output:
        png=report(reference("figures/panel_share.png"), caption="../report/panel.rst", category="Panel"),
        pdf=reference("figures/panel_share.pdf"),
    log:
        reference("figures/panel_share.log"),
    script:
        "../scripts/panel_share_figure.py"


rule panel_dependence_validation:
    """The dependence method (analysis.studies.panel.dependence) on synthetic members with known answers — a
    monotone effect, a |x − x0| effect, an interaction of two unknowns, pure noise — on the
    panel's own design (all members, and the pilot's), beside the earlier rank correlation and
    Chatterjee's ξ: how often each is recovered, and the false reports."""
    input:
        code=code("analysis"),
    output:
        reference("tables/panel_dependence_validation.csv"),
    log:
        reference("tables/panel_dependence_validation.log"),
    params:
        members=PANEL_MEMBERS,
        pilot_members=config["panel"]["pilot_members"],
        ranges=config["panel"]["parameters"],
    script:
        "../scripts/panel_dependence_validation.py"


rule panel_baselines_table:
    """PD against each baseline over the members, paired and Holm-corrected per setup, and the
    claims "PD's force peaks are smaller than <baseline>'s" in the panel's claims' form
    (analysis.studies.baselines)."""
    input:
        outcomes=expand(reference("panel/m{member}/outcome.json"), member=PANEL_IDS),
        code=code("analysis"),
    output:
        members=reference("tables/panel_baselines_members.csv"),
        comparisons=report(reference("tables/panel_baselines.csv"), caption="../report/baselines.rst", category="Baselines"),
        claims=report(reference("tables/panel_baselines_claims.csv"), caption="../report/baselines.rst", category="Baselines"),
    log:
        reference("tables/panel_baselines.log"),
    script:
        "../scripts/panel_baselines_table.py"


rule panel_baselines_figure:
    """Each member's PD − baseline per setup, baseline and direction (analysis.figures.panel_baselines)."""
    input:
        members=reference("tables/panel_baselines_members.csv"),
        comparisons=reference("tables/panel_baselines.csv"),
        code=code("analysis"),
    output:
        png=report(reference("figures/panel_baselines.png"), caption="../report/baselines.rst", category="Baselines"),
        pdf=reference("figures/panel_baselines.pdf"),
    log:
        reference("figures/panel_baselines.log"),
    script:
        "../scripts/panel_baselines_figure.py"


#: The panel's baselines outputs (none where baseline_cases is empty).
PANEL_BASELINES = (
    [
        reference("tables/panel_baselines_claims.csv"),
        *figure("panel_baselines"),
    ]
    if config["baseline_cases"]
    else []
)
