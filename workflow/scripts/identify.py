"""Snakemake script of rule identify."""

from sims.files import start_job
from sims.identify import write_identified

start_job(snakemake.log[0])
out = snakemake.output
write_identified(snakemake.wildcards.setup, snakemake.params.config, out.laws, out.pairs)
