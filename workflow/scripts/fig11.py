"""Snakemake script of rule fig11."""

from analysis.figures.fig11 import from_runs
from sims.files import start_job
from sims.log import damaged_logs_removed

start_job(snakemake.log[0])
with damaged_logs_removed():
    i, p, out = snakemake.input, snakemake.params, snakemake.output
    from_runs(i.logs, i.summary, p.movement, p.period_s, p.window_s, out.png, out.pdf)
