"""Snakemake script of rule fig07."""

from analysis.figures.fig07 import from_tables
from sims.files import start_job

start_job(snakemake.log[0])
i, out = snakemake.input, snakemake.output
from_tables(i.summary, i.ttests, out.png, out.pdf)
