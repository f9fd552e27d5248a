"""Snakemake script of rule realism_table."""

from analysis.studies.realism import realism_table
from sims.files import start_job, write_csv

start_job(snakemake.log[0])
paths = dict(zip(snakemake.params.variants, snakemake.input.claims, strict=True))
write_csv(realism_table(paths), snakemake.output[0], index=False)
