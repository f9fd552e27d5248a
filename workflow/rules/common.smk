# Shared helpers: target lists and input functions. No rule lives here.

SIM_KEYS = ("control_period_s", "experiment", "sec6", "setup_a", "setup_b", "hand")


def sim_config():
    """The part of the config a simulation reads (figure settings do not rerun simulations)."""
    return {key: config[key] for key in SIM_KEYS}


def _per_run(pattern, setup, experiment="sec5", seeds=None):
    """``pattern`` expanded over the configured cases and seeds of a setup and experiment."""
    seeds = config["seeds"] if seeds is None else seeds
    cases = config["cases"] if experiment == "sec5" else config["sec6_cases"]
    return expand(pattern, setup=setup, experiment=experiment, case=cases, seed=seeds)


def identify_config():
    """What identification reads: the plants and the identification's own settings."""
    return {**sim_config(), "identification": config["identification"]}


def runs(setup, seeds=None, experiment="sec5"):
    """Every run log of a setup and experiment: one per configured case and seed."""
    return _per_run("results/runs/{setup}/{experiment}/{case}/seed{seed}.mcap", setup, experiment, seeds)


def peak_tables(wildcards):
    """Every per-run peak table (Sec. 5) of the setup in ``wildcards``."""
    return _per_run("results/peaks/{setup}/{case}/seed{seed}.csv", wildcards.setup)


def sec6_tables(wildcards):
    """Every per-run Sec. 6 metric table of the setup in ``wildcards``."""
    return _per_run("results/sec6/{setup}/{case}/seed{seed}.csv", wildcards.setup, "sec6")


def tables(setup):
    """The pooled tables of a setup: Sec. 5 and Sec. 6."""
    kinds = ["peaks", "summary", "ttests", "tracking", "sec6_metrics", "sec6_summary", "sec6_ttests"]
    return expand("results/tables/{setup}_{kind}.csv", setup=setup, kind=kinds)


def figure(name):
    """A figure's PNG and PDF."""
    return [f"results/figures/{name}.png", f"results/figures/{name}.pdf"]


def first_seed_runs(setup, experiment="sec5"):
    """One log per configured case, of the first seed: what a 'typical cycle' figure shows."""
    return runs(setup, seeds=config["seeds"][:1], experiment=experiment)


def identified_friction(wildcards):
    """The identified friction a run's compensator needs: none for NC or with friction_source truth."""
    source = config[f"setup_{wildcards.setup.lower()}"]["compensator"]["friction_source"]
    if wildcards.case == "NC" or source == "truth":
        return []
    return [f"results/identified/{wildcards.setup}.json"]
