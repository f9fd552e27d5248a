"""Snakemake script of rule fig03."""

from analysis.figures.fig03 import from_tables
from sims.files import start_job

start_job(snakemake.log[0])
i, out = snakemake.input, snakemake.output
from_tables(i.ramp_a, i.ramp_b, out.png, out.pdf)
