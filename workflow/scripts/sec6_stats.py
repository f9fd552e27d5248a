"""Snakemake script of rule sec6_stats."""

import sys

from analysis.sec6_tables import make_sec6_tables

sys.stderr = open(snakemake.log[0], "w")  # noqa: SIM115 (stays open for the job's lifetime)
out = snakemake.output
make_sec6_tables(snakemake.input, out.metrics, out.summary, out.ttests)
