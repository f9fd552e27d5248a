"""Snakemake script of rule panel_outcome."""

from sims.files import start_job
from sims.numerics import record
from sims.studies.panel import outcome_from_tables, write_outcome

start_job(snakemake.log[0])
member = int(snakemake.wildcards.member)
outcome = outcome_from_tables(member, snakemake.input.claims, snakemake.input.quantities)
write_outcome(outcome, snakemake.output[0])
record(snakemake.output[0])
