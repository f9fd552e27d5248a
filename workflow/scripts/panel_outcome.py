"""Snakemake script of rule panel_outcome."""

from sims.files import start_job
from sims.numerics import record
from sims.studies.panel import outcome_from_tables, write_outcome
from sims.studies.provenance import write_record

start_job(snakemake.log[0])
i = snakemake.input
outcome = outcome_from_tables(
    int(snakemake.wildcards.member),
    i.claims,
    i.quantities,
    i.get("baselines"),
    i.get("baseline_claims"),
)
write_outcome(outcome, snakemake.output[0])
record(snakemake.output[0])
write_record(snakemake.output[0], snakemake.params.record)
