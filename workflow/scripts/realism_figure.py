"""Snakemake script of rule realism_figure."""

from analysis.figures.realism import from_table
from sims.files import start_job

start_job(snakemake.log[0])
from_table(snakemake.input.table, snakemake.output.png, snakemake.output.pdf)
