"""Snakemake script of rule fig10."""

import sys

from analysis.figures.fig10 import from_runs

sys.stderr = open(snakemake.log[0], "w")  # noqa: SIM115 (stays open for the job's lifetime)
i, p, out = snakemake.input, snakemake.params, snakemake.output
from_runs(i.logs, i.summary, p.movement, p.period_s, out.png, out.pdf)
