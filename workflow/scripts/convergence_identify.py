"""Snakemake script of rule convergence_identify."""

from analysis.studies.convergence.batch import identify_table
from sims.files import start_job, write_csv
from sims.numerics import record
from sims.studies.provenance import write_record

start_job(snakemake.log[0])
w = snakemake.wildcards
rows = identify_table(snakemake.params.config, w.setup, int(w.substeps))
write_csv(rows, snakemake.output[0], index=False)
record(snakemake.output[0])
write_record(snakemake.output[0], snakemake.params.record)
