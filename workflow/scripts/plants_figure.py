"""Snakemake script of rule plants_figure."""

from analysis.figures.plants import draw
from sims.files import start_job
from sims.pictures.plants import render

start_job(snakemake.log[0])
out = snakemake.output
draw({setup: render(snakemake.params.config, setup) for setup in ("A", "B")}, out.png, out.pdf)
