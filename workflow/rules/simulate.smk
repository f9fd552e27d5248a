rule simulate:
    """One experimenter session on a setup with a compensator case (sims.experiment)."""
    output:
        "results/runs/{setup}/{case}/seed{seed}.mcap",
    log:
        "results/runs/{setup}/{case}/seed{seed}.log",
    params:
        config=sim_config(),
    wildcard_constraints:
        setup="[AB]",
        seed=r"\d+",
    script:
        "../scripts/simulate.py"
