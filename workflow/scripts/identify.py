"""Snakemake script of rule identify."""

import sys

from sims.identify import write_identified

sys.stderr = open(snakemake.log[0], "w")  # noqa: SIM115 (stays open for the job's lifetime)
out = snakemake.output
write_identified(snakemake.wildcards.setup, snakemake.params.config, out.laws, out.pairs)
