"""Snakemake script of rule panel_baselines_figure."""

from analysis.figures.panel_baselines import from_tables
from sims.files import start_job

start_job(snakemake.log[0])
i, out = snakemake.input, snakemake.output
from_tables(i.members, i.comparisons, out.png, out.pdf)
