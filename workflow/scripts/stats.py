"""Snakemake script of rule stats."""

from analysis.tables import make_tables
from sims.files import start_job

start_job(snakemake.log[0])
out = snakemake.output
make_tables(snakemake.input.peaks, out.peaks, out.summary, out.ttests, out.tracking)
