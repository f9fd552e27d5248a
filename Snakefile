# Reproduction of "Some Improvements in Elastoplastic Friction Compensator" in simulation.
#
# Path scheme of results/ (every output has its log beside it, same name, suffix .log; the root is
# the config's results_dir: results/ for the full run, results-smoke/ for the smoke run):
#   results/identified/<setup>.json, <setup>_pairs.csv, <setup>_ramp.csv   friction identified
#                                                (Sec. 2.3) and the ramp test (Sec. 2.2): sims.identify
#   results/runs/<setup>/<experiment>/<case>/seed<k>.mcap   one simulated session (python -m sims run);
#                                                experiment: sec5 (metronome cycles) or sec6 (hold)
#   results/peaks/<setup>/<case>/seed<k>.csv     a sec5 run's 1.5 s windowed force peaks (analysis.peaks)
#   results/sec6/<setup>/<case>/seed<k>.csv      a sec6 run's per-movement metrics (analysis.hold)
#   results/tables/<setup>_{peaks,summary,ttests,tracking}.csv   pooled peaks, mean ± sd, t-tests,
#                                                and how well the experimenter tracks the markers
#   results/tables/<setup>_sec6_{metrics,summary,ttests}.csv   the same for Sec. 6.2
#   results/tables/identified_vs_true.csv        identified against true friction
#   results/figures/figNN.{png,pdf}              one figure per target (fig03, fig04, fig06, ...)
#   results/figures/plants.{png,pdf}             the two plants as simulated (sims.pictures.plants)
#   results/tables/claims_paper.{csv,md}, claims_quantities.csv   the claims checked paper-style on
#                                                this run (analysis.claims), and what each measured
#   results/panel/m<k>/                          panel member k's configuration (sims.studies): the same
#                                                paths as above below it (runs/ temporary), config.yaml,
#                                                and outcome.json (committed: its verdicts and inequalities)
#   results/tables/panel_{members,verdicts,claims,correlation}.csv   the panel (analysis.studies.panel.verdicts)
#   results/figures/panel_{verdicts,correlation}.{png,pdf}
#   results/claims.{csv,md}                      the claims: paper-style and over the panel
#   <outcome>.provenance                         beside each study outcome: the digests of the code and
#                                                configuration it was made from (committed; current ones are
#                                                read as committed, --config 'regenerate=[<study>]' remakes them)
#   results/last_run.txt                         what the last run made and read as committed
#   results/report.html                          snakemake --report results/report.html
#
#   results/realism/<variant>/                   a realism variant's configuration (sims.studies), as a
#                                                member's; its tables/claims_paper.csv committed
#   results/tables/realism.csv, figures/realism.{png,pdf}   claims × realism variants
#
#   results/engines/<engine>/s<seed>/outcome.json   the paper-style run on one engine and seed: its
#                                                verdicts and session mean peaks (committed)
#   results/tables/engines{,_peaks}.csv, figures/engines.{png,pdf}   what changes with the engine
#
#   results/guidelines/m<k>/<setup>_<sweep>.csv  one sweep's rows on member k (sims.studies.guidelines, analysis.studies.guidelines.sweep;
#                                                committed: the batch's outcome)
#   results/tables/guidelines{,_points}.csv, saw{,_ttests}.csv   the guidelines and PD_saw vs PD
#   results/figures/guidelines_{maps,curves}.{png,pdf}, saw.{png,pdf}
#
#   results/tables/baselines_{summary,ttests}.csv, figures/baselines.{png,pdf}   PD against the
#                                                field's compensators (config baseline_cases), paper-style
#
#   results/convergence/<setup>/<experiment>/<case>/s<k>.csv   one case's seed ensemble at k physics
#                                                steps a tick, reduced to rows (committed: the batch's
#                                                outcome); <setup>/identify/s<k>.csv the identification at k
#   results/tables/convergence{,_steps,_identified}.csv, figures/convergence.{png,pdf}   each step
#                                                against the finest (sims.studies.convergence)
#
# Studies (sims.studies): a panel member or realism variant is a configuration derived from this
# config, and the rules below run it as they run the reference one: their outputs take the
# configuration's results root as the wildcard {root} (workflow/rules/common.smk), so every
# member's sessions are simulate jobs of this one DAG (no nested Snakemake).
#
# Targets: all (default: the paper-style run, then the panel's tables from its members' outcomes:
# the committed ones where current, sims.studies.provenance), paper (the paper-style run alone,
# with PD against the baselines), claims, panel, fig03, fig04, fig06 ... fig11, tables, baselines,
# plants_figure; realism (the claims under
# each realism knob, five more configurations: not part of all); engines (the paper-style run on
# PyBullet and MuJoCo with several seeds, sims.studies.engines: not part of all); guidelines (the paper's future work, issue
# 18: sweeps and the saw-wave dither; not part of all); convergence (the physics step's seed
# ensembles, sims.studies.convergence: not part of all); a smoke run: --configfile workflow/config/smoke.yaml
# Every rule has the package code it runs as an input (workflow/rules/common.smk): editing sims/ or
# analysis/ reruns what depends on it.
import sys

