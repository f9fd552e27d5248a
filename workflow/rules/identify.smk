rule identify:
    """Identify a setup's friction (Sec. 2.3): F_p, F_n and Φ per joint, from actuator force and encoder."""
    output:
        laws="results/identified/{setup}.json",
        pairs="results/identified/{setup}_pairs.csv",
    log:
        "results/identified/{setup}.log",
    params:
        config=identify_config(),
    wildcard_constraints:
        setup="[AB]",
    script:
        "../scripts/identify.py"


rule ramp:
    """The presliding ramp test of Fig. 3 on a setup (joint 0 on Setup B)."""
    output:
        "results/identified/{setup}_ramp.csv",
    log:
        "results/identified/{setup}_ramp.log",
    params:
        config=identify_config(),
    wildcard_constraints:
        setup="[AB]",
    script:
        "../scripts/ramp.py"


rule identified_vs_true:
    """The identified friction against the plants' ground truth."""
    input:
        laws=expand("results/identified/{setup}.json", setup=["A", "B"]),
        pairs=expand("results/identified/{setup}_pairs.csv", setup=["A", "B"]),
    output:
        report("results/tables/identified_vs_true.csv", caption="../report/identified.rst", category="Tables"),
    log:
        "results/tables/identified_vs_true.log",
    params:
        config=sim_config(),
    script:
        "../scripts/identified_vs_true.py"
