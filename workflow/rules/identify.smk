rule identify:
    """Identify a setup's friction (Sec. 2.3): F_p, F_n and Φ per joint, from actuator force and encoder."""
    input:
        code=SIMS_CODE,
    output:
        laws=R("identified/{setup}.json"),
        pairs=R("identified/{setup}_pairs.csv"),
    log:
        R("identified/{setup}.log"),
    params:
        config=identify_config(),
    wildcard_constraints:
        setup="[AB]",
    script:
        "../scripts/identify.py"


rule ramp:
    """The presliding ramp test of Fig. 3 on a setup (joint 0 on Setup B)."""
    input:
        code=SIMS_CODE,
    output:
        R("identified/{setup}_ramp.csv"),
    log:
        R("identified/{setup}_ramp.log"),
    params:
        config=identify_config(),
    wildcard_constraints:
        setup="[AB]",
    script:
        "../scripts/ramp.py"


rule identified_vs_true:
    """The identified friction against the plants' ground truth."""
    input:
        laws=expand(R("identified/{setup}.json"), setup=["A", "B"]),
        pairs=expand(R("identified/{setup}_pairs.csv"), setup=["A", "B"]),
        code=ANALYSIS_CODE,
    output:
        report(R("tables/identified_vs_true.csv"), caption="../report/identified.rst", category="Tables"),
    log:
        R("tables/identified_vs_true.log"),
    params:
        config=sim_config(),
    script:
        "../scripts/identified_vs_true.py"
