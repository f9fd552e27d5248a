"""Snakemake script of rule ramp."""

from sims.files import start_job, write_csv
from sims.identify import ramp_test

start_job(snakemake.log[0])
table = ramp_test(snakemake.wildcards.setup, snakemake.params.config)
write_csv(table, snakemake.output[0], index=False)
