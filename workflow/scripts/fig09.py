"""Snakemake script of rule fig09."""

import sys

from analysis.figures.fig09 import from_tables

sys.stderr = open(snakemake.log[0], "w")  # noqa: SIM115 (stays open for the job's lifetime)
i, out = snakemake.input, snakemake.output
from_tables(i.summary, i.ttests, out.png, out.pdf)
