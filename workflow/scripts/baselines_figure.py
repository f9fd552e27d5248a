"""Snakemake script of rule baselines_figure."""

from analysis.figures.baselines import from_tables
from sims.files import start_job

start_job(snakemake.log[0])
i, out = snakemake.input, snakemake.output
from_tables(i.summary, i.comparisons, out.png, out.pdf)
