"""Snakemake script of rule fig08."""

from analysis.figures.fig08 import from_logs
from sims.files import start_job
from sims.log import damaged_logs_removed

start_job(snakemake.log[0])
with damaged_logs_removed():
    p, out = snakemake.params, snakemake.output
    from_logs(snakemake.input.logs, p.first_window, p.window_s, out.png, out.pdf)
