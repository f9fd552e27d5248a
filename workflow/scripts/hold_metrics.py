"""Snakemake script of rule hold_metrics."""

import sys

from analysis.hold import extract_file

sys.stderr = open(snakemake.log[0], "w")  # noqa: SIM115 (stays open for the job's lifetime)
p = snakemake.params
table = extract_file(snakemake.input[0], p.window_s, p.rest_window_s, p.rest_band_m)
table.to_csv(snakemake.output[0], index=False)
