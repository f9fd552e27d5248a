"""Snakemake script of rule panel_baselines_table."""

from analysis.studies.panel.baselines import make_panel_tables
from sims.files import start_job

start_job(snakemake.log[0])
out = snakemake.output
make_panel_tables(snakemake.input.outcomes, out.members, out.comparisons, out.claims)
