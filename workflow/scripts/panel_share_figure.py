"""Snakemake script of rule panel_share_figure."""

from analysis.figures.panel import share_from_tables
from sims.files import start_job

start_job(snakemake.log[0])
i, o = snakemake.input, snakemake.output
share_from_tables(i.verdicts, i.power, o.png, o.pdf)
