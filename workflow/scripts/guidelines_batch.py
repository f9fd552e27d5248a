"""Snakemake script of rule guidelines_batch."""

import sys
from pathlib import Path

import yaml

from analysis.studies.guidelines.sweep import batch_table
from sims.files import start_job, write_csv
from sims.numerics import record
from sims.studies.provenance import write_record

start_job(snakemake.log[0])
w = snakemake.wildcards
member = int(w.member)
if member == 0:
    config = dict(snakemake.params.config)
else:
    config = yaml.safe_load(Path(snakemake.input.member_config).read_text())
friction = Path(snakemake.input.friction)
config["guidelines"] = snakemake.params.guidelines
rows = batch_table(
    config,
    member,
    w.setup,
    w.sweep,
    str(friction) if friction.is_file() else None,
    lambda line: print(line, file=sys.stderr, flush=True),
)
write_csv(rows, snakemake.output[0], index=False)
record(snakemake.output[0])
write_record(snakemake.output[0], snakemake.params.record)
