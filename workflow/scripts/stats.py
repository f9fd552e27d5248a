"""Snakemake script of rule stats."""

import sys

from analysis.tables import make_tables

sys.stderr = open(snakemake.log[0], "w")  # noqa: SIM115 (stays open for the job's lifetime)
out = snakemake.output
make_tables(snakemake.input, out.peaks, out.summary, out.ttests, out.tracking)
