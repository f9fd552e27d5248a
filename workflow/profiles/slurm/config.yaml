# The workflow on a SLURM cluster, through Snakemake's executor plugin (docs/cluster.md).
# Install the plugin once (the optional dependency group `cluster`, pinned in uv.lock):
#   uv sync --group cluster
# then, on the cluster's login node, in this folder:
#   uv run --group cluster snakemake --profile workflow/profiles/slurm
# Every job's own log is beside its output as in a local run; SLURM's logs of failed jobs are in
# .snakemake/slurm_logs/rule_<rule>/<wildcards>/<jobid>.log (successful ones are deleted).
#
# What a site changes (marked SITE below): the partition, and an account where the site needs one
# (replace slurm-no-account with default-resources: slurm_account: <name>).
#
# Resources, measured on this workstation (2 cores, 24 GiB; `uv run python -m sims.bench` and the
# job times and peak RSS of a full local run, docs/cluster.md), each with a margin:
# memory about twice the measured peak, runtime (minutes) at least three times the measured wall
# time and never below 5, since a job killed at its limit costs more than a generous limit.

executor: slurm
jobs: 100                            # chosen: submissions in flight; the default run has ~420 jobs, most of them sessions
# What one job may take, for the grouped jobs below: Snakemake sums the cores and memory of a
# group's jobs that could run in parallel and stacks them in series to stay within these, so a
# group asks for no more than one node has (SITE: a node's cores and memory).
cores: 2
resources:
  - mem_mb=8000
latency-wait: 60                     # chosen: a shared file system may show a job's outputs late
slurm-status-command: squeue         # the one-node test cluster has no accounting (no sacct); squeue works everywhere
slurm-no-account: true               # SITE: remove, and set slurm_account below, where accounts are required
slurm-init-seconds-before-status-checks: 5   # chosen: most jobs here run for seconds to minutes

default-resources:
  slurm_partition: main              # SITE: the partition to run in ("main" on the one-node cluster)
  mem_mb: 1000                       # analysis and figure jobs: peak RSS 150–250 MB
  runtime: 5                         # minutes; analysis and figure jobs: 2–8 s each
  cpus_per_task: 1

set-resources:
  simulate:
    mem_mb: 1500                     # a Setup B session: peak RSS 603 MB (sims.bench)
    runtime: 5                       # a Setup B session: 16.7 s (sims.bench); Setup A 3.3 s
  simulate_study:                    # a panel member's or realism variant's session: the same
    mem_mb: 1500
    runtime: 5
  identify:
    mem_mb: 1500                     # Setup B's identification: 3 joints, each a short session
    runtime: 5                       # 3.5 s (job times of a full run)
  guidelines_batch:
    mem_mb: 1500                     # one session at a time, in memory (no log): a Setup B session's 603 MB
    runtime: 25                      # the longest batch, Setup B's 42-point α × R_d map of 10-cycle sessions: 421 s on 2 busy cores (docs/guidelines.md)

# Short jobs go to the scheduler together, not one two-second job each: a group's connected jobs
# run as one SLURM job, and group-components packs that many unconnected ones into it.
groups:
  simulate_study: sessions           # a study's sessions (panel members, realism variants): seconds to a minute each
  ramp: short
  identify: short
  panel_config: short
  peaks: analysis
  hold_metrics: analysis
  stats: analysis
  stats_study: analysis
  sec6_stats: analysis
  sec6_stats_study: analysis
  identified_vs_true: analysis
  identified_vs_true_study: analysis
  paper_claims: analysis
  panel_outcome: analysis
  fig03: figures
  fig04: figures
  fig06: figures
  fig07: figures
  fig08: figures
  fig09: figures
  fig10: figures
  fig11: figures
  panel_table: panel
  claims: panel
  panel_verdicts_figure: panel
  panel_correlation_figure: panel
  guidelines_table: panel
  guidelines_maps_figure: figures
  guidelines_curves_figure: figures
  saw_figure: figures
group-components:
  sessions: 16                       # chosen: one configuration's worth of sessions a SLURM job (2 cores: 1–3 min in all)
  short: 20                          # up to 20 identifications, ramps and member configs in one job
  analysis: 20
  figures: 10
  panel: 4
