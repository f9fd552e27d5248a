"""Snakemake script of rule panel_correlation_figure."""

from analysis.figures.panel import correlation_from_table
from sims.files import start_job

start_job(snakemake.log[0])
correlation_from_table(snakemake.input.correlation, snakemake.output.png, snakemake.output.pdf)
