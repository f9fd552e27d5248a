rule fig03:
    """Fig. 3: presliding displacement under a force ramp, Setup A and joint 0 of Setup B."""
    input:
        ramp_a=reference("identified/A_ramp.csv"),
        ramp_b=reference("identified/B_ramp.csv"),
        code=code("analysis"),
    output:
        png=report(reference("figures/fig03.png"), caption="../report/fig03.rst", category="Identification"),
        pdf=reference("figures/fig03.pdf"),
    log:
        reference("figures/fig03.log"),
    script:
        "../scripts/fig03.py"


rule fig04:
    """Fig. 4: the identified rate-dependent friction with its (velocity, force) pairs."""
    input:
        laws=expand(reference("identified/{setup}.json"), setup=["A", "B"]),
        pairs=expand(reference("identified/{setup}_pairs.csv"), setup=["A", "B"]),
        code=code("analysis"),
    output:
        png=report(reference("figures/fig04.png"), caption="../report/fig04.rst", category="Identification"),
        pdf=reference("figures/fig04.pdf"),
    log:
        reference("figures/fig04.log"),
    params:
        config=sim_config(),
    script:
        "../scripts/fig04.py"


rule fig06:
    """Fig. 6: one typical cycle of Setup A for the five cases."""
    input:
        logs=first_seed_runs("A"),
        code=code("analysis"),
    output:
        png=report(reference("figures/fig06.png"), caption="../report/fig06.rst", category="Setup A"),
        pdf=reference("figures/fig06.pdf"),
    log:
        reference("figures/fig06.log"),
    params:
        first_window=config["figures"]["fig06_first_window"],
        window_s=config["experiment"]["window_s"],
    script:
        "../scripts/fig06.py"


rule fig07:
    """Fig. 7: mean ± sd of the peak force per case and direction, Setup A, with t-test marks."""
    input:
        summary=reference("tables/A_summary.csv"),
        ttests=reference("tables/A_ttests.csv"),
        logs=runs("A"),  # their /config: which sessions the lab's rule stopped
        code=code("analysis"),
    output:
        png=report(reference("figures/fig07.png"), caption="../report/fig07.rst", category="Setup A"),
        pdf=reference("figures/fig07.pdf"),
    log:
        reference("figures/fig07.log"),
    script:
        "../scripts/fig07.py"


rule fig08:
    """Fig. 8: one square cycle of Setup B for the five cases."""
    input:
        logs=first_seed_runs("B"),
        code=code("analysis"),
    output:
        png=report(reference("figures/fig08.png"), caption="../report/fig08.rst", category="Setup B"),
        pdf=reference("figures/fig08.pdf"),
    log:
        reference("figures/fig08.log"),
    params:
        first_window=config["figures"]["fig08_first_window"],
        window_s=config["experiment"]["window_s"],
    script:
        "../scripts/fig08.py"


rule fig09:
    """Fig. 9: mean ± sd of the peak force in each of four directions per case, Setup B."""
    input:
        summary=reference("tables/B_summary.csv"),
        ttests=reference("tables/B_ttests.csv"),
        logs=runs("B"),  # their /config: which sessions the lab's rule stopped
        code=code("analysis"),
    output:
        png=report(reference("figures/fig09.png"), caption="../report/fig09.rst", category="Setup B"),
        pdf=reference("figures/fig09.pdf"),
    log:
        reference("figures/fig09.log"),
    script:
        "../scripts/fig09.py"


rule fig10:
    """Fig. 10: one movement and its hold on Setup A for alpha_N, alpha_H and algFC2, with the metrics."""
    input:
        logs=first_seed_runs("A", experiment="sec6"),
        summary=reference("tables/A_sec6_summary.csv"),
        code=code("analysis"),
    output:
        png=report(reference("figures/fig10.png"), caption="../report/fig10.rst", category="Setup A"),
        pdf=reference("figures/fig10.pdf"),
    log:
        reference("figures/fig10.log"),
    params:
        movement=config["figures"]["sec6_movement"],
        period_s=config["sec6"]["movement_period_s"],
        window_s=config["experiment"]["window_s"],
    script:
        "../scripts/fig10.py"


rule fig11:
    """Fig. 11: one movement and its hold on Setup B for alpha_N, alpha_H and algFC2, with the metrics."""
    input:
        logs=first_seed_runs("B", experiment="sec6"),
        summary=reference("tables/B_sec6_summary.csv"),
        code=code("analysis"),
    output:
        png=report(reference("figures/fig11.png"), caption="../report/fig11.rst", category="Setup B"),
        pdf=reference("figures/fig11.pdf"),
    log:
        reference("figures/fig11.log"),
    params:
        movement=config["figures"]["sec6_movement"],
        period_s=config["sec6"]["movement_period_s"],
        window_s=config["experiment"]["window_s"],
    script:
        "../scripts/fig11.py"


rule plants_figure:
    """The two plants as the simulation builds them, rendered by PyBullet (sims.pictures.plants):
    the grip, the force sensor's axes and the experimenter's motion labelled."""
    input:
        sims=code("sims"),
        pictures=sorted(str(p) for p in (SIMS_ROOT / "pictures").glob("*.py")),
        code=code("analysis"),
    output:
        png=report(reference("figures/plants.png"), caption="../report/plants.rst", category="Setups"),
        pdf=reference("figures/plants.pdf"),
    log:
        reference("figures/plants.log"),
    params:
        config=sim_config(),
    script:
        "../scripts/plants_figure.py"
