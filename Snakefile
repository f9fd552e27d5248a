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
#   results/claims.{csv,md}                      the paper's claims checked (analysis.claims)
#   results/report.html                          snakemake --report results/report.html
#
#   results/realism/<variant>/claims.csv        the claims under one realism variant (sims.realism)
#   results/tables/realism.csv, figures/realism.{png,pdf}   claims × realism variants
#
# Targets: all (default), claims, fig03, fig04, fig06 ... fig11, tables; realism (the claims under
# each realism knob, six whole runs: not part of all); a smoke run: --configfile workflow/config/smoke.yaml
# Every rule has the package code it runs as an input (workflow/rules/common.smk): editing sims/ or
# analysis/ reruns what depends on it.
import sys

from snakemake.utils import min_version, validate

from sims.config import ConfigError, coerce_cli_values
from sims.config import validate as check_config

min_version("9.0")


configfile: "workflow/config/default.yaml"


# A bad config is refused here, before any job, in one line naming the key (sims.config).
try:
    check_config(coerce_cli_values(config), workflow=True)
except ConfigError as error:
    print(f"error: {error}", file=sys.stderr)
    sys.exit(2)
validate(config, "workflow/schemas/config.schema.yaml")  # fills the schema's defaults


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/identify.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/peaks.smk"
include: "workflow/rules/stats.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/claims.smk"
include: "workflow/rules/realism.smk"


rule all:
    default_target: True
    input:
        tables("A"),
        tables("B"),
        R("tables/identified_vs_true.csv"),
        R("claims.csv"),
        figure("fig03"),
        figure("fig04"),
        figure("fig06"),
        figure("fig07"),
        figure("fig08"),
        figure("fig09"),
        figure("fig10"),
        figure("fig11"),


rule realism:
    """The claims with each realism knob of the plants alone and all together (issue 15)."""
    input:
        R("tables/realism.csv"),
        figure("realism"),
