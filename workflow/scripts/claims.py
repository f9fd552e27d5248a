"""Snakemake script of rule paper_claims."""

from analysis.claims import make_claims
from sims.files import start_job
from sims.log import damaged_logs_removed

start_job(snakemake.log[0])
with damaged_logs_removed():
    inputs = dict(snakemake.input.items())
    p, out = snakemake.params, snakemake.output
    make_claims(inputs, p.config, p.window_s, out.csv, out.md, out.quantities)
