"""Snakemake script of rule panel_verdicts_figure."""

from analysis.figures.panel import verdicts_from_tables
from sims.files import start_job

start_job(snakemake.log[0])
i, o = snakemake.input, snakemake.output
verdicts_from_tables(i.verdicts, i.claims, o.png, o.pdf)
