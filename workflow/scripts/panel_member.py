"""Snakemake script of rule panel_member."""

from sims.files import start_job
from sims.panel import run_member, write_outcome

start_job(snakemake.log[0])
member = int(snakemake.wildcards.member)
outcome = run_member(
    member, snakemake.input.config, snakemake.threads, snakemake.log[0], snakemake.params.keep_logs
)
write_outcome(outcome, snakemake.output[0])
