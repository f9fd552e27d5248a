"""Snakemake script of rule panel_reference."""

from sims.files import start_job
from sims.panel import outcome_from_tables, write_outcome

start_job(snakemake.log[0])
outcome = outcome_from_tables(0, snakemake.input.claims, snakemake.input.quantities)
write_outcome(outcome, snakemake.output[0])
