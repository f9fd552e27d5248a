"""Snakemake script of rule peaks."""

import sys

from analysis.peaks import extract_file

sys.stderr = open(snakemake.log[0], "w")  # noqa: SIM115 (stays open for the job's lifetime)
extract_file(snakemake.input[0], snakemake.params.window_s).to_csv(snakemake.output[0], index=False)
