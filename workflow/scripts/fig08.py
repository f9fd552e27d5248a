"""Snakemake script of rule fig08."""

import sys

from analysis.figures.fig08 import from_logs

sys.stderr = open(snakemake.log[0], "w")  # noqa: SIM115 (stays open for the job's lifetime)
p, out = snakemake.params, snakemake.output
from_logs(snakemake.input, p.first_window, p.window_s, out.png, out.pdf)
