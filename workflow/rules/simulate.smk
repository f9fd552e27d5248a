rule simulate:
    """One experimenter session on a setup, experiment and compensator case (sims.experiment)."""
    input:
        friction=identified_friction,
        code=SIMS_CODE,
    output:
        R("runs/{setup}/{experiment}/{case}/seed{seed}.mcap"),
    log:
        R("runs/{setup}/{experiment}/{case}/seed{seed}.log"),
    params:
        config=sim_config(),
    wildcard_constraints:
        setup="[AB]",
        experiment="sec5|sec6",
        seed=r"\d+",
    script:
        "../scripts/simulate.py"