from snakemake.utils import min_version, validate

from sims.errors import UserError  # importing sims pins the kernels for every job (sims.numerics)
from sims.files import remove_stale_temporaries
from workflow.guards import check_workflow_paths, stop_workflow_cleanly_on_signals
from sims.studies import check_outcomes, check_workflow_config

min_version("9.0")


configfile: "workflow/config/default.yaml"


# A bad config is refused here, before any job, in one line naming the key (sims.config), and so
# is a panel whose ranges are bad or whose members the simulation cannot run (sims.studies.panel), a
# results_dir outside the project or that cannot be written, an interpreter path that Snakemake
# cannot run (workflow/guards.py), and a damaged committed outcome (sims.studies: before any job, as
# Snakemake deletes a failed job's outputs, the committed tables among them).
try:
    check_workflow_config(config)
    check_workflow_paths(config.get("results_dir", "results"))
    check_outcomes(config)
except UserError as error:
    print(f"error: {error}", file=sys.stderr)
    sys.exit(2)
validate(config, "workflow/schemas/config.schema.yaml")  # fills the schema's defaults


report: "workflow/report/workflow.rst"


onstart:
    # What a process killed outright (kill -9) left half-written: never taken for a result, and
    # removed here rather than only when that output is next written; a temporary that a live
    # writer holds (a second run in this clone) is left to it (sims.files).
    for stale in remove_stale_temporaries(config.get("results_dir", "results")):
        print(f"removed the stale temporary {stale}", file=sys.stderr)
    # SIGTERM and Ctrl-C end the run without the deadlock of Snakemake 9.27.1's own handler.
    stop_workflow_cleanly_on_signals(workflow.scheduler)


onsuccess:
    # what this run made and which study outcomes it read as committed (common.smk)
    report_provenance()


include: "workflow/rules/common.smk"
include: "workflow/rules/code.smk"
include: "workflow/rules/identify.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/peaks.smk"
include: "workflow/rules/stats.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/claims.smk"
include: "workflow/rules/panel.smk"
include: "workflow/rules/realism.smk"
include: "workflow/rules/guidelines.smk"
include: "workflow/rules/engines.smk"
include: "workflow/rules/convergence.smk"
include: "workflow/rules/baselines.smk"


PAPER = [
    reference_sessions(),
    tables("A"),
    tables("B"),
    reference("tables/identified_vs_true.csv"),
    reference("tables/claims_paper.csv"),
    *[figure(f"fig{n:02d}") for n in (3, 4, 6, 7, 8, 9, 10, 11)],
    *BASELINES,
    *figure("plants"),
]


rule all:
    """The paper-style reproduction, then the panel and the claims table with both."""
    default_target: True
    input:
        PAPER,
        reference("claims.csv"),
        figure("panel_verdicts"),
        figure("panel_correlation"),
        figure("panel_share"),
        reference("tables/panel_dependence_validation.csv"),
        PANEL_BASELINES,


rule paper:
    """The paper-style reproduction alone: one experimenter on one device (member 0)."""
    input:
        PAPER,


rule panel:
    """The panel's tables and figures."""
    input:
        reference("tables/panel_claims.csv"),
        figure("panel_verdicts"),
        figure("panel_correlation"),
        figure("panel_share"),
        reference("tables/panel_dependence_validation.csv"),
        PANEL_BASELINES,


rule baselines:
    """PD against the field's compensators on the reference's sessions: the tables and the figure."""
    input:
        BASELINES,


rule realism:
    """The claims with each realism knob of the plants alone and all together."""
    input:
        reference("tables/realism.csv"),
        figure("realism"),


rule engines:
    """The paper-style run on each physics engine with several session seeds: per claim the
    verdict on each engine, per case and direction the mean peaks and a paired test."""
    input:
        reference("tables/engines.csv"),
        reference("tables/engines_peaks.csv"),
        figure("engines"),


rule convergence:
    """The physics step's convergence: every case's seed ensemble at each step against the
    finest, the step each setup's statistics agree at, and the identification at each step."""
    input:
        reference("tables/convergence.csv"),
        reference("tables/convergence_steps.csv"),
        reference("tables/convergence_identified.csv"),
        figure("convergence"),


rule guidelines:
    """The paper's future work: the design parameters' maps and curves, the guidelines
    table, and PD with the encoder-triggered saw-wave dither against PD."""
    input:
        reference("tables/guidelines.csv"),
        reference("tables/saw.csv"),
        figure("guidelines_maps"),
        figure("guidelines_curves"),
        figure("saw"),
