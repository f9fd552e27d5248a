"""Snakemake script of rule fig04."""

from analysis.figures.fig04 import draw
from sims.files import start_job

start_job(snakemake.log[0])
i, out = snakemake.input, snakemake.output
laws, pairs = dict(zip("AB", i.laws, strict=True)), dict(zip("AB", i.pairs, strict=True))
draw(snakemake.params.config, laws, pairs, out.png, out.pdf)
