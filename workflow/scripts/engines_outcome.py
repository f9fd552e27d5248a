"""Snakemake script of rule engines_outcome."""

import json

import pandas as pd

from analysis.studies.engines import outcome, session_means
from sims.files import start_job, write_text
from sims.numerics import record
from sims.studies.provenance import write_record

start_job(snakemake.log[0])
inputs = snakemake.input
sessions = pd.concat(
    [
        session_means(pd.read_csv(inputs[f"{setup}_{kind}"]), experiment)
        for setup in "AB"
        for kind, experiment in (("peaks", "sec5"), ("sec6_metrics", "sec6"))
    ],
    ignore_index=True,
)
claims = pd.read_csv(inputs.claims, keep_default_na=False)
result = outcome(snakemake.wildcards.engine, int(snakemake.wildcards.seed), claims, sessions)
write_text(snakemake.output[0], json.dumps(result, indent=1, sort_keys=True) + "\n")
record(snakemake.output[0])
write_record(snakemake.output[0], snakemake.params.record)
