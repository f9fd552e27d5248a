"""Snakemake script of rule fig03."""

import sys

from analysis.figures.fig03 import from_tables

sys.stderr = open(snakemake.log[0], "w")  # noqa: SIM115 (stays open for the job's lifetime)
i, out = snakemake.input, snakemake.output
from_tables(i.ramp_a, i.ramp_b, out.png, out.pdf)
