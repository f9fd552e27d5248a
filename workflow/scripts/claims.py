"""Snakemake script of rule claims."""

import sys

from analysis.claims import make_claims

sys.stderr = open(snakemake.log[0], "w")  # noqa: SIM115 (stays open for the job's lifetime)
inputs = dict(snakemake.input.items())
p, out = snakemake.params, snakemake.output
make_claims(inputs, p.config, p.window_s, out.csv, out.md)
