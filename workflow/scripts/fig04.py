"""Snakemake script of rule fig04."""

import sys

from analysis.figures.fig04 import draw

sys.stderr = open(snakemake.log[0], "w")  # noqa: SIM115 (stays open for the job's lifetime)
i, out = snakemake.input, snakemake.output
laws, pairs = dict(zip("AB", i.laws, strict=True)), dict(zip("AB", i.pairs, strict=True))
draw(snakemake.params.config, laws, pairs, out.png, out.pdf)
