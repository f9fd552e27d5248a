"""Snakemake script of rules simulate and simulate_study."""

from sims.experiment import run_to_file
from sims.files import start_job

start_job(snakemake.log[0])
w = snakemake.wildcards
friction = snakemake.input.friction[0] if snakemake.input.friction else None
run_to_file(
    w.setup,
    w.case,
    int(w.seed),
    snakemake.params.config,
    snakemake.output[0],
    False,
    w.experiment,
    friction,
    record_loss=snakemake.params.record_loss,
)
