"""Snakemake script of rule sec6_stats."""

from analysis.sec6_tables import make_sec6_tables
from sims.files import start_job

start_job(snakemake.log[0])
out = snakemake.output
make_sec6_tables(snakemake.input.metrics, out.metrics, out.summary, out.ttests)
