"""Snakemake script of rule engines_figure."""

from analysis.figures.engines import from_tables
from sims.files import start_job

start_job(snakemake.log[0])
from_tables(
    snakemake.input.claims, snakemake.input.peaks, snakemake.output.png, snakemake.output.pdf
)
