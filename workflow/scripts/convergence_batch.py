"""Snakemake script of the convergence study's batch rules: first stage, follow-up, confirmation."""

import sys

from analysis.studies.convergence.batch import batch_table
from sims.files import start_job, write_csv
from sims.numerics import record
from sims.studies.provenance import write_record

start_job(snakemake.log[0])
w = snakemake.wildcards
rows = batch_table(
    snakemake.params.config,
    w.setup,
    w.experiment,
    w.case,
    int(w.substeps),
    snakemake.input.friction,
    lambda line: print(line, file=sys.stderr, flush=True),
    snakemake.params.get("seeds"),  # a follow-up's or a confirmation's; else convergence.seeds
)
write_csv(rows, snakemake.output[0], index=False)
record(snakemake.output[0])
write_record(snakemake.output[0], snakemake.params.record)
