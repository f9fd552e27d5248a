"""Snakemake script of rule simulate."""

import sys

from sims.experiment import run_to_file

sys.stderr = open(snakemake.log[0], "w")  # noqa: SIM115 (stays open for the job's lifetime)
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
)
