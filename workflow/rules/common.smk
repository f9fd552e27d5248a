# Shared helpers: target lists and input functions. No rule lives here.

SIM_KEYS = ("control_period_s", "experiment", "setup_a", "setup_b", "hand")


def sim_config():
    """The part of the config a simulation reads (figure settings do not rerun simulations)."""
    return {key: config[key] for key in SIM_KEYS}


def runs(setup, seeds=None):
    """Every run log of a setup: one per configured case and seed."""
    seeds = config["seeds"] if seeds is None else seeds
    return expand(
        "results/runs/{setup}/{case}/seed{seed}.mcap",
        setup=setup,
        case=config["cases"],
        seed=seeds,
    )


def peak_tables(wildcards):
    """Every per-run peak table of the setup in ``wildcards``."""
    return [
        path.replace("results/runs/", "results/peaks/").replace(".mcap", ".csv")
        for path in runs(wildcards.setup)
    ]


def tables(setup):
    """The pooled tables of a setup."""
    return expand("results/tables/{setup}_{kind}.csv", setup=setup, kind=["peaks", "summary", "ttests", "tracking"])


def figure(name):
    """A figure's PNG and PDF."""
    return [f"results/figures/{name}.png", f"results/figures/{name}.pdf"]


def first_seed_runs(setup):
    """One log per configured case, of the first seed: what a 'typical cycle' figure shows."""
    return runs(setup, seeds=config["seeds"][:1])
