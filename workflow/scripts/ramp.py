"""Snakemake script of rule ramp."""

import sys

from sims.identify import ramp_test

sys.stderr = open(snakemake.log[0], "w")  # noqa: SIM115 (stays open for the job's lifetime)
ramp_test(snakemake.wildcards.setup, snakemake.params.config).to_csv(
    snakemake.output[0], index=False
)
