# Shared helpers: the results root, the code each stage runs, target lists and input functions.
# No rule lives here.

from pathlib import Path

import analysis
import sims

#: Where every output goes (config key results_dir: results/ for the full run, results-smoke/ for
#: the smoke run, so that a smoke run never overwrites the committed results).
RESULTS = config.get("results_dir", "results")


def R(path):
    """A path under the results root."""
    return f"{RESULTS}/{path}"


def _code(package):
    root = Path(package.__file__).resolve().parent
    return sorted(str(p) for p in [*root.rglob("*.py"), *root.rglob("*.urdf"), *root.rglob("*.mplstyle")])


#: The package code a stage runs, an input of its rules: editing it reruns what depends on it (the
#: analysis stages are downstream of the simulations, so a sims edit reruns them too).
#: (sims/panel.py draws the panel's members and runs them: a member's values reach its run through
#: its config, so editing the module does not rerun the sessions; sims/guidelines.py defines the
#: sweeps, an input of their batches only.)
SIMS_CODE = [p for p in _code(sims) if not p.endswith(("sims/panel.py", "sims/guidelines.py"))]
ANALYSIS_CODE = _code(analysis)
#: What a nested whole run (a panel member, a realism variant) executes: the package code but the
#: panel's and the guidelines' own analysis and the figures, which its paper_claims target does not
#: run (editing them must not rerun every member).
NOT_NESTED = ("analysis/panel.py", "analysis/guidelines.py", "analysis/sweep.py")
NESTED_CODE = [
    *SIMS_CODE,
    *(p for p in ANALYSIS_CODE if "/figures/" not in p and not p.endswith(NOT_NESTED)),
]

#: The keys a simulation reads; the analysis-only keys (windows, rest criteria) are left out, so
#: that changing them does not rerun the sessions.
ANALYSIS_ONLY = {"experiment": ("window_s",), "sec6": ("rest_window_s", "rest_band_m")}
SIM_KEYS = ("control_period_s", "experiment", "sec6", "setup_a", "setup_b", "hand", "force_sensor")


def sim_config():
    """The part of the config a simulation reads (figure and analysis settings do not rerun it)."""
    out = {}
    for key in SIM_KEYS:
        value = config[key]
        if key in ANALYSIS_ONLY:
            value = {k: v for k, v in value.items() if k not in ANALYSIS_ONLY[key]}
        out[key] = value
    return out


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
    return _per_run(R("runs/{setup}/{experiment}/{case}/seed{seed}.mcap"), setup, experiment, seeds)


def sec5_logs(wildcards):
    """Every Sec. 5 session log of the setup in ``wildcards``, in the order of its peak tables."""
    return runs(wildcards.setup)


def sec6_logs(wildcards):
    """Every Sec. 6.2 session log of the setup in ``wildcards``, in the order of its metric tables."""
    return runs(wildcards.setup, experiment="sec6")


def peak_tables(wildcards):
    """Every per-run peak table (Sec. 5) of the setup in ``wildcards``."""
    return _per_run(R("peaks/{setup}/{case}/seed{seed}.csv"), wildcards.setup)


def sec6_tables(wildcards):
    """Every per-run Sec. 6 metric table of the setup in ``wildcards``."""
    return _per_run(R("sec6/{setup}/{case}/seed{seed}.csv"), wildcards.setup, "sec6")


def tables(setup):
    """The pooled tables of a setup: Sec. 5 and Sec. 6."""
    kinds = ["peaks", "summary", "ttests", "tracking", "sec6_metrics", "sec6_summary", "sec6_ttests"]
    return expand(R("tables/{setup}_{kind}.csv"), setup=setup, kind=kinds)


def figure(name):
    """A figure's PNG and PDF."""
    return [R(f"figures/{name}.png"), R(f"figures/{name}.pdf")]


def first_seed_runs(setup, experiment="sec5"):
    """One log per configured case, of the first seed: what a 'typical cycle' figure shows."""
    return runs(setup, seeds=config["seeds"][:1], experiment=experiment)


def identified_friction(wildcards):
    """The identified friction a run's compensator needs: none for NC or with friction_source truth."""
    source = config[f"setup_{wildcards.setup.lower()}"]["compensator"]["friction_source"]
    if wildcards.case == "NC" or source == "truth":
        return []
    return [R(f"identified/{wildcards.setup}.json")]


def c_session_log(setup):
    """The first seed's case-C log of a setup (the reversal claims), or none if C is not configured."""
    if "C" not in config["cases"]:
        return []
    return R(f"runs/{setup}/sec5/C/seed{config['seeds'][0]}.mcap")
